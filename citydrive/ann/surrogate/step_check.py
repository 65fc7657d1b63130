"""Rollouts of the network engine against the reference engine: the acceleration test (with
its networks, or with every network's output at its training mean: the ablation), and
recorded drives replayed open-loop through both engines.

One-step errors are not enough for a learned step model, since they compound; these checks
drive whole runs. They take plain data (cars, tick dictionaries), so they need neither the
lesson room nor SUMO: the caller reads the lesson logs.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

from citydrive.ann.surrogate.step_engine import NetworkEngine
from citydrive.ann.surrogate.step_model import StepModel
from citydrive.cars.spec import CarSpec
from citydrive.physics.acceleration import TARGET_SPEEDS_KMH, acceleration_run
from citydrive.physics.reference import Gearbox, PhysicsEngine
from citydrive.physics.types import NEUTRAL, Controls, Engine, VehicleState
from citydrive.units import wrap_angle

BOXES = ("manual", "automatic")
REPLAY_STEP = 0.1
"""Tick of a recorded lesson [s]."""


@dataclass(frozen=True)
class AccelerationComparison:
    """One car's acceleration test through both engines."""

    car: str
    reference: dict[int, float | None]
    """0-to-N km/h times of `PhysicsEngine` [s]."""
    surrogate: dict[int, float | None]
    """The same with the engine compared, the reference's surrogate [s]."""

    def deviation(self, target: int) -> float | None:
        """The surrogate's time minus the reference's, per the reference's [%]."""
        ref, ann = self.reference[target], self.surrogate[target]
        if ref is None or ann is None:
            return None
        return 100.0 * (ann - ref) / ref

    @property
    def worst(self) -> float:
        """Largest |deviation| over the targets [%]; infinite if a target was missed."""
        values = [self.deviation(t) for t in TARGET_SPEEDS_KMH]
        return max(math.inf if v is None else abs(v) for v in values)


def compare_acceleration(
    car: CarSpec, engine: Engine, gearbox: Gearbox = "manual"
) -> AccelerationComparison:
    """The acceleration test of `car` with `PhysicsEngine` and with `engine` (both with
    `gearbox`)."""
    reference = acceleration_run(PhysicsEngine(car, gearbox=gearbox)).times
    surrogate = acceleration_run(engine).times
    return AccelerationComparison(car.name, dict(reference), dict(surrogate))


def controls_from_ticks(ticks: Sequence[Mapping]) -> list[Controls]:
    """The controls of a lesson log's ticks (steer, throttle, brake, clutch), with a gear
    request wherever the logged gear differs from the tick before (neutral before the first)."""
    controls, gear = [], NEUTRAL
    for tick in ticks:
        logged = int(tick["gear"])
        controls.append(
            Controls(
                steer=float(tick["steer"]),
                throttle=float(tick["throttle"]),
                brake=float(tick["brake"]),
                clutch=float(tick["clutch"]),
                gear_request=logged if logged != gear else None,
            )
        )
        gear = logged
    return controls


def replay(engine: Engine, start: VehicleState, controls: Sequence[Controls]) -> list[VehicleState]:
    """The states after each of `controls`, open-loop from `start`."""
    states, state = [], start
    for control in controls:
        state = engine.step(state, control, REPLAY_STEP)
        states.append(state)
    return states


HORIZON_TICKS = 100
"""Ticks of each re-anchored stretch of `ReplayComparison.horizon_speed_rms` [-]."""
YARDSTICK_SUBSTEPS = 8
"""Substeps of the reference's yardstick run (its default is 4) [-]."""


def horizon_speed_errors(
    engine: Engine, reference: Sequence[VehicleState], start: VehicleState, controls
) -> list[float]:
    """Speed differences [m/s] of `engine` against the `reference` states when it restarts
    from the reference's state every `HORIZON_TICKS` ticks (from `start` at first)."""
    errors = []
    for first in range(0, len(controls), HORIZON_TICKS):
        anchor = start if first == 0 else reference[first - 1]
        stretch = replay(engine, anchor, controls[first : first + HORIZON_TICKS])
        errors += [b.speed - a.speed for a, b in zip(reference[first:], stretch, strict=False)]
    return errors


def _rms(values: Sequence[float]) -> float:
    return math.sqrt(sum(v * v for v in values) / len(values))


