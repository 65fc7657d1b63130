"""Data for a network that computes the whole step (`step`): every step of randomised
drives through the reference engine's batch form, as (inputs, targets) per 0.1 s step.

The fleet and the drivers are the surrogate's (`data.fleet`, `driver.RandomDrivers`); unlike
`data.drive_fleet`, which keeps only the transient steps and the corrections to the
closed-form estimate, this records every step with the reference's own outcome.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

from citydrive.ann.surrogate.data import regime_of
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
from citydrive.physics.mathops import ArrayMath
from citydrive.physics.reference import PhysicsEngine
from citydrive.physics.types import VehicleBatch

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
    """Index into `data.REGIMES` per sample."""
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
