"""`citydrive ann train|check`: the ANN engine's network ("ann").

  citydrive ann train [--seed N] [--out FILE] [--epochs N] ...
      retrains the ANN engine's network from a seed and writes its weight file;
  citydrive ann check [--weights FILE] [--log DIR] [--json] ...
      the ANN engine against the reference engine: fingerprints, car ranges, acceleration
      times, and lesson logs replayed through both.

`--engine ann-step` trains or checks the network engine (`step_engine.NetworkEngine`, whose
networks compute every step) instead; its check adds the ablation (every network's output
at its training mean).

Progress goes to stderr, so `--json` output on stdout stays machine-readable.
"""

from __future__ import annotations

import argparse
import json
import sys
import warnings
from pathlib import Path

from citydrive.cars import load_car, load_cars
from citydrive.cli.arguments import positive_int

STEP_ACCELERATION_GOAL = 0.5
"""The network engine's acceleration goal: every 0-to-N time within this of the reference [%]."""
ABLATION_GOAL = 5.0
"""Without its networks the engine must be at least this far off [%]."""
STEP_REPLAY_GOAL = 0.1
"""Open-loop replay speed RMS goal of the network engine [m/s]."""


def register(actions) -> None:
    """Add `train` and `check` to the `ann` actions."""
    train = actions.add_parser(
        "train", help="retrain the ANN engine's network from a seed and write its weight file"
    )
    train.add_argument("--seed", type=int, default=0, help="(default 0)")
    train.add_argument("--out", type=Path, help="weight file (default: the shipped one)")
    train.add_argument("--epochs", type=positive_int, help="(default: the engine's)")
    train.add_argument("--samples", type=positive_int, help="(per net for ann-step)")
    train.add_argument("--fleet", type=positive_int, help="cars per gearbox")
    train.add_argument("--steps", type=positive_int, help="steps per car")
    train.add_argument(
        "--leave-out", metavar="CAR", action="append", default=[], help="train without this car"
    )
    train.add_argument("--show", type=positive_int, default=25, help="progress every N epochs")
    train.add_argument("--engine", choices=("ann", "ann-step"), default="ann")
    train.set_defaults(run=run_train)

    check = actions.add_parser(
        "check", help="the ANN engine against the reference: acceleration times, lesson replays"
    )
    check.add_argument("--weights", type=Path, help="(default: the shipped file)")
    check.add_argument("--engine", choices=("ann", "ann-step"), default="ann")
    check.add_argument("--car", action="append", help="car name or YAML path (default: all)")
    check.add_argument("--gearbox", choices=("manual", "automatic", "both"), default="both")
    check.add_argument(
        "--log", type=Path, action="append", default=[], help="lesson log (or its directory)"
    )
    check.add_argument("--json", action="store_true", help="print JSON for machines")
    check.set_defaults(run=run_check)


def run_train(args: argparse.Namespace) -> int:
    """Train the surrogate and write its weight file."""
    from citydrive.ann.surrogate.model import SHIPPED_WEIGHTS
    from citydrive.ann.surrogate.train import SurrogateSettings, train_surrogate

    cars = [c for c in load_cars() if c.name not in set(args.leave_out)]
    if args.engine == "ann-step":
        return run_train_step(args, cars)
    args.out = args.out or SHIPPED_WEIGHTS
    settings = SurrogateSettings(seed=args.seed, **_sizes(args))

    def note(text: str) -> None:
        print(text, file=sys.stderr, flush=True)

    def epochs(epoch: int, train: float, validation: float | None, mu: float) -> None:
        if epoch % args.show == 0:
            note(
                f"epoch {epoch:4d}  train MSE {train:.4e}  validation MSE {validation:.4e}  "
                f"mu {mu:.0e}"
            )

    outcome = train_surrogate(cars, settings, note, epochs)
    outcome.model.save(args.out)
    print(
        f"{args.out}: {outcome.model.layer_sizes} trained on {', '.join(c.name for c in cars)} "
        f"(seed {args.seed}): {outcome.stop_reason} after {outcome.epochs} epochs (best "
        f"{outcome.best_epoch}); data {outcome.data_seconds:.0f} s, training "
        f"{outcome.training_seconds:.0f} s"
    )
    return 130 if outcome.stop_reason == "interrupted" else 0


def _sizes(args: argparse.Namespace) -> dict:
    """The size options given on the command line, as settings fields."""
    given = {
        "epochs": args.epochs,
        "samples": args.samples,
        "fleet_size": args.fleet,
        "steps": args.steps,
    }
    return {k: v for k, v in given.items() if v is not None}


def run_train_step(args: argparse.Namespace, cars) -> int:
    """Train the network engine's nets and write them (a progress bar per net on stderr;
    Ctrl-C writes the best weights so far and exits 130)."""
    from citydrive.ann.surrogate.step_model import STEP_WEIGHTS
    from citydrive.ann.surrogate.step_train import StepSettings, train_step_model

    sizes = _sizes(args)
    if "samples" in sizes:
        sizes["slipping_samples"] = sizes["locked_samples"] = sizes["samples"]
    settings = StepSettings(seed=args.seed, **sizes)
    out = args.out or STEP_WEIGHTS

    def note(text: str) -> None:
        print(text, file=sys.stderr, flush=True)

    def bar(name: str):
        def show(epoch: int, train: float, validation: float | None, mu: float) -> None:
            filled = round(30 * epoch / settings.epochs)
            print(
                f"\r{name:22s} [{'#' * filled}{'.' * (30 - filled)}] {epoch:4d}/"
                f"{settings.epochs}  validation MSE {validation or 0.0:.3e}",
                end="\n" if epoch >= settings.epochs else "",
                file=sys.stderr,
                flush=True,
            )

        return show

    model = train_step_model(cars, settings, note, bar)
    model.save(out)
    print(
        f"{out}: {len(model.nets)} nets trained on {', '.join(c.name for c in cars)} "
        f"(seed {args.seed}) in {model.info['seconds']} s"
        + (" (interrupted: the best weights so far)" if model.info["interrupted"] else "")
    )
    return 130 if model.info["interrupted"] else 0


