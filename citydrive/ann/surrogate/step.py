"""The formulation of a network that computes the whole 0.1 s step (the successor of the
estimate-based `features`, measured by `tools/fit_step_network.py`; `AnnEngine` does not use
it yet): what the network sees and yields, and the discrete rules around it. Works on floats
or arrays (see `citydrive.physics.mathops`).

Before the network (`step_start`), closed-form and shared with the reference engine: the
gear request (`manual_gear_change` / `automatic_gear_change`), the restart rule and the
shift timer's countdown over the reference's substeps; then the paper's physical quantities
at the step's start: torque at the current engine speed, traction force, air and rolling
resistance, brake force, clutch capacity, and the car's constants (`FEATURE_NAMES`).

Everything is seen along the drive direction `sign` (+1 forward gears, -1 reverse; in
neutral the sign of the speed), so one network serves forwards and backwards.

What the network yields (`OUTPUT_NAMES`): the step's mean acceleration along the drive
direction per g, and the change of clutch slip (engine speed minus the driveline's), each
for the whole step: no closed-form driveline model stands behind them. After the network
(`step_end`) only discrete rules: holding at standstill (a car is never pushed through
zero speed within a step), the clutch's lock (a slip the network brings within
`LOCK_SLIP` of zero while the clutch transmits is zero) and the stall rule (below
`STALL_FRACTION` of idle speed). The rev limiter's cut is in the torque input (the
reference's fuel cut takes the torque away; nothing caps an engine the wheels drive).
"""

from __future__ import annotations

from dataclasses import dataclass

from citydrive.cars.spec import CarSpec
from citydrive.physics.automatic_clutch import automatic_engagement
from citydrive.physics.gearbox import automatic_gear_change, manual_gear_change
from citydrive.physics.longitudinal import driven_axle_load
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
    CarParams,
)
from citydrive.physics.powertrain import engine_torque
from citydrive.physics.reference import RESTART_CLUTCH
from citydrive.physics.types import NEUTRAL

STEP = 0.1
"""The step the network computes [s]."""

VARYING_NAMES: tuple[str, ...] = (
    "speed",
    "engine_per_idle",
    "slip",
    "torque_share",
    "torque_slope",
    "traction_per_mass",
    "clutch_per_mass",
    "air_per_mass",
    "rolling_per_mass",
    "brake_per_mass",
    "capacity_share",
    "engagement",
    "drive_fraction",
    "throttle",
    "running",
)
"""Inputs that change from step to step. Units: speed along the drive direction [m/s];
engine speed per idle speed [-]; slip, engine minus driveline speed, held to
+-`SLIP_INPUT_LIMIT` [rad/s]; engine torque at the current engine speed and throttle per
peak torque [-]; its slope over engine speed per peak torque per idle speed [-]; the
traction force that torque gives at the wheels in the engaged gear (the paper's TF, over the
share of the step with drive, 0 with the clutch open), the traction force the clutch's
capacity gives in the direction of the slip (0 at no slip), air resistance (AR), rolling
resistance (RR) and brake force, each per the car's mass with its wheels [m/s^2]; clutch
capacity (engagement, held to the driven tyres' grip) per peak torque [-]; engagement
[0, 1]; share of the step with drive possible (shift timing) [-]; throttle pedal [0, 1];
running: 0 or 1."""
CONSTANT_NAMES: tuple[str, ...] = (
    "mass",
    "wheel_radius",
    "drag_coefficient",
    "gear",
    "gear_ratio",
    "final_drive",
    "coupling",
    "efficiency",
    "automatic",
)
"""Inputs fixed for a car in a gear (folded into the first layer's biases at run time): the
paper's M [kg], R_w [m], C_d [-], G [-], x_g [-] and x_d [-]; the engine's inertia reflected
to the wheels per mass, J_e (x_g x_d / R_w)^2 eta / M [-]; the driveline efficiency eta [-];
automatic gearbox: 0 or 1."""
FEATURE_NAMES: tuple[str, ...] = VARYING_NAMES + CONSTANT_NAMES
"""The network's inputs, in order."""
OUTPUT_NAMES: tuple[str, ...] = ("acceleration_per_g", "slip_change")
"""What the network yields for a step: the mean acceleration along the drive direction per
g [-], and the change of clutch slip [rad/s] (compressed, see `SLIP_COMPRESSION`)."""
SLIP_COMPRESSION = 2.0
"""s of the slip output's compression: the network's output z means a slip change
s sinh(z) [rad/s], so small changes (a clutch about to lock, an idling engine) are learnt
as finely as a clutch dropped at 300 rad/s of slip."""

SLIP_INPUT_LIMIT = 400.0
"""The slip input is held within +- this: beyond it (a wrong gear at speed) the clutch
slips at its capacity whatever the slip [rad/s]."""
STANDSTILL_SPEED = 0.05
"""Below this speed brakes and rolling hold like static friction, as in the reference [m/s]."""
LOCK_SLIP = 2.0
"""A clutch that transmits and ends the step within this slip is locked [rad/s]."""


