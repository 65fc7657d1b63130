"""The centre-line path of a lesson route, for the autopilot to follow.

Lanes are chosen so that each one connects to the next route edge (car lanes only);
junctions are crossed on SUMO's own internal lanes of the link taken, so the path goes
where the network says a car goes, on any network.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from citydrive.cars.spec import CarSpec
from citydrive.world import turnaround
from citydrive.world.drive_graph import TURNAROUNDS
from citydrive.world.errors import CityError
from citydrive.world.geometry import Connection, RoadGeometry
from citydrive.world.pose import Pose
from citydrive.world.routes import plan_lanes, via_lanes

POINT_SPACING = 1.0
"""Distance between path points [m]."""
CORNERING_ACCELERATION = 2.0
"""Comfortable lateral acceleration in curves [m/s^2]."""
LANE_CHANGE_LENGTH = 25.0
"""Length over which the path moves across to another lane [m]."""
TURN_RADIUS = 5.5
"""Tightest curve of a path unless told otherwise: a car's turning circle (about 4 m at the
rear axle) with a margin [m]."""
TURN_RADIUS_MARGIN = 1.35
"""A path's tightest curve over the car's own turning circle [-]: room for the steering to
catch up."""
LANE_SHIFT = 0.5
"""Easing moves a point on a lane at most this far, keeping a car inside its lane [m]."""
JUNCTION_SHIFT = 2.0
"""... and a point inside a junction at most this far [m]."""
EASING_ROUNDS = 400
"""Most rounds of easing a path's tight curves [-]."""
EASING_REACH = 4
"""Path points either side of a tight one that are eased with it [-]."""


@dataclass(frozen=True)
class Turn:
    """A movement at a junction along the path."""

    at: float
    """Path distance of the stop line [m]."""
    direction: str
    """SUMO link direction: s, l, r, L, R."""
    junction_id: str
    link: Connection | None = None
    """The link taken (its signal and its fixed state)."""
    crossing: float = 0.0
    """Length of the path through the junction, stop line to the next road [m]."""


@dataclass(frozen=True)
class LaneChange:
    """A change of lane along an edge."""

    start: float
    """Path distance where the car starts across [m]."""
    side: str
    """'left' or 'right'."""


