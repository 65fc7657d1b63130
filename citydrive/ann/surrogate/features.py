"""What the surrogate's network sees for one 0.1 s step, and the closed-form rules around it.
Works on floats or arrays (see `citydrive.physics.mathops`).

Before the network (`step_start`), closed-form and shared with the reference engine: the
gear request (`manual_gear_change` / `automatic_gear_change`), the restart rule, the shift
timer's countdown over the reference's substeps; then physically derived features: engine
torque at the engine's speed and at the driveline's, clutch capacity (with the driven tyres'
grip), drag, rolling and brake friction, the engine's inertia reflected to the wheels, and
the closed-form estimate of the step (`estimate`).

Everything is seen along the drive direction `sign` (+1 forward gears, -1 reverse; in neutral
the sign of the speed), so one network serves forwards and backwards.

What a step yields (`OUTPUT_NAMES`):
  drive_dv     speed change from drive and drag alone [m/s]; brakes and rolling are applied
               after it as dry friction, so they stop the car but never push it back;
  slip_change  change of clutch slip, engine speed minus the driveline's speed [rad/s].
The estimate gives both; on transient steps (`StepStart.transient`) the network adds its
correction. After that (`step_end`): dry friction, the new engine speed from the slip, and
the stall rule (below `STALL_FRACTION` of idle speed).
"""

from __future__ import annotations

from dataclasses import dataclass

from citydrive.ann.surrogate.estimate import Drive, refined_estimate
from citydrive.physics.automatic_clutch import automatic_engagement
from citydrive.physics.gearbox import automatic_gear_change, manual_gear_change
from citydrive.physics.longitudinal import driven_axle_load
from citydrive.physics.params import (
    CLUTCH_CAPACITY,
    ENGINE_INERTIA,
    GRAVITY,
    ROLLING_RESISTANCE_SPEED_SQUARED,
    STALL_FRACTION,
    SUBSTEPS_PER_STEP,
    CarParams,
)
from citydrive.physics.powertrain import engine_torque
from citydrive.physics.reference import RESTART_CLUTCH
from citydrive.physics.types import NEUTRAL

FEATURE_NAMES: tuple[str, ...] = (
    "speed",
    "slip",
    "engine_per_idle",
    "engine_torque_w",
    "driveline_torque_w",
    "capacity_w",
    "engine_torque_v",
    "capacity_v",
    "coupling",
    "drag_v",
    "friction_v",
    "resistance_w",
    "drive_fraction",
    "engagement",
    "running",
    "throttle",
    "slip_share",
    "estimate_drive_dv",
    "estimate_slip_change",
    "automatic",
)
"""The network's inputs, in order. Units: speed [m/s] along the drive direction; slip,
engine speed minus driveline speed [rad/s]; engine_per_idle [-]; *_w: what a torque or force
does to the engine speed over one step [rad/s] (driveline_torque_w: the torque while locked,
at the driveline's speed halfway through the step); *_v: what it does to the car's speed over
one step [m/s]; coupling: engine inertia reflected to the wheels per car mass [-];
drive_fraction: share of the step with drive possible [-]; engagement: clutch engagement at
the start [-]; running, automatic: 0 or 1; throttle: pedal [0, 1]; slip_share: share of the
drive part the clutch slips in the estimate [-]; estimate_*: the estimate of the outputs
[m/s], [rad/s]."""

OUTPUT_NAMES: tuple[str, ...] = ("drive_dv", "slip_change")
"""What a step yields: speed change from drive and drag [m/s], slip change [rad/s]."""
STANDSTILL_SPEED = 0.05
"""Below this speed brakes and rolling hold like static friction, as in the reference [m/s]."""
SLIP_SHARE_STEADY = 1e-6
"""A slip share below this counts as a clutch locked all step [-]."""
FIRST_SUBSTEP_SHARE = 1.0 / SUBSTEPS_PER_STEP
"""Share of the step whose tyre grip sees the previous step's weight transfer [-]."""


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
    driveline_factor: object
    """Overall ratio over wheel radius, unsigned: driveline speed per speed along the drive
    direction [rad/m]."""
    friction_dv: object
    """Speed brakes and rolling resistance can take away over the step [m/s]."""
    stall_speed: object
    """Engine speed below which the engine stalls [rad/s]."""
    features: tuple
    """The network's inputs in `FEATURE_NAMES` order."""
    estimate: tuple
    """Closed-form estimate of (drive_dv [m/s], slip_change [rad/s])."""
    transient: object
    """True where the network corrects the estimate (see `is_transient`)."""
    locks: object
    """True where the estimate ends the step with the clutch locked: the slip is then zero
    whatever the network says (the lock is decided in closed form)."""