@dataclass
class GearValues:
    """What the step needs of the engaged gear (floats, or arrays per car)."""

    ratio: object
    """Overall ratio x_g x_d, negative in reverse, 0 in neutral [-]."""
    rho: object
    """Driveline speed per road speed, |ratio| / R_w [rad/m]."""
    traction_gain: object
    """Traction force per engine torque per mass, rho eta / M [1/(kg m)]."""
    grip_factor: object
    """Clutch torque the driven tyres' grip allows per axle load [m]."""


def gear_values(p: CarParams, gear_index: int) -> GearValues:
    """`GearValues` of one car (floats) at `gear_index` (gear + 1)."""
    ratio = p.overall_ratios[gear_index]
    rho = abs(ratio) / p.wheel_radius
    return GearValues(
        ratio=ratio,
        rho=rho,
        traction_gain=rho * p.driveline_efficiency / p.effective_mass,
        grip_factor=p.grip * p.wheel_radius / (max(abs(ratio), 1e-6) * p.driveline_efficiency),
    )


def constant_inputs(car: CarSpec, p: CarParams, automatic: bool, gear_index: int) -> tuple:
    """`CONSTANT_NAMES` of one car (floats) in the gear at `gear_index` (gear + 1)."""
    ratio = abs(p.overall_ratios[gear_index])
    rho = ratio / p.wheel_radius
    return (
        p.mass,
        p.wheel_radius,
        car.drag_coefficient,
        float(gear_index - 1),
        ratio / car.differential_ratio,
        car.differential_ratio,
        ENGINE_INERTIA * rho * rho * p.driveline_efficiency / p.effective_mass,
        p.driveline_efficiency,
        1.0 if automatic else 0.0,
    )


@dataclass
class StepStart:
    """The closed-form part of one step, before the network (floats or arrays)."""

    gear: object
    shift_remaining: object
    """After the step's countdown [s]."""
    running: object
    """After the restart rule (the stall rule comes after the network)."""
    sign: object
    """Drive direction: +1 or -1."""
    rho: object
    """Driveline speed per speed along the drive direction [rad/m]."""
    slip: object
    """Engine speed minus driveline speed at the start [rad/s]."""
    engine_speed: object
    """At the start, after a restart [rad/s]."""
    transmitting: object
    """True where the clutch can pass torque this step."""
    inputs: tuple
    """The network's varying inputs in `VARYING_NAMES` order."""


def gear_and_restart(p: CarParams, s, u, request, automatic: bool, xp):
    """Gear, shift timer, running flag and engine speed after the gear request and restart.

    Exactly `PhysicsEngine`'s rules: a stalled engine restarts with the clutch pressed at
    least `RESTART_CLUTCH` or in neutral (an automatic: in neutral).
    """
    if automatic:
        gear, remaining = automatic_gear_change(
            p, s.gear, s.shift_remaining, s.speed, request, u.throttle, xp
        )
        restart = xp.logical_not(s.engine_running) & (gear == NEUTRAL)
    else:
        gear, remaining = manual_gear_change(p, s.gear, s.shift_remaining, s.speed, request, xp)
        restart = xp.logical_not(s.engine_running) & (
            (u.clutch >= RESTART_CLUTCH) | (gear == NEUTRAL)
        )
    running = s.engine_running | restart
    engine_speed = xp.where(restart, xp.maximum(s.engine_speed, p.idle_speed), s.engine_speed)
    return gear, remaining, running, engine_speed


def drive_fraction(gear, shift_remaining, h, xp):
    """Share of the reference's substeps with drive possible, and the shift timer after them.

    The same countdown, in the same floating-point steps, as `PhysicsEngine`.
    """
    possible = 0.0
    for _ in range(SUBSTEPS_PER_STEP):
        possible = possible + xp.where((gear != NEUTRAL) & (shift_remaining <= 0.0), 1.0, 0.0)
        shift_remaining = xp.maximum(shift_remaining - h, 0.0)
    return possible / SUBSTEPS_PER_STEP, shift_remaining


def torque_slope(p: CarParams, engine_speed, throttle, running, xp):
    """Slope of `powertrain.engine_torque` over engine speed [N m s/rad] from idle control
    to the redline (the rev limiter's 10 rad/s fuel-cut band above it is left out: its
    torque input says enough)."""
    idle = p.idle_speed
    governing = running & ((idle - engine_speed) * IDLE_GOVERNOR_GAIN > throttle)
    governor = xp.clip((idle - engine_speed) * IDLE_GOVERNOR_GAIN, 0.0, 1.0)
    opening = xp.where(running, xp.where(governing, governor, throttle), 0.0)
    clamped = xp.clip(engine_speed, idle, p.redline_speed)
    in_band = (engine_speed > idle) & (engine_speed < p.redline_speed)
    curve = p.peak_torque - p.torque_curvature * (clamped - p.peak_torque_speed) ** 2
    above = engine_speed >= idle
    full_slope = xp.where(
        in_band, -2.0 * p.torque_curvature * (clamped - p.peak_torque_speed), 0.0
    ) + xp.where(above, 0.0, curve / idle)
    span = p.redline_speed - idle
    rise = (ENGINE_FRICTION_AT_REDLINE - ENGINE_FRICTION_AT_IDLE) / span
    share = ENGINE_FRICTION_AT_IDLE + rise * (engine_speed - idle)
    below = xp.clip(engine_speed / idle, 0.0, 1.0)
    positive = share > 0.0
    friction = p.peak_torque * xp.maximum(share, 0.0) * below
    friction_slope = p.peak_torque * xp.where(
        positive, rise * below + xp.where(above, 0.0, share / idle), 0.0
    )
    full = xp.maximum(curve, 0.0) * below
    opening_slope = xp.where(governing & (governor < 1.0), -IDLE_GOVERNOR_GAIN, 0.0)
    return (
        opening * full_slope - (1.0 - opening) * friction_slope + opening_slope * (full + friction)
    )


