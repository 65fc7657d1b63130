"""`PedalWork`: turns a wanted speed into throttle, brake, clutch and gear the way a careful
driver does it: gentle acceleration, planned braking, the clutch let out over a moment after
moving off and after every gear change, and the clutch in before the car comes to rest."""

from __future__ import annotations

from dataclasses import dataclass

from citydrive.cars.spec import RPM_TO_RAD_PER_S, CarSpec
from citydrive.physics.types import VehicleState

SPEED_TIME_CONSTANT = 0.7
"""Speed errors are closed over about this long [s]."""
MAX_ACCELERATION = 1.8
"""Wanted acceleration at most [m/s^2]."""
MAX_PLANNED_DECELERATION = 3.0
"""Wanted deceleration at most, outside emergencies, with room for engine braking below
the examiner's 3.5 to 4 m/s^2 of harsh braking [m/s^2]."""
ENGINE_BRAKING = 0.4
"""Deceleration left to engine braking and rolling before the brake pedal is used [m/s^2]."""
LAUNCH_TIME = 1.5
"""Clutch let out over this long when moving off [s]."""
CLUTCH_RELEASE_TIME = 0.6
"""Clutch let out over this long after a gear change [s]."""
LAUNCH_THROTTLE = 0.3
"""Throttle held while moving off [0, 1]."""
CLUTCH_IN_BELOW = 2.5
"""The clutch goes in below this speed when stopping [m/s]."""
CLUTCH_IN_BRAKING_BELOW = 5.0
"""... and below this speed while braking, so low-gear engine braking does not add to the
brakes [m/s]."""
REV_MATCH_THROTTLE = 0.25
"""Throttle blipped while the clutch comes back in with the engine slower than the wheels."""
UPSHIFT_RPM = 2800.0
DOWNSHIFT_RPM = 1300.0


@dataclass(frozen=True)
class Pedals:
    """Pedal positions and a gear request."""

    throttle: float
    brake: float
    clutch: float
    gear_request: int | None


class PedalWork:
    """Pedals and gears for a manual or automatic box.

    Args:
        car: the car (mass, brakes, gears).
        automatic: True for an automatic box (no clutch, drive selected).
    """

    def __init__(self, car: CarSpec, automatic: bool):
        self.car = car
        self.automatic = automatic
        self._brake_per_pedal = min(car.max_brake_force, car.tyre_grip * car.mass * 9.81) / car.mass
        self._phase: tuple[str, float] | None = None
        """("launch" or "engage", since when [s]) while the clutch is being let out."""
        self._engage_next = True
        """The clutch is (or was just) in: let it out gently on the next tick that drives."""

    def wanted_acceleration(self, speed: float, target: float, emergency: bool) -> float:
        """Acceleration that brings `speed` to `target` [m/s^2]."""
        wanted = (target - speed) / SPEED_TIME_CONSTANT
        floor = -self._brake_per_pedal if emergency else -MAX_PLANNED_DECELERATION
        return min(max(wanted, floor), MAX_ACCELERATION)

    def pedals(
        self, t: float, state: VehicleState, target: float, emergency: bool = False
    ) -> Pedals:
        """Pedals for the tick starting at `t` [s] to drive at `target` [m/s]."""
        v = state.speed
        accel = self.wanted_acceleration(v, target, emergency)
        throttle = min(1.0, max(0.0, 0.12 + 0.3 * accel + 0.012 * v)) if accel > -0.15 else 0.0
        brake = 0.0
        if accel < -ENGINE_BRAKING:
            brake = min(1.0, (-accel - ENGINE_BRAKING) / self._brake_per_pedal)
        stopping = target < 0.3 and v < 0.5
        if stopping:
            throttle, brake = 0.0, max(brake, 0.3)
        if self.automatic:
            return Pedals(throttle, brake, 0.0, 1)
        return self._manual(t, state, target, throttle, brake)

    def _manual(
        self, t: float, state: VehicleState, target: float, throttle: float, brake: float
    ) -> Pedals:
        v = state.speed
        braking_low = brake > 0.0 and v < CLUTCH_IN_BRAKING_BELOW
        if state.gear < 1 or (v < CLUTCH_IN_BELOW and target < 1.0) or braking_low:
            self._phase, self._engage_next = None, True
            request = 1 if state.gear != 1 and v < CLUTCH_IN_BELOW else None
            return Pedals(0.0, brake, 1.0, request)
        if state.shift_remaining > 0.0:
            return Pedals(0.0, brake, 1.0, None)
        if self._engage_next:
            launching = v < CLUTCH_IN_BELOW and state.gear == 1
            self._phase, self._engage_next = ("launch" if launching else "engage", t), False
        if self._phase is None:
            rpm = state.engine_speed / RPM_TO_RAD_PER_S
            request = None
            if rpm > UPSHIFT_RPM and state.gear < self.car.gear_count and brake == 0.0:
                request = state.gear + 1
            elif rpm < DOWNSHIFT_RPM and state.gear > 1:
                request = state.gear - 1
            if request is not None:
                self._engage_next = True
                return Pedals(0.0, brake, 1.0, request)
            return Pedals(throttle, brake, 0.0, None)
        kind, since = self._phase
        duration = LAUNCH_TIME if kind == "launch" else CLUTCH_RELEASE_TIME
        clutch = max(0.0, 1.0 - (t - since) / duration)
        if kind == "launch" and brake == 0.0:
            throttle = max(throttle, LAUNCH_THROTTLE)
        ratio = (self.car.gear_ratios[state.gear - 1]) * self.car.differential_ratio
        if kind == "engage" and state.engine_speed < abs(v) * ratio / self.car.tyre_radius_unloaded:
            throttle = max(throttle, REV_MATCH_THROTTLE)  # blip to meet the lower gear's revs
        if clutch == 0.0:
            self._phase = None
        return Pedals(throttle, brake, clutch, None)
