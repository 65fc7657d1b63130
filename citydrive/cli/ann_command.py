"""`citydrive ann ...`: the paper's neural-network engine and the ANN engine ("ann").

  citydrive ann paper-table [--json] [--seeds N] [--epochs N] [--show N] ...
      trains SCG6-8 and LM6-8 on the paper data set and prints Table 3 beside the paper's;
  citydrive ann dataset [--json] ...
      the paper data set's ranges beside Table 5, and what Table 5 implies;
  citydrive ann train ... and citydrive ann check ...
      the ANN engine's networks (`citydrive.cli.ann_engine_command`).

Progress goes to stderr, so `--json` output on stdout stays machine-readable.
"""

from __future__ import annotations

import argparse
import json
import sys

import numpy as np

from citydrive.ann.paper.dataset import RUN_STARTS, PaperSplit, paper_dataset
from citydrive.ann.paper.table import (
    PAPER_MODELS,
    STAT_NAMES,
    VALIDATION_FRACTION,
    ModelRun,
    ModelSpec,
    PaperTable,
    paper_table,
)
from citydrive.ann.paper.table5 import ROUNDING_RMS_KMH, table5_evidence
from citydrive.cars import load_cars
from citydrive.cli import ann_engine_command
from citydrive.cli.arguments import positive_int

STAT_LABELS = {
    "rms": "RMS km/h",
    "r2_paper": "R2 paper",
    "r2_determination": "R2 determ.",
    "mape": "MAPE %",
}
"""Column heads; "R2 paper" is the paper's absolute fraction of variance."""
STAT_FORMATS = {"rms": ".4f", "r2_paper": ".7f", "r2_determination": ".7f", "mape": ".4f"}
SPREAD_FORMATS = {"rms": ".4f", "r2_paper": ".1e", "r2_determination": ".1e", "mape": ".4f"}


def register(commands) -> None:
    """Add the `ann` subcommand group."""
    parser = commands.add_parser("ann", help="the paper's neural-network engine")
    actions = parser.add_subparsers(dest="ann_command", required=True, metavar="ACTION")

    table = actions.add_parser(
        "paper-table", help="train SCG6-8 and LM6-8 and print the paper's Table 3 beside ours"
    )
    _data_options(table)
    table.add_argument("--seeds", type=positive_int, default=3, help="seeds per net (default 3)")
    table.add_argument(
        "--epochs", type=positive_int, default=1000, help="maximum epochs per run (default 1000)"
    )
    table.add_argument(
        "--show", type=positive_int, default=100, help="print progress every N epochs (default 100)"
    )
    table.add_argument(
        "--whole-kmh",
        action="store_true",
        help="train and score against speeds rounded to whole km/h, as the paper's program shows",
    )
    table.add_argument(
        "--no-early-stopping",
        action="store_true",
        help="fit all 1874 training samples, no validation hold-out",
    )
    table.set_defaults(run=run_paper_table)

    dataset = actions.add_parser("dataset", help="the paper data set's ranges beside Table 5")
    _data_options(dataset)
    dataset.set_defaults(run=run_dataset)
    ann_engine_command.register(actions)


