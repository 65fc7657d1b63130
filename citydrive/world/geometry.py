"""Road geometry of a SUMO network, read with sumolib (no simulation needed).

`RoadGeometry` answers what the lesson, the drivers and the viewer need to know about the
roads: lane shapes, widths and speed limits, stop lines, junction shapes and types, the
connections leaving a lane with their direction, and routes. It works on any valid SUMO
network, from a netgenerate grid to a large city extract: loading is one pass of sumolib,
and everything else is computed on demand and cached per lane or edge.
"""

from __future__ import annotations

import bisect
import itertools
import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from functools import cached_property
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
import sumolib

from citydrive.physics.types import Indicator
from citydrive.world import routes
from citydrive.world.drive_graph import PASSENGER, DriveGraph
from citydrive.world.errors import CityError
from citydrive.world.pose import Pose

if TYPE_CHECKING:
    from citydrive.cars.spec import CarSpec

"""The SUMO vehicle class of the learner's car and of the background traffic."""

DIRECTION_PREFERENCE: dict[str, tuple[str, ...]] = {
    "off": ("s", "R", "L", "r", "l", "t"),
    "hazard": ("s", "R", "L", "r", "l", "t"),
    "left": ("l", "L", "s", "R", "r", "t"),
    "right": ("r", "R", "s", "L", "l", "t"),
}
"""SUMO link directions in order of preference for each indicator position: straight-most
first when not indicating. `s` straight, `r`/`l` right/left, `R`/`L` partly right/left,
`t` turnaround."""


@dataclass(frozen=True)
class LaneInfo:
    """One lane of the network."""

    id: str
    edge_id: str
    index: int
    """0 is the right-most lane."""
    shape: tuple[tuple[float, float], ...]
    """Centre line from start to end [m]."""
    width: float
    """[m]"""
    speed_limit: float
    """[m/s]"""
    length: float
    """Length as SUMO counts lane positions [m]; may differ slightly from the shape's."""
    is_internal: bool
    """True for a lane inside a junction (id starts with ':')."""
    junction_id: str | None
    """The junction the lane ends at (normal lane) or lies in (internal lane)."""


@dataclass(frozen=True)
class Connection:
    """A link from one lane across a junction into another."""

    from_lane: str
    to_lane: str
    via_lane: str | None
    """The internal lane inside the junction, None where the net has none."""
    direction: str
    """SUMO link direction: `s`, `l`, `r`, `L`, `R`, `t`."""
    state: str
    """Link state as built into the net (`M`, `m`, `=`, `s`, `w`, `o`, `O`, ...); a signal's
    current colour is only known while the simulation runs."""
    tls_id: str | None
    tls_link_index: int
    """Index into the signal state string, -1 without a signal."""
    junction_id: str
    passenger: bool = True
    """True if the link itself allows passenger cars (its lanes may still not)."""


