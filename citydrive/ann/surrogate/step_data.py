"""The network engine's training data: every step of randomised drives through the reference
engine's batch form, as (inputs, targets) per 0.1 s step, and a sample balanced by kind of
step.

The fleet holds every given car as it is and randomised variants of them (mass, torque,
power, engine speeds, gearing, tyres, drag, brakes varied around the originals), so the
networks learn how the car's parameters enter the step rather than six cars by heart; the
drivers are `driver.RandomDrivers`.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

from citydrive.ann.surrogate.driver import RandomDrivers
from citydrive.ann.surrogate.step import (
    LOCK_SLIP,
    LOCKED,
    SLIPPING,
    STEP,
    VARYING_NAMES,
    phase_of,
    step_start,
    targets,
)
from citydrive.ann.surrogate.tables import FleetTables
from citydrive.cars.spec import CarSpec
from citydrive.physics.derive import car_params
from citydrive.physics.mathops import ArrayMath, ScalarMath
from citydrive.physics.powertrain import full_load_torque
from citydrive.physics.reference import PhysicsEngine
from citydrive.physics.types import VehicleBatch

ORIGINAL_SHARE = 0.3
"""Share of the fleet that are the cars as their files give them [-]."""

REGIMES = ("standing", "locked", "slipping", "free", "shift_ends", "braking", "stalled")
"""Kinds of step, for balancing the training set ("locked": the slip is under 1 rad/s at
the start)."""
REGIME_SHARES = (0.1, 0.2, 0.3, 0.1, 0.15, 0.1, 0.05)
"""Share of the training set each kind gets, as far as the data have them [-]."""

StepProgress = Callable[[int, int], None]
"""Called with (steps driven, steps to drive)."""


@dataclass(frozen=True)
class Steps:
    """Recorded steps: the network's inputs (samples, `step.FEATURE_NAMES`) and what the
    reference did, as the networks' outputs would give it (samples, 2): acceleration per g
    [-], engine speed change [rad/s]."""

    inputs: np.ndarray
    targets: np.ndarray
    censored: np.ndarray
    """True where the car ended the step at rest: its acceleration target is only a bound."""
    regime: np.ndarray
    """Index into `REGIMES` per sample."""
    phase: np.ndarray
    """Index into `step.PHASES` of the network that learns the sample: a step that starts
    locked and that the reference does not keep locked is learnt as slipping."""
    ends_locked: np.ndarray
    """True where the engine ends the step within `step.LOCK_SLIP` of the driveline."""

    def __len__(self) -> int:
        return len(self.inputs)

    def subset(self, index: np.ndarray) -> Steps:
        """The samples at `index`."""
        return Steps(*(getattr(self, f.name)[index] for f in dataclasses.fields(self)))

    @classmethod
    def concatenate(cls, parts: Sequence[Steps]) -> Steps:
        """All samples of `parts`, in order."""
        return cls(
            *(np.concatenate([getattr(p, f.name) for p in parts]) for f in dataclasses.fields(cls))
        )


def record_fleet(
    cars: Sequence[CarSpec],
    automatic: bool,
    steps: int,
    rng: np.random.Generator,
    progress: StepProgress | None = None,
) -> Steps:
    """Drive `cars` (one per batch entry) `steps` steps with random drivers through the
    reference engine and record every step."""
    engine = PhysicsEngine(list(cars), gearbox="automatic" if automatic else "manual")
    tables = FleetTables(cars, automatic)
    p = engine.params
    drivers = RandomDrivers(p, automatic, rng)
    states = VehicleBatch.from_states([engine.initial_state() for _ in cars])
    parts = []
    for step in range(steps):
        controls = drivers.controls(step * STEP, states)
        new = engine.step_batch(states, controls, STEP)
        start = step_start(p, tables, states, controls, controls.gear_request, automatic, ArrayMath)
        parts.append(_record(start, tables.constant_inputs(start.gear), controls, new))
        states = new
        if progress is not None:
            progress(step + 1, steps)
    return Steps.concatenate(parts)


def _record(start, constants: np.ndarray, controls, new: VehicleBatch) -> Steps:
    """One batch step as samples."""
    size = len(new.speed)
    varying = [np.broadcast_to(np.asarray(v, dtype=float), (size,)) for v in start.inputs]
    columns = dict(zip(VARYING_NAMES, varying, strict=True))
    acceleration, engine_change, censored = targets(start, new.speed, new.engine_speed, ArrayMath)
    along = start.sign * new.speed
    phase = np.broadcast_to(phase_of(start, ArrayMath), (size,))
    kept = np.abs(new.engine_speed - along * start.rho) <= LOCK_SLIP
    phase = np.where((phase == LOCKED) & ~kept, SLIPPING, phase)
    return Steps(
        inputs=np.concatenate([np.stack(varying, axis=1), constants], axis=1),
        targets=np.stack([acceleration, engine_change], axis=1),
        censored=np.asarray(censored),
        regime=regime_of(columns, controls.brake, new.engine_running, along),
        phase=phase,
        ends_locked=kept,
    )


MIN_TORQUE_AT_IDLE = 0.15
"""A variant's full-load torque at idle speed is at least this share of its peak [-]."""
MIN_TORQUE_AT_REDLINE = 0.5
"""... and at the redline at least this share [-]."""
VARIANT_TRIES = 50
"""Draws before giving up on a plausible variant and taking the car as it is."""


