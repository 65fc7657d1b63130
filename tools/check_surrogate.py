"""The ANN engine's accuracy figures against the reference engine, as Markdown.

    python tools/check_surrogate.py [--weights FILE] [--lesson long-mixed] [--loo DIR]

Prints: the acceleration test for every car and gearbox (goal: within 1 %), the same with
the closed-form estimate alone (the network switched off), the lesson driven headless with
the physics engine and its recorded controls replayed open-loop through both engines (goal:
speed RMS <= 0.3 m/s), the reference against itself with 8 substeps as a yardstick of how
sensitive an open-loop replay is, leave-one-car-out results from `--loo DIR` (weight files
`loo-<car>.npz`, made by `citydrive ann train --leave-out CAR --out DIR/loo-CAR.npz`), and
the shipped surrogate's training record.
"""

from __future__ import annotations

import argparse
import dataclasses
import math
import tempfile
from pathlib import Path

import numpy as np

from citydrive.ann.surrogate.check import (
    compare_acceleration,
    compare_replay,
    controls_from_ticks,
    replay,
)
from citydrive.ann.surrogate.model import SHIPPED_WEIGHTS, load_model
from citydrive.ann.surrogate.report import acceleration_table, replay_table
from citydrive.cars import load_car, load_cars
from citydrive.lesson.catalogue import find_lesson
from citydrive.lesson.log import read_log
from citydrive.lesson.loop import run_lesson
from citydrive.physics import PhysicsEngine
from citydrive.physics.acceleration import TARGET_SPEEDS_KMH

BOXES = ("manual", "automatic")


def record_lesson(name: str, car: str | None, gearbox: str | None, folder: Path) -> Path:
    """Drive lesson `name` headless with the physics engine; returns its log's folder."""
    spec = find_lesson(name)
    changes = {"engine": "physics"}
    if car:
        changes["car"] = car
    if gearbox:
        changes["gearbox"] = gearbox
    spec = dataclasses.replace(spec, **changes)
    out = folder / f"{name}-{spec.car}-{spec.gearbox}"
    run_lesson(spec, out)
    return out


def yardstick(log_dir: Path) -> tuple[float, float]:
    """Speed RMS [m/s] and end drift [m] of the reference with 8 substeps against 4."""
    record = read_log(log_dir)
    car = load_car(record.header["car"])
    box = record.header["lesson"]["gearbox"]
    controls = controls_from_ticks(record.ticks)
    first = record.ticks[0]
    pose = (first["x"], first["y"], first["heading"])
    runs = []
    for substeps in (4, 8):
        engine = PhysicsEngine(car, gearbox=box, substeps=substeps)
        runs.append(replay(engine, engine.initial_state(*pose), controls))
    errors = [a.speed - b.speed for a, b in zip(*runs, strict=True)]
    drift = math.hypot(runs[0][-1].x - runs[1][-1].x, runs[0][-1].y - runs[1][-1].y)
    return math.sqrt(sum(e * e for e in errors) / len(errors)), drift


def leave_one_out_table(folder: Path) -> str:
    """Markdown: each held-out car's times with the network trained without it."""
    lines = [
        "| held-out car | gearbox | "
        + " | ".join(f"0-{t} ref / ann [s] | dev." for t in TARGET_SPEEDS_KMH)
        + " | 0-100 within 3 %? |",
        "|---|---|" + "---|---|" * len(TARGET_SPEEDS_KMH) + "---|",
    ]
    for car in load_cars():
        path = folder / f"loo-{car.name}.npz"
        if not path.is_file():
            continue
        model = load_model(path, check_fingerprint=False)
        if car.name in model.info.get("cars", []):
            raise ValueError(f"{path} was trained with {car.name}")
        for box in BOXES:
            row = compare_acceleration(car, model, box)
            cells = " | ".join(
                f"{row.reference[t]:.2f} / {row.surrogate[t]:.2f} | {row.deviation(t):+.2f} %"
                for t in TARGET_SPEEDS_KMH
            )
            verdict = "yes" if abs(row.deviation(100)) <= 3.0 else "NO"
            lines.append(f"| {car.name} | {box} | {cells} | {verdict} |")
    return "\n".join(lines)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--weights", type=Path, default=SHIPPED_WEIGHTS)
    parser.add_argument("--lesson", default="long-mixed")
    parser.add_argument("--more", action="store_true", help="replay every car and gearbox too")
    parser.add_argument("--loo", type=Path, help="folder with loo-<car>.npz weight files")
    args = parser.parse_args()
    model = load_model(args.weights)
    estimate_only = dataclasses.replace(model, weights=np.zeros_like(model.weights))
    cars = load_cars()

    print("### Acceleration test, ANN engine against PhysicsEngine (goal: within 1 %)\n")
    rows = [(box, compare_acceleration(c, model, box)) for box in BOXES for c in cars]
    print(acceleration_table(rows))
    print(f"\nworst: {max(r.worst for _, r in rows):.2f} %\n")
    print("### The same with the closed-form estimate alone (network off)\n")
    ablation = [(box, compare_acceleration(c, estimate_only, box)) for box in BOXES for c in cars]
    print(acceleration_table(ablation))
    print(f"\nworst: {max(r.worst for _, r in ablation):.2f} %\n")

    with tempfile.TemporaryDirectory() as folder:
        logs = [record_lesson(args.lesson, None, None, Path(folder))]
        if args.more:
            logs += [
                record_lesson(args.lesson, c.name, box, Path(folder))
                for box in BOXES
                for c in cars
                if (c.name, box) != ("civic", "manual")
            ]
        replays, plain, sticks = [], [], []
        for log in logs:
            record = read_log(log)
            car = load_car(record.header["car"])
            box = record.header["lesson"]["gearbox"]
            replays.append((log.name, compare_replay(car, record.ticks, box, model)))
            plain.append((log.name, compare_replay(car, record.ticks, box, estimate_only)))
            sticks.append((log.name, *yardstick(log)))
    print(f"### Lesson '{args.lesson}' replayed open-loop (goal: speed RMS <= 0.3 m/s)\n")
    print(replay_table(replays))
    print("\nThe same with the closed-form estimate alone (network off):\n")
    print(replay_table(plain))
    print("\nYardstick: PhysicsEngine with 8 substeps against its own 4, same controls:\n")
    print("| log | speed RMS [m/s] | end position drift [m] |\n|---|---|---|")
    for name, rms, drift in sticks:
        print(f"| {name} | {rms:.3f} | {drift:.1f} |")

    if args.loo:
        print(
            "\n### Leave one car out: trained on five (and their variants), tested on the sixth\n"
        )
        print(leave_one_out_table(args.loo))

    info = model.info
    print(
        f"\nShipped surrogate: {model.layer_sizes}, {info['trainer']}, {info['epochs']} epochs "
        f"(best {info['best_epoch']}, {info['stop_reason']}); {info['transient_steps']} "
        f"transient steps of {info['driven_steps']} driven; data {info['data_seconds']} s, "
        f"training {info['training_seconds']} s; validation MSE {info['validation_mse']:.4g}"
    )


if __name__ == "__main__":
    main()
