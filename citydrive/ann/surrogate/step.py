"""The formulation of the network engine (`step_engine`), whose networks compute the whole
0.1 s step: what they see and yield, and the discrete rules around them. Works on floats or
arrays (see `citydrive.physics.mathops`).

Before the networks (`step_start`), closed-form and shared with the reference engine: the
gear request (`manual_gear_change` / `automatic_gear_change`), the restart rule and the
shift timer's countdown over the reference's substeps; then the paper's physical quantities
at the step's start: torque at the current engine speed, traction force, air and rolling
resistance, brake force, clutch capacity (each as an acceleration per the mass it moves),
and the car's constants (`FEATURE_NAMES`); and the phase of the step (`phase_of`).

Everything is seen along the drive direction `sign` (+1 forward gears, -1 reverse; in
neutral the sign of the speed), so one network serves forwards and backwards.

What the networks yield: the step's mean acceleration along the drive
direction per g, and where the clutch is not locked the engine speed change, each for the
whole step: no closed-form driveline model stands behind them. After the networks
(`clutch_holds`, `step_end`) only discrete rules: a locked clutch that cannot pass the
torque slips; holding at standstill; the clutch's lock; the stall rule (below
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
    "engagement",
    "drive_fraction",
    "throttle",
    "running",
    "traction_locked",
    "air_locked",
    "rolling_locked",
    "brake_locked",
    "traction_braking",
    "air_braking",
    "rolling_braking",
    "brake_braking",
    "torque_feedback",
    "air_feedback",
    "clutch_free",
    "air_free",
    "rolling_free",
    "brake_free",
    "torque_engine",
    "clutch_engine",
)
"""Inputs that change from step to step. Units: speed along the drive direction [m/s];
engine speed per idle speed [-]; slip, engine minus driveline speed, held to
+-`SLIP_INPUT_LIMIT` [rad/s]; engine torque at the current engine speed and throttle per
peak torque [-]; engagement [0, 1]; share of the step with drive possible (shift timing)
[-]; throttle pedal [0, 1]; running: 0 or 1.

Then the paper's forces at the step's start as accelerations [g], in two units: per the
car's mass with the engine's inertia reflected through the engaged gear (`_locked`: what a
locked clutch accelerates) and per the car's mass with its wheels alone (`_free`: what a
slipping or open clutch leaves the road wheels to), and in a third for engine braking
(`_braking`: per the mass with the engine's inertia reflected without the driveline's
efficiency loss, as when the wheels drive the engine): traction force TF at the engine's
torque (0 unless the clutch transmits, times the drive share of the step), air resistance
AR, rolling resistance RR and brake force (the last two against the motion, forwards at
rest), and the traction the clutch carries at its capacity
in the direction of the slip (at no slip, in the direction of the engine's torque: where a
lock breaks, the clutch slips that way). How much of a speed change the torque curve and
the air resistance feed back within the step, per unit speed change over a step, locked
(`torque_feedback`, `air_feedback`) [-]. The engine's own torque and the clutch's capacity
in that direction as engine speed change over a step, per the engine's inertia
[rad/s]."""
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
FRACTION = VARYING_NAMES.index("drive_fraction")
"""Where the drive share of the step is among the inputs."""

SLIP_INPUT_LIMIT = 400.0
"""The slip input is held within +- this: beyond it (a wrong gear at speed) the clutch
slips at its capacity whatever the slip [rad/s]."""
LOCK_SLIP = 2.0
"""A clutch that transmits and ends the step within this slip is locked [rad/s]."""


@dataclass
class GearValues:
    """What the step needs of the engaged gear (floats, or arrays per car)."""

    ratio: object
    """Overall ratio x_g x_d, negative in reverse, 0 in neutral [-]."""
    rho: object
    """Driveline speed per road speed, |ratio| / R_w [rad/m]."""
    grip_factor: object
    """Clutch torque the driven tyres' grip allows per axle load [m]."""
    locked_per_g: object
    """1 / (g (M_eff + J_e rho^2 eta)): acceleration in g per force of the car with its
    engine coupled through this gear, the engine driving [1/N]."""
    braking_per_g: object
    """1 / (g (M_eff + J_e rho^2)): the same, the wheels driving the engine [1/N]."""


