"""Passing a broken-down car: on a road with one lane each way, the autopilot waits behind
an obstruction (a standing vehicle with its hazard lights on) until the other side of the
road is clear of oncoming traffic, slows down, moves over onto it, passes, and comes back.
It does not pass near a junction."""

from __future__ import annotations

import math
from typing import Any

from citydrive.units import from_kmh
from citydrive.world.snapshot import WorldSnapshot

LOOKAHEAD = 40.0
"""An obstruction this close ahead (gap to it) is passed [m]."""
BACK_BEYOND = 12.0
"""The car is back in its lane this far beyond the obstruction's front [m]."""
SPEED = from_kmh(25.0)
"""Speed while passing [m/s]."""
PULL_OUT_SPEED = 1.5
"""Speed while moving out from standing close behind the obstruction [m/s]."""
ONCOMING_CLEAR_TIME = 12.0
"""Oncoming traffic must be at least this far off in time (closing speed) to pass [s]."""
ONCOMING_RANGE = 250.0
"""Oncoming vehicles this far ahead are looked at [m]."""
SLOW_BY = 15.0
"""The car is down to `SPEED` this far before the obstruction, and moves out from there [m]."""
JUNCTION_CLEAR = 30.0
"""No pass that would end closer than this to the next stop line or the route's end [m]."""


class PassingPlan:
    """Whether the car is passing an obstruction, and until where along its route."""

    def __init__(self, car_length: float):
        self.car_length = car_length
        self.vehicle: str | None = None
        """The obstruction being passed, None when not passing."""
        self.until = 0.0
        """Route distance at which the pass is over [m]."""

    @property
    def active(self) -> bool:
        """True while passing."""
        return self.vehicle is not None

    def update(
        self, snapshot: WorldSnapshot | None, along: float, passable: bool, room: float
    ) -> None:
        """Start a pass when an obstruction is close ahead on a `passable` road, the other
        side is clear and `room` [m] (to the next stop line or the route's end) allows it;
        end it once the car is `BACK_BEYOND` past the obstruction."""
        if self.vehicle is not None:
            if along >= self.until:
                self.vehicle = None
            return
        if snapshot is None or not passable or snapshot.in_junction:
            return
        obstruction = obstruction_ahead(snapshot)
        if obstruction is None:
            return
        vehicle, gap = obstruction
        reach = gap + vehicle.length + self.car_length + BACK_BEYOND
        if room < reach + JUNCTION_CLEAR:
            return  # too near a junction, or the end: wait
        if oncoming_clear(snapshot, reach):
            self.vehicle = vehicle.id
            self.until = along + reach

    def gap(self, snapshot: WorldSnapshot, car_length: float) -> float | None:
        """From the car's front to the obstruction's rear along the car's heading [m]
        (negative once beside it); None when not passing or it is out of sight."""
        vehicle = next((v for v in snapshot.nearby if v.id == self.vehicle), None)
        if vehicle is None:
            return None
        ego = snapshot.ego
        ahead = (vehicle.x - ego.x) * math.cos(ego.heading) + (vehicle.y - ego.y) * math.sin(
            ego.heading
        )
        return ahead - 0.5 * (vehicle.length + car_length)


def obstruction_ahead(snapshot: WorldSnapshot) -> tuple[Any, float] | None:
    """The broken-down vehicle leading the car within `LOOKAHEAD`, and the gap to it [m]."""
    leader = snapshot.leader
    if leader is None or leader.gap > LOOKAHEAD:
        return None
    vehicle = next((v for v in snapshot.nearby if v.id == leader.vehicle_id), None)
    if vehicle is None or not vehicle.broken_down:
        return None
    return vehicle, leader.gap


def oncoming_clear(snapshot: WorldSnapshot, reach: float) -> bool:
    """Nothing coming the other way within `ONCOMING_CLEAR_TIME`, and nothing standing on the
    other side within `reach` [m] ahead (the stretch the pass takes)."""
    ego = snapshot.ego
    cos_h, sin_h = math.cos(ego.heading), math.sin(ego.heading)
    for other in snapshot.nearby:
        turn = math.atan2(
            math.sin(other.heading - ego.heading), math.cos(other.heading - ego.heading)
        )
        if abs(turn) < math.radians(150):
            continue
        ahead = (other.x - ego.x) * cos_h + (other.y - ego.y) * sin_h
        if not -5.0 < ahead < ONCOMING_RANGE:
            continue
        if other.speed < 0.5:
            if ahead < reach:
                return False
        elif ahead / (max(ego.speed, 0.0) + other.speed) < ONCOMING_CLEAR_TIME:
            return False
    return True
