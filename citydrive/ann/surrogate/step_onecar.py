"""`StepOneCar`: the network engine's step for one car in plain Python floats.

The same step as `step.step_start`, `step_engine.NetworkEngine._one`, `step.step_end` and
`kinematics` (written for floats and arrays alike), term by term in the same order, with the
car's gear values looked up once instead of dispatched through `mathops` on every call.
`tests/ann/test_step_engine.py` checks that both give the same states.
"""

from __future__ import annotations

from citydrive.ann.surrogate.floatcar import FloatCar, clip
from citydrive.ann.surrogate.step import LOCK_SLIP, SLIP_INPUT_LIMIT, STEP
from citydrive.ann.surrogate.tables import OneCarTables
from citydrive.physics.automatic_clutch import automatic_engagement
from citydrive.physics.gearbox import automatic_gear_change, manual_gear_change
from citydrive.physics.mathops import ScalarMath
from citydrive.physics.params import (
    CLUTCH_CAPACITY,
    ENGINE_FRICTION_AT_IDLE,
    ENGINE_FRICTION_AT_REDLINE,
    ENGINE_INERTIA,
    GRAVITY,
    IDLE_GOVERNOR_GAIN,
    ROLLING_RESISTANCE_SPEED_SQUARED,
    STALL_FRACTION,
    SUBSTEPS_PER_STEP,
)
from citydrive.physics.reference import RESTART_CLUTCH
from citydrive.physics.types import KEEP_GEAR, NEUTRAL