@dataclass(frozen=True)
class ReplayComparison:
    """A recorded drive replayed through both engines from the same start."""

    ticks: int
    distance: float
    """Distance the reference drove [m]."""
    speed_rms: float
    """RMS of the speed difference over all ticks [m/s]."""
    speed_max: float
    """Largest speed difference [m/s]."""
    final_position_drift: float
    """Distance between the two cars at the end [m]."""
    max_position_drift: float
    """Largest distance between the two cars on the way [m]."""
    distance_difference: float
    """The surrogate's odometer minus the reference's at the end [m]."""
    final_heading_difference: float
    """The surrogate's heading minus the reference's at the end, wrapped [rad]."""
    gear_mismatch_ticks: int
    stall_mismatch_ticks: int
    """Ticks where one engine's engine runs and the other's has stalled."""
    horizon_speed_rms: float
    """RMS of the speed difference when the surrogate restarts from the reference's state
    every `HORIZON_TICKS` ticks [m/s]: the error of a 10 s prediction, without the drift a
    whole lesson open-loop accumulates where the speed a car settles at barely depends on
    its force balance."""
    yardstick_speed_rms: float
    """The same open-loop figure for the reference with `YARDSTICK_SUBSTEPS` substeps
    against its own default [m/s]: how far the drive is from repeatable at all."""


def compare_replay(
    car: CarSpec, ticks: Sequence[Mapping], engine: Engine, gearbox: Gearbox = "manual"
) -> ReplayComparison:
    """Replay a lesson log's `ticks` (dictionaries with x, y, heading, steer, throttle,
    brake, clutch, gear) through `PhysicsEngine` (with `gearbox`) and `engine`.

    Both start standing at the first tick's pose, as the lesson did (the first tick's pose
    is the start pose: the lesson's driver stands still at first).
    """
    controls = controls_from_ticks(ticks)
    first = ticks[0]
    reference_engine = PhysicsEngine(car, gearbox=gearbox)
    pose = (float(first["x"]), float(first["y"]), float(first["heading"]))
    reference = replay(reference_engine, reference_engine.initial_state(*pose), controls)
    surrogate = replay(engine, engine.initial_state(*pose), controls)
    speed_errors = [a.speed - b.speed for a, b in zip(reference, surrogate, strict=True)]
    start = reference_engine.initial_state(*pose)
    horizon = horizon_speed_errors(engine, reference, start, controls)
    finer = PhysicsEngine(car, gearbox=gearbox, substeps=YARDSTICK_SUBSTEPS)
    yardstick = replay(finer, finer.initial_state(*pose), controls)
    drifts = [math.hypot(a.x - b.x, a.y - b.y) for a, b in zip(reference, surrogate, strict=True)]
    heading = surrogate[-1].heading - reference[-1].heading
    return ReplayComparison(
        ticks=len(controls),
        distance=reference[-1].odometer,
        speed_rms=_rms(speed_errors),
        speed_max=max(abs(e) for e in speed_errors),
        final_position_drift=drifts[-1],
        max_position_drift=max(drifts),
        distance_difference=surrogate[-1].odometer - reference[-1].odometer,
        final_heading_difference=wrap_angle(heading),
        gear_mismatch_ticks=sum(
            a.gear != b.gear for a, b in zip(reference, surrogate, strict=True)
        ),
        stall_mismatch_ticks=sum(
            a.engine_running != b.engine_running for a, b in zip(reference, surrogate, strict=True)
        ),
        horizon_speed_rms=_rms(horizon),
        yardstick_speed_rms=_rms(
            [a.speed - b.speed for a, b in zip(reference, yardstick, strict=True)]
        ),
    )


def acceleration_rows(model: StepModel, cars: Sequence[CarSpec], boxes=BOXES, ablate=False):
    """(gearbox, `AccelerationComparison`) for every car and gearbox."""
    return [
        (box, compare_acceleration(car, NetworkEngine(car, box, model, ablate), box))
        for box in boxes
        for car in cars
    ]


Drive = tuple[str, CarSpec, str, Sequence[Mapping]]
"""A recorded drive: its name, car, gearbox and ticks (see `compare_replay`)."""


def replay_rows(model: StepModel, drives: Sequence[Drive]):
    """(name, `ReplayComparison`) for each recorded drive."""
    return [
        (name, compare_replay(car, ticks, NetworkEngine(car, box, model), box))
        for name, car, box, ticks in drives
    ]