class RoutePath:
    """Points every `POINT_SPACING` m along the route, with limits, turns and lane changes.

    Lanes and links come from `routes.plan_lanes` (car lanes only, as few lane changes as
    the turns allow); a junction is crossed on SUMO's own internal lanes of the chosen link,
    then the whole line is eased until no curve is tighter than `turn_radius`. A turnaround
    the route asks for is crossed on the car's own U-turn (`turnaround.turnaround_path`),
    at `turnaround.SPEED`, and not eased.

    Args:
        geometry: the network.
        edges: a drivable route.
        turn_radius: the tightest curve the path may have [m] (from the car's turning
            circle, with a margin).
        car: the car driven; needed only for a route with a turnaround.
    """

    def __init__(
        self,
        geometry: RoadGeometry,
        edges: list[str] | tuple[str, ...],
        turn_radius: float = TURN_RADIUS,
        car: CarSpec | None = None,
    ):
        self.edges = tuple(edges)
        plan = plan_lanes(geometry, self.edges)
        points: list[np.ndarray] = []
        shifts: list[np.ndarray] = []
        tightest: list[np.ndarray] = []
        limits: list[np.ndarray] = []
        places: list[str] = []
        turn_marks: list[tuple[int, int, Connection]] = []
        change_marks: list[tuple[int, str]] = []
        count = 0
        for index, step in enumerate(plan):
            entry = geometry.lane_shape(step.entry_lane)
            limit = geometry.speed_limit(step.exit_lane)
            if step.entry_lane == step.exit_lane:
                shape = _resample(entry)
            else:
                shape = _lane_change(entry, geometry.lane_shape(step.exit_lane))
                side = (
                    "left"
                    if geometry.lane(step.exit_lane).index > geometry.lane(step.entry_lane).index
                    else "right"
                )
                start = min(int(_change_start(entry) / POINT_SPACING), len(shape) - 1)
                change_marks.append((count + start, side))
            points.append(shape)
            shifts.append(np.full(len(shape), LANE_SHIFT))
            tightest.append(np.full(len(shape), 1.0 / turn_radius))
            limits.append(np.full(len(shape), limit))
            places += [self.edges[index]] * len(shape)
            count += len(shape)
            if step.link is None:
                continue
            if step.link.direction in TURNAROUNDS:
                if car is None:
                    raise CityError("a path with a turnaround needs the car that makes it")
                crossing = _resample(turnaround.turnaround_path(geometry, step.link, car))[1:-1]
                shift, curve = 0.0, 1.05 / turnaround.uturn_radius(car)
                fastest = turnaround.SPEED
            else:
                crossing = _crossing(geometry, step.link, shape[-1])
                shift, curve = JUNCTION_SHIFT, 1.0 / turn_radius
                # the higher of the two roads' limits: never SUMO's internal junction speed
                fastest = max(limit, geometry.speed_limit(step.link.to_lane))
            turn_marks.append((count - 1, count + len(crossing), step.link))
            if len(crossing):
                points.append(crossing)
                shifts.append(np.full(len(crossing), shift))
                tightest.append(np.full(len(crossing), curve))
                limits.append(np.full(len(crossing), fastest))
                places += [step.link.junction_id] * len(crossing)
                count += len(crossing)
        raw = _ease_curves(
            np.vstack(points), _widen_peaks(np.concatenate(tightest)), np.concatenate(shifts)
        )
        steps = np.hypot(*np.diff(raw, axis=0).T)
        keep = np.concatenate([[True], steps > 1e-6])
        kept_index = np.cumsum(keep) - 1  # raw index -> index among the kept points
        self.points = raw[keep]
        self.distance = np.concatenate([[0.0], np.cumsum(steps[steps > 1e-6])])
        self.speed_limit = np.concatenate(limits)[keep]
        self.places: tuple[str, ...] = tuple(np.array(places, dtype=object)[keep])
        """Per point: the route edge, or the junction id on a crossing."""
        last = len(self.distance) - 1
        self.turns = [
            Turn(
                float(self.distance[kept_index[i]]),
                link.direction,
                link.junction_id,
                link,
                float(self.distance[kept_index[min(j, len(kept_index) - 1)]])
                - float(self.distance[min(kept_index[i], last)]),
            )
            for i, j, link in turn_marks
        ]
        self.lane_changes = [
            LaneChange(float(self.distance[kept_index[i]]), side) for i, side in change_marks
        ]
        self.length = float(self.distance[-1])
        self.curvature = _curvature(self.points)
        self.curve_speed = np.sqrt(CORNERING_ACCELERATION / np.maximum(self.curvature, 1e-4))
        """Speed at each point that keeps cornering comfortable [m/s]."""
        self.first_lane = plan[0].entry_lane
        self.last_lane = plan[-1].exit_lane
        self.passable = frozenset(edge for edge in self.edges if geometry.passable(edge))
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

    def pose_at(self, distance: float) -> Pose:
        """The point `distance` [m] along the path (clamped), between its two nearest
        points, and the path's heading there."""
        along = min(max(distance, 0.0), self.length)
        i = int(np.searchsorted(self.distance, along, side="right")) - 1
        i = min(max(i, 0), len(self.points) - 2)
        a, b = self.points[i], self.points[i + 1]
        span = float(self.distance[i + 1] - self.distance[i])
        share = 0.0 if span <= 0.0 else (along - float(self.distance[i])) / span
        x, y = a + share * (b - a)
        return Pose(float(x), float(y), math.atan2(b[1] - a[1], b[0] - a[0]))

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


def path_turn_radius(car: CarSpec) -> float:
    """The tightest curve a path for `car` may have: its turning circle at the rear axle
    with `TURN_RADIUS_MARGIN`, never below `TURN_RADIUS` [m]."""
    circle = car.wheelbase / math.tan(car.max_road_wheel_angle)
    return max(TURN_RADIUS, TURN_RADIUS_MARGIN * circle)