def plausible(car: CarSpec) -> bool:
    """True if `car`'s torque curve can idle and pull to the redline."""
    p = car_params(car)
    idle = full_load_torque(p, p.idle_speed, ScalarMath) / p.peak_torque
    redline = full_load_torque(p, p.redline_speed, ScalarMath) / p.peak_torque
    return (
        p.torque_curvature > 0.0
        and idle >= MIN_TORQUE_AT_IDLE
        and redline >= (MIN_TORQUE_AT_REDLINE)
    )


def car_variant(car: CarSpec, rng: np.random.Generator) -> CarSpec:
    """`car` with its parameters varied at random, physically plausible (see `plausible`)."""
    for _ in range(VARIANT_TRIES):
        variant = _draw_variant(car, rng)
        if plausible(variant):
            return variant
    return car


def _draw_variant(car: CarSpec, rng: np.random.Generator) -> CarSpec:
    def scale(low: float, high: float) -> float:
        return float(rng.uniform(low, high))

    torque = scale(0.8, 1.3)
    peak_torque_speed = car.peak_torque_speed * scale(0.85, 1.12)
    redline = car.redline_speed * scale(0.92, 1.08)
    peak_power_speed = min(car.peak_power_speed * scale(0.92, 1.06), 0.97 * redline)
    peak_power_speed = max(peak_power_speed, 1.2 * peak_torque_speed)
    power = car.peak_power * torque * scale(0.93, 1.07)
    power = min(power, 0.97 * car.peak_torque * torque * peak_power_speed)
    spread = scale(0.9, 1.1)
    gears = [g * spread * scale(0.96, 1.04) for g in car.gear_ratios]
    gears = [max(g, 1.02 * later) for g, later in zip(gears, [*gears[1:], 0.0], strict=True)]
    return dataclasses.replace(
        car,
        name=f"{car.name}-variant",
        mass=car.mass * scale(0.85, 1.25),
        peak_torque=car.peak_torque * torque,
        peak_torque_speed=peak_torque_speed,
        peak_power=power,
        peak_power_speed=peak_power_speed,
        idle_speed=car.idle_speed * scale(0.9, 1.1),
        redline_speed=redline,
        gear_ratios=tuple(gears),
        differential_ratio=car.differential_ratio * scale(0.9, 1.1),
        reverse_ratio=car.reverse_ratio * scale(0.9, 1.1),
        transmission_efficiency=min(car.transmission_efficiency * scale(0.92, 1.12), 0.95),
        tyre_radius_unloaded=car.tyre_radius_unloaded * scale(0.93, 1.07),
        tyre_grip=car.tyre_grip * scale(0.85, 1.1),
        drag_coefficient=car.drag_coefficient * scale(0.85, 1.15),
        frontal_area=car.frontal_area * scale(0.9, 1.1),
        max_brake_force=car.max_brake_force * scale(0.85, 1.2),
        front_axle_load_fraction=min(car.front_axle_load_fraction * scale(0.95, 1.05), 0.7),
        cg_height=car.cg_height * scale(0.9, 1.1),
        wheelbase=car.wheelbase * scale(0.95, 1.05),
    )


def fleet(cars: Sequence[CarSpec], size: int, rng: np.random.Generator) -> list[CarSpec]:
    """`size` cars: the given ones in turn, and about (1 - `ORIGINAL_SHARE`) variants."""
    chosen = []
    for index in range(size):
        car = cars[index % len(cars)]
        chosen.append(car if rng.uniform() < ORIGINAL_SHARE else car_variant(car, rng))
    return chosen


def regime_of(features: dict, brake, running, new_speed) -> np.ndarray:
    """The kind of each step (index into `REGIMES`)."""
    fraction, engagement = features["drive_fraction"], features["engagement"]
    speed, slip = features["speed"], features["slip"]
    conditions = [
        ~running.astype(bool) | (features["running"] == 0.0),
        (np.abs(speed) < 0.05) & (np.abs(new_speed) < 0.05),
        (fraction > 0.0) & (fraction < 1.0),
        brake > 0.0,
        (fraction == 0.0) | (engagement == 0.0),
        np.abs(slip) < 1.0,
    ]
    choices = [REGIMES.index(k) for k in ("stalled", "standing", "shift_ends", "braking", "free")]
    choices.append(REGIMES.index("locked"))
    return np.select(conditions, choices, REGIMES.index("slipping"))


def balanced_sample(regime: np.ndarray, total: int, rng: np.random.Generator) -> np.ndarray:
    """Indices of about `total` samples with `REGIME_SHARES` of each kind; a kind with too
    few samples gives all it has and the rest is shared out among the others."""
    counts = np.bincount(regime, minlength=len(REGIMES))
    shares = np.array(REGIME_SHARES, dtype=float)
    quota = np.zeros(len(REGIMES), dtype=np.int64)
    left, open_ = total, counts > 0
    while left > 0 and open_.any():
        weights = np.where(open_, shares, 0.0)
        if weights.sum() == 0.0:
            weights = open_.astype(float)
        want = np.floor(left * weights / weights.sum()).astype(np.int64)
        want = np.maximum(want, open_.astype(np.int64))
        take = np.minimum(want, counts - quota)
        quota += take
        left -= int(take.sum())
        open_ = counts - quota > 0
        if take.sum() == 0:
            break
    chosen = [
        rng.choice(np.nonzero(regime == k)[0], size=quota[k], replace=False)
        for k in range(len(REGIMES))
        if quota[k] > 0
    ]
    return rng.permutation(np.concatenate(chosen))