def _data_options(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--json", action="store_true", help="print JSON for machines")
    parser.add_argument(
        "--data-seed", type=int, default=0, help="seed of the train/test draw (default 0)"
    )
    parser.add_argument(
        "--start",
        choices=RUN_STARTS,
        default="chained",
        help="gears continue from the previous gear's speed (chained) or start from rest",
    )


def _split(args: argparse.Namespace) -> PaperSplit:
    return paper_dataset(np.random.default_rng(args.data_seed), start=args.start)


def _progress_printer(every: int):
    def progress_for(spec: ModelSpec, seed: int):
        parameter = "mu" if spec.algorithm == "lm" else "lambda"

        def progress(epoch: int, train: float, validation: float | None, value: float) -> None:
            if epoch % every == 0:
                val = "-" if validation is None else f"{validation:.3e}"
                print(
                    f"{spec.name} seed {seed}: epoch {epoch:5d}  train MSE {train:.3e}  "
                    f"validation MSE {val}  {parameter} {value:.1e}",
                    file=sys.stderr,
                    flush=True,
                )

        return progress

    return progress_for


def _print_run(run: ModelRun) -> None:
    print(
        f"{run.model} seed {run.seed}: {run.stop_reason} after {run.epochs} epochs "
        f"(best {run.best_epoch}) in {run.seconds:.2f} s; test RMS {run.test.rms:.4f} km/h, "
        f"MAPE {run.test.mape:.4f} %",
        file=sys.stderr,
        flush=True,
    )


def run_paper_table(args: argparse.Namespace) -> int:
    """Train the six nets and print Table 3."""
    split = _split(args)
    validation_fraction = 0.0 if args.no_early_stopping else VALIDATION_FRACTION
    table = paper_table(
        split,
        seeds=tuple(range(args.seeds)),
        epochs=args.epochs,
        models=PAPER_MODELS,
        progress_for=_progress_printer(args.show),
        on_run=_print_run,
        validation_fraction=validation_fraction,
        whole_kmh=args.whole_kmh,
    )
    if args.json:
        print(json.dumps(table_json(table, args), indent=2))
    else:
        print_table(table, args)
    return 130 if table.interrupted else 0


def _spread_json(spread) -> dict:
    return {"mean": spread.mean, "std": spread.std, "min": spread.low, "max": spread.high}


def table_json(table: PaperTable, args: argparse.Namespace) -> dict:
    """The result as the JSON object `--json` prints."""
    return {
        "settings": {
            "seeds": list(table.seeds),
            "epochs": table.epochs,
            "validation_fraction": table.validation_fraction,
            "start": args.start,
            "whole_kmh": args.whole_kmh,
            "data_seed": args.data_seed,
        },
        "interrupted": table.interrupted,
        "notes": table.notes,
        "models": {
            s.model: {
                "train": {k: _spread_json(v) for k, v in s.train.items()},
                "test": {k: _spread_json(v) for k, v in s.test.items()},
                "seconds": _spread_json(s.seconds),
                "epochs": _spread_json(s.epochs),
                "paper": {
                    part: dict(zip(("rms", "r2_paper", "mape"), values, strict=True))
                    for part, values in s.paper.items()
                },
            }
            for s in table.summaries
        },
        "runs": [
            {
                "model": r.model,
                "seed": r.seed,
                "train": r.train.as_dict(),
                "test": r.test.as_dict(),
                "seconds": r.seconds,
                "epochs": r.epochs,
                "best_epoch": r.best_epoch,
                "stop_reason": str(r.stop_reason),
            }
            for r in table.runs
        ],
        "published": {
            variant: [
                {
                    "reading": e.reading,
                    "train": e.train.as_dict(),
                    "test": e.test.as_dict(),
                    "all_rows": e.all_rows.as_dict(),
                    "output_range_kmh": list(e.output_range_kmh),
                }
                for e in evaluations
            ]
            for variant, evaluations in table.published.items()
        },
    }


def _cell(spread, key: str) -> str:
    return f"{spread.mean:{STAT_FORMATS[key]}}±{spread.std:{SPREAD_FORMATS[key]}}"


def print_table(table: PaperTable, args: argparse.Namespace) -> None:
    """Table 3 as text: ours (mean ± std over seeds) beside the paper's."""
    early = (
        f"validation {table.validation_fraction:.0%} of the training samples, max_fail 6"
        if table.validation_fraction
        else "no early stopping"
    )
    print(
        f"Table 3 re-measured: seeds {', '.join(map(str, table.seeds))}; up to {table.epochs} "
        f"epochs; {early}; data: {args.start} runs, data seed {args.data_seed}"
        + ("; targets in whole km/h" if args.whole_kmh else "")
    )
    heads = "".join(f"{STAT_LABELS[k]:>24}" for k in STAT_NAMES)
    print(f"{'net':<5} {'set':<5}{heads}   | paper: RMS  R2 (paper)  MAPE")
    for s in table.summaries:
        for part, spreads in (("train", s.train), ("test", s.test)):
            cells = "".join(f"{_cell(spreads[k], k):>24}" for k in STAT_NAMES)
            rms, r2, mape = s.paper[part]
            print(f"{s.model:<5} {part:<5}{cells}   | {rms:.6f} {r2:.6f} {mape:.6f}")
    print("Training time per run [s] (mean, min-max) and epochs (mean):")
    for s in table.summaries:
        print(
            f"  {s.model:<5} {s.seconds.mean:7.2f}  ({s.seconds.low:.2f}-{s.seconds.high:.2f})"
            f"  {s.epochs.mean:7.0f} epochs"
        )
    print(
        "Published LM-7 weights (Table 4, eq. 9), test / training set "
        "(RMS km/h, R2 paper, R2 determ., MAPE %):"
    )
    for variant, evaluations in table.published.items():
        for e in evaluations:
            parts = []
            for stats in (e.test, e.train):
                values = " ".join(f"{getattr(stats, k):{STAT_FORMATS[k]}}" for k in STAT_NAMES)
                parts.append(values)
            print(f"  AR, RR by {variant:<18} F_i {e.reading:<7} {parts[0]}  /  {parts[1]}")
    print(f"(RMS of rounding to whole km/h: {ROUNDING_RMS_KMH:.4f} km/h)")
    for note in table.notes:
        print(note)


def run_dataset(args: argparse.Namespace) -> int:
    """Print the data set's ranges beside Table 5 and what Table 5 implies."""
    split = _split(args)
    cars = load_cars()
    evidence = table5_evidence(cars)
    rows = split.all_rows.range_comparison()
    counts = {f"{car} {gear}": n for (car, gear), n in sorted(split.test_counts.items())}
    if args.json:
        print(
            json.dumps(
                {
                    "rows": len(split.all_rows),
                    "train": len(split.train),
                    "test": len(split.test),
                    "test_counts": counts,
                    "ranges": [vars(r) | {"inside": r.inside} for r in rows],
                    "table5_evidence": vars(evidence),
                },
                indent=2,
            )
        )
        return 0
    print(
        f"{len(split.all_rows)} rows ({args.start} runs); {len(split.train)} training, "
        f"{len(split.test)} test samples in {len(counts)} (car, gear) groups"
    )
    print(f"{'':<4} {'ours min':>10} {'ours max':>10} {'Table 5 min':>12} {'Table 5 max':>12}")
    for r in rows:
        mark = "" if r.inside else "  outside"
        print(
            f"{r.name:<4} {r.data_min:10.2f} {r.data_max:10.2f} {r.table5_min:12.2f} "
            f"{r.table5_max:12.2f}{mark}"
        )
    print("Test points per (car, gear): " + ", ".join(f"{k}: {n}" for k, n in counts.items()))
    car, gear, force = evidence.traction_max
    low_car, low_gear, low_force = evidence.traction_min_in_range
    print(
        f"Table 5's TF max is eq. 7 for the {car} in gear {gear} ({force:.2f} N), its min the "
        f"{low_car} in gear {low_gear} ({low_force:.2f} N)."
    )
    for name, reason in evidence.fourth_gears_outside.items():
        print(f"No 4th gear of the {name} in the paper's set: {reason}.")
    print(
        f"Eq. 6 reaches AR max at {evidence.speed_at_ar_max_kmh:.1f} km/h, eq. 5 RR max at "
        f"{evidence.speed_at_rr_max_kmh:.1f} km/h, Table 5's v max is 149 km/h."
    )
    weakest, speed = evidence.weakest_first_step
    print(
        f"RR min over the {weakest}'s first 0.1 s ({speed:.4f} m/s) gives c_r = "
        f"{evidence.rolling_coefficient:.3f} N s/m; then AR max gives c_a = "
        f"{evidence.drag_coefficient:.4f} N s2/m2 at {evidence.implied_speed_max_kmh:.2f} km/h; "
        f"c_r/c_a = {evidence.coefficient_ratio:.2f} m/s."
    )
    return 0
