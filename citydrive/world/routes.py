"""Routes a passenger car may and can drive, on any SUMO network (over the `drive_graph`):
checking, shortest routes, random routes of a given length, the lanes a car takes along a
route and where it starts (the line it drives is `route_path.RoutePath`).

Works on any SUMO network through `RoadGeometry`; the random routes come from a seeded numpy
`Generator`, so the same seed gives the same route. Random routes stay inside the network's
largest strongly connected part of the drive graph, so no route runs into a dead-end stub
that only a turnaround would leave.
"""

from __future__ import annotations

import itertools
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from citydrive.world.drive_graph import TURNAROUNDS, drivable_links
from citydrive.world.errors import CityError
from citydrive.world.pose import Pose
from citydrive.world.turnaround import turnaround_links, turnaround_path

if TYPE_CHECKING:
    from citydrive.cars.spec import CarSpec
    from citydrive.world.geometry import Connection, RoadGeometry

MIN_START_EDGE = 25.0
"""A drawn route starts on an edge at least this long, so the car stands wholly on it,
clear of both junctions [m]."""

MIN_END_EDGE = 25.0
"""A drawn route ends on an edge at least this long, so the car can stop clear of the last
junction [m]."""

START_OFFSET = 5.0
"""Distance from the start of the route's first lane to the car's rear bumper at the start
[m]."""

MAX_VIA_LANES = 8
"""Most internal lanes one link runs through (guards against a malformed net)."""


def route_length(geometry: RoadGeometry, edges: Iterable[str]) -> float:
    """Sum of the edge lengths of a route, junction interiors not counted [m]."""
    return sum(geometry.edge_length(e) for e in edges)


def check_route(geometry: RoadGeometry, edges: Sequence[str], car: CarSpec | None = None) -> None:
    """Raise `CityError` unless `edges` is a chain of normal edges a passenger car may drive:
    every edge has a car lane, every link allows cars, no link is a hairpin, and no link is
    a turnaround unless `car` is given, the network has a turnaround for cars there and the
    car can turn round in it (`turnaround.turnaround_path`); the message names the edges."""
    if not edges:
        raise CityError("the route is empty")
    for edge_id in edges:
        if not geometry.has_edge(edge_id):
            raise CityError(f"route edge '{edge_id}' is not in the network {geometry.net_path}")
        if geometry.edge_function(edge_id) != "":
            raise CityError(f"route edge '{edge_id}' is not a normal road")
        if edge_id not in geometry.passenger_edge_set:
            raise CityError(f"route edge '{edge_id}' has no lane a passenger car may use")
    graph = geometry.drive_graph
    turnarounds = False
    for here, there in itertools.pairwise(edges):
        if graph.follows(here, there):
            continue
        if car is not None and turnaround_links(geometry, here, there):
            turnarounds = True
            continue
        links = [
            c for c in geometry.edge_connections(here) if geometry.lane(c.to_lane).edge_id == there
        ]
        if any(c.direction in TURNAROUNDS for c in links) or there == geometry.opposite_edge(here):
            raise CityError(
                f"the route turns round from '{here}' into '{there}', where "
                + (
                    "the network has no turnaround open to cars"
                    if car is not None
                    else "only a lesson's own car may turn round"
                )
            )
        if not links:
            raise CityError(f"route edge '{there}' does not follow '{here}' for a passenger car")
        if all(c.passenger for c in links):
            raise CityError(
                f"the route turns from '{here}' into '{there}' more sharply than a car can"
            )
        raise CityError(f"the link from '{here}' into '{there}' is closed to passenger cars")
    if turnarounds:
        for step in plan_lanes(geometry, edges):
            if step.link is not None and step.link.direction in TURNAROUNDS:
                there = geometry.lane(step.link.to_lane).edge_id
                try:
                    turnaround_path(geometry, step.link, car)
                except CityError as error:
                    raise CityError(
                        f"the route turns round from '{step.edge_id}' into '{there}', but {error}"
                    ) from None


def shortest_route(geometry: RoadGeometry, from_edge: str, to_edge: str) -> list[str] | None:
    """Shortest drivable route between two edges (both included), None if there is none."""
    for edge_id in (from_edge, to_edge):
        if not geometry.has_edge(edge_id):
            raise CityError(f"the network has no edge '{edge_id}'")
    return geometry.drive_graph.shortest(from_edge, to_edge)