class RouteProgress:
    """How far along a `RoutePath` the car is: the path point nearest its rear axle, found
    near last tick's, once per state however many readers ask.

    Args:
        path: the route's path.
        car: the car driven (where its rear axle and front bumper are).
    """

    END_MARGIN = 8.0
    """The route counts as driven once the car stands with its front bumper this close to
    the route's end, or drives past it [m]."""
    STOPPED_SPEED = 0.3
    """Slower than this the car counts as standing [m/s]."""

    def __init__(self, path: RoutePath, car: CarSpec):
        self.path = path
        self.cg_to_rear_axle = car.cg_to_rear_axle
        self.rear_axle_to_front = car.cg_to_rear_axle + 0.5 * car.length
        """From the rear axle forward to the front bumper [m]."""
        self.index = 0
        self.off_path = 0.0
        """Distance of the rear axle from the path [m]."""
        self.speed = 0.0
        """The car's speed at the last update [m/s]."""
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
        self.speed = float(state.speed)

    @property
    def along(self) -> float:
        """Distance of the rear axle along the route [m]."""
        return float(self.path.distance[self.index])

    @property
    def front_along(self) -> float:
        """Distance of the front bumper along the route [m]."""
        return self.along + self.rear_axle_to_front

    @property
    def to_end(self) -> float:
        """From the front bumper to the route's end [m] (negative past it)."""
        return self.path.length - self.front_along

    @property
    def finished(self) -> bool:
        """True once the car stands at the end of the route, or has driven past it."""
        if self.to_end <= 0.0:
            return True
        return self.to_end <= self.END_MARGIN and abs(self.speed) < self.STOPPED_SPEED

    @property
    def place(self) -> str:
        """The route edge, or the junction, the car is at."""
        return self.path.places[self.index]


def _crossing(geometry: RoadGeometry, link, start: np.ndarray) -> np.ndarray:
    """Points through the junction along the link's internal lanes, every `POINT_SPACING` m,
    both ends left out (they are the roads' ends)."""
    vias = via_lanes(geometry, link)
    if not vias:
        end = geometry.lane_shape(link.to_lane)[0]
        gap = float(np.hypot(*(end - start)))
        count = max(int(gap / POINT_SPACING), 1)
        return start + (end - start) * np.linspace(0.0, 1.0, count + 1)[1:-1, None]
    shape = np.vstack([geometry.lane_shape(via) for via in vias])
    resampled = _resample(np.vstack([start, shape]))
    return resampled[1:-1] if len(resampled) > 2 else resampled[1:1]


def _ease_curves(
    points: np.ndarray, max_curvature: np.ndarray, max_shift: np.ndarray
) -> np.ndarray:
    """The line with every curve tighter than its point's `max_curvature` [1/m] eased: points
    there and
    a few either side are pulled towards their neighbours' mean, round after round, until
    none is too tight (the curve then starts earlier and ends later, like a driver's), but
    no point further than its `max_shift` [m] from where it was, so the car keeps to its
    lane and to the junction. The first and last points stay put."""
    eased = points.copy()
    for _ in range(EASING_ROUNDS):
        tight = _curvature(eased) > max_curvature
        if not tight.any():
            break
        near = np.convolve(tight, np.ones(2 * EASING_REACH + 1), "same") > 0
        near[0] = near[-1] = False
        mean = eased.copy()
        mean[1:-1] = 0.5 * eased[1:-1] + 0.25 * (eased[:-2] + eased[2:])
        moved = mean[near] - points[near]
        shift = np.hypot(moved[:, 0], moved[:, 1])
        scale = np.minimum(1.0, max_shift[near] / np.maximum(shift, 1e-9))
        eased[near] = points[near] + moved * scale[:, None]
    return eased


def _widen_peaks(tightest: np.ndarray, reach: int = 10) -> np.ndarray:
    """Each point's allowed curvature raised to the highest within `reach` points of it
    (a U-turn's own tight curve starts and ends on the lanes either side)."""
    padded = np.pad(tightest, reach, mode="edge")
    windows = np.lib.stride_tricks.sliding_window_view(padded, 2 * reach + 1)
    return windows.max(axis=1)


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
