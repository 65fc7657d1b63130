"""Gap acceptance at a junction: whether the car can cross or join another road's traffic
before any vehicle there reaches its path.

Each other road user's way is taken as the ray along its heading; where the ray crosses the
car's own path ahead is the conflict point. The car needs the time to cover the distance to
it plus its own length from its present speed, accelerating gently; the other needs the time
to reach it from its speed, allowed to speed up to the limit as a starting or slowing car
may. The gap is accepted only when the other arrives `SAFETY_MARGIN` after the car has
cleared. Standing vehicles count too (a car waiting at the same green may move off), near
the conflict point only.
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from typing import Any

import numpy as np

from citydrive.units import wrap_angle

CAR_ACCELERATION = 1.5
"""Acceleration the car is assumed to cross with [m/s^2]."""
OTHER_ACCELERATION = 2.6
"""Acceleration another vehicle may speed up with towards the conflict [m/s^2] (SUMO's
default for a passenger car)."""
OTHER_TOP_SPEED = 14.0
"""Speed another vehicle may reach on the way [m/s] (a 50 km/h road)."""
SAFETY_MARGIN = 2.0
"""The other arrives at least this long after the car has cleared the conflict [s]."""
CLEARING_MARGIN = 2.0
"""Distance beyond its own length the car must be past the conflict point [m]."""
SEARCH_AHEAD = 60.0
"""Conflict points are sought this far along the car's path [m]."""
SAME_WAY = math.radians(30.0)
"""A vehicle heading within this of the car goes its way: no crossing conflict [rad]."""
STANDING_SPEED = 0.5
"""Slower than this a vehicle counts as standing [m/s]."""
STANDING_REACH = 30.0
"""A standing vehicle counts only this close to the conflict point [m]."""


def time_to_cover(distance: float, speed: float, acceleration: float, top: float) -> float:
    """Time to drive `distance` [m] from `speed` [m/s], speeding up at `acceleration`
    [m/s^2] to no more than `top` [m/s] [s]."""
    if distance <= 0.0:
        return 0.0
    speed = max(speed, 0.0)
    top = max(top, speed, 0.1)
    to_top = (top * top - speed * speed) / (2.0 * acceleration)
    if distance <= to_top:
        return (math.sqrt(speed * speed + 2.0 * acceleration * distance) - speed) / acceleration
    return (top - speed) / acceleration + (distance - to_top) / top


def conflict_point(
    points: np.ndarray, along: np.ndarray, x: float, y: float, heading: float
) -> tuple[float, float] | None:
    """Where the ray from (x, y) [m] along `heading` [rad] first crosses the polyline
    `points` (path distances `along` [m]): (path distance [m], distance along the ray
    [m]); None if it does not."""
    if len(points) < 2:
        return None
    start, step = points[:-1], np.diff(points, axis=0)
    ray = np.array([math.cos(heading), math.sin(heading)])
    offset = start - (x, y)
    denominator = ray[0] * step[:, 1] - ray[1] * step[:, 0]
    with np.errstate(divide="ignore", invalid="ignore"):
        on_ray = (offset[:, 0] * step[:, 1] - offset[:, 1] * step[:, 0]) / denominator
        on_step = (offset[:, 0] * ray[1] - offset[:, 1] * ray[0]) / denominator
    hits = np.flatnonzero(
        (np.abs(denominator) > 1e-9) & (on_ray >= 0.0) & (on_step >= 0.0) & (on_step <= 1.0)
    )
    if not len(hits):
        return None
    i = int(hits[0])
    length = float(np.hypot(*step[i]))
    return float(along[i] + on_step[i] * length), float(on_ray[i])


def crossing_is_clear(
    path: Any,
    front_along: float,
    speed: float,
    car_length: float,
    heading: float,
    others: Iterable[Any],
    lead_time: float = 0.0,
    standing_reach: float = STANDING_REACH,
    top_speed: float = OTHER_TOP_SPEED,
) -> bool:
    """True when no vehicle of `others` would reach the car's path before the car, starting
    `lead_time` [s] from now, has crossed it with `SAFETY_MARGIN` to spare.

    Args:
        path: the car's `RoutePath`.
        front_along: path distance of the car's front bumper [m].
        speed: the car's speed [m/s].
        car_length: [m]
        heading: the car's heading [rad].
        others: nearby vehicles (`NearbyVehicle`: x, y, heading, speed, length).
        lead_time: time before the car moves on over its line [s].
        standing_reach: standing vehicles count this close to the conflict point [m].
        top_speed: the fastest the car crosses [m/s] (walking speed on a U-turn).
    """
    first = int(np.searchsorted(path.distance, front_along))
    last = int(np.searchsorted(path.distance, front_along + SEARCH_AHEAD)) + 1
    points, along = path.points[first:last], path.distance[first:last]
    for other in others:
        turn = abs(wrap_angle(other.heading - heading))
        if turn < SAME_WAY:
            continue
        hit = conflict_point(points, along, other.x, other.y, other.heading)
        if hit is None:
            continue
        ego_to_conflict, other_to_conflict = hit[0] - front_along, hit[1] - 0.5 * other.length
        if other.speed < STANDING_SPEED and other_to_conflict > standing_reach:
            continue
        clear_after = lead_time + time_to_cover(
            ego_to_conflict + car_length + CLEARING_MARGIN,
            speed,
            CAR_ACCELERATION,
            top_speed,
        )
        arrives = time_to_cover(
            max(other_to_conflict, 0.0), other.speed, OTHER_ACCELERATION, OTHER_TOP_SPEED
        )
        if arrives < clear_after + SAFETY_MARGIN:
            return False
    return True