def is_transient(capacity, share, fraction, engagement, automatic: bool):
    """Steps whose estimate the network corrects: the clutch transmits and slips for part of
    the step, or a gear change ends within it, or an automatic's clutch is closing. With the
    driveline locked all step, or the clutch open, the estimate is close to exact."""
    slipping = (share > SLIP_SHARE_STEADY) | (fraction < 1.0)
    if automatic:
        slipping = slipping | (engagement < 1.0)
    return (capacity > 0.0) & slipping


def drive_fraction(gear, shift_remaining, h, xp):
    """Share of the reference's substeps with drive possible, and the shift timer after them.

    The same countdown, in the same floating-point steps, as `PhysicsEngine`.
    """
    possible = 0.0
    for _ in range(SUBSTEPS_PER_STEP):
        possible = possible + xp.where((gear != NEUTRAL) & (shift_remaining <= 0.0), 1.0, 0.0)
        shift_remaining = xp.maximum(shift_remaining - h, 0.0)
    return possible / SUBSTEPS_PER_STEP, shift_remaining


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


def step_start(p: CarParams, s, u, request, automatic: bool, dt: float, xp) -> StepStart:
    """Closed-form rules and the network's inputs for state `s` under controls `u`."""
    gear, remaining, running, w = gear_and_restart(p, s, u, request, automatic, xp)
    fraction, remaining = drive_fraction(gear, remaining, dt / SUBSTEPS_PER_STEP, xp)

    ratio = xp.lookup(p.overall_ratios, gear + 1)
    sign = xp.where(
        ratio > 0.0, 1.0, xp.where(ratio < 0.0, -1.0, xp.where(s.speed < 0.0, -1.0, 1.0))
    )
    speed = sign * s.speed
    rho = xp.absolute(ratio) / p.wheel_radius
    driveline = speed * rho
    per_mass = dt / p.effective_mass
    per_inertia = dt / ENGINE_INERTIA
    gain = per_mass * rho * p.driveline_efficiency

    def capacity_at(engagement, acceleration):
        """What the clutch can pass [N m], held to the driven tyres' grip under the weight
        transfer of `acceleration` [m/s^2]."""
        grip_torque = (
            p.grip
            * driven_axle_load(p, acceleration, xp)
            * p.wheel_radius
            / (xp.maximum(xp.absolute(ratio), 1e-6) * p.driveline_efficiency)
        )
        limit = xp.minimum(engagement * CLUTCH_CAPACITY * p.peak_torque, grip_torque)
        return xp.where(fraction > 0.0, limit, 0.0)

    def capacity_during(engine_speed, driveline_speed, drive_dv):
        # the reference's first substep sees the last step's acceleration, the others this one's
        acceleration = (
            FIRST_SUBSTEP_SHARE * s.acceleration
            + (1.0 - FIRST_SUBSTEP_SHARE) * sign * drive_dv / dt
        )
        during = (
            automatic_engagement(p, engine_speed, driveline_speed, xp) if automatic else engagement
        )
        return capacity_at(during, acceleration)

    engagement = automatic_engagement(p, w, driveline, xp) if automatic else 1.0 - u.clutch
    capacity = capacity_at(engagement, s.acceleration)
    drag_per_speed2 = p.drag_factor * per_mass
    brake_force = xp.minimum(u.brake * p.max_brake_force, p.grip * p.mass * GRAVITY)
    rolling = p.rolling_force * (1.0 + ROLLING_RESISTANCE_SPEED_SQUARED * speed * speed)
    friction = (brake_force + rolling) * per_mass
    drive = Drive(
        speed=speed,
        slip=w - driveline,
        rho=rho,
        efficiency=p.driveline_efficiency,
        fraction=fraction,
        per_inertia=per_inertia,
        gain=gain,
        coupling=ENGINE_INERTIA * rho * gain / dt,
        torque=engine_torque(p, w, u.throttle, running, xp),
        capacity=capacity,
        drag=drag_per_speed2 * speed * xp.absolute(speed),
        held=xp.where(xp.absolute(speed) > STANDSTILL_SPEED, friction, 0.0),
    )
    share, drive_dv, slip_change, locks, locked_torque = refined_estimate(
        drive,
        lambda engine_speed: engine_torque(p, engine_speed, u.throttle, running, xp),
        lambda along: drag_per_speed2 * along * xp.absolute(along),
        capacity_during,
        xp,
    )
    features = (
        speed,
        drive.slip,
        w / p.idle_speed,
        drive.torque * per_inertia,
        locked_torque * per_inertia,
        capacity * per_inertia,
        drive.torque * gain,
        capacity * gain,
        drive.coupling,
        drive.drag,
        friction,
        rho * (drive.drag + friction),
        fraction,
        engagement,
        xp.where(running, 1.0, 0.0),
        u.throttle,
        share,
        drive_dv,
        slip_change,
        1.0 if automatic else 0.0,
    )
    return StepStart(
        gear=gear,
        shift_remaining=remaining,
        running=running,
        sign=sign,
        driveline_factor=rho,
        friction_dv=friction,
        stall_speed=STALL_FRACTION * p.idle_speed,
        features=features,
        estimate=(drive_dv, slip_change),
        transient=is_transient(capacity, share, fraction, engagement, automatic),
        locks=locks,
    )


