"""A closed-form estimate of one 0.1 s step of the reference's driveline, in one substep.

No drive until a gear change ends, then the clutch slips at its capacity until engine and
driveline meet (at a time found in closed form), then engine and car turn as one body if
the clutch can hold them; torques and drag are taken where the reference's substeps take
them on average. The
surrogate's network corrects this estimate where it is known to be rough (see
`features.is_transient`). Works on floats or arrays (see
`citydrive.physics.mathops`); all speeds are along the drive direction.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

from citydrive.physics.params import SUBSTEPS_PER_STEP

SUBSTEP_LAG = 0.5 * (SUBSTEPS_PER_STEP - 1) / SUBSTEPS_PER_STEP
"""Where in a step the reference's substeps take torque and drag on average: each substep
takes them at its start, so with an even change over the step at 3/8 of it (4 substeps) [-]."""


@dataclass
class Drive:
    """What the estimate needs of one step (floats or arrays)."""

    speed: object
    """[m/s]"""
    slip: object
    """Engine speed minus driveline speed [rad/s]."""
    rho: object
    """Driveline speed per speed [rad/m]."""
    efficiency: object
    """Driveline efficiency when the engine drives [-]."""
    fraction: object
    """Share of the step with drive possible [-]."""
    per_inertia: object
    """Engine speed change over the step per engine torque [rad/s / N m]."""
    gain: object
    """Speed change over the step per engine torque, engine driving [m/s / N m]."""
    coupling: object
    """Engine inertia reflected to the wheels per car mass, engine driving [-]."""
    torque: object
    """Engine torque at the step's start [N m]."""
    capacity: object
    """Torque the clutch can pass [N m]."""
    drag: object
    """Drag's speed loss over the step [m/s]."""
    held: object
    """Brakes' and rolling's speed loss over the step while moving, 0 at rest [m/s]."""


def locked_change(d: Drive, torque, drag, xp):
    """(drive_dv [m/s], clutch torque [N m]) of the drive part with the clutch locked, for
    engine torque `torque` [N m] and drag's speed loss `drag` [m/s]: engine and car as one
    body, the driveline's efficiency counted only while the engine drives the car."""
    torque_v = torque * d.gain
    driving = (torque_v - drag + d.coupling * d.held) / (1.0 + d.coupling)
    overrun_coupling = d.coupling / d.efficiency
    overrun = (torque_v / d.efficiency - drag + overrun_coupling * d.held) / (
        1.0 + overrun_coupling
    )
    clutch = torque - d.rho * (driving - d.held) / d.per_inertia
    locked = xp.where(clutch >= 0.0, driving, overrun)
    return d.fraction * locked, torque - d.rho * (locked - d.held) / d.per_inertia


def _slipping(d: Drive, direction, torque_w, capacity_w, drag, held, xp):
    """(drive_dv [m/s], slip_change [rad/s]) of the drive part with the clutch slipping at its
    capacity in `direction` (+1: the engine is faster and drives the car)."""
    # a clutch that holds the car back passes its torque without the driveline's losses
    coupling = xp.where(direction > 0.0, d.coupling, d.coupling / d.efficiency)
    capacity_v = capacity_w * coupling / xp.maximum(d.rho, 1e-9)
    drive_dv = direction * capacity_v - drag
    slip_change = torque_w - direction * capacity_w * (1.0 + coupling) + d.rho * (drag + held)
    return drive_dv, slip_change


def estimate(d: Drive, free_torque, slip_torque, locked_torque, locked_drag, xp):
    """(slip share of the drive part [-], drive_dv [m/s], slip_change [rad/s], locks) of the
    step; `locks` is True where the clutch ends the step locked.

    The clutch slips in the direction of the slip (at no slip: of the torque it would need to
    stay locked) until the slip reaches zero; then it locks if it can hold the torque, or
    slips the other way.

    Args:
        d: the step's quantities.
        free_torque: engine torque while there is no drive [N m].
        slip_torque: engine torque while the clutch slips [N m].
        locked_torque: engine torque while locked [N m].
        locked_drag: drag's speed loss over the step while locked [m/s].
    """
    free = 1.0 - d.fraction
    free_dv = -free * d.drag
    free_ds = free * (free_torque * d.per_inertia + d.rho * (d.drag + d.held))
    slip = d.slip + free_ds
    torque_w = d.fraction * slip_torque * d.per_inertia
    capacity_w = d.fraction * d.capacity * d.per_inertia
    drag, held = d.fraction * d.drag, d.fraction * d.held

    locked_dv, clutch = locked_change(d, locked_torque, locked_drag, xp)
    holds = (xp.absolute(clutch) <= d.capacity) & (d.capacity > 0.0)
    direction = xp.where(
        slip > 0.0, 1.0, xp.where(slip < 0.0, -1.0, xp.where(clutch >= 0.0, 1.0, -1.0))
    )
    first_dv, first_ds = _slipping(d, direction, torque_w, capacity_w, drag, held, xp)
    closing = direction * first_ds < 0.0
    share = xp.where(
        closing,
        xp.clip(xp.absolute(slip) / xp.maximum(xp.absolute(first_ds), 1e-9), 0.0, 1.0),
        1.0,
    )
    then_dv, then_ds = _slipping(d, -direction, torque_w, capacity_w, drag, held, xp)
    rest_dv = xp.where(holds, locked_dv, then_dv)
    rest_ds = xp.where(holds, 0.0, (1.0 - share) * then_ds)
    crossed = share < 1.0
    drive_dv = free_dv + share * first_dv + (1.0 - share) * rest_dv
    slip_change = free_ds + xp.where(crossed, -slip + rest_ds, first_ds)
    return share, drive_dv, slip_change, crossed & holds


def refined_estimate(d: Drive, torque_at, drag_at, capacity_at, xp):
    """The estimate twice: with the start's torque, then with torque, drag and clutch
    capacity taken `SUBSTEP_LAG` of the way through the part without drive and the slipping
    part (at the engine's speed) and the locked part (at the driveline's), as the reference's
    substeps take them.

    Args:
        torque_at: engine torque [N m] at an engine speed [rad/s].
        drag_at: drag's speed loss over the step [m/s] at a speed [m/s].
        capacity_at: clutch capacity [N m] at an engine and a driveline speed [rad/s] and
            a drive_dv [m/s] (through an automatic's clutch and the tyres' grip).

    Returns (share [-], drive_dv [m/s], slip_change [rad/s], locks, torque while locked
    [N m]).
    """
    share, drive_dv, _, _ = estimate(d, d.torque, d.torque, d.torque, d.drag, xp)
    engine_speed = d.slip + d.speed * d.rho
    direction = xp.where(d.slip >= 0.0, 1.0, -1.0)
    free_change = (1.0 - d.fraction) * d.torque * d.per_inertia
    free_torque = torque_at(engine_speed + SUBSTEP_LAG * free_change)
    after_free = engine_speed + (1.0 - d.fraction) * free_torque * d.per_inertia
    slipping = d.fraction * share * (d.torque - direction * d.capacity) * d.per_inertia
    slip_torque = torque_at(after_free + SUBSTEP_LAG * slipping)
    middle = d.speed + SUBSTEP_LAG * (drive_dv - d.fraction * d.held)
    locked_torque = torque_at(middle * d.rho)
    d = replace(
        d, capacity=capacity_at(after_free + SUBSTEP_LAG * slipping, middle * d.rho, drive_dv)
    )
    share, drive_dv, slip_change, locks = estimate(
        d, free_torque, slip_torque, locked_torque, drag_at(middle), xp
    )
    return share, drive_dv, slip_change, locks, locked_torque
