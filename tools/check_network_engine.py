"""The ANN engine's accuracy figures against the reference engine.

    python tools/check_network_engine.py [--weights FILE] [--lesson long-mixed]
        [--logs DIR] [--loo DIR] [--json]

The acceleration test for every car and gearbox with the networks and with every network's
output replaced by its training mean (the ablation); the lesson driven headless with the
physics engine for every car and gearbox (or the logs in `--logs DIR`, made by an earlier
run) and its controls replayed open-loop through both engines; leave-one-car-out 0-100
times from `--loo DIR` (weight files `loo-<car>.npz`, made by `tools/train_step_model.py
--leave-out CAR`).
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import tempfile
import warnings
from pathlib import Path

from citydrive.ann.surrogate.report import acceleration_table, network_engine_report, replay_table
from citydrive.ann.surrogate.step_check import BOXES, acceleration_rows
from citydrive.ann.surrogate.step_model import STEP_WEIGHTS, load_step_model
from citydrive.cars import load_cars
from citydrive.cli.ann_engine_command import read_drive
from citydrive.lesson.catalogue import find_lesson
from citydrive.lesson.loop import run_lesson


def record_lesson(name: str, car: str, gearbox: str, folder: Path) -> Path:
    """Drive lesson `name` headless with the physics engine, `car` and `gearbox`; returns its
    log's folder."""
    spec = dataclasses.replace(find_lesson(name), engine="physics", car=car, gearbox=gearbox)
    out = folder / f"{name}-{spec.car}-{spec.gearbox}"
    run_lesson(spec, out)
    return out


def leave_one_out(folder: Path) -> list[dict]:
    """Each held-out car's 0-100 deviation with the networks trained without it [%]."""
    rows = []
    for car in load_cars():
        path = folder / f"loo-{car.name}.npz"
        if not path.is_file():
            continue
        model = load_step_model(path, check_fingerprint=False)
        if car.name in model.info.get("cars", []):
            raise ValueError(f"{path} was trained with {car.name}")
        for box, row in acceleration_rows(model, [car]):
            rows.append({"car": car.name, "gearbox": box, "deviation_100_pct": row.deviation(100)})
    return rows


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--weights", type=Path, default=STEP_WEIGHTS)
    parser.add_argument("--lesson", default="long-mixed")
    parser.add_argument("--logs", type=Path, help="folder of lesson logs from an earlier run")
    parser.add_argument("--loo", type=Path, help="folder with loo-<car>.npz weight files")
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()
    model = load_step_model(args.weights, check_fingerprint=False)
    cars = load_cars()
    warnings.simplefilter("ignore")
    with tempfile.TemporaryDirectory() as scratch:
        folder = args.logs or Path(scratch)
        logs = sorted(folder.glob(f"{args.lesson}-*")) if args.logs else []
        if not logs:
            logs = [record_lesson(args.lesson, c.name, b, folder) for b in BOXES for c in cars]
        drives = [read_drive(log) for log in logs]
        report, accel, ablation, replays = network_engine_report(model, cars, drives)
    loo = leave_one_out(args.loo) if args.loo else []
    report["leave_one_out"] = loo
    report["leave_one_out_worst_100_pct"] = max(
        (abs(r["deviation_100_pct"]) for r in loo), default=None
    )
    if args.json:
        print(json.dumps(report, indent=2))
        return
    print("### Acceleration test, the ANN engine against PhysicsEngine\n")
    print(acceleration_table(accel))
    print(f"\nworst: {report['acceleration_worst_pct']:.2f} %\n")
    print("### The same with every network's output replaced by its training mean\n")
    print(acceleration_table(ablation))
    print(f"\nbest: {report['ablation_acceleration_best_pct']} %\n")
    print(f"### Lesson '{args.lesson}' replayed open-loop\n")
    print(replay_table(replays))
    if loo:
        print("\n### Leave one car out (0-100 deviation)\n")
        for row in loo:
            print(f"- {row['car']} {row['gearbox']}: {row['deviation_100_pct']:+.2f} %")


if __name__ == "__main__":
    main()
