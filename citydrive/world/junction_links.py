"""`JunctionLinks`: which link (incoming lane -> outgoing lane) each internal lane of a
junction belongs to, and the speed limit that holds on it.

SUMO gives an internal lane the design speed of its turn (10 km/h on a tight right turn, the
roundabout's speed on a roundabout), which is not a speed limit. Inside a junction the limit
is the higher of the limits of the road the car came from and the road it goes into.
"""

from __future__ import annotations

from citydrive.world.errors import CityError
from citydrive.world.geometry import Connection, RoadGeometry

MAX_CHAIN = 8
"""No link runs through more internal lanes than this (a guard against loops) [-]."""


class JunctionLinks:
    """Internal lanes by their links, read lazily one junction at a time."""

    def __init__(self, geometry: RoadGeometry):
        self.geometry = geometry
        self._links: dict[str, Connection] = {}
        self._chains: dict[str, tuple[str, ...]] = {}
        self._read: set[str] = set()

    def link_of(self, internal_lane: str) -> Connection | None:
        """The link an internal lane is part of; None for an unknown lane or one that belongs
        to no link from a normal lane (pedestrian crossings, walking areas)."""
        link = self._links.get(internal_lane)
        if link is None and internal_lane.startswith(":"):
            try:
                junction = self.geometry.lane(internal_lane).junction_id
            except CityError:  # a lane the net does not have: no link
                return None
            if junction is not None and junction not in self._read:
                self._read_junction(junction)
                link = self._links.get(internal_lane)
        return link

    def lanes_after(self, internal_lane: str) -> tuple[str, ...]:
        """The lanes a car on `internal_lane` drives next on its link: the rest of the link's
        internal lanes, then the outgoing lane; () for an unknown lane."""
        link = self.link_of(internal_lane)
        if link is None:
            return ()
        chain = self._chains[link.via_lane or ""]
        return (*chain[chain.index(internal_lane) + 1 :], link.to_lane)

    def chain(self, via_lane: str | None) -> tuple[str, ...]:
        """The internal lanes of the link whose first internal lane is `via_lane`, in order;
        () for None."""
        if via_lane is None:
            return ()
        self.link_of(via_lane)
        return self._chains.get(via_lane, (via_lane,))

    def speed_limit(self, internal_lane: str) -> float | None:
        """The limit inside a junction on `internal_lane`: the higher of the limits of the
        link's incoming and outgoing lanes [m/s]; None for an unknown lane."""
        link = self.link_of(internal_lane)
        if link is None:
            return None
        geometry = self.geometry
        return max(geometry.speed_limit(link.from_lane), geometry.speed_limit(link.to_lane))

    def _read_junction(self, junction_id: str) -> None:
        self._read.add(junction_id)
        geometry = self.geometry
        for edge_id in geometry.incoming_edges(junction_id):
            for lane_id in geometry.edge_lanes(edge_id):
                for link in geometry.connections(lane_id):
                    if link.via_lane is None:
                        continue
                    chain = self._follow(link.via_lane)
                    self._chains[link.via_lane] = chain
                    for internal in chain:
                        self._links.setdefault(internal, link)

    def _follow(self, via_lane: str) -> tuple[str, ...]:
        chain = []
        lane: str | None = via_lane
        net = self.geometry.net
        while lane is not None and lane.startswith(":") and len(chain) < MAX_CHAIN:
            chain.append(lane)
            onward = net.getLane(lane).getOutgoing()
            lane = (onward[0].getViaLaneID() or None) if onward else None
        return tuple(chain)