def run_check_step(args: argparse.Namespace, cars) -> int:
    """The network engine's check; exit 1 if a goal is missed."""
    from citydrive.ann.surrogate.report import acceleration_table, replay_table
    from citydrive.ann.surrogate.step_check import network_engine_report
    from citydrive.ann.surrogate.step_model import STEP_WEIGHTS, load_step_model

    model = load_step_model(args.weights or STEP_WEIGHTS, check_fingerprint=False)
    boxes = ("manual", "automatic") if args.gearbox == "both" else (args.gearbox,)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        drives = [read_drive(path) for path in args.log]
        report, accel, ablation, replays = network_engine_report(model, cars, drives, boxes)
    worst, ablated = report["acceleration_worst_pct"], report["ablation_acceleration_best_pct"]
    missed = (
        worst == "inf"
        or worst > STEP_ACCELERATION_GOAL
        or (ablated != "inf" and ablated < ABLATION_GOAL)
        or any(r.speed_rms > STEP_REPLAY_GOAL for _, r in replays)
    )
    if args.json:
        print(json.dumps({**report, "info": model.info, "goals_met": not missed}, indent=2))
        return 1 if missed else 0
    print(acceleration_table(accel))
    print("\nwith every network's output at its training mean (the ablation):\n")
    print(acceleration_table(ablation))
    if replays:
        print(replay_table(replays))
    return 1 if missed else 0


def run_check(args: argparse.Namespace) -> int:
    """Compare the ANN engine with the reference; exit 1 if a goal is missed."""
    import dataclasses

    import numpy as np

    from citydrive.ann.surrogate.check import compare_acceleration, compare_replay
    from citydrive.ann.surrogate.engine import car_range_problems
    from citydrive.ann.surrogate.model import SHIPPED_WEIGHTS, check_fingerprints, load_model
    from citydrive.ann.surrogate.report import (
        ACCELERATION_GOAL,
        REPLAY_SPEED_GOAL,
        acceleration_json,
        acceleration_table,
        replay_json,
        replay_table,
    )
    from citydrive.lesson.log import read_log
    from citydrive.physics.derive import car_params

    cars = [load_car(name) for name in args.car] if args.car else load_cars()
    if args.engine == "ann-step":
        return run_check_step(args, cars)
    args.weights = args.weights or SHIPPED_WEIGHTS
    model = load_model(args.weights, check_fingerprint=False)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        fingerprints = check_fingerprints(model, args.weights)
        ranges = {c.name: car_range_problems(model, car_params(c)) for c in cars}
        boxes = ("manual", "automatic") if args.gearbox == "both" else (args.gearbox,)
        accel = [(box, compare_acceleration(c, model, box)) for box in boxes for c in cars]
        # the ablation: the network switched off (zero corrections to the estimate)
        off = dataclasses.replace(model, weights=np.zeros_like(model.weights))
        ablation = [(box, compare_acceleration(c, off, box)) for box in boxes for c in cars]
        replays = []
        for path in args.log:
            record = read_log(path)
            box = record.header.get("lesson", {}).get("gearbox", "manual")
            car = load_car(record.header["car"])
            replays.append((str(path), compare_replay(car, record.ticks, box, model)))
    missed = any(r.worst > ACCELERATION_GOAL for _, r in accel) or any(
        r.speed_rms > REPLAY_SPEED_GOAL for _, r in replays
    )
    if args.json:
        report = {
            "weights": str(args.weights),
            "info": model.info,
            "fingerprint_problems": fingerprints,
            "range_problems": ranges,
            "acceleration_worst_pct": max(r.worst for _, r in accel),
            "ablation_acceleration_worst_pct": max(r.worst for _, r in ablation),
            "replay_worst_speed_rms_m_s": max((r.speed_rms for _, r in replays), default=None),
            "acceleration": acceleration_json(accel),
            "ablation": acceleration_json(ablation),
            "replays": replay_json(replays),
            "goals_met": not missed,
        }
        print(json.dumps(report, indent=2))
        return 1 if missed else 0
    print(f"{args.weights}: network {model.layer_sizes}, trained on {model.info.get('cars')}")
    print("fingerprints: " + ("match" if not fingerprints else "; ".join(fingerprints)))
    for name, problems in ranges.items():
        print(f"{name}: " + ("inside the training range" if not problems else "; ".join(problems)))
    print(acceleration_table(accel))
    print("\nwith the network switched off (the closed-form estimate alone):\n")
    print(acceleration_table(ablation))
    if replays:
        print(replay_table(replays))
    return 1 if missed else 0


def read_drive(path: Path):
    """A lesson log as a recorded drive (name, car, gearbox, ticks) for `step_check`."""
    from citydrive.lesson.log import read_log

    record = read_log(path)
    box = record.header.get("lesson", {}).get("gearbox", "manual")
    return (Path(path).name, load_car(record.header["car"]), box, record.ticks)
