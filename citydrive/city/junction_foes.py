"""`JunctionFoeReader`: the vehicles whose way across a junction crosses or merges with the
ego's, and who gives way to whom.

Which links conflict and which link must give way to which come from the junction's logic in
the net (its request table: `foes` and `response` per link index). A link that waits inside
the junction (a left turn with an internal stop) gives way there, not at the entry, so its
response leaves those foes out; for them the link states decide: a major link (`M`, `G`, `O`)
has priority over a minor one. A foe whose signal shows red has no priority. The foes' lanes
and next links are read from SUMO, for the few vehicles near the junction only.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

from citydrive.city._libsumo import libsumo as ls
from citydrive.world import link_states
from citydrive.world.drive_graph import TURNAROUNDS
from citydrive.world.geometry import Connection, RoadGeometry
from citydrive.world.junction_links import JunctionLinks
from citydrive.world.snapshot import JunctionFoe, NearbyVehicle
from citydrive.world.turnaround import LOOK_RANGE

FOE_LOOKAHEAD = 50.0
"""Foes are read while the ego is this close to a stop line, or inside a junction [m]."""
FOE_WALK = 100.0
"""A vehicle is followed along its next links up to this far from the junction [m]."""
FOE_RADIUS = 100.0
"""Vehicles this close to the junction's centre are candidates [m]."""


class JunctionFoeReader:
    """Junction foes of the ego, from the net's junction logic and the foes' next links."""

    def __init__(self, geometry: RoadGeometry, links: JunctionLinks):
        self.geometry = geometry
        self.links = links
        self._index: dict[tuple[str, str | None], int] = {}
        self._indexed: set[str] = set()

    def read(
        self,
        junction_id: str,
        ego_link: Connection,
        ego_state: str | None,
        nearby: Sequence[NearbyVehicle],
        signals: Mapping[str, str],
    ) -> tuple[JunctionFoe, ...]:
        """The foes of the ego crossing `junction_id` over `ego_link` (current state
        `ego_state`), among the `nearby` vehicles, sorted by id."""
        node = self.geometry.net.getNode(junction_id)
        ego_index = self._link_index(junction_id, ego_link)
        if ego_index is None:
            return ()
        cx, cy = self.geometry.junction_position(junction_id)
        # a car turning round at walking speed needs the way clear for longer
        reach = LOOK_RANGE if ego_link.direction in TURNAROUNDS else FOE_RADIUS
        foes = []
        for vehicle in nearby:
            if (vehicle.x - cx) ** 2 + (vehicle.y - cy) ** 2 > reach * reach:
                continue
            found = self._foe_link(vehicle.id, junction_id, reach)
            if found is None:
                continue
            link, distance = found
            foe_index = self._link_index(junction_id, link)
            if foe_index is None or foe_index == ego_index:
                continue
            if not _bit(node._foes.get(ego_index, ""), foe_index):
                continue
            foe_state = _state(link, signals)
            foes.append(
                JunctionFoe(
                    vehicle_id=vehicle.id,
                    ego_yields=_gives_way(node, ego_index, ego_state, foe_index, foe_state),
                    foe_yields=_gives_way(node, foe_index, foe_state, ego_index, ego_state),
                    foe_distance=distance,
                    link_state=foe_state,
                )
            )
        return tuple(sorted(foes, key=lambda f: f.vehicle_id))

    def _foe_link(
        self, vehicle_id: str, junction_id: str, walk: float = FOE_WALK
    ) -> tuple[Connection, float] | None:
        """The link a vehicle takes across the junction, and its distance to the junction
        [m] (negative inside it), or None if it is not about to cross it. A vehicle some
        short roads away (round a roundabout, through a cluster of small junctions) is
        followed along its next links up to `walk` [m]."""
        lane_id = ls.vehicle.getLaneID(vehicle_id)
        if not lane_id:
            return None
        geometry = self.geometry
        lane = geometry.lane(lane_id)
        position = ls.vehicle.getLanePosition(vehicle_id)
        if lane.is_internal:
            link = self.links.link_of(lane_id)
            if link is None:
                return None
            if link.junction_id == junction_id:
                return link, -(self._internal_before(link, lane_id) + position)
            # on its way out of another junction: from the road it goes into
            lane_id = link.to_lane
            distance = lane.length - position + geometry.lane(lane_id).length
        else:
            distance = lane.length - position
        for to_lane, *_, via, _state, _direction, via_length in ls.vehicle.getNextLinks(vehicle_id):
            if distance > walk:
                return None
            if geometry.lane(lane_id).junction_id == junction_id:
                for link in geometry.connections(lane_id):
                    if link.via_lane == (via or None) and link.to_lane == to_lane:
                        return link, distance
                return None
            distance += via_length + geometry.lane(to_lane).length
            lane_id = to_lane
        return None

    def _internal_before(self, link: Connection, lane_id: str) -> float:
        """Length of the link's internal lanes before `lane_id` [m]."""
        total = 0.0
        for internal in self.links.chain(link.via_lane):
            if internal == lane_id:
                break
            total += self.geometry.lane(internal).length
        return total

    def _link_index(self, junction_id: str, link: Connection) -> int | None:
        """The link's index in the junction's request table (SUMO's order: the incoming
        lanes in turn, each lane's links in order, walking-area links left out)."""
        if junction_id not in self._indexed:
            self._indexed.add(junction_id)
            net = self.geometry.net
            node = net.getNode(junction_id)
            index = 0
            for lane_id in node._incLanes:
                if not net.hasEdge(lane_id.rsplit("_", 1)[0]):
                    continue
                for c in net.getLane(lane_id).getOutgoing():
                    to_function = c.getToLane().getEdge().getFunction()
                    from_function = c.getFromLane().getEdge().getFunction()
                    if to_function == "walkingarea" or (
                        from_function == "walkingarea" and to_function != "crossing"
                    ):
                        continue
                    key = (c.getFromLane().getID(), c.getViaLaneID() or c.getToLane().getID())
                    self._index[key] = index
                    index += 1
        return self._index.get((link.from_lane, link.via_lane or link.to_lane))


def _bit(bits: str, index: int) -> bool:
    """SUMO's request bit strings are read from the right: link 0 is the last character."""
    return 0 <= index < len(bits) and bits[-(index + 1)] == "1"


def _gives_way(node, index: int, state: str | None, other: int, other_state: str | None) -> bool:
    """True if link `index` (state `state`) must give way to the conflicting link `other`."""
    if other_state is not None and other_state in link_states.RED:
        return False
    if _bit(node._prohibits.get(index, ""), other):
        return True
    return (
        state is not None
        and other_state is not None
        and state not in link_states.PRIORITY
        and other_state in link_states.PRIORITY
    )


def _state(link: Connection, signals: Mapping[str, str]) -> str | None:
    """A link's current state: its signal's colour, or its fixed state from the net."""
    if link.tls_id is None:
        return link.state
    states = signals.get(link.tls_id)
    if states is None:
        states = ls.trafficlight.getRedYellowGreenState(link.tls_id)
    if 0 <= link.tls_link_index < len(states):
        return states[link.tls_link_index]
    return None
