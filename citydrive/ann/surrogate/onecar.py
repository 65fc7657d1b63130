"""`OneCar`: the ANN engine's step for one car in plain Python floats.

The same model as `features`, `estimate` and `kinematics`
(written for floats and arrays alike), term by term in the same order, with the car's
constants looked up once per gear instead of dispatched through `mathops` on every call:
about three times faster for one car. The gear rules are the shared ones of
`citydrive.physics.gearbox`. `tests/ann/test_surrogate_engine.py` checks that both give the
same states.
"""

from __future__ import annotations

from citydrive.ann.surrogate.estimate import SUBSTEP_LAG
from citydrive.ann.surrogate.features import (
    FIRST_SUBSTEP_SHARE,
    SLIP_SHARE_STEADY,
    STANDSTILL_SPEED,
)
from citydrive.ann.surrogate.floatcar import FloatCar, clip, sign_of
from citydrive.physics.automatic_clutch import automatic_engagement
from citydrive.physics.gearbox import automatic_gear_change, manual_gear_change
from citydrive.physics.mathops import ScalarMath
from citydrive.physics.params import (
    CLUTCH_CAPACITY,
    ENGINE_INERTIA,
    GRAVITY,
    ROLLING_RESISTANCE_SPEED_SQUARED,
    STALL_FRACTION,
    SUBSTEPS_PER_STEP,
    CarParams,
)
from citydrive.physics.reference import RESTART_CLUTCH
from citydrive.physics.types import KEEP_GEAR, NEUTRAL


