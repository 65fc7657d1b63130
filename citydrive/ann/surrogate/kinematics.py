"""Closed-form planar motion for the network engine: a steady-state single-track model.

The reference engine integrates a dynamic single-track model (lateral speed and yaw rate as
states, saturating tyres) in substeps. Here, once per step, the car takes the steady-state
turn of the single-track model at its speed on the reference's saturating tyres (starting
from the linear one: yaw rate v tan(delta) / (L + K v^2) with the understeer gradient
K = m (l_r / C_f - l_f / C_r) / L), the side-slip that goes with it, and the lateral
acceleration held to the tyres' grip. Below `KINEMATIC_BELOW` it is purely
kinematic (yaw rate v tan(delta) / L, lateral speed yaw rate x l_r), blended in up to
`DYNAMIC_ABOVE` as the reference blends its models. The speed changes by the reference's own
formula (`turn`) evaluated at that steady state.

What it loses against the reference at speed: the yaw and side-slip transients (the
reference's yaw rate lags a steering change by about 0.1-0.3 s; here it follows at once), the
longitudinal load transfer into the axles' grip, and skids: beyond the grip limit the
reference's tyres saturate and the car runs wide with growing side-slip (and loses speed
fast), here the turn is only held to the limit. Works on floats or arrays (see
`citydrive.physics.mathops`).
"""

from __future__ import annotations

import numpy as np

from citydrive.physics.lateral import MIN_DYNAMIC_SPEED
from citydrive.physics.params import DYNAMIC_ABOVE, GRAVITY, KINEMATIC_BELOW, CarParams

SATURATION_STEPS = 4
"""Damped fixed-point steps from the linear steady turn to the saturating one [-]."""
FORCE_SHARE_LIMIT = 0.995
"""An axle's side force is held below this share of its grip when the slip angle is found
from it (at the grip itself the slip angle would be infinite) [-]."""
POSITION_SPEED_WEIGHT = 0.625
"""Positions move with v0 + this x (v1 - v0) over a step: the mean of the end-of-substep
speeds of the reference's four substeps when the speed changes evenly [-]."""


def understeer_gradient(p: CarParams):
    """K of the linear single-track model [rad s^2/m]."""
    return (
        p.mass
        * (p.cg_to_rear / p.cornering_stiffness_front - p.cg_to_front / p.cornering_stiffness_rear)
        / p.wheelbase
    )


def turn(p: CarParams, speed, steer_angle, understeer, dt: float, xp):
    """Yaw rate [rad/s], lateral speed [m/s] and the speed after the step's cornering [m/s]
    of a car at `speed` [m/s] with the front wheels at `steer_angle` [rad] for `dt` [s].

    The dynamic part is the steady turn on the reference's saturating tyres, found by a few
    damped fixed-point steps from the linear one: the axle forces a turn needs give the slip
    angles (the tyre law inverted), and those the yaw rate. The speed changes as the
    reference's does, blended the same way: by the body turning under the side-slip (yaw
    rate x lateral speed) less the front tyre's force along the car; in a steady turn that is
    the tyres' induced drag. In the blend from the kinematic model the first term wins, and
    the car gains a little speed, as in the reference.
    """
    atanh = np.arctanh
    blend = xp.clip((speed - KINEMATIC_BELOW) / (DYNAMIC_ABOVE - KINEMATIC_BELOW), 0.0, 1.0)
    tan_delta = xp.tan(steer_angle)
    kinematic = speed * tan_delta / p.wheelbase
    v = xp.maximum(speed, MIN_DYNAMIC_SPEED)
    weight = p.mass * GRAVITY
    grip_front = p.grip * weight * p.front_load_fraction
    grip_rear = p.grip * weight * (1.0 - p.front_load_fraction)
    front_share = p.mass * p.cg_to_rear / p.wheelbase / grip_front
    rear_share = p.mass * p.cg_to_front / p.wheelbase / grip_rear
    yaw_rate = v * tan_delta / (p.wheelbase + understeer * v * v)
    slip_rear = 0.0 * yaw_rate
    for _ in range(SATURATION_STEPS):
        lateral_acceleration = v * yaw_rate
        front = xp.clip(front_share * lateral_acceleration, -FORCE_SHARE_LIMIT, FORCE_SHARE_LIMIT)
        rear = xp.clip(rear_share * lateral_acceleration, -FORCE_SHARE_LIMIT, FORCE_SHARE_LIMIT)
        slip_front = grip_front / p.cornering_stiffness_front * atanh(front)
        slip_rear = grip_rear / p.cornering_stiffness_rear * atanh(rear)
        geometric = v * (xp.tan(steer_angle - slip_front) + xp.tan(slip_rear)) / p.wheelbase
        yaw_rate = 0.5 * (yaw_rate + geometric)
    dynamic_lateral = p.cg_to_rear * yaw_rate - v * xp.tan(slip_rear)
    yaw_rate = blend * yaw_rate + (1.0 - blend) * kinematic
    limit = p.grip * GRAVITY / xp.maximum(xp.absolute(speed), 0.1)
    yaw_rate = xp.clip(yaw_rate, -limit, limit)
    lateral_speed = blend * dynamic_lateral + (1.0 - blend) * kinematic * p.cg_to_rear
    slip_front = steer_angle - xp.atan((lateral_speed + p.cg_to_front * yaw_rate) / v)
    force_front = grip_front * xp.tanh(p.cornering_stiffness_front * slip_front / grip_front)
    along = yaw_rate * lateral_speed - force_front * xp.sin(steer_angle) / p.mass
    return yaw_rate, lateral_speed, speed + dt * blend * along


def move(x, y, heading, old_speed, new_speed, lateral_speed, yaw_rate, dt: float, xp):
    """Pose after the step: heading turned by the new yaw rate, position moved along the
    mean heading. Returns (x, y, heading, distance along the path [m])."""
    new_heading = heading + dt * yaw_rate
    mid = 0.5 * (heading + new_heading)
    forward = old_speed + POSITION_SPEED_WEIGHT * (new_speed - old_speed)
    cos_h, sin_h = xp.cos(mid), xp.sin(mid)
    new_x = x + dt * (forward * cos_h - lateral_speed * sin_h)
    new_y = y + dt * (forward * sin_h + lateral_speed * cos_h)
    travelled = dt * xp.absolute(forward)
    return new_x, new_y, new_heading, travelled