class RoadGeometry:
    """Geometry and topology of one SUMO network."""

    def __init__(self, net: sumolib.net.Net, net_path: Path):
        self.net = net
        """The sumolib network, for anything not covered here."""
        self.net_path = net_path
        self._lanes: dict[str, LaneInfo] = {}
        self._lane_arc: dict[str, tuple[list[float], float]] = {}
        self._connections: dict[str, tuple[Connection, ...]] = {}
        self._next_edges: dict[str, tuple[tuple[str, str], ...]] = {}

    @classmethod
    def load(cls, net_path: str | Path) -> RoadGeometry:
        """Read a `.net.xml` (internal lanes and signal programs included)."""
        path = Path(net_path)
        if not path.is_file():
            raise CityError(f"network file not found: {path}")
        try:
            net = sumolib.net.readNet(str(path), withInternal=True, withPrograms=True)
        except Exception as error:  # sumolib raises whatever its XML parser raises
            raise CityError(f"cannot read the SUMO network {path}: {error}") from error
        return cls(net, path)

    # --- lanes -------------------------------------------------------------------------

    def lane(self, lane_id: str) -> LaneInfo:
        """The lane `lane_id`; raises `CityError` if the net has no such lane."""
        info = self._lanes.get(lane_id)
        if info is None:
            try:
                lane = self.net.getLane(lane_id)
            except KeyError:
                raise CityError(f"the network has no lane '{lane_id}'") from None
            edge = lane.getEdge()
            internal = edge.getFunction() == "internal"
            node = edge.getFromNode() if internal else edge.getToNode()
            info = LaneInfo(
                id=lane_id,
                edge_id=edge.getID(),
                index=lane.getIndex(),
                shape=tuple((float(x), float(y)) for x, y in lane.getShape()),
                width=float(lane.getWidth()),
                speed_limit=float(lane.getSpeed()),
                length=float(lane.getLength()),
                is_internal=internal,
                junction_id=node.getID() if node is not None else None,
            )
            self._lanes[lane_id] = info
        return info

    def lane_allows_passenger_cars(self, lane_id: str) -> bool:
        """True if a passenger car may use the lane."""
        self.lane(lane_id)  # a clear error for an unknown lane
        return bool(self.net.getLane(lane_id).allows(PASSENGER))

    def lane_shape(self, lane_id: str) -> np.ndarray:
        """Centre line of a lane as an (n, 2) array [m]."""
        return np.array(self.lane(lane_id).shape, dtype=float)

    def lane_width(self, lane_id: str) -> float:
        """Lane width [m]."""
        return self.lane(lane_id).width

    def speed_limit(self, lane_id: str) -> float:
        """Speed limit of a lane [m/s]."""
        return self.lane(lane_id).speed_limit

    def lane_pose(self, lane_id: str, lane_pos: float) -> Pose:
        """Point on a lane's centre line `lane_pos` [m] from its start (SUMO lane position,
        clamped to the lane): (x [m], y [m], heading [rad, CCW from east])."""
        cumulative, scale = self._arc(lane_id)
        shape = self.lane(lane_id).shape
        s = min(max(lane_pos, 0.0), self.lane(lane_id).length) * scale
        i = min(max(bisect.bisect_right(cumulative, s) - 1, 0), len(shape) - 2)
        (x0, y0), (x1, y1) = shape[i], shape[i + 1]
        segment = cumulative[i + 1] - cumulative[i]
        f = 0.0 if segment <= 0.0 else (s - cumulative[i]) / segment
        return Pose(x0 + f * (x1 - x0), y0 + f * (y1 - y0), math.atan2(y1 - y0, x1 - x0))

    def _arc(self, lane_id: str) -> tuple[list[float], float]:
        """Cumulative shape length at each vertex, and shape length per SUMO lane metre."""
        arc = self._lane_arc.get(lane_id)
        if arc is None:
            info = self.lane(lane_id)
            cumulative = [0.0]
            for (x0, y0), (x1, y1) in itertools.pairwise(info.shape):
                cumulative.append(cumulative[-1] + math.hypot(x1 - x0, y1 - y0))
            scale = cumulative[-1] / info.length if info.length > 0 and cumulative[-1] > 0 else 1.0
            arc = (cumulative, scale)
            self._lane_arc[lane_id] = arc
        return arc

    def start_lane(self, edge_id: str) -> str:
        """The right-most lane of an edge a passenger car may use."""
        for lane_id in self.edge_lanes(edge_id):
            if self.lane_allows_passenger_cars(lane_id):
                return lane_id
        raise CityError(f"edge '{edge_id}' has no lane a passenger car may use")

    def vertex_positions(self, lane_id: str) -> list[float]:
        """SUMO lane position of each vertex of a lane's shape [m]."""
        cumulative, scale = self._arc(lane_id)
        return [c / scale for c in cumulative]

    def stop_line(self, lane_id: str) -> tuple[float, float]:
        """Where a lane meets its junction: the end of its centre line (x, y) [m]."""
        return self.lane(lane_id).shape[-1]

    # --- edges and junctions -----------------------------------------------------------

    def has_edge(self, edge_id: str) -> bool:
        """True if the net has an edge (normal or internal) of this id."""
        return self.net.hasEdge(edge_id)

    def edge_function(self, edge_id: str) -> str:
        """SUMO edge function: '' for a normal road, 'internal', 'crossing', 'walkingarea'
        or 'connector'."""
        return self._edge(edge_id).getFunction()

    def edge_length(self, edge_id: str) -> float:
        """Length of an edge [m]."""
        return float(self._edge(edge_id).getLength())

    def edge_lanes(self, edge_id: str) -> tuple[str, ...]:
        """Lane ids of an edge, right-most first."""
        return tuple(lane.getID() for lane in self._edge(edge_id).getLanes())

    def edge_end_junction(self, edge_id: str) -> str:
        """The junction an edge leads into."""
        return self._edge(edge_id).getToNode().getID()

    def passable(self, edge_id: str) -> bool:
        """A road with one lane and a lane the other way beside it: an obstruction on it
        is passed on the other side."""
        return len(self.edge_lanes(edge_id)) == 1 and self.opposite_edge(edge_id) is not None

    def opposite_edge(self, edge_id: str) -> str | None:
        """The normal edge running the other way between the same two junctions, if any."""
        edge = self._edge(edge_id)
        start = edge.getFromNode()
        for other in edge.getToNode().getOutgoing():
            if other.getToNode() == start and not other.isSpecial():
                return other.getID()
        return None

    def incoming_edges(self, junction_id: str) -> tuple[str, ...]:
        """The normal edges that lead into a junction."""
        return tuple(
            edge.getID() for edge in self._node(junction_id).getIncoming() if not edge.isSpecial()
        )

    def edge_start_junction(self, edge_id: str) -> str:
        """The junction an edge starts from."""
        return self._edge(edge_id).getFromNode().getID()

    def junction_type(self, junction_id: str) -> str:
        """SUMO junction type: 'priority', 'traffic_light', 'right_before_left',
        'allway_stop', 'priority_stop', 'dead_end', 'internal', ..."""
        return self._node(junction_id).getType()

    def junction_shape(self, junction_id: str) -> np.ndarray:
        """Outline of a junction as an (n, 2) array [m]; empty where the net has none."""
        shape = self._node(junction_id).getShape()
        return np.array([(p[0], p[1]) for p in shape], dtype=float).reshape(-1, 2)

    def junction_position(self, junction_id: str) -> tuple[float, float]:
        """Centre point of a junction (x, y) [m]."""
        x, y = self._node(junction_id).getCoord()[:2]
        return float(x), float(y)

    def point_in_junction(self, junction_id: str, x: float, y: float) -> bool:
        """True if (x, y) [m] lies inside the junction's outline."""
        shape = self._node(junction_id).getShape()
        inside = False
        n = len(shape)
        for i in range(n):
            x0, y0 = shape[i][0], shape[i][1]
            x1, y1 = shape[(i + 1) % n][0], shape[(i + 1) % n][1]
            if (y0 > y) != (y1 > y) and x < x0 + (y - y0) * (x1 - x0) / (y1 - y0):
                inside = not inside
        return inside

    def signal_plan(self, tls_id: str) -> tuple[str, ...]:
        """The state strings of the phases of a signal's first program, as built into the net
        (a running simulation may switch programs).

        Raises:
            CityError: the network has no signal `tls_id`.
        """
        try:
            programs = self.net.getTLS(tls_id).getPrograms()
        except KeyError:
            raise CityError(f"the network has no traffic light '{tls_id}'") from None
        program = programs[min(programs)]
        return tuple(phase.state for phase in program.getPhases())

    def long_signal_phases(self, longer_than: float) -> tuple[tuple[str, float], ...]:
        """Traffic lights whose first program has a phase longer than `longer_than` [s]:
        (light id, its longest phase [s]), in net order. Some demo networks hold a light at
        one colour for 1000 s, meant to be switched by a game."""
        found = []
        for tls in self.net.getTrafficLights():
            programs = tls.getPrograms()
            if not programs:
                continue
            longest = max(
                (float(p.duration) for p in programs[min(programs)].getPhases()), default=0
            )
            if longest > longer_than:
                found.append((tls.getID(), longest))
        return tuple(found)

    @cached_property
    def traffic_light_positions(self) -> dict[str, tuple[float, float]]:
        """Each traffic light's position (x, y) [m]: the mean of its junctions' centres."""
        positions: dict[str, tuple[float, float]] = {}
        for tls in self.net.getTrafficLights():
            nodes = {c[0].getEdge().getToNode() for c in tls.getConnections()}
            if nodes:
                xs = [n.getCoord()[0] for n in nodes]
                ys = [n.getCoord()[1] for n in nodes]
                positions[tls.getID()] = (sum(xs) / len(xs), sum(ys) / len(ys))
        return positions

    def _edge(self, edge_id: str) -> sumolib.net.edge.Edge:
        try:
            return self.net.getEdge(edge_id)
        except KeyError:
            raise CityError(f"the network has no edge '{edge_id}'") from None

    def _node(self, junction_id: str) -> sumolib.net.node.Node:
        try:
            return self.net.getNode(junction_id)
        except KeyError:
            raise CityError(f"the network has no junction '{junction_id}'") from None

    # --- connections -------------------------------------------------------------------

    def connections(self, lane_id: str) -> tuple[Connection, ...]:
        """Links leaving a normal lane across the junction at its end."""
        cached = self._connections.get(lane_id)
        if cached is None:
            self.lane(lane_id)  # a clear error for an unknown lane
            cached = tuple(self._connection(c) for c in self.net.getLane(lane_id).getOutgoing())
            self._connections[lane_id] = cached
        return cached

    def edge_connections(self, edge_id: str) -> tuple[Connection, ...]:
        """Links leaving any lane of an edge."""
        return tuple(c for lane_id in self.edge_lanes(edge_id) for c in self.connections(lane_id))

    def connection_between(self, from_lane: str, to_lane: str) -> Connection | None:
        """The link from `from_lane` to `to_lane`; failing that, any link between their
        edges (a car may cross a junction from or into a neighbouring lane); else None."""
        links = self.connections(from_lane)
        for link in links:
            if link.to_lane == to_lane:
                return link
        to_edge = self.lane(to_lane).edge_id
        for link in links:
            if self.lane(link.to_lane).edge_id == to_edge:
                return link
        for link in self.edge_connections(self.lane(from_lane).edge_id):
            if self.lane(link.to_lane).edge_id == to_edge:
                return link
        return None

    def _connection(self, c: sumolib.net.connection.Connection) -> Connection:
        tls = c.getTLSID()
        return Connection(
            from_lane=c.getFromLane().getID(),
            to_lane=c.getToLane().getID(),
            via_lane=c.getViaLaneID() or None,
            direction=c.getDirection(),
            state=c.getState(),
            tls_id=tls or None,
            tls_link_index=int(c.getTLLinkIndex()) if tls else -1,
            junction_id=c.getFrom().getToNode().getID(),
            passenger=bool(c.allows(PASSENGER)),
        )

    def next_edges(self, edge_id: str) -> tuple[tuple[str, str], ...]:
        """Normal edges a passenger car may take after `edge_id` (turnarounds included; see
        `drive_graph` for the routes a lesson draws): (edge id, direction), one per edge."""
        cached = self._next_edges.get(edge_id)
        if cached is None:
            seen: dict[str, str] = {}
            for link in self.edge_connections(edge_id):
                target = self.lane(link.to_lane).edge_id
                if target not in seen and self._car_link(link):
                    seen[target] = link.direction
            cached = self._next_edges[edge_id] = tuple(seen.items())
        return cached

    def _car_link(self, link: Connection) -> bool:
        return (
            link.passenger
            and self.lane_allows_passenger_cars(link.from_lane)
            and self.lane_allows_passenger_cars(link.to_lane)
        )

    def choose_next_edge(self, edge_id: str, indicator: Indicator = "off") -> str | None:
        """The edge after `edge_id` a driver most likely takes: the indicated turn if
        there is one, otherwise the straight-most; None at a dead end."""
        options = self.next_edges(edge_id)
        if not options:
            return None
        order = DIRECTION_PREFERENCE.get(indicator, DIRECTION_PREFERENCE["off"])
        rank = {d: i for i, d in enumerate(order)}
        return min(options, key=lambda option: rank.get(option[1], len(order)))[0]

    # --- routes (see citydrive.world.routes) ---------------------------------------------

    @cached_property
    def passenger_edges(self) -> tuple[str, ...]:
        """Normal edges a passenger car may drive on, in net order."""
        return tuple(
            e.getID() for e in self.net.getEdges() if e.getFunction() == "" and e.allows(PASSENGER)
        )

    @cached_property
    def passenger_edge_set(self) -> frozenset[str]:
        """`passenger_edges` as a set."""
        return frozenset(self.passenger_edges)

    @cached_property
    def drive_graph(self) -> DriveGraph:
        """Which edge may follow which for a car, turnarounds and hairpins left out."""
        return DriveGraph(self)

    def route_length(self, edges: Iterable[str]) -> float:
        """Sum of the edge lengths of a route, junction interiors not counted [m]."""
        return routes.route_length(self, edges)

    def check_route(self, edges: Sequence[str], car: CarSpec | None = None) -> None:
        """Raise `CityError` unless `edges` is a drivable chain of normal edges (with a
        turnaround only where `car` can make it)."""
        routes.check_route(self, edges, car)

    def shortest_route(self, from_edge: str, to_edge: str) -> list[str] | None:
        """Shortest drivable route between two edges (both included), None if there is none."""
        return routes.shortest_route(self, from_edge, to_edge)

    def route_of_length(self, min_length: float, rng: np.random.Generator | int) -> list[str]:
        """A drivable route of at least `min_length` [m], drawn with `rng` (a numpy
        `Generator` or a seed); see `routes.route_of_length`."""
        if not isinstance(rng, np.random.Generator):
            rng = np.random.default_rng(rng)
        return routes.route_of_length(self, min_length, rng)