class OneCar(FloatCar):
    """One car's step in floats.

    Args:
        p: the car's parameters (floats).
        automatic: True for an automatic gearbox.
        correct: the network's corrections for the features of a transient step.
        understeer: the car's understeer gradient [rad s^2/m].
        dt: the step [s].
    """

    def __init__(self, p: CarParams, automatic: bool, correct, understeer: float, dt: float):
        super().__init__(p, understeer, dt)
        self.automatic, self.correct = automatic, correct
        self.h = dt / SUBSTEPS_PER_STEP
        self.per_mass = dt / p.effective_mass
        self.per_inertia = dt / ENGINE_INERTIA
        self.drag_per_speed2 = p.drag_factor * self.per_mass
        self.max_brake = p.grip * p.mass * GRAVITY
        self.clutch_limit = CLUTCH_CAPACITY * p.peak_torque
        self.gears = {}
        for index, ratio in enumerate(p.overall_ratios):
            rho = abs(ratio) / p.wheel_radius
            gain = self.per_mass * rho * p.driveline_efficiency
            self.gears[index - 1] = (
                ratio,
                rho,
                gain,
                ENGINE_INERTIA * rho * gain / dt,
                p.grip * p.wheel_radius / (max(abs(ratio), 1e-6) * p.driveline_efficiency),
            )

    def advance(self, s, u, request: int) -> dict:
        """The new state's fields after one step from state `s` under controls `u`."""
        p, dt = self.p, self.dt
        if self.automatic:
            gear, remaining = automatic_gear_change(
                p, s.gear, s.shift_remaining, s.speed, request, u.throttle, ScalarMath
            )
            restart = not s.engine_running and gear == NEUTRAL
        else:
            if request == KEEP_GEAR:
                gear, remaining = s.gear, s.shift_remaining
            else:
                gear, remaining = manual_gear_change(
                    p, s.gear, s.shift_remaining, s.speed, request, ScalarMath
                )
            restart = not s.engine_running and (u.clutch >= RESTART_CLUTCH or gear == NEUTRAL)
        running = s.engine_running or restart
        w = max(s.engine_speed, p.idle_speed) if restart else s.engine_speed
        possible = 0.0
        for _ in range(SUBSTEPS_PER_STEP):
            possible = possible + (1.0 if gear != NEUTRAL and remaining <= 0.0 else 0.0)
            remaining = max(remaining - self.h, 0.0)
        fraction = possible / SUBSTEPS_PER_STEP

        ratio, rho, gain, coupling, grip_factor = self.gears[gear]
        sign = 1.0 if ratio > 0.0 else -1.0 if ratio < 0.0 else -1.0 if s.speed < 0.0 else 1.0
        speed = sign * s.speed
        driveline = speed * rho
        throttle = u.throttle
        automatic = self.automatic
        engagement = (
            automatic_engagement(p, w, driveline, ScalarMath) if automatic else 1.0 - u.clutch
        )
        capacity = self._capacity(engagement, s.acceleration, grip_factor, fraction)
        brake_force = min(u.brake * p.max_brake_force, self.max_brake)
        rolling = p.rolling_force * (1.0 + ROLLING_RESISTANCE_SPEED_SQUARED * speed * speed)
        friction = (brake_force + rolling) * self.per_mass
        slip = w - driveline
        torque = self.torque(w, throttle, running)
        drag = self.drag_per_speed2 * speed * abs(speed)
        held = friction if abs(speed) > STANDSTILL_SPEED else 0.0
        efficiency = p.driveline_efficiency
        quantities = (speed, slip, rho, efficiency, fraction, gain, coupling, drag, held)

        # the refined estimate (estimate.refined_estimate)
        share, drive_dv, _, _ = self._estimate(quantities, capacity, torque, torque, torque, drag)
        engine_speed = slip + speed * rho
        direction = 1.0 if slip >= 0.0 else -1.0
        free_change = (1.0 - fraction) * torque * self.per_inertia
        free_torque = self.torque(engine_speed + SUBSTEP_LAG * free_change, throttle, running)
        after_free = engine_speed + (1.0 - fraction) * free_torque * self.per_inertia
        slipping = fraction * share * (torque - direction * capacity) * self.per_inertia
        slip_torque = self.torque(after_free + SUBSTEP_LAG * slipping, throttle, running)
        middle = speed + SUBSTEP_LAG * (drive_dv - fraction * held)
        locked_torque = self.torque(middle * rho, throttle, running)
        acceleration = (
            FIRST_SUBSTEP_SHARE * s.acceleration
            + (1.0 - FIRST_SUBSTEP_SHARE) * sign * drive_dv / dt
        )
        if self.automatic:
            engine_speed_during = after_free + SUBSTEP_LAG * slipping
            during = automatic_engagement(p, engine_speed_during, middle * rho, ScalarMath)
        else:
            during = engagement
        during_capacity = self._capacity(during, acceleration, grip_factor, fraction)
        drag_middle = self.drag_per_speed2 * middle * abs(middle)
        share, drive_dv, slip_change, locks = self._estimate(
            quantities,
            during_capacity,
            free_torque,
            slip_torque,
            locked_torque,
            drag_middle,
        )

        slipping_part = share > SLIP_SHARE_STEADY or fraction < 1.0
        if self.automatic:
            slipping_part = slipping_part or engagement < 1.0
        if capacity > 0.0 and slipping_part:
            features = (
                speed, slip, w / p.idle_speed, torque * self.per_inertia,
                locked_torque * self.per_inertia, capacity * self.per_inertia, torque * gain,
                capacity * gain, coupling, drag, friction, rho * (drag + friction), fraction,
                engagement, 1.0 if running else 0.0, throttle, share, drive_dv, slip_change,
            )  # fmt: skip
            correction_dv, correction_ds = self.correct(features)
            drive_dv = drive_dv + correction_dv
            if not locks:
                slip_change = slip_change + correction_ds

        # step_end
        free = speed + drive_dv
        along = 0.0 if abs(free) <= friction else free - sign_of(free) * friction
        if speed >= 0.0:
            along = max(along, 0.0)
        new_speed = sign * along
        end_slip = slip + slip_change
        new_engine_speed = max(along * rho + end_slip, 0.0)
        running = running and new_engine_speed >= STALL_FRACTION * p.idle_speed

        # the turn and the move (kinematics)
        steer_angle = u.steer * p.max_steer_angle
        yaw_rate, lateral_speed, turned = self.turn(new_speed, steer_angle)
        if end_slip == 0.0 and new_engine_speed > 0.0:
            new_engine_speed = max(new_engine_speed + sign * (turned - new_speed) * rho, 0.0)
        return {
            **self.moved(s, turned, lateral_speed, yaw_rate),
            "speed": turned,
            "lateral_speed": lateral_speed,
            "yaw_rate": yaw_rate,
            "acceleration": (turned - s.speed) / dt,
            "engine_speed": new_engine_speed,
            "gear": gear,
            "shift_remaining": remaining,
            "engine_running": running,
            "road_wheel_angle": steer_angle,
        }

    def _capacity(self, engagement, acceleration, grip_factor, fraction) -> float:
        grip_torque = grip_factor * self.axle_load(acceleration)
        limit = min(engagement * self.clutch_limit, grip_torque)
        return limit if fraction > 0.0 else 0.0

    def _estimate(self, q, capacity, free_torque, slip_torque, locked_torque, drag_l):
        """`estimate.estimate` in floats."""
        _, slip0, rho, efficiency, fraction, gain, coupling, drag0, held0 = q
        per_inertia = self.per_inertia
        free = 1.0 - fraction
        free_dv = -free * drag0
        free_ds = free * (free_torque * per_inertia + rho * (drag0 + held0))
        slip = slip0 + free_ds
        torque_w = fraction * slip_torque * per_inertia
        capacity_w = fraction * capacity * per_inertia
        drag, held = fraction * drag0, fraction * held0

        # locked_change
        torque_v = locked_torque * gain
        driving = (torque_v - drag_l + coupling * held0) / (1.0 + coupling)
        overrun_coupling = coupling / efficiency
        overrun = (torque_v / efficiency - drag_l + overrun_coupling * held0) / (
            1.0 + overrun_coupling
        )
        clutch = locked_torque - rho * (driving - held0) / per_inertia
        locked = driving if clutch >= 0.0 else overrun
        locked_dv = fraction * locked
        clutch = locked_torque - rho * (locked - held0) / per_inertia

        holds = abs(clutch) <= capacity and capacity > 0.0
        if slip > 0.0:
            direction = 1.0
        elif slip < 0.0:
            direction = -1.0
        else:
            direction = 1.0 if clutch >= 0.0 else -1.0
        first_dv, first_ds = self._slipping(q, direction, torque_w, capacity_w, drag, held)
        if direction * first_ds < 0.0:
            share = clip(abs(slip) / max(abs(first_ds), 1e-9), 0.0, 1.0)
        else:
            share = 1.0
        then_dv, then_ds = self._slipping(q, -direction, torque_w, capacity_w, drag, held)
        rest_dv = locked_dv if holds else then_dv
        rest_ds = 0.0 if holds else (1.0 - share) * then_ds
        crossed = share < 1.0
        drive_dv = free_dv + share * first_dv + (1.0 - share) * rest_dv
        slip_change = free_ds + (-slip + rest_ds if crossed else first_ds)
        return share, drive_dv, slip_change, crossed and holds

    @staticmethod
    def _slipping(q, direction, torque_w, capacity_w, drag, held):
        rho, efficiency, coupling = q[2], q[3], q[6]
        if direction <= 0.0:
            coupling = coupling / efficiency
        capacity_v = capacity_w * coupling / max(rho, 1e-9)
        drive_dv = direction * capacity_v - drag
        slip_change = torque_w - direction * capacity_w * (1.0 + coupling) + rho * (drag + held)
        return drive_dv, slip_change
