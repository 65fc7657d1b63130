"""`FloatCar`: the closed-form parts of the network engine's float step (`step_onecar`), for
one car in plain Python floats.

The engine torque (`powertrain.engine_torque`), the driven axle's load
(`longitudinal.driven_axle_load`), the steady turn and the move (`kinematics.turn`,
`kinematics.move`), term by term as those (written for floats and arrays alike), with the
car's constants worked out once instead of dispatched through `mathops` on every call.
"""

from __future__ import annotations

import math

from citydrive.ann.surrogate.kinematics import (
    FORCE_SHARE_LIMIT,
    POSITION_SPEED_WEIGHT,
    SATURATION_STEPS,
)
from citydrive.physics.lateral import MIN_DYNAMIC_SPEED
from citydrive.physics.params import (
    DYNAMIC_ABOVE,
    ENGINE_FRICTION_AT_IDLE,
    ENGINE_FRICTION_AT_REDLINE,
    GRAVITY,
    IDLE_GOVERNOR_GAIN,
    KINEMATIC_BELOW,
    REV_LIMITER_BAND,
    CarParams,
)


def clip(value: float, low: float, high: float) -> float:
    """`value` limited to [low, high]."""
    return low if value < low else high if value > high else value


class FloatCar:
    """One car's closed-form parts in floats.

    Args:
        p: the car's parameters (floats).
        understeer: the car's understeer gradient [rad s^2/m].
        dt: the step [s].
    """

    def __init__(self, p: CarParams, understeer: float, dt: float):
        self.p, self.understeer, self.dt = p, understeer, dt
        self.friction_span = p.redline_speed - p.idle_speed
        weight = p.mass * GRAVITY
        self.grip_front = p.grip * weight * p.front_load_fraction
        self.grip_rear = p.grip * weight * (1.0 - p.front_load_fraction)
        self.front_share = p.mass * p.cg_to_rear / p.wheelbase / self.grip_front
        self.rear_share = p.mass * p.cg_to_front / p.wheelbase / self.grip_rear
        self.front_slip_per = self.grip_front / p.cornering_stiffness_front
        self.rear_slip_per = self.grip_rear / p.cornering_stiffness_rear

    def torque(self, w: float, throttle: float, running: bool) -> float:
        """`powertrain.engine_torque` [N m] at engine speed `w` [rad/s]."""
        p = self.p
        governor = clip((p.idle_speed - w) * IDLE_GOVERNOR_GAIN, 0.0, 1.0)
        opening = max(throttle, governor) if running else 0.0
        clamped = clip(w, p.idle_speed, p.redline_speed)
        curve = p.peak_torque - p.torque_curvature * (clamped - p.peak_torque_speed) ** 2
        below_idle = clip(w / p.idle_speed, 0.0, 1.0)
        limiter = clip((p.redline_speed + REV_LIMITER_BAND - w) / REV_LIMITER_BAND, 0.0, 1.0)
        full = max(curve, 0.0) * below_idle * limiter
        share = (
            ENGINE_FRICTION_AT_IDLE
            + (ENGINE_FRICTION_AT_REDLINE - ENGINE_FRICTION_AT_IDLE)
            * (w - p.idle_speed)
            / self.friction_span
        )
        friction = p.peak_torque * max(share, 0.0) * below_idle
        return opening * full - (1.0 - opening) * friction

    def axle_load(self, acceleration: float) -> float:
        """`longitudinal.driven_axle_load` [N] at `acceleration` [m/s^2]."""
        p = self.p
        weight = p.mass * GRAVITY
        transfer = p.cg_height / p.wheelbase * p.mass * acceleration
        front = weight * p.front_load_fraction - transfer
        rear = weight * (1.0 - p.front_load_fraction) + transfer
        return max(front if p.front_drive else rear, 0.0)

    def turn(self, speed: float, steer_angle: float) -> tuple[float, float, float]:
        """`kinematics.turn`: yaw rate [rad/s], lateral speed [m/s] and the speed after the
        step's cornering [m/s]."""
        p, dt = self.p, self.dt
        wheelbase = p.wheelbase
        blend = (speed - KINEMATIC_BELOW) / (DYNAMIC_ABOVE - KINEMATIC_BELOW)
        blend = 0.0 if blend < 0.0 else 1.0 if blend > 1.0 else blend
        tan_delta = math.tan(steer_angle)
        kinematic = speed * tan_delta / wheelbase
        v = max(speed, MIN_DYNAMIC_SPEED)
        yaw_rate = v * tan_delta / (wheelbase + self.understeer * v * v)
        slip_rear = 0.0
        if blend > 0.0:
            front_share, rear_share = self.front_share, self.rear_share
            front_slip_per, rear_slip_per = self.front_slip_per, self.rear_slip_per
            limit, tan, atanh = FORCE_SHARE_LIMIT, math.tan, math.atanh
            for _ in range(SATURATION_STEPS):
                lateral_acceleration = v * yaw_rate
                front = front_share * lateral_acceleration
                front = -limit if front < -limit else limit if front > limit else front
                rear = rear_share * lateral_acceleration
                rear = -limit if rear < -limit else limit if rear > limit else rear
                slip_front = front_slip_per * atanh(front)
                slip_rear = rear_slip_per * atanh(rear)
                geometric = v * (tan(steer_angle - slip_front) + tan(slip_rear)) / wheelbase
                yaw_rate = 0.5 * (yaw_rate + geometric)
        dynamic_lateral = p.cg_to_rear * yaw_rate - v * math.tan(slip_rear)
        yaw_rate = blend * yaw_rate + (1.0 - blend) * kinematic
        limit = p.grip * GRAVITY / max(abs(speed), 0.1)
        yaw_rate = -limit if yaw_rate < -limit else limit if yaw_rate > limit else yaw_rate
        lateral_speed = blend * dynamic_lateral + (1.0 - blend) * kinematic * p.cg_to_rear
        slip_front = steer_angle - math.atan((lateral_speed + p.cg_to_front * yaw_rate) / v)
        grip_front = self.grip_front
        force_front = grip_front * math.tanh(p.cornering_stiffness_front * slip_front / grip_front)
        along = yaw_rate * lateral_speed - force_front * math.sin(steer_angle) / p.mass
        return yaw_rate, lateral_speed, speed + dt * blend * along

    def moved(self, s, speed: float, lateral_speed: float, yaw_rate: float) -> dict:
        """`kinematics.move` from state `s` to the new speed [m/s]: the new state's x, y,
        heading and odometer."""
        dt = self.dt
        heading = s.heading + dt * yaw_rate
        mid = 0.5 * (s.heading + heading)
        forward = s.speed + POSITION_SPEED_WEIGHT * (speed - s.speed)
        cos_h, sin_h = math.cos(mid), math.sin(mid)
        return {
            "x": s.x + dt * (forward * cos_h - lateral_speed * sin_h),
            "y": s.y + dt * (forward * sin_h + lateral_speed * cos_h),
            "heading": heading,
            "odometer": s.odometer + dt * abs(forward),
        }
