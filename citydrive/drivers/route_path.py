"""The centre-line path of a lesson route, for the autopilot to follow.

Lanes are chosen so that each one connects to the next route edge; junctions are crossed on
a quadratic curve from the end of the incoming lane to the start of the outgoing one, so
the path needs nothing from the network but lane shapes and connections (any network).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from citydrive.city.geometry import RoadGeometry
from citydrive.drivers.passing import passable_road

POINT_SPACING = 1.0
"""Distance between path points [m]."""
CORNERING_ACCELERATION = 2.0
"""Comfortable lateral acceleration in curves [m/s^2]."""
LANE_CHANGE_LENGTH = 25.0
"""Length over which the path moves across to another lane [m]."""


@dataclass(frozen=True)
class Turn:
    """A movement at a junction along the path."""

    at: float
    """Path distance of the stop line [m]."""
    direction: str
    """SUMO link direction: s, l, r, L, R, t."""
    junction_id: str


@dataclass(frozen=True)
class LaneChange:
    """A change of lane along an edge."""

    start: float
    """Path distance where the car starts across [m]."""
    side: str
    """'left' or 'right'."""


class RoutePath:
    """Points every `POINT_SPACING` m along the route, with limits, turns and lane changes."""

    def __init__(self, geometry: RoadGeometry, edges: list[str] | tuple[str, ...]):
        self.edges = tuple(edges)
        lanes = _choose_lanes(geometry, self.edges)
        points: list[np.ndarray] = []
        limits: list[np.ndarray] = []
        places: list[str] = []
        self.turns: list[Turn] = []
        self.lane_changes: list[LaneChange] = []
        length = 0.0
        previous_end: np.ndarray | None = None
        previous_heading: np.ndarray | None = None
        for index, (entry_lane, exit_lane) in enumerate(lanes):
            entry = np.array(geometry.lane_shape(entry_lane), dtype=float)
            exit_shape = np.array(geometry.lane_shape(exit_lane), dtype=float)
            if previous_end is not None:
                link = geometry.connection_between(lanes[index - 1][1], entry_lane)
                crossing = _junction_curve(
                    previous_end, previous_heading, entry[0], entry[1] - entry[0]
                )
                self.turns.append(
                    Turn(
                        at=length,
                        direction=link.direction if link else "s",
                        junction_id=link.junction_id if link else "",
                    )
                )
                points.append(crossing)
                limits.append(np.full(len(crossing), geometry.speed_limit(entry_lane)))
                junction = (
                    link.junction_id if link else geometry.edge_start_junction(self.edges[index])
                )
                places += [junction] * len(crossing)
                length += _polyline_length(np.vstack([previous_end, crossing, entry[0]]))
            if entry_lane == exit_lane:
                shape = _resample(entry)
            else:
                shape = _lane_change(entry, exit_shape)
                side = (
                    "left"
                    if geometry.lane(exit_lane).index > geometry.lane(entry_lane).index
                    else "right"
                )
                self.lane_changes.append(LaneChange(start=length + _change_start(entry), side=side))
            points.append(shape)
            limits.append(np.full(len(shape), geometry.speed_limit(exit_lane)))
            places += [self.edges[index]] * len(shape)
            length += _polyline_length(shape)
            previous_end = shape[-1]
            previous_heading = shape[-1] - shape[-2] if len(shape) > 1 else np.array([1.0, 0.0])
        raw = np.vstack(points)
        limit = np.concatenate(limits)
        distance = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(raw, axis=0).T))])
        keep = np.concatenate([[True], np.diff(distance) > 1e-6])
        self.points = raw[keep]
        self.distance = distance[keep]
        self.speed_limit = limit[keep]
        self.places: tuple[str, ...] = tuple(np.array(places, dtype=object)[keep])
        """Per point: the route edge, or the junction id on a crossing."""
        self.length = float(self.distance[-1])
        self.curvature = _curvature(self.points)
        self.curve_speed = np.sqrt(CORNERING_ACCELERATION / np.maximum(self.curvature, 1e-4))
        """Speed at each point that keeps cornering comfortable [m/s]."""
        self.first_lane = lanes[0][0]
        self.passable = frozenset(edge for edge in self.edges if passable_road(geometry, edge))
        """Route edges with one lane and a lane the other way beside it, where a standing
        obstruction is passed on the other side of the road."""

    def nearest(self, x: float, y: float, hint: int = 0, window: int = 80) -> int:
        """Index of the path point nearest (x, y), searching forward of `hint` first."""
        low = max(hint - 10, 0)
        high = min(hint + window, len(self.points))
        local = self.points[low:high]
        index = low + int(np.argmin(np.hypot(local[:, 0] - x, local[:, 1] - y)))
        if np.hypot(*(self.points[index] - (x, y))) > 15.0:
            index = int(np.argmin(np.hypot(self.points[:, 0] - x, self.points[:, 1] - y)))
        return index

    def point_at(self, distance: float, left_offset: float = 0.0) -> np.ndarray:
        """The path point `distance` [m] from the start (clamped to the path), moved
        `left_offset` [m] to the left of the path (negative: to the right)."""
        index = min(
            int(np.searchsorted(self.distance, min(max(distance, 0.0), self.length))),
            len(self.points) - 1,
        )
        point = self.points[index]
        if left_offset == 0.0:
            return point
        before, after = (
            self.points[max(index - 1, 0)],
            self.points[min(index + 1, len(self.points) - 1)],
        )
        direction = after - before
        direction = direction / (np.linalg.norm(direction) or 1.0)
        return point + left_offset * np.array([-direction[1], direction[0]])


class RouteProgress:
    """How far along a `RoutePath` the car is: the path point nearest its rear axle, found
    near last tick's, once per state however many readers ask."""

    END_MARGIN = 8.0
    """The route counts as driven this close to its end [m]."""

    def __init__(self, path: RoutePath, cg_to_rear_axle: float):
        self.path = path
        self.cg_to_rear_axle = cg_to_rear_axle
        self.index = 0
        self.off_path = 0.0
        """Distance of the rear axle from the path [m]."""
        self._seen: object = None

    def update(self, state) -> None:
        """Follow the car to `state` (a `VehicleState`)."""
        if state is self._seen:
            return
        self._seen = state
        rear_x = state.x - self.cg_to_rear_axle * np.cos(state.heading)
        rear_y = state.y - self.cg_to_rear_axle * np.sin(state.heading)
        self.index = self.path.nearest(rear_x, rear_y, self.index)
        self.off_path = float(np.hypot(*(self.path.points[self.index] - (rear_x, rear_y))))

    @property
    def along(self) -> float:
        """Distance along the route [m]."""
        return float(self.path.distance[self.index])

    @property
    def finished(self) -> bool:
        """True once the car is at the end of the route."""
        return self.along >= self.path.length - self.END_MARGIN

    @property
    def place(self) -> str:
        """The route edge, or the junction, the car is at."""
        return self.path.places[self.index]