class StepOneCar(FloatCar):
    """One car's network-engine step in floats.

    Args:
        tables: the car's gear values.
        automatic: True for an automatic gearbox.
        nets: the locked, open and slipping phases' `step_engine.FoldedNets`.
        understeer: the car's understeer gradient [rad s^2/m].
    """

    def __init__(self, tables: OneCarTables, automatic: bool, nets: tuple, understeer: float):
        super().__init__(tables.params, understeer, STEP)
        p = self.p
        self.automatic = automatic
        self.locked_nets, self.open_nets, self.slipping_nets = nets
        self.gears = {
            gear: (g.ratio, g.rho, g.grip_factor, g.locked_per_g, g.braking_per_g)
            for gear, g in tables.gears.items()
        }
        self.h = STEP / SUBSTEPS_PER_STEP
        self.max_brake = p.grip * p.mass * GRAVITY
        self.free = 1.0 / (p.effective_mass * GRAVITY)
        self.engine = STEP / ENGINE_INERTIA
        self.friction_rise = (ENGINE_FRICTION_AT_REDLINE - ENGINE_FRICTION_AT_IDLE) / (
            p.redline_speed - p.idle_speed
        )

    def torque_slope(self, w: float, throttle: float, running: bool) -> float:
        """`step.torque_slope` [N m s/rad] at engine speed `w` [rad/s]."""
        p = self.p
        idle = p.idle_speed
        governing = running and (idle - w) * IDLE_GOVERNOR_GAIN > throttle
        governor = clip((idle - w) * IDLE_GOVERNOR_GAIN, 0.0, 1.0)
        opening = (governor if governing else throttle) if running else 0.0
        clamped = clip(w, idle, p.redline_speed)
        curve = p.peak_torque - p.torque_curvature * (clamped - p.peak_torque_speed) ** 2
        above = w >= idle
        full_slope = (
            -2.0 * p.torque_curvature * (clamped - p.peak_torque_speed)
            if idle < w < p.redline_speed
            else 0.0
        ) + (0.0 if above else curve / idle)
        rise = self.friction_rise
        share = ENGINE_FRICTION_AT_IDLE + rise * (w - idle)
        below = clip(w / idle, 0.0, 1.0)
        friction = p.peak_torque * max(share, 0.0) * below
        friction_slope = p.peak_torque * (
            rise * below + (0.0 if above else share / idle) if share > 0.0 else 0.0
        )
        full = max(curve, 0.0) * below
        opening_slope = -IDLE_GOVERNOR_GAIN if governing and governor < 1.0 else 0.0
        return (
            opening * full_slope
            - (1.0 - opening) * friction_slope
            + opening_slope * (full + friction)
        )

    def advance(self, s, u, request: int) -> dict:
        """The new state's fields after one step from state `s` under controls `u`."""
        p = self.p
        # gear_and_restart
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
        if remaining <= 0.0:  # no gear change under way: the countdown stays at 0
            fraction, remaining = (0.0 if gear == NEUTRAL else 1.0), 0.0
        else:
            possible = 0.0
            for _ in range(SUBSTEPS_PER_STEP):
                possible = possible + (1.0 if gear != NEUTRAL and remaining <= 0.0 else 0.0)
                remaining = max(remaining - self.h, 0.0)
            fraction = possible / SUBSTEPS_PER_STEP

        # the network's inputs (step_start)
        ratio, rho, grip_factor, locked, braking = self.gears[gear]
        sign = 1.0 if ratio > 0.0 else -1.0 if ratio < 0.0 else -1.0 if s.speed < 0.0 else 1.0
        speed = sign * s.speed
        driveline = speed * rho
        throttle = u.throttle
        if self.automatic:
            engagement = automatic_engagement(p, w, driveline, ScalarMath)
        else:
            engagement = 1.0 - u.clutch
        grip_torque = grip_factor * self.axle_load(s.acceleration)
        capacity = (
            min(engagement * CLUTCH_CAPACITY * p.peak_torque, grip_torque)
            if fraction > 0.0
            else 0.0
        )
        torque = self.torque(w, throttle, running)
        slope = self.torque_slope(w, throttle, running)
        backwards = -1.0 if speed < 0.0 else 1.0
        brake = backwards * min(u.brake * p.max_brake_force, self.max_brake)
        rolling = backwards * p.rolling_force * (1.0 + ROLLING_RESISTANCE_SPEED_SQUARED * speed**2)
        air = p.drag_factor * speed * abs(speed)
        slip = w - driveline
        transmitting = capacity > 0.0
        efficiency = p.driveline_efficiency
        free = self.free
        traction = torque * rho * efficiency * fraction if transmitting else 0.0
        if slip != 0.0:
            clutch = capacity if slip > 0.0 else -capacity
        else:  # the way the engine's torque would make it slip if the lock breaks
            clutch = capacity if torque >= 0.0 else -capacity
        engine = self.engine
        inputs = (
            speed,
            w / p.idle_speed,
            clip(slip, -SLIP_INPUT_LIMIT, SLIP_INPUT_LIMIT),
            torque / p.peak_torque,
            engagement,
            fraction,
            throttle,
            1.0 if running else 0.0,
            traction * locked,
            air * locked,
            rolling * locked,
            brake * locked,
            traction / efficiency * braking,
            air * braking,
            rolling * braking,
            brake * braking,
            slope * rho * rho * efficiency * locked * GRAVITY * STEP,
            2.0 * p.drag_factor * abs(speed) * locked * GRAVITY * STEP,
            clutch * rho * efficiency * fraction * free,
            air * free,
            rolling * free,
            brake * free,
            torque * engine,
            clutch * engine,
        )
        drive = transmitting or (fraction > 0.0 and self.automatic)
        braked_still = (
            speed == 0.0
            and brake + rolling >= capacity * rho * efficiency
            and (engagement >= 1.0 or not self.automatic)
        )

        # the phase and its network (step_engine.NetworkEngine._many)
        lock_phase = transmitting and abs(slip) <= LOCK_SLIP and fraction == 1.0
        change = 0.0
        holds = False
        if lock_phase:
            acceleration = float(self.locked_nets.one(inputs, gear)[0])
            holds = abs(torque - ENGINE_INERTIA * rho * GRAVITY * acceleration) <= capacity
        if not holds:
            nets = self.slipping_nets if drive else self.open_nets
            acceleration, change = nets.one(inputs, gear).tolist()

        # the discrete rules after it (step.step_end)
        along = speed + STEP * GRAVITY * acceleration
        along = max(along, 0.0) if speed >= 0.0 else min(along, 0.0)
        if not drive:
            along = min(along, speed) if speed >= 0.0 else max(along, speed)
        if braked_still:
            along = 0.0
        end_driveline = along * rho
        free_speed = w + change
        end_slip = free_speed - end_driveline
        crossed = abs(end_slip) <= LOCK_SLIP or (
            end_slip * slip < 0.0
            and fraction == 1.0
            and abs(torque - ENGINE_INERTIA * rho * GRAVITY * acceleration) <= capacity
        )
        locks = holds or (drive and crossed)
        engine_speed = max(end_driveline if locks else free_speed, 0.0)
        running = running and engine_speed >= STALL_FRACTION * p.idle_speed
        new_speed = sign * along

        # the turn and the move (kinematics)
        steer_angle = u.steer * p.max_steer_angle
        yaw_rate, lateral_speed, turned = self.turn(new_speed, steer_angle)
        if abs(engine_speed - sign * new_speed * rho) < 1e-9 and engine_speed > 0.0:
            engine_speed = max(engine_speed + sign * (turned - new_speed) * rho, 0.0)
        else:
            engine_speed = max(engine_speed, 0.0)
        return {
            **self.moved(s, turned, lateral_speed, yaw_rate),
            "speed": turned,
            "lateral_speed": lateral_speed,
            "yaw_rate": yaw_rate,
            "acceleration": (turned - s.speed) / STEP,
            "engine_speed": engine_speed,
            "gear": gear,
            "shift_remaining": remaining,
            "engine_running": running,
            "road_wheel_angle": steer_angle,
        }
