"""The surrogate's figures as Markdown tables and JSON-ready dictionaries, shared by
`citydrive ann check` and the tools."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import asdict

from citydrive.ann.surrogate.check import AccelerationComparison, ReplayComparison
from citydrive.physics.acceleration import TARGET_SPEEDS_KMH

ACCELERATION_GOAL = 1.0
"""Largest deviation of a surrogate's 0-50/0-100/0-130 time from the reference's [%]."""
REPLAY_SPEED_GOAL = 0.3
"""Largest RMS speed difference over a replayed lesson [m/s]."""


def _time(value: float | None) -> str:
    return "-" if value is None else f"{value:.2f}"


def _deviation(value: float | None) -> str:
    return "missed" if value is None else f"{value:+.2f} %"


def acceleration_table(rows: Sequence[tuple[str, AccelerationComparison]]) -> str:
    """Markdown: reference and surrogate times per car and target, with the deviation."""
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
