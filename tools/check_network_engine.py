"""The network engine's accuracy figures against the reference engine.

    python tools/check_network_engine.py [--weights FILE] [--lesson long-mixed]
        [--logs DIR] [--loo DIR] [--json]

The acceleration test for every car and gearbox with the networks and with every network's
output replaced by its training mean (the ablation); the lesson driven headless with the
physics engine for every car and gearbox (or the logs in `--logs DIR`, made by an earlier
run) and its controls replayed open-loop through both engines; leave-one-car-out 0-100
times from `--loo DIR` (weight files `loo-<car>.npz`, trained without that car).
"""

from __future__ import annotations

import argparse
import json
import math
import tempfile
import warnings
from pathlib import Path

from check_surrogate import BOXES, record_lesson

from citydrive.ann.surrogate.check import compare_acceleration, compare_replay
from citydrive.ann.surrogate.report import (
    acceleration_json,
    acceleration_table,
    replay_json,
    replay_table,
)
from citydrive.ann.surrogate.step_engine import NetworkEngine
from citydrive.ann.surrogate.step_model import STEP_WEIGHTS, load_step_model
from citydrive.cars import load_car, load_cars
from citydrive.lesson.log import read_log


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
        for box in BOXES:
            engine = NetworkEngine(car, box, model)
            row = compare_acceleration(car, gearbox=box, engine=engine)
            rows.append({"car": car.name, "gearbox": box, "deviation_100_pct": row.deviation(100)})
    return rows


def _number(value: float) -> float | str:
    """A figure for JSON: a target never reached is "inf" (infinitely off)."""
    return value if math.isfinite(value) else "inf"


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
    accel, ablation = [], []
    for box in BOXES:
        for car in cars:
            engine = NetworkEngine(car, box, model)
            accel.append((box, compare_acceleration(car, gearbox=box, engine=engine)))
            ablated = NetworkEngine(car, box, model, ablate=True)
            ablation.append((box, compare_acceleration(car, gearbox=box, engine=ablated)))
    with tempfile.TemporaryDirectory() as scratch:
        folder = args.logs or Path(scratch)
        logs = sorted(folder.glob(f"{args.lesson}-*")) if args.logs else []
        if not logs:
            logs = [record_lesson(args.lesson, c.name, b, folder) for b in BOXES for c in cars]
        replays = []
        for log in logs:
            record = read_log(log)
            car = load_car(record.header["car"])
            box = record.header["lesson"]["gearbox"]
            engine = NetworkEngine(car, box, model)
            replays.append((log.name, compare_replay(car, record.ticks, box, engine=engine)))
    loo = leave_one_out(args.loo) if args.loo else []
    report = {
        "acceleration_worst_pct": max(r.worst for _, r in accel),
        "ablation_acceleration_worst_pct": _number(max(r.worst for _, r in ablation)),
        "ablation_acceleration_best_pct": _number(min(r.worst for _, r in ablation)),
        "replay_worst_speed_rms_m_s": max(r.speed_rms for _, r in replays),
        "leave_one_out_worst_100_pct": max(
            (abs(r["deviation_100_pct"]) for r in loo), default=None
        ),
        "acceleration": acceleration_json(accel),
        "ablation": acceleration_json(ablation),
        "replays": replay_json(replays),
        "leave_one_out": loo,
    }
    if args.json:
        print(json.dumps(report, indent=2, default=str))
        return
    print("### Acceleration test, network engine against PhysicsEngine\n")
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