def gear_values(p: CarParams, gear_index: int) -> GearValues:
    """`GearValues` of one car (floats) at `gear_index` (gear + 1)."""
    ratio = p.overall_ratios[gear_index]
    rho = abs(ratio) / p.wheel_radius
    return GearValues(
        ratio=ratio,
        rho=rho,
        grip_factor=p.grip * p.wheel_radius / (max(abs(ratio), 1e-6) * p.driveline_efficiency),
        locked_per_g=1.0
        / (GRAVITY * (p.effective_mass + ENGINE_INERTIA * rho * rho * p.driveline_efficiency)),
        braking_per_g=1.0 / (GRAVITY * (p.effective_mass + ENGINE_INERTIA * rho * rho)),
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
    """True where the clutch can pass torque at the step's start."""
    drive: object
    """True where it may pass torque some time within the step (an automatic's clutch
    closes as the engine speeds up)."""
    torque: object
    """Engine torque at the start [N m]."""
    capacity: object
    """Torque the clutch (and the driven tyres' grip) can carry [N m]."""
    braked_still: object
    """True where the car stands and its brakes and rolling resistance hold it against all
    the traction the clutch can pass (an automatic's only once its clutch is closed: until
    then its capacity grows as the engine speeds up)."""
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
    backwards = xp.where(speed < 0.0, -1.0, 1.0)
    brake = backwards * xp.minimum(u.brake * p.max_brake_force, p.grip * p.mass * GRAVITY)
    rolling = backwards * p.rolling_force * (1.0 + ROLLING_RESISTANCE_SPEED_SQUARED * speed**2)
    air = p.drag_factor * speed * xp.absolute(speed)
    slip = w - driveline
    transmitting = capacity > 0.0
    locked = g.locked_per_g
    free = 1.0 / (p.effective_mass * GRAVITY)
    traction = xp.where(transmitting, torque * g.rho * p.driveline_efficiency * fraction, 0.0)
    # at no slip, the way the engine's torque would make it slip if the lock breaks
    direction = xp.where(slip != 0.0, xp.sign(slip), xp.where(torque >= 0.0, 1.0, -1.0))
    clutch = direction * capacity
    engine = STEP / ENGINE_INERTIA
    inputs = (
        speed,
        w / p.idle_speed,
        xp.clip(slip, -SLIP_INPUT_LIMIT, SLIP_INPUT_LIMIT),
        torque / p.peak_torque,
        engagement,
        fraction,
        u.throttle,
        xp.where(running, 1.0, 0.0),
        traction * locked,
        air * locked,
        rolling * locked,
        brake * locked,
        traction / p.driveline_efficiency * g.braking_per_g,
        air * g.braking_per_g,
        rolling * g.braking_per_g,
        brake * g.braking_per_g,
        slope * g.rho * g.rho * p.driveline_efficiency * locked * GRAVITY * STEP,
        2.0 * p.drag_factor * xp.absolute(speed) * locked * GRAVITY * STEP,
        clutch * g.rho * p.driveline_efficiency * fraction * free,
        air * free,
        rolling * free,
        brake * free,
        torque * engine,
        clutch * engine,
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
        drive=transmitting | ((fraction > 0.0) & automatic),
        torque=torque,
        capacity=capacity,
        braked_still=(speed == 0.0)
        & (brake + rolling >= capacity * g.rho * p.driveline_efficiency)
        & ((engagement >= 1.0) if automatic else True),
        inputs=inputs,
    )


PHASES = ("locked", "open", "slipping")
"""The step's phases, each with its own networks: the clutch locked (it transmits all step
and the engine turns with the driveline, within `LOCK_SLIP`), open (no torque can pass all
step: neutral, a gear change all step, the pedal down), slipping (everything else: the
clutch slips, closes, or a gear change ends within the step)."""
LOCKED, OPEN, SLIPPING = range(3)


def phase_of(start: StepStart, xp):
    """Index into `PHASES` of each step, from the state at its start."""
    full_step = start.inputs[FRACTION] == 1.0
    locked = start.transmitting & (xp.absolute(start.slip) <= LOCK_SLIP) & full_step
    return xp.where(locked, LOCKED, xp.where(start.drive, SLIPPING, OPEN))


def clutch_holds(start: StepStart, acceleration_per_g, xp):
    """Where a locked clutch stays locked: the torque it must pass for the network's
    acceleration (the engine's torque less what speeds up the engine's own inertia with the
    driveline) is within its capacity."""
    needed = start.torque - ENGINE_INERTIA * start.rho * GRAVITY * acceleration_per_g
    return xp.absolute(needed) <= start.capacity


def step_end(p: CarParams, start: StepStart, phase, acceleration_per_g, engine_change, xp):
    """Speed [m/s], engine speed [rad/s] and running flag after the step, from the network's
    outputs and the discrete rules.

    Holding at standstill: a car moving along (or standing in) its drive direction never
    ends the step moving against it, nor one moving against it with it; without drive (the
    open phase) it never gains speed; a standing car its brakes hold against all the clutch
    can pass (`StepStart.braked_still`) stays. The clutch's lock:
    a locked phase's engine turns with the driveline, and so does one whose slip the network
    brings within `LOCK_SLIP` of zero while the clutch may transmit, or through zero where
    the clutch can pass torque all step and hold the lock (`clutch_holds`; one that cannot
    locks and lets go again within the step, as the reference's does). The stall
    rule.

    Args:
        phase: index into `PHASES` of each step.
        engine_change: the network's engine speed change (unused where locked) [rad/s].
    """
    speed = start.inputs[0]
    along = speed + STEP * GRAVITY * acceleration_per_g
    along = xp.where(speed >= 0.0, xp.maximum(along, 0.0), xp.minimum(along, 0.0))
    coasting = xp.where(speed >= 0.0, xp.minimum(along, speed), xp.maximum(along, speed))
    along = xp.where(phase == OPEN, coasting, along)
    along = xp.where(start.braked_still, 0.0, along)
    driveline = along * start.rho
    free = start.engine_speed + engine_change
    slip = free - driveline
    crossed = (xp.absolute(slip) <= LOCK_SLIP) | (
        (slip * start.slip < 0.0)
        & (start.inputs[FRACTION] == 1.0)
        & clutch_holds(start, acceleration_per_g, xp)
    )
    locks = (phase == LOCKED) | (start.drive & crossed)
    engine_speed = xp.maximum(xp.where(locks, driveline, free), 0.0)
    running = start.running & (engine_speed >= STALL_FRACTION * p.idle_speed)
    return start.sign * along, engine_speed, running


def targets(start: StepStart, new_speed, new_engine_speed, xp):
    """The outputs that make `step_end` give the reference's `new_speed` and
    `new_engine_speed` (up to the discrete rules), and whether the acceleration target is
    censored: a car that ends the step at rest only bounds it.

    Returns (acceleration per g [-], engine speed change [rad/s], censored).
    """
    along = start.sign * new_speed
    acceleration_per_g = (along - start.inputs[0]) / (STEP * GRAVITY)
    return acceleration_per_g, new_engine_speed - start.engine_speed, along == 0.0