def step_start(p: CarParams, lookup, s, u, request, automatic: bool, xp) -> StepStart:
    """Closed-form rules and the network's varying inputs for state `s` under controls `u`.

    Args:
        lookup: `GearValues` for a gear (an int, or an array per car).
    """
    gear, remaining, running, w = gear_and_restart(p, s, u, request, automatic, xp)
    fraction, remaining = drive_fraction(gear, remaining, STEP / SUBSTEPS_PER_STEP, xp)
    g = lookup(gear)
    sign = xp.where(
        g.ratio > 0.0, 1.0, xp.where(g.ratio < 0.0, -1.0, xp.where(s.speed < 0.0, -1.0, 1.0))
    )
    speed = sign * s.speed
    driveline = speed * g.rho
    engagement = automatic_engagement(p, w, driveline, xp) if automatic else 1.0 - u.clutch
    grip_torque = g.grip_factor * driven_axle_load(p, s.acceleration, xp)
    capacity = xp.where(
        fraction > 0.0,
        xp.minimum(engagement * CLUTCH_CAPACITY * p.peak_torque, grip_torque),
        0.0,
    )
    torque = engine_torque(p, w, u.throttle, running, xp)
    slope = torque_slope(p, w, u.throttle, running, xp)
    per_mass = 1.0 / p.effective_mass
    brake = xp.minimum(u.brake * p.max_brake_force, p.grip * p.mass * GRAVITY)
    rolling = p.rolling_force * (1.0 + ROLLING_RESISTANCE_SPEED_SQUARED * speed * speed)
    per_peak = 1.0 / p.peak_torque
    slip = w - driveline
    transmitting = capacity > 0.0
    inputs = (
        speed,
        w / p.idle_speed,
        xp.clip(slip, -SLIP_INPUT_LIMIT, SLIP_INPUT_LIMIT),
        torque * per_peak,
        slope * p.idle_speed * per_peak,
        xp.where(transmitting, torque * g.traction_gain * fraction, 0.0),
        xp.sign(slip) * capacity * g.traction_gain * fraction,
        p.drag_factor * speed * xp.absolute(speed) * per_mass,
        rolling * per_mass,
        brake * per_mass,
        capacity * per_peak,
        engagement,
        fraction,
        u.throttle,
        xp.where(running, 1.0, 0.0),
    )
    return StepStart(
        gear=gear,
        shift_remaining=remaining,
        running=running,
        sign=sign,
        rho=g.rho,
        slip=slip,
        engine_speed=w,
        transmitting=transmitting,
        inputs=inputs,
    )


def step_end(p: CarParams, start: StepStart, acceleration_per_g, slip_change, xp):
    """Speed [m/s], engine speed [rad/s], running flag and clutch slip [rad/s] after the step,
    from the network's outputs and the discrete rules.

    Holding at standstill: a car moving along (or standing in) its drive direction never
    ends the step moving against it, nor one moving against it with it; the clutch's lock;
    the stall rule.
    """
    speed, slip = start.inputs[0], start.slip
    along = speed + STEP * GRAVITY * acceleration_per_g
    along = xp.where(speed >= 0.0, xp.maximum(along, 0.0), xp.minimum(along, 0.0))
    slip = slip + slip_change
    slip = xp.where(start.transmitting & (xp.absolute(slip) <= LOCK_SLIP), 0.0, slip)
    engine_speed = xp.maximum(along * start.rho + slip, 0.0)
    running = start.running & (engine_speed >= STALL_FRACTION * p.idle_speed)
    return start.sign * along, engine_speed, running, slip


def targets(start: StepStart, new_speed, new_engine_speed, xp):
    """The outputs that make `step_end` give the reference's `new_speed` and
    `new_engine_speed` (up to the discrete rules), and whether the acceleration target is
    censored: a car that ends the step at rest only bounds it.

    Returns (acceleration per g [-], slip change [rad/s], censored).
    """
    speed, slip = start.inputs[0], start.slip
    along = start.sign * new_speed
    acceleration_per_g = (along - speed) / (STEP * GRAVITY)
    slip_change = new_engine_speed - along * start.rho - slip
    return acceleration_per_g, slip_change, along == 0.0