def step_end(start: StepStart, drive_dv, slip_change, xp):
    """Speed [m/s], engine speed [rad/s], running flag and clutch slip [rad/s] after the step.

    Brakes and rolling act as dry friction after the drive: they can bring the car to rest
    within the step but never reverse it, and neither can anything else.
    """
    speed = start.features[0]
    free = speed + drive_dv
    friction = start.friction_dv
    along = xp.where(xp.absolute(free) <= friction, 0.0, free - xp.sign(free) * friction)
    # nothing pushes a car against its drive direction (the engine never turns backwards,
    # friction and drag only slow it): one moving with it, or standing, never reverses
    along = xp.where(speed >= 0.0, xp.maximum(along, 0.0), along)
    new_speed = start.sign * along
    slip = start.features[1] + slip_change
    engine_speed = xp.maximum(along * start.driveline_factor + slip, 0.0)
    running = start.running & (engine_speed >= start.stall_speed)
    return new_speed, engine_speed, running, slip


def targets(start: StepStart, new_speed, new_engine_speed, xp, at_rest=None):
    """The outputs that make `step_end` give `new_speed` and `new_engine_speed`: the inverse
    of `step_end`, for training data.

    A car that comes to rest only bounds drive_dv (friction could take anything up to
    `friction_dv`): then `at_rest` (a guess, by default the estimate) clipped to the bounds.
    """
    speed = start.features[0]
    along = start.sign * new_speed
    friction = start.friction_dv
    moving = xp.where(along > 0.0, along + friction, along - friction) - speed
    guess = start.estimate[0] if at_rest is None else at_rest
    resting = xp.clip(guess, -speed - friction, -speed + friction)
    drive_dv = xp.where(along == 0.0, resting, moving)
    slip_after = new_engine_speed - along * start.driveline_factor
    return drive_dv, slip_after - start.features[1]


DESCRIPTOR_NAMES: tuple[str, ...] = (
    "first_gear_torque_v",
    "top_gear_torque_v",
    "first_gear_coupling",
    "top_gear_coupling",
    "reverse_coupling",
    "peak_torque_w",
    "idle_torque_share",
    "idle_speed",
    "redline_per_idle",
    "brake_v",
    "drag_v_at_40",
    "rolling_v",
)
"""Car-level extremes of the network's inputs, to tell whether a car lies inside what the
network was trained on: peak torque's speed gain over a step in first and top gear [m/s],
the engine's reflected inertia per car mass in first, top and reverse [-], peak torque's
engine speed gain over a step [rad/s], full-load torque at idle per peak [-], idle speed
[rad/s], redline per idle [-], full brakes' and rolling resistance's speed loss over a step
[m/s], drag's at 40 m/s [m/s]."""


def car_descriptors(p: CarParams, dt: float) -> tuple[float, ...]:
    """`DESCRIPTOR_NAMES` for one car's parameters (floats), for steps of `dt` [s]."""
    from citydrive.physics.mathops import ScalarMath
    from citydrive.physics.powertrain import full_load_torque

    ratios = p.overall_ratios
    per_mass = dt / p.effective_mass

    def torque_v(ratio: float) -> float:
        return p.peak_torque * abs(ratio) / p.wheel_radius * p.driveline_efficiency * per_mass

    def coupling(ratio: float) -> float:
        rho = abs(ratio) / p.wheel_radius
        return ENGINE_INERTIA * rho * rho * p.driveline_efficiency / p.effective_mass

    brake = min(p.max_brake_force, p.grip * p.mass * GRAVITY)
    return (
        torque_v(ratios[2]),
        torque_v(ratios[-1]),
        coupling(ratios[2]),
        coupling(ratios[-1]),
        coupling(ratios[0]),
        p.peak_torque * dt / ENGINE_INERTIA,
        full_load_torque(p, p.idle_speed, ScalarMath) / p.peak_torque,
        p.idle_speed,
        p.redline_speed / p.idle_speed,
        brake * per_mass,
        p.drag_factor * 40.0**2 * per_mass,
        p.rolling_force * per_mass,
    )
