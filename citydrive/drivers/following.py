"""Following the vehicle ahead: which vehicle is the car's leader, the speed that keeps a
time gap to it, and when closing in calls for full braking."""

from __future__ import annotations

import math
from typing import Any

from citydrive.drivers.junction_driving import COMFORT_DECELERATION, PREVIEW_TIME
from citydrive.physics.types import VehicleState
from citydrive.units import wrap_angle
from citydrive.world.snapshot import WorldSnapshot

EMERGENCY_DECELERATION = 3.0
"""Closing on the vehicle ahead so fast that matching its speed needs more than this calls
for full braking [m/s^2]."""
EMERGENCY_GAP = 1.5
"""The gap full braking keeps to the vehicle ahead [m]."""
LEADER_MAX_HEADING = math.radians(60.0)
"""A vehicle SUMO names as leader whose heading differs from the car's by more than this is
crossing its path (a junction foe), not ahead of it in its lane [rad]."""


def path_leader(snapshot: WorldSnapshot) -> Any:
    """The snapshot's leader if it drives along the car's way; None for a vehicle crossing
    it (SUMO names junction foes as leaders; gap acceptance deals with those)."""
    leader = snapshot.leader
    if leader is None:
        return None
    heading = snapshot.ego.heading
    for other in snapshot.nearby:
        if other.id == leader.vehicle_id:
            turn = wrap_angle(other.heading - heading)
            return leader if abs(turn) <= LEADER_MAX_HEADING else None
    return leader


def following_speed(
    v: float, leader: Any, time_gap: float, standstill_gap: float, preview: float = PREVIEW_TIME
) -> float:
    """Speed that keeps `time_gap` [s] plus `standstill_gap` [m] to the leader, approached
    smoothly, the braking room counted from where the car is `preview` [s] later [m/s]."""
    if leader is None:
        return math.inf
    spare = leader.gap - standstill_gap
    if spare <= 0.0:
        return 0.0
    # braking room counted from where the pedals' lag will have carried the car
    room = max(spare - v * preview, 0.0)
    return max(
        0.0, min(spare / time_gap, math.sqrt(leader.speed**2 + 2 * COMFORT_DECELERATION * room))
    )


def emergency(state: VehicleState, leader: Any) -> bool:
    """True when the vehicle ahead closes in faster than planned braking can answer: the
    deceleration that matches its speed within the gap (less `EMERGENCY_GAP`) is over
    `EMERGENCY_DECELERATION`, or it is closer than `EMERGENCY_GAP` while not pulling away."""
    if leader is None or state.speed < 1.0:
        return False
    closing = state.speed - leader.speed
    room = leader.gap - EMERGENCY_GAP
    if room <= 0.0:
        return closing >= 0.0
    return closing > 0.0 and closing * closing / (2.0 * room) > EMERGENCY_DECELERATION
