"""`DriveGraph`: which normal edge may follow which for a passenger car on a SUMO network —
links whose lanes and whose connection allow passenger cars, with no turnaround and no
hairpin — its largest strongly connected part, and shortest routes over it."""

from __future__ import annotations

import heapq
import math
from typing import TYPE_CHECKING

from citydrive.units import wrap_angle

if TYPE_CHECKING:
    from citydrive.world.geometry import Connection, RoadGeometry

PASSENGER = "passenger"
"""The SUMO vehicle class routes are made for."""

TURNAROUNDS = ("t", "T")
"""SUMO link directions of a turnaround (right- and left-hand traffic)."""

MAX_TURN_ANGLE = math.radians(150.0)
"""A link that turns the car further than this is a hairpin no car makes in one go [rad]."""


class DriveGraph:
    """Which normal edge may follow which for a passenger car: links whose lanes and whose
    connection allow passenger cars, no turnaround, no hairpin sharper than `MAX_TURN_ANGLE`.

    Args:
        geometry: the network.
    """

    def __init__(self, geometry: RoadGeometry):
        self.geometry = geometry
        self._next: dict[str, tuple[tuple[str, str], ...]] = {}
        self._core: frozenset[str] | None = None

    def next_edges(self, edge_id: str) -> tuple[tuple[str, str], ...]:
        """Edges a car may take after `edge_id`: (edge id, SUMO direction), one per edge."""
        cached = self._next.get(edge_id)
        if cached is None:
            seen: dict[str, str] = {}
            for link in drivable_links(self.geometry, edge_id):
                target = self.geometry.lane(link.to_lane).edge_id
                seen.setdefault(target, link.direction)
            cached = self._next[edge_id] = tuple(seen.items())
        return cached

    def follows(self, edge_id: str, next_edge: str) -> bool:
        """True if a car may drive from `edge_id` straight on into `next_edge`."""
        return any(target == next_edge for target, _ in self.next_edges(edge_id))

    @property
    def core(self) -> frozenset[str]:
        """The largest set of passenger edges each reachable from every other (Tarjan's
        strongly connected components, iterative)."""
        if self._core is None:
            self._core = frozenset(max(self._components(), key=len, default=()))
        return self._core

    def _components(self) -> list[list[str]]:
        order: dict[str, int] = {}
        low: dict[str, int] = {}
        on_stack: set[str] = set()
        stack: list[str] = []
        components: list[list[str]] = []
        for root in self.geometry.passenger_edges:
            if root in order:
                continue
            work = [(root, iter(self.next_edges(root)))]
            order[root] = low[root] = len(order)
            stack.append(root)
            on_stack.add(root)
            while work:
                edge, successors = work[-1]
                advanced = False
                for target, _ in successors:
                    if target not in order:
                        order[target] = low[target] = len(order)
                        stack.append(target)
                        on_stack.add(target)
                        work.append((target, iter(self.next_edges(target))))
                        advanced = True
                        break
                    if target in on_stack:
                        low[edge] = min(low[edge], order[target])
                if advanced:
                    continue
                work.pop()
                if work:
                    parent = work[-1][0]
                    low[parent] = min(low[parent], low[edge])
                if low[edge] == order[edge]:
                    component = []
                    while True:
                        member = stack.pop()
                        on_stack.discard(member)
                        component.append(member)
                        if member == edge:
                            break
                    components.append(component)
        return components

    def shortest(self, from_edge: str, to_edge: str) -> list[str] | None:
        """Shortest route by length between two edges (both included), None if none."""
        geometry = self.geometry
        best = {from_edge: 0.0}
        previous: dict[str, str] = {}
        queue = [(0.0, from_edge)]
        while queue:
            cost, edge = heapq.heappop(queue)
            if edge == to_edge:
                route = [edge]
                while route[-1] != from_edge:
                    route.append(previous[route[-1]])
                return route[::-1]
            if cost > best.get(edge, math.inf):
                continue
            for target, _ in self.next_edges(edge):
                reached = cost + geometry.edge_length(target)
                if reached < best.get(target, math.inf):
                    best[target] = reached
                    previous[target] = edge
                    heapq.heappush(queue, (reached, target))
        return None


def drivable_links(geometry: RoadGeometry, edge_id: str) -> list[Connection]:
    """Links out of an edge a passenger car may use and can make: both lanes and the link
    allow passenger cars; no turnaround, no reversal onto the opposite edge, no hairpin."""
    opposite = geometry.opposite_edge(edge_id)
    links = []
    for link in geometry.edge_connections(edge_id):
        if not link.passenger or link.direction in TURNAROUNDS:
            continue
        if not (
            geometry.lane_allows_passenger_cars(link.from_lane)
            and geometry.lane_allows_passenger_cars(link.to_lane)
        ):
            continue
        if geometry.lane(link.to_lane).edge_id == opposite:
            continue
        if abs(turn_angle(geometry, link)) > MAX_TURN_ANGLE:
            continue
        links.append(link)
    return links


def turn_angle(geometry: RoadGeometry, link: Connection) -> float:
    """How far a link turns the car, from the end of its lane to the start of the next one
    [rad, counter-clockwise positive, -pi..pi]."""
    before = geometry.lane(link.from_lane).shape
    after = geometry.lane(link.to_lane).shape
    heading_in = math.atan2(before[-1][1] - before[-2][1], before[-1][0] - before[-2][0])
    heading_out = math.atan2(after[1][1] - after[0][1], after[1][0] - after[0][0])
    turn = heading_out - heading_in
    return wrap_angle(turn)
