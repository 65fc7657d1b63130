"""Training data for the surrogate: randomised drives of many cars through the reference
engine's batch form, recorded as (network inputs, network targets) per 0.1 s step.

The fleet holds every given car as it is and randomised variants of them (mass, torque,
power, engine speeds, gearing, tyres, drag, brakes varied around the originals), so the one
network learns how the car's parameters enter the features rather than six cars by heart.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

from citydrive.ann.surrogate.driver import RandomDrivers
from citydrive.ann.surrogate.features import FEATURE_NAMES, step_start, targets
from citydrive.cars.spec import CarSpec
from citydrive.physics.derive import car_params
from citydrive.physics.mathops import ArrayMath, ScalarMath
from citydrive.physics.powertrain import full_load_torque
from citydrive.physics.reference import PhysicsEngine
from citydrive.physics.types import VehicleBatch

STEP = 0.1
"""The step the surrogate learns [s]."""
ORIGINAL_SHARE = 0.3
"""Share of the fleet that are the cars as their files give them [-]."""

REGIMES = ("standing", "locked", "slipping", "free", "shift_ends", "braking", "stalled")
"""Kinds of transient step, for balancing the training set ("locked": the slip is under
1 rad/s at the start)."""
REGIME_SHARES = (0.1, 0.2, 0.3, 0.1, 0.15, 0.1, 0.05)
"""Share of the training set each kind gets, as far as the data have them [-]."""

DataProgress = Callable[[str], None]


@dataclass(frozen=True)
class Transitions:
    """Recorded transient steps: inputs (samples, features), targets (samples, 2): the
    reference's drive_dv [m/s] and slip_change [rad/s] less the closed-form estimate, and what
    the censored drive_dv target of a car coming to rest may be."""

    inputs: np.ndarray
    targets: np.ndarray
    regime: np.ndarray
    """Index into `REGIMES` per sample."""
    resting: np.ndarray
    """True where the car came to rest: drive_dv is only bounded there."""
    rest_low: np.ndarray
    rest_high: np.ndarray
    """Bounds of the drive_dv target where `resting` [m/s]."""

    def __len__(self) -> int:
        return len(self.inputs)

    def subset(self, index: np.ndarray) -> Transitions:
        """The samples at `index`."""
        return Transitions(*(getattr(self, f.name)[index] for f in dataclasses.fields(self)))

    @classmethod
    def concatenate(cls, parts: Sequence[Transitions]) -> Transitions:
        """All samples of `parts`, in order."""
        return cls(
            *(np.concatenate([getattr(p, f.name) for p in parts]) for f in dataclasses.fields(cls))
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


def drive_fleet(
    cars: Sequence[CarSpec],
    automatic: bool,
    steps: int,
    rng: np.random.Generator,
    progress: DataProgress | None = None,
) -> Transitions:
    """Drive `cars` (one per batch entry) `steps` steps with random drivers and record the
    transient steps (see `features.is_transient`)."""
    engine = PhysicsEngine(list(cars), gearbox="automatic" if automatic else "manual")
    p = engine.params
    drivers = RandomDrivers(p, automatic, rng)
    states = VehicleBatch.from_states([engine.initial_state() for _ in cars])
    parts = []
    for step in range(steps):
        t = step * STEP
        controls = drivers.controls(t, states)
        new = engine.step_batch(states, controls, STEP)
        start = step_start(p, states, controls, controls.gear_request, automatic, STEP, ArrayMath)
        keep = np.nonzero(start.transient)[0]
        if keep.size:
            parts.append(_corrections(start, controls, new, keep))
        states = new
        if progress is not None and (step + 1) % 500 == 0:
            box = "automatic" if automatic else "manual"
            progress(f"  {box}: {step + 1}/{steps} steps of {len(cars)} cars")
    return Transitions.concatenate(parts)


def _corrections(start, controls, new: VehicleBatch, keep: np.ndarray) -> Transitions:
    """The transient steps `keep` of one batch step, with the network's targets: what the
    reference did less the estimate (no slip correction where the estimate locks the
    clutch: the engine holds it at zero slip)."""
    size = len(new.speed)
    columns = {
        name: np.broadcast_to(np.asarray(value, dtype=float), (size,))[keep]
        for name, value in zip(FEATURE_NAMES, start.features, strict=True)
    }
    drive_dv, slip_change = targets(start, new.speed, new.engine_speed, ArrayMath)
    estimate_dv, estimate_ds = (np.asarray(e)[keep] for e in start.estimate)
    along = (start.sign * new.speed)[keep]
    locks = np.broadcast_to(start.locks, (size,))[keep]
    speed, friction = columns["speed"], np.asarray(start.friction_dv)[keep]
    return Transitions(
        inputs=np.stack([columns[n] for n in FEATURE_NAMES], axis=1),
        targets=np.stack(
            [
                drive_dv[keep] - estimate_dv,
                np.where(locks, 0.0, slip_change[keep] - estimate_ds),
            ],
            axis=1,
        ),
        regime=regime_of(columns, controls.brake[keep], new.engine_running[keep], along),
        resting=along == 0.0,
        rest_low=-speed - friction - estimate_dv,
        rest_high=-speed + friction - estimate_dv,
    )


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