def _choose_lanes(geometry: RoadGeometry, edges: tuple[str, ...]) -> list[tuple[str, str]]:
    """(entry lane, exit lane) per edge: exit lanes connect to the next edge."""
    exits: list[str] = []
    entries: list[str] = []
    for index, edge in enumerate(edges):
        lanes = [
            lane for lane in geometry.edge_lanes(edge) if geometry.lane_allows_passenger_cars(lane)
        ]
        if index + 1 < len(edges):
            links = [
                c
                for c in geometry.edge_connections(edge)
                if geometry.lane(c.to_lane).edge_id == edges[index + 1]
            ]
            if not links:
                raise ValueError(f"route edge '{edges[index + 1]}' does not follow '{edge}'")
            left_turn = links[0].direction in ("l", "L", "t")
            ordered = sorted(
                links, key=lambda c: geometry.lane(c.from_lane).index, reverse=left_turn
            )
            exits.append(ordered[0].from_lane)
        else:
            exits.append(lanes[0])
        if index == 0:
            entries.append(exits[0])
        else:
            link = geometry.connection_between(exits[index - 1], exits[index])
            arriving = (
                link.to_lane
                if link and geometry.lane(link.to_lane).edge_id == edge
                else exits[index]
            )
            entries.append(arriving)
    return list(zip(entries, exits, strict=True))