def route_of_length(
    geometry: RoadGeometry, min_length: float, rng: np.random.Generator, max_attempts: int = 50
) -> list[str]:
    """A drivable route of at least `min_length` [m], drawn with `rng`.

    Starts on a random edge of the drive graph's core at least `MIN_START_EDGE` long and
    chains shortest routes to random waypoints of the core until it is long enough, then
    goes on to an edge at least `MIN_END_EDGE` long. The core is strongly connected, so
    every leg exists and none ends in a stub. Each leg is one Dijkstra search. Raises
    `CityError` if the network has no such route.
    """
    graph = geometry.drive_graph
    core = [e for e in geometry.passenger_edges if e in graph.core]
    starts = [e for e in core if geometry.edge_length(e) >= MIN_START_EDGE]
    if len(core) < 2 or not starts:
        raise CityError(
            f"the network {geometry.net_path} has no roads a passenger car can drive round "
            "without turning around"
        )
    for _ in range(max_attempts):
        route = [starts[int(rng.integers(len(starts)))]]
        length = geometry.edge_length(route[0])
        failures = 0
        while length < min_length and failures < max_attempts:
            leg = graph.shortest(route[-1], core[int(rng.integers(len(core)))])
            if leg is None or len(leg) < 2:
                failures += 1
                continue
            for edge_id in leg[1:]:
                route.append(edge_id)
                length += geometry.edge_length(edge_id)
                if length >= min_length:
                    break
        if length >= min_length and _end_on_a_long_edge(geometry, route):
            return route
    raise CityError(
        f"found no route of {min_length:.0f} m in {geometry.net_path} after {max_attempts} tries"
    )


def _end_on_a_long_edge(geometry: RoadGeometry, route: list[str]) -> bool:
    """Extend `route` straight on (within the core) until its last edge is long enough."""
    graph = geometry.drive_graph
    for _ in range(20):
        if geometry.edge_length(route[-1]) >= MIN_END_EDGE:
            return True
        options = [(e, d) for e, d in graph.next_edges(route[-1]) if e in graph.core]
        if not options:
            return False
        rank = {d: i for i, d in enumerate(("s", "R", "L", "r", "l"))}
        route.append(min(options, key=lambda option: rank.get(option[1], 9))[0])
    return False


@dataclass(frozen=True)
class LaneStep:
    """How a car drives one route edge."""

    edge_id: str
    entry_lane: str
    """The lane it arrives on."""
    exit_lane: str
    """The lane it leaves by (the same as `entry_lane` unless it changes lanes)."""
    link: Connection | None
    """The link it takes into the next route edge; None on the last edge."""


def plan_lanes(geometry: RoadGeometry, edges: Sequence[str]) -> tuple[LaneStep, ...]:
    """The lanes a car takes along a drivable route, chosen from the end backwards: on each
    edge the link into the next edge that arrives on the lane needed there (so the car
    changes lanes as little as possible), right-most for straight on and right turns,
    left-most for left turns and turnarounds; car lanes and links only (a turnaround only
    where the route asks for one)."""
    exit_lane = geometry.start_lane(edges[-1])
    steps = [LaneStep(edges[-1], exit_lane, exit_lane, None)]
    for k in range(len(edges) - 2, -1, -1):
        wanted = steps[0].entry_lane
        candidates = [
            c
            for c in drivable_links(geometry, edges[k])
            if geometry.lane(c.to_lane).edge_id == edges[k + 1]
        ] or turnaround_links(geometry, edges[k], edges[k + 1])
        if not candidates:
            check_route(geometry, edges)  # names what is wrong
            raise CityError(f"route edge '{edges[k + 1]}' does not follow '{edges[k]}'")
        link = min(candidates, key=lambda c, w=wanted: _lane_cost(geometry, c, w))
        following = steps[0]
        steps[0] = LaneStep(following.edge_id, link.to_lane, following.exit_lane, following.link)
        steps.insert(0, LaneStep(edges[k], link.from_lane, link.from_lane, link))
    first = steps[0]
    steps[0] = LaneStep(first.edge_id, first.exit_lane, first.exit_lane, first.link)
    return tuple(steps)


def _lane_cost(geometry: RoadGeometry, link: Connection, wanted_lane: str) -> tuple[int, int]:
    """Order of preference of a link: lanes to change after it, then the side of the road
    its lane is on (right-most first, left-most for a left turn or a turnaround)."""
    change = abs(geometry.lane(link.to_lane).index - geometry.lane(wanted_lane).index)
    side = geometry.lane(link.from_lane).index
    return change, -side if link.direction in ("l", "L", *TURNAROUNDS) else side


def start_lane_of_route(geometry: RoadGeometry, edges: Sequence[str]) -> str:
    """The lane a car starts a route on: the one it leaves the first edge by."""
    return plan_lanes(geometry, edges)[0].exit_lane


def start_pose(geometry: RoadGeometry, edges: Sequence[str], car_length: float) -> Pose:
    """Where a car starts a route: on the centre line of the lane it leaves the first edge
    by, rear bumper `START_OFFSET` [m] in (or centred on a shorter lane), heading along it."""
    lane_id = start_lane_of_route(geometry, edges)
    length = geometry.lane(lane_id).length
    centre = min(START_OFFSET + 0.5 * car_length, 0.5 * length)
    return geometry.lane_pose(lane_id, centre)


def via_lanes(geometry: RoadGeometry, link: Connection) -> list[str]:
    """The internal lanes a link runs through, in order (SUMO's own path through the
    junction)."""
    chain: list[str] = []
    lane = link.via_lane
    while lane is not None and lane.startswith(":") and len(chain) < MAX_VIA_LANES:
        chain.append(lane)
        following = geometry.net.getLane(lane).getOutgoing()
        if not following:
            break
        lane = following[0].getViaLaneID() or None
    return chain
