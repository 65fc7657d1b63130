"""`citydrive batch`: many lessons, each in its own process, on a local process pool or a
Ray cluster, into one folder with `results.sqlite` and `summary.html`; or the rule book run
again over recorded lessons (`--rescore`)."""

from __future__ import annotations

import argparse
import sys
from dataclasses import replace
from pathlib import Path
from typing import Any

from citydrive.batch.executor import ProcessPool, default_workers
from citydrive.batch.rescore_work import rescore_tasks
from citydrive.batch.runner import run_batch
from citydrive.batch.spec import (
    NO_KNOB,
    BatchBlock,
    BatchFileError,
    BatchSpec,
    load_batch,
    parse_batch,
)
from citydrive.batch.tasks import expand
from citydrive.cli.arguments import positive_int, positive_number
from citydrive.rules.profile import profile_names

AXIS_FLAGS = ("lessons", "networks", "seeds", "cars", "engines", "gearboxes", "misbehave")
"""Flags that give a batch's axes (instead of a batch file)."""
KNOB_JOIN = "+"
"""Joins the knobs of one --misbehave variant."""
COMMAND_LINE = "command line"
"""Where the flags' batch comes from, in its errors before they are named by flag."""
INTERRUPTED = 130
"""Exit status after Ctrl-C (128 + SIGINT)."""


def _names(text: str) -> list[str]:
    return [name.strip() for name in text.split(",") if name.strip()]


def _seeds(text: str) -> list[int]:
    try:
        return [int(seed) for seed in _names(text)]
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected whole numbers a,b,c, got {text!r}") from None


def register(commands) -> None:
    """Add the `batch` subcommand."""
    parser = commands.add_parser(
        "batch",
        help="run many lessons (lessons x networks x seeds x cars x ...) or re-score recorded ones",
        description="Run a batch of lessons, each in its own process, into OUT: "
        "OUT/results.sqlite (one row per lesson), OUT/summary.html, OUT/lessons/*/. "
        "Running the same batch into the same OUT again skips the lessons already done.",
    )
    parser.add_argument("batch_file", nargs="?", type=Path, help="a YAML batch file")
    parser.add_argument("--out", type=Path, required=True, help="the batch's folder")
    axes = parser.add_argument_group("axes (instead of a batch file)")
    axes.add_argument("--lessons", type=_names, help="lesson names or YAML paths, a,b")
    axes.add_argument("--networks", type=_names, help=".net.xml paths or zoo:NAME, a,b")
    axes.add_argument("--seeds", type=_seeds, help="seeds, 1,2,3")
    axes.add_argument("--cars", type=_names, help="car names, civic,focus")
    axes.add_argument("--engines", type=_names, help="engines, ann,physics")
    axes.add_argument("--gearboxes", type=_names, help="manual,automatic")
    axes.add_argument(
        "--misbehave",
        action="append",
        metavar="VARIANT",
        help=f"a knob variant: a knob, knobs joined by '{KNOB_JOIN}', or '{NO_KNOB}' (repeatable)",
    )
    shared = parser.add_argument_group("settings of every lesson")
    shared.add_argument("--duration", type=positive_number("seconds"), help="longest lesson [s]")
    shared.add_argument("--profile", choices=profile_names(), help="marking scheme")
    shared.add_argument("--traffic-vph", type=float, help="background traffic [vehicles/h]")
    shared.add_argument("--route-km", type=positive_number("km"), help="route on a network [km]")
    shared.add_argument("--net-seed", type=int, help="seed the zoo networks are built with")
    how = parser.add_argument_group("how")
    how.add_argument(
        "--workers",
        type=positive_int,
        help=f"lessons at once on this machine (default: its cores, {default_workers()})",
    )
    how.add_argument(
        "--ray", metavar="ADDRESS", help="run on a Ray cluster at ADDRESS ('local': start one here)"
    )
    how.add_argument(
        "--rescore",
        nargs="+",
        type=Path,
        metavar="FOLDER",
        help="judge recorded lessons again (lesson folders, or folders of them) under --profile",
    )
    parser.set_defaults(run=run)


def batch_from_args(args: argparse.Namespace) -> BatchSpec:
    """The batch of a batch file, or of the axis flags (checked as a batch file is)."""
    given = [flag for flag in AXIS_FLAGS if getattr(args, flag) is not None]
    settings = {
        "duration_s": args.duration,
        "profile": args.profile,
        "traffic_vph": args.traffic_vph,
        "route_km": args.route_km,
        "net_seed": args.net_seed,
    }
    settings = {key: value for key, value in settings.items() if value is not None}
    if args.batch_file is not None:
        if given:
            flags = ", ".join(f"--{flag}" for flag in given)
            raise ValueError(f"{args.batch_file} gives the axes: {flags} cannot go with it")
        batch = load_batch(args.batch_file)
        if not settings:
            return batch
        # The command line's settings win over every block's.
        return BatchSpec(batch.name, tuple(_with(b, settings) for b in batch.blocks), batch.source)
    if not given:
        raise ValueError("give a batch file, or --lessons or --networks (see --help)")
    document: dict[str, Any] = {f: getattr(args, f) for f in given if f != "misbehave"}
    if args.misbehave is not None:
        document["misbehave"] = [variant.split(KNOB_JOIN) for variant in args.misbehave]
        document["misbehave"] = [NO_KNOB if v == [NO_KNOB] else v for v in document["misbehave"]]
    try:
        return parse_batch({"name": "Batch", **document, **settings}, Path(COMMAND_LINE))
    except BatchFileError as error:
        flag = "--duration" if error.key == "duration_s" else f"--{error.key.replace('_', '-')}"
        raise ValueError(str(error).replace(f"{COMMAND_LINE}: key '{error.key}'", flag)) from None


def _with(block: BatchBlock, settings: dict[str, Any]) -> BatchBlock:
    names = {"duration_s": "duration"}
    return replace(block, **{names.get(key, key): value for key, value in settings.items()})


def run(args: argparse.Namespace) -> int:
    """Run the batch; 0 when every lesson ran, 1 when some failed, 130 after Ctrl-C."""
    if args.ray is not None and args.workers is not None:
        raise ValueError("--workers is for the local pool: Ray runs a lesson per CPU")
    out = args.out.resolve()
    if args.rescore is not None:
        given = [f"--{flag}" for flag in AXIS_FLAGS if getattr(args, flag) is not None]
        if args.batch_file is not None or given:
            what = ", ".join(given or [str(args.batch_file)])
            raise ValueError(f"--rescore judges recorded lessons again: {what} cannot go with it")
        tasks, title = rescore_tasks(args.rescore, args.profile, out), "Re-scored lessons"
    else:
        batch = batch_from_args(args)
        tasks, title = expand(batch, out), batch.name
    if args.ray is not None:
        from citydrive.batch.ray_executor import RayExecutor

        executor = RayExecutor(args.ray)
        where = f"Ray ({executor.workers} CPUs)"
    else:
        executor = ProcessPool(args.workers)
        where = f"{executor.workers} local workers"
    print(f"batch '{title}': {len(tasks)} lessons on {where}, into {out}", flush=True)
    result = run_batch(tasks, out, executor, title=title)
    print(
        f"{result.ran} run ({result.failed} failed), {result.skipped} already done; "
        f"results {result.results}, summary {result.summary}"
    )
    if result.interrupted:
        print(
            "stopped by Ctrl-C: the finished lessons are kept, run again to go on", file=sys.stderr
        )
        return INTERRUPTED
    return 1 if result.failed else 0
