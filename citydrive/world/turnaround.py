"""Turnarounds a lesson file asks for: where a car can turn round in one forward sweep, and
the path it takes.

A lesson route may turn round from an edge into the opposite one only at a junction where
the network has a turnaround link open to passenger cars, and only when the car's turning
circle fits the space there: the U-turn is a shortest forward path of curves no tighter
than the car's turning circle (with `RADIUS_MARGIN`) and straights (Dubins' paths), from
the end of the arriving lane to the start of the leaving one, whose footprint stays within
`FIT_MARGIN` of the drivable area all along. A single-lane road through a plain crossing is
too narrow for most cars; a turn in the road (forwards and back) is not planned, so such a
turnaround is refused with the space it would need.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

from citydrive.units import wrap_angle
from citydrive.world.drivable_area import drivable_area
from citydrive.world.drive_graph import TURNAROUNDS
from citydrive.world.errors import CityError

if TYPE_CHECKING:
    from citydrive.cars.spec import CarSpec
    from citydrive.world.geometry import Connection, RoadGeometry

RADIUS_MARGIN = 1.15
"""A U-turn's curves over the car's turning circle at the rear axle [-]: at walking speed
the steering has time to reach full lock."""

SPEED = 2.0
"""A U-turn is driven at walking speed [m/s]."""

FIT_MARGIN = 0.25
"""The car's footprint may reach this far beyond the drivable area on a U-turn path, half
the examiner's off-road margin [m]."""

LOOK_RANGE = 250.0
"""On a route with a U-turn the car sees other vehicles this far off [m]: one at 50 km/h
covers it in the 15-20 s a U-turn at walking speed takes from the line."""

SAMPLE_SPACING = 0.5
"""Distance between the poses whose footprint is checked [m]."""


def turnaround_links(geometry: RoadGeometry, edge_id: str, next_edge: str) -> list[Connection]:
    """Turnaround links from `edge_id` into `next_edge` open to passenger cars (link and
    both lanes)."""
    return [
        link
        for link in geometry.edge_connections(edge_id)
        if link.direction in TURNAROUNDS
        and link.passenger
        and geometry.lane(link.to_lane).edge_id == next_edge
        and geometry.lane_allows_passenger_cars(link.from_lane)
        and geometry.lane_allows_passenger_cars(link.to_lane)
    ]


def uturn_radius(car: CarSpec) -> float:
    """The radius of a U-turn's curves at the rear axle [m]."""
    return RADIUS_MARGIN * car.wheelbase / math.tan(car.max_road_wheel_angle)


def turnaround_path(geometry: RoadGeometry, link: Connection, car: CarSpec) -> np.ndarray:
    """Rear-axle points every `SAMPLE_SPACING` m of the shortest U-turn `car` can make on
    `link`: from the end of the arriving lane to the start of the leaving one, ends
    included. Raises `CityError` naming the junction and the room needed when no
    such path keeps the car on the road."""
    radius = uturn_radius(car)
    area = drivable_area(geometry)
    arriving = geometry.lane_shape(link.from_lane)
    leaving = geometry.lane_shape(link.to_lane)
    start = (*arriving[-1], _heading(arriving[-2], arriving[-1]))
    end = (*leaving[0], _heading(leaving[0], leaving[1]))
    best = None
    worst_overhang = math.inf
    side = 1.0 if link.direction == "t" else -1.0  # round to the left, or the right
    for path in dubins_paths(start, end, radius):
        if not _turns_round_once(path, side):
            continue
        overhang = max(area.footprint_beyond(_footprint(car, p)) for p in path)
        if overhang <= FIT_MARGIN:
            best = path
            break
        worst_overhang = min(worst_overhang, overhang)
    if best is None:
        raise CityError(
            f"a car with a {2 * radius / RADIUS_MARGIN:.1f} m turning circle cannot turn "
            f"round at junction '{link.junction_id}' in one sweep (it would run "
            f"{worst_overhang:.1f} m off the road; a turn in the road is not planned)"
        )
    return np.array([p[:2] for p in best])


def dubins_paths(
    start: tuple[float, float, float], end: tuple[float, float, float], radius: float
) -> list[list[tuple[float, float, float]]]:
    """Every Dubins path (three curves or curve-straight-curve, each curve of `radius` [m])
    from pose `start` to pose `end` (x [m], y [m], heading [rad]), as poses every
    `SAMPLE_SPACING` m, shortest first. A word whose sampled end misses `end` by more than
    1 cm is left out."""
    found: list[tuple[float, list[tuple[float, float, float]]]] = []
    for word in ("LSL", "RSR", "LSR", "RSL", "RLR", "LRL"):
        lengths = _word_lengths(word, start, end, radius)
        if lengths is None:
            continue
        poses = _drive(start, word, lengths, radius)
        x, y, h = poses[-1]
        if math.hypot(x - end[0], y - end[1]) > 0.01 or abs(wrap_angle(h - end[2])) > 1e-3:
            continue
        found.append((sum(lengths), poses))
    found.sort(key=lambda item: item[0])
    return [poses for _, poses in found]


