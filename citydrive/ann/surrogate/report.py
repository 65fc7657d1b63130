"""The network engine's figures against the reference (`step_check`) as Markdown tables and
JSON-ready dictionaries, shared by `citydrive ann check` and the tools."""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import asdict

from citydrive.ann.surrogate.step_check import (
    BOXES,
    AccelerationComparison,
    Drive,
    ReplayComparison,
    acceleration_rows,
    replay_rows,
)
from citydrive.ann.surrogate.step_model import StepModel
from citydrive.cars.spec import CarSpec
from citydrive.physics.acceleration import TARGET_SPEEDS_KMH

ACCELERATION_GOAL = 0.5
"""Largest deviation of the network engine's 0-50/0-100/0-130 time from the reference's [%]."""
ABLATION_GOAL = 5.0
"""With every network's output at its training mean the engine must be at least this far off
for every car [%]."""
REPLAY_SPEED_GOAL = 0.1
"""Largest RMS speed difference over a lesson replayed open-loop [m/s]."""


def _time(value: float | None) -> str:
    return "-" if value is None else f"{value:.2f}"


def _deviation(value: float | None) -> str:
    return "missed" if value is None else f"{value:+.2f} %"


def acceleration_table(rows: Sequence[tuple[str, AccelerationComparison]]) -> str:
    """Markdown: reference and network engine times per car and target, with the deviation."""
    heads = " | ".join(f"0-{t} ref / ann [s] | dev." for t in TARGET_SPEEDS_KMH)
    lines = [
        f"| car | gearbox | {heads} | worst (goal <= {ACCELERATION_GOAL:g} %) |",
        "|---|---|" + "---|---|" * len(TARGET_SPEEDS_KMH) + "---|",
    ]
    for gearbox, row in rows:
        cells = " | ".join(
            f"{_time(row.reference[t])} / {_time(row.surrogate[t])} | "
            f"{_deviation(row.deviation(t))}"
            for t in TARGET_SPEEDS_KMH
        )
        verdict = "ok" if row.worst <= ACCELERATION_GOAL else "MISS"
        lines.append(f"| {row.car} | {gearbox} | {cells} | {row.worst:.2f} % {verdict} |")
    return "\n".join(lines)


def replay_table(rows: Sequence[tuple[str, ReplayComparison]]) -> str:
    """Markdown: one row per replayed lesson log."""
    lines = [
        f"| log | ticks | distance [m] | speed RMS [m/s] (goal <= {REPLAY_SPEED_GOAL:g}) | "
        "max speed diff. [m/s] | end position drift [m] | max drift [m] | odometer diff. [m] | "
        "end heading diff. [deg] | 10 s horizon speed RMS [m/s] | reference 8 against 4 "
        "substeps, speed RMS [m/s] |",
        "|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for name, r in rows:
        verdict = "ok" if r.speed_rms <= REPLAY_SPEED_GOAL else "MISS"
        lines.append(
            f"| {name} | {r.ticks} | {r.distance:.0f} | {r.speed_rms:.3f} {verdict} | "
            f"{r.speed_max:.2f} | {r.final_position_drift:.1f} | {r.max_position_drift:.1f} | "
            f"{r.distance_difference:+.1f} | {57.29578 * r.final_heading_difference:+.1f} | "
            f"{r.horizon_speed_rms:.3f} | {r.yardstick_speed_rms:.3f} |"
        )
    return "\n".join(lines)


def acceleration_json(rows: Sequence[tuple[str, AccelerationComparison]]) -> list[dict]:
    """The acceleration comparison for machines."""
    return [
        {
            "car": row.car,
            "gearbox": gearbox,
            "reference_s": {str(t): row.reference[t] for t in TARGET_SPEEDS_KMH},
            "surrogate_s": {str(t): row.surrogate[t] for t in TARGET_SPEEDS_KMH},
            "deviation_pct": {str(t): row.deviation(t) for t in TARGET_SPEEDS_KMH},
            "worst_pct": row.worst,
        }
        for gearbox, row in rows
    ]


def replay_json(rows: Sequence[tuple[str, ReplayComparison]]) -> list[dict]:
    """The replay comparison for machines."""
    return [{"log": name, **asdict(r)} for name, r in rows]


def _number(value: float) -> float | str:
    """A figure for JSON: a target never reached is "inf" (infinitely off)."""
    return value if math.isfinite(value) else "inf"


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
