"""`citydrive ann train|check`: the ANN engine's networks ("ann", `NetworkEngine`).

  citydrive ann train [--seed N] [--out FILE] [--epochs N] [--samples N] ...
      retrains the networks from a seed and writes their weight file (a progress bar per
      net; Ctrl-C writes the best weights so far and exits 130);
  citydrive ann check [--weights FILE] [--log DIR] [--json] ...
      the ANN engine against the reference engine: acceleration times with its networks and
      with every network's output at its training mean (the ablation), and lesson logs
      replayed through both.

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


def register(actions) -> None:
    """Add `train` and `check` to the `ann` actions."""
    train = actions.add_parser(
        "train", help="retrain the ANN engine's networks from a seed and write their weight file"
    )
    train.add_argument("--seed", type=int, default=0, help="(default 0)")
    train.add_argument("--out", type=Path, help="weight file (default: the shipped one)")
    train.add_argument("--epochs", type=positive_int, help="(default: the engine's)")
    train.add_argument("--samples", type=positive_int, help="samples of every net")
    train.add_argument("--fleet", type=positive_int, help="cars per gearbox")
    train.add_argument("--steps", type=positive_int, help="steps per car")
    train.add_argument("--hidden", type=positive_int, help="hidden units of the open nets")
    train.add_argument("--locked-hidden", type=positive_int, help="of the locked net")
    train.add_argument("--locked-samples", type=positive_int, help="of the locked net")
    train.add_argument("--slipping-hidden", type=positive_int, help="of the slipping nets")
    train.add_argument("--slipping-samples", type=positive_int, help="of the slipping nets")
    train.add_argument("--scg-epochs", type=int, help="SCG's epochs, reported beside LM")
    train.add_argument(
        "--leave-out", metavar="CAR", action="append", default=[], help="train without this car"
    )
    train.set_defaults(run=run_train)

    check = actions.add_parser(
        "check", help="the ANN engine against the reference: acceleration times, lesson replays"
    )
    check.add_argument("--weights", type=Path, help="(default: the shipped file)")
    check.add_argument("--car", action="append", help="car name or YAML path (default: all)")
    check.add_argument("--gearbox", choices=("manual", "automatic", "both"), default="both")
    check.add_argument(
        "--log", type=Path, action="append", default=[], help="lesson log (or its directory)"
    )
    check.add_argument("--json", action="store_true", help="print JSON for machines")
    check.set_defaults(run=run_check)


def _sizes(args: argparse.Namespace) -> dict:
    """The size options given on the command line, as settings fields."""
    given = {
        "epochs": args.epochs,
        "fleet_size": args.fleet,
        "steps": args.steps,
        "hidden": args.hidden,
        "locked_hidden": args.locked_hidden,
        "slipping_hidden": args.slipping_hidden,
        "scg_epochs": args.scg_epochs,
    }
    # --samples sizes every net's sample unless the net's own option does
    for field in ("samples", "locked_samples", "slipping_samples"):
        given[field] = getattr(args, field) or args.samples
    return {k: v for k, v in given.items() if v is not None}


def run_train(args: argparse.Namespace) -> int:
    """Train the ANN engine's nets and write them (a progress bar per net on stderr; Ctrl-C
    writes the best weights so far and exits 130)."""
    from citydrive.ann.surrogate.step_model import STEP_WEIGHTS
    from citydrive.ann.surrogate.step_train import StepSettings, train_step_model

    cars = [c for c in load_cars() if c.name not in set(args.leave_out)]
    settings = StepSettings(seed=args.seed, **_sizes(args))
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


def run_check(args: argparse.Namespace) -> int:
    """Compare the ANN engine with the reference; exit 1 if a goal is missed."""
    from citydrive.ann.surrogate.report import (
        ABLATION_GOAL,
        ACCELERATION_GOAL,
        REPLAY_SPEED_GOAL,
        acceleration_table,
        network_engine_report,
        replay_table,
    )
    from citydrive.ann.surrogate.step_engine import NetworkEngine
    from citydrive.ann.surrogate.step_model import (
        STEP_WEIGHTS,
        check_step_fingerprints,
        load_step_model,
    )

    cars = [load_car(name) for name in args.car] if args.car else load_cars()
    weights = args.weights or STEP_WEIGHTS
    model = load_step_model(weights, check_fingerprint=False)
    boxes = ("manual", "automatic") if args.gearbox == "both" else (args.gearbox,)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        fingerprints = check_step_fingerprints(model, weights)
        ranges = {c.name: NetworkEngine(c, model=model).range_problems[c.name] for c in cars}
        drives = [read_drive(path) for path in args.log]
        report, accel, ablation, replays = network_engine_report(model, cars, drives, boxes)
    worst, ablated = report["acceleration_worst_pct"], report["ablation_acceleration_best_pct"]
    missed = (
        worst == "inf"
        or worst > ACCELERATION_GOAL
        or (ablated != "inf" and ablated < ABLATION_GOAL)
        or any(r.speed_rms > REPLAY_SPEED_GOAL for _, r in replays)
    )
    if args.json:
        checks = {"weights": str(weights), "fingerprint_problems": fingerprints}
        checks |= {"range_problems": ranges, "info": model.info, "goals_met": not missed}
        print(json.dumps({**checks, **report}, indent=2))
        return 1 if missed else 0
    print(f"{weights}: {len(model.nets)} nets, trained on {model.info.get('cars')}")
    print("fingerprints: " + ("match" if not fingerprints else "; ".join(fingerprints)))
    for name, problems in ranges.items():
        print(f"{name}: " + ("inside the training range" if not problems else "; ".join(problems)))
    print(acceleration_table(accel))
    print("\nwith every network's output at its training mean (the ablation):\n")
    print(acceleration_table(ablation))
    if replays:
        print(replay_table(replays))
    return 1 if missed else 0


def read_drive(path: Path):
    """A lesson log as a recorded drive (name, car, gearbox, ticks) for
    `report.network_engine_report`."""
    from citydrive.lesson.log import read_log

    record = read_log(path)
    box = record.header.get("lesson", {}).get("gearbox", "manual")
    return (Path(path).name, load_car(record.header["car"]), box, record.ticks)
