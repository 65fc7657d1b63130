"""Model constants shared by all cars, and `CarParams`, the per-car values the model uses.

The shared constants were calibrated once, for all cars together, against the Civic's
magazine times (BENCHMARKS.md); no car is tuned to its own target. This module imports
nothing of the physics package, so every model module can; `derive` makes a car's
`CarParams` from its `CarSpec`.
"""

from __future__ import annotations

from dataclasses import dataclass

GRAVITY = 9.81
"""Gravitational acceleration [m/s^2]."""
AIR_DENSITY = 1.225
"""Air density at 15 degC, sea level [kg/m^3]."""
ROLLING_RESISTANCE_COEFFICIENT = 0.012
"""Rolling resistance force per weight, c_rr [-]."""
ROLLING_RESISTANCE_SPEED_SQUARED = 1.0 / 60.0**2
"""Growth of c_rr with speed squared, c_rr(v) = c_rr (1 + v^2/60^2) [s^2/m^2]."""
ROLLING_RADIUS_UNDER_LOAD = 0.97
"""Loaded rolling radius over unloaded tyre radius [-]."""
ENGINE_INERTIA = 0.25
"""Crankshaft, flywheel, clutch and gearbox input shaft [kg m^2]."""
WHEEL_INERTIA = 3.2
"""Four wheels with tyres, brake discs and half shafts [kg m^2]."""
CLUTCH_CAPACITY = 1.6
"""Torque the fully engaged clutch holds, per peak engine torque [-]."""
SHIFT_TIME = 0.50
"""Time without drive during a manual gear change [s]."""
AUTOMATIC_SHIFT_TIME = 0.25
"""Time without drive during an automatic gear change [s]."""
ENGINE_FRICTION_AT_IDLE = 0.06
"""Closed-throttle (engine braking) torque at idle, per peak torque [-]."""
ENGINE_FRICTION_AT_REDLINE = 0.30
"""Closed-throttle torque at the redline, per peak torque (TORCS uses about a third) [-]."""
IDLE_GOVERNOR_GAIN = 0.05
"""Throttle the idle control adds per rad/s below idle speed [s/rad]."""
STALL_FRACTION = 0.4
"""The engine stalls below this fraction of its idle speed [-]."""
REV_LIMITER_BAND = 10.0
"""Engine speed above the redline over which the fuel cut takes all torque away [rad/s]."""
REVERSE_ENGAGE_MAX_SPEED = 1.0
"""Reverse (or forward from reverse) engages only below this speed [m/s]."""
YAW_INERTIA_FACTOR = 1.0
"""Yaw inertia as a multiple of mass x l_f x l_r (radius of gyration^2 ~ l_f l_r) [-]."""
KINEMATIC_BELOW = 3.0
"""Below this speed the lateral model is purely kinematic [m/s]."""
DYNAMIC_ABOVE = 6.0
"""Above this speed the lateral model is purely dynamic (linear tyres) [m/s]."""
SUBSTEPS_PER_STEP = 4
"""Internal integration substeps per call of `PhysicsEngine.step` [-]."""


@dataclass(frozen=True)
class CarParams:
    """Per-car constants the model uses, derived from `CarSpec` (see `derive`): floats for
    one car, or arrays (one entry per car) for a mixed batch."""

    mass: object
    """[kg]"""
    effective_mass: object
    """Mass plus the wheels' rotating inertia [kg]."""
    wheel_radius: object
    """Loaded rolling radius [m]."""
    driveline_efficiency: object
    """Table 1's transmission efficiency, applied when the engine drives the wheels [-]."""
    overall_ratios: object
    """x_g x_d by gear index gear + 1 (R, N, 1, 2, ...), reverse negative [-]."""
    gear_count: object
    peak_torque: object
    """[N m]"""
    peak_torque_speed: object
    """[rad/s]"""
    torque_curvature: object
    """k of T(w) = T_max - k (w - w_T)^2 [N m s^2/rad^2]."""
    idle_speed: object
    """[rad/s]"""
    redline_speed: object
    """[rad/s]"""
    drag_factor: object
    """0.5 rho C_d A [kg/m]."""
    rolling_force: object
    """c_rr M g [N]."""
    max_brake_force: object
    """[N]"""
    grip: object
    """Tyre friction coefficient [-]."""
    front_drive: object
    """True for front-wheel drive."""
    front_load_fraction: object
    cg_height: object
    """[m]"""
    wheelbase: object
    """[m]"""
    cg_to_front: object
    """l_f [m]"""
    cg_to_rear: object
    """l_r [m]"""
    yaw_inertia: object
    """[kg m^2]"""
    cornering_stiffness_front: object
    """[N/rad]"""
    cornering_stiffness_rear: object
    """[N/rad]"""
    max_steer_angle: object
    """[rad]"""
    upshift_speeds: object
    """Engine speed for a full-throttle upshift by gear index (as overall_ratios) [rad/s]."""