def _word_lengths(word, start, end, radius) -> tuple[float, float, float] | None:
    """Segment lengths [m] of one Dubins word (Shkel and Lumelsky's closed forms), None if
    the word has no solution."""
    dx, dy = end[0] - start[0], end[1] - start[1]
    d = math.hypot(dx, dy) / radius
    theta = math.atan2(dy, dx)
    a, b = _mod(start[2] - theta), _mod(end[2] - theta)
    sa, sb, ca, cb = math.sin(a), math.sin(b), math.cos(a), math.cos(b)
    cab = math.cos(a - b)
    if word == "LSL":
        p2 = 2 + d * d - 2 * cab + 2 * d * (sa - sb)
        if p2 < 0:
            return None
        angle = math.atan2(cb - ca, d + sa - sb)
        t, p, q = _mod(angle - a), math.sqrt(p2), _mod(b - angle)
    elif word == "RSR":
        p2 = 2 + d * d - 2 * cab + 2 * d * (sb - sa)
        if p2 < 0:
            return None
        angle = math.atan2(ca - cb, d - sa + sb)
        t, p, q = _mod(a - angle), math.sqrt(p2), _mod(angle - b)
    elif word == "LSR":
        p2 = -2 + d * d + 2 * cab + 2 * d * (sa + sb)
        if p2 < 0:
            return None
        p = math.sqrt(p2)
        angle = math.atan2(-ca - cb, d + sa + sb) - math.atan2(-2.0, p)
        t, q = _mod(angle - a), _mod(angle - b)
    elif word == "RSL":
        p2 = d * d - 2 + 2 * cab - 2 * d * (sa + sb)
        if p2 < 0:
            return None
        p = math.sqrt(p2)
        angle = math.atan2(ca + cb, d - sa - sb) - math.atan2(2.0, p)
        t, q = _mod(a - angle), _mod(b - angle)
    elif word == "RLR":
        cosine = (6 - d * d + 2 * cab + 2 * d * (sa - sb)) / 8
        if abs(cosine) > 1:
            return None
        p = _mod(2 * math.pi - math.acos(cosine))
        t = _mod(a - math.atan2(ca - cb, d - sa + sb) + p / 2)
        q = _mod(a - b - t + p)
    else:  # LRL
        cosine = (6 - d * d + 2 * cab + 2 * d * (sb - sa)) / 8
        if abs(cosine) > 1:
            return None
        p = _mod(2 * math.pi - math.acos(cosine))
        t = _mod(-a + math.atan2(-ca + cb, d + sa - sb) + p / 2)
        q = _mod(b - a - t + p)
    return t * radius, p * radius, q * radius


def _drive(start, word, lengths, radius) -> list[tuple[float, float, float]]:
    """Poses every `SAMPLE_SPACING` m along the segments of a word, both ends included."""
    x, y, h = start
    poses = [(x, y, h)]
    for kind, length in zip(word, lengths, strict=True):
        count = max(math.ceil(length / SAMPLE_SPACING), 1)
        step = length / count
        for _ in range(count):
            if kind == "S":
                x, y = x + step * math.cos(h), y + step * math.sin(h)
                poses.append((x, y, h))
                continue
            turn = (step / radius) * (1.0 if kind == "L" else -1.0)
            cx, cy = x - radius * math.sin(h), y + radius * math.cos(h)
            if kind == "R":
                cx, cy = x + radius * math.sin(h), y - radius * math.cos(h)
            h += turn
            if kind == "L":
                x, y = cx + radius * math.sin(h), cy - radius * math.cos(h)
            else:
                x, y = cx - radius * math.sin(h), cy + radius * math.cos(h)
            poses.append((x, y, h))
    return poses


def _turns_round_once(poses: list[tuple[float, float, float]], side: float) -> bool:
    """True if a path turns the car half round towards `side` (+1 left, -1 right) in all,
    and never crosses itself: a U-turn, not a loop."""
    net = poses[-1][2] - poses[0][2]
    if abs(net - side * math.pi) > 0.05:
        return False
    points = np.array([p[:2] for p in poses])
    along = np.arange(len(points)) * SAMPLE_SPACING
    for i in range(len(points)):
        later = along - along[i] > 4.0
        if np.any(np.hypot(*(points[later] - points[i]).T) < 1.0):
            return False
    return True


def _footprint(car: CarSpec, pose: tuple[float, float, float]) -> list[tuple[float, float]]:
    """Corners and side midpoints of the car's outline with its rear axle at `pose`."""
    x, y, h = pose
    front = car.cg_to_rear_axle + 0.5 * car.length
    back = front - car.length
    half = 0.5 * car.width
    c, s = math.cos(h), math.sin(h)
    middle = 0.5 * (front + back)
    return [
        (x + along * c - side * s, y + along * s + side * c)
        for along in (front, middle, back)
        for side in (half, -half)
    ]


def _heading(a, b) -> float:
    return math.atan2(b[1] - a[1], b[0] - a[0])


def _mod(angle: float) -> float:
    return angle % (2 * math.pi)