def _resample(shape: np.ndarray) -> np.ndarray:
    distance = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(shape, axis=0).T))])
    samples = np.arange(0.0, distance[-1], POINT_SPACING)
    samples = np.append(samples, distance[-1])
    return np.c_[
        np.interp(samples, distance, shape[:, 0]), np.interp(samples, distance, shape[:, 1])
    ]


def _change_start(shape: np.ndarray) -> float:
    length = _polyline_length(shape)
    return max(0.3 * length - LANE_CHANGE_LENGTH / 2, 0.0)


def _lane_change(entry: np.ndarray, exit_shape: np.ndarray) -> np.ndarray:
    a, b = _resample(entry), _resample(exit_shape)
    count = min(len(a), len(b))
    a, b = a[:count], b[:count]
    start = int(_change_start(entry) / POINT_SPACING)
    steps = int(LANE_CHANGE_LENGTH / POINT_SPACING)
    weight = np.clip((np.arange(count) - start) / max(steps, 1), 0.0, 1.0)
    weight = weight * weight * (3 - 2 * weight)  # smoothstep: no kink at either end
    return a * (1 - weight[:, None]) + b * weight[:, None]


def _junction_curve(
    start: np.ndarray, start_dir: np.ndarray, end: np.ndarray, end_dir: np.ndarray
) -> np.ndarray:
    start_dir = start_dir / (np.linalg.norm(start_dir) or 1.0)
    end_dir = end_dir / (np.linalg.norm(end_dir) or 1.0)
    gap = float(np.linalg.norm(end - start))
    control = _tangent_intersection(start, start_dir, end, end_dir)
    if control is None or np.linalg.norm(control - start) > 2 * gap + 1.0:
        control = (start + end) / 2
    count = max(int(gap / POINT_SPACING), 2)
    t = np.linspace(0.0, 1.0, count + 1)[1:-1, None]
    return (1 - t) ** 2 * start + 2 * (1 - t) * t * control + t**2 * end


def _tangent_intersection(
    p: np.ndarray, u: np.ndarray, q: np.ndarray, w: np.ndarray
) -> np.ndarray | None:
    matrix = np.array([u, -w]).T
    if abs(np.linalg.det(matrix)) < 1e-6:
        return None
    a, b = np.linalg.solve(matrix, q - p)
    if a <= 0 or b <= 0:
        return None
    return p + a * u


def _polyline_length(points: np.ndarray) -> float:
    return float(np.hypot(*np.diff(points, axis=0).T).sum()) if len(points) > 1 else 0.0


def _curvature(points: np.ndarray) -> np.ndarray:
    """Unsigned curvature at each point from three neighbours 5 points apart [1/m]."""
    spread = 5
    padded = np.vstack(
        [np.repeat(points[:1], spread, 0), points, np.repeat(points[-1:], spread, 0)]
    )
    a, b, c = padded[: -2 * spread], padded[spread:-spread], padded[2 * spread :]
    ab, bc, ca = (np.hypot(*(b - a).T), np.hypot(*(c - b).T), np.hypot(*(a - c).T))
    cross = np.abs((b - a)[:, 0] * (c - a)[:, 1] - (b - a)[:, 1] * (c - a)[:, 0])
    with np.errstate(divide="ignore", invalid="ignore"):
        kappa = np.where(ab * bc * ca > 1e-9, 2 * cross / (ab * bc * ca), 0.0)
    return kappa
