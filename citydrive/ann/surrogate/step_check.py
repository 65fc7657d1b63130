"""The network engine's figures against the reference engine: the acceleration test with
its networks and with every network's output at its training mean (the ablation), and
recorded drives replayed open-loop through both engines. Plain data in (cars, tick
dictionaries), as `check`: the caller reads the lesson logs."""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence

from citydrive.ann.surrogate.check import compare_acceleration, compare_replay
from citydrive.ann.surrogate.report import acceleration_json, replay_json
from citydrive.ann.surrogate.step_engine import NetworkEngine
from citydrive.ann.surrogate.step_model import StepModel
from citydrive.cars.spec import CarSpec

BOXES = ("manual", "automatic")


def _number(value: float) -> float | str:
    """A figure for JSON: a target never reached is "inf" (infinitely off)."""
    return value if math.isfinite(value) else "inf"


def acceleration_rows(model: StepModel, cars: Sequence[CarSpec], boxes=BOXES, ablate=False):
    """(gearbox, `AccelerationComparison`) for every car and gearbox."""
    return [
        (box, compare_acceleration(car, gearbox=box, engine=NetworkEngine(car, box, model, ablate)))
        for box in boxes
        for car in cars
    ]


Drive = tuple[str, CarSpec, str, Sequence[Mapping]]
"""A recorded drive: its name, car, gearbox and ticks (see `check.compare_replay`)."""


def replay_rows(model: StepModel, drives: Sequence[Drive]):
    """(name, `ReplayComparison`) for each recorded drive."""
    return [
        (name, compare_replay(car, ticks, box, engine=NetworkEngine(car, box, model)))
        for name, car, box, ticks in drives
    ]


def network_engine_report(
    model: StepModel, cars: Sequence[CarSpec], drives: Sequence[Drive], boxes=BOXES
) -> tuple[dict, list, list, list]:
    """The figures for machines, and the rows of the three tables (acceleration, ablation,
    replays)."""
    accel = acceleration_rows(model, cars, boxes)
    ablation = acceleration_rows(model, cars, boxes, ablate=True)
    replays = replay_rows(model, drives)
    report = {
        "acceleration_worst_pct": _number(max(r.worst for _, r in accel)),
        "ablation_acceleration_worst_pct": _number(max(r.worst for _, r in ablation)),
        "ablation_acceleration_best_pct": _number(min(r.worst for _, r in ablation)),
        "replay_worst_speed_rms_m_s": max((r.speed_rms for _, r in replays), default=None),
        "replay_worst_horizon_speed_rms_m_s": max(
            (r.horizon_speed_rms for _, r in replays), default=None
        ),
        "reference_yardstick_worst_speed_rms_m_s": max(
            (r.yardstick_speed_rms for _, r in replays), default=None
        ),
        "acceleration": acceleration_json(accel),
        "ablation": acceleration_json(ablation),
        "replays": replay_json(replays),
    }
    return report, accel, ablation, replays
