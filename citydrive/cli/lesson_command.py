"""`citydrive lesson list|run`: the lessons there are, and running one."""

from __future__ import annotations

import argparse
import json
import sys
from datetime import UTC, datetime
from pathlib import Path

from citydrive.cli.arguments import driver_name, misbehaviour_knob, positive_number
from citydrive.cli.interactive import KEYBOARD, NoDisplayError, run_interactive_lesson
from citydrive.cli.server_commands import add_serve_arguments, lesson_speed, start_serving
from citydrive.drivers.profile_files import find_profile
from citydrive.lesson.catalogue import find_lesson, lesson_files
from citydrive.lesson.engines import ENGINE_NAMES
from citydrive.lesson.log import LOG_NAME
from citydrive.lesson.loop import LessonOutcome, run_lesson
from citydrive.lesson.spec import MISBEHAVIOURS, LessonSpec, load_lesson, spot_lesson
from citydrive.report import ReportListener, default_db_path
from citydrive.rules import verdict_title
from citydrive.viewer.cameras import CAMERA_KEY_NAME, CAMERA_NAMES
from citydrive.viewer.listener import ViewerListener


def register(commands) -> None:
    """Add the `lesson` subcommand and its own subcommands."""
    lesson = commands.add_parser("lesson", help="list or run lessons")
    actions = lesson.add_subparsers(dest="action", required=True, metavar="ACTION")
    listing = actions.add_parser("list", help="the shipped lessons")
    listing.add_argument("--json", action="store_true")
    listing.set_defaults(run=run_list)

    run = actions.add_parser("run", help="run a lesson (headless with the autopilot by default)")
    run.add_argument("lesson", nargs="?", help="lesson name (see `lesson list`) or YAML path")
    run.add_argument("--driver", type=driver_name, help="autopilot or script:FILE")
    run.add_argument("--car", help="car name or YAML path")
    run.add_argument("--engine", choices=ENGINE_NAMES)
    run.add_argument("--gearbox", choices=("manual", "automatic"))
    run.add_argument(
        "--seed", type=int, help="seed of SUMO, of the background traffic and of every random draw"
    )
    run.add_argument(
        "--duration",
        type=positive_number("seconds"),
        help="longest lesson [s]; default: to the route's end",
    )
    run.add_argument(
        "--headless", action="store_true", help="no window: the lesson's driver drives"
    )
    run.add_argument(
        "--device",
        help="input device profile (see `citydrive joystick list`), a YAML file, or keyboard",
    )
    run.add_argument(
        "--camera",
        choices=CAMERA_NAMES,
        default="chase",
        help=f"the window's camera to start with (default chase; {CAMERA_KEY_NAME} switches)",
    )
    run.add_argument("--out", type=Path, help="directory for the log and summary")
    run.add_argument(
        "--force", action="store_true", help="let --out replace an earlier lesson's files"
    )
    run.add_argument("--network", type=Path, help="make a lesson on the spot on this .net.xml")
    run.add_argument(
        "--route-km",
        type=positive_number("km"),
        default=2.0,
        help="route length with --network [km]",
    )
    run.add_argument(
        "--misbehave",
        action="append",
        type=misbehaviour_knob,
        default=[],
        metavar="KNOB",
        help=f"make the autopilot commit a fault: {', '.join(MISBEHAVIOURS)} (repeatable)",
    )
    add_serve_arguments(run)
    run.add_argument(
        "--candidate",
        help="the candidate's name, for the report; records the lesson in the history",
    )
    run.add_argument("--db", type=Path, help="history database (default: the user's data folder)")
    run.add_argument(
        "--no-history", action="store_true", help="do not record the lesson, even with --candidate"
    )
    run.set_defaults(run=run_lesson_command)


def run_list(args: argparse.Namespace) -> int:
    """Print the shipped lessons."""
    rows = []
    for name, path in lesson_files().items():
        spec = load_lesson(path)
        rows.append(
            {"name": name, "title": spec.name, "network": spec.network.name, "file": str(path)}
        )
    if args.json:
        print(json.dumps(rows, indent=2))
    else:
        for row in rows:
            print(f"{row['name']:<20} {row['title']:<40} {row['network']}")
    return 0


def lesson_from_args(args: argparse.Namespace) -> LessonSpec:
    """The lesson to run, with the command line's overrides."""
    if args.network is not None:
        if not args.network.is_file():
            raise ValueError(f"{args.network}: expected an existing SUMO network file")
        spec = spot_lesson(args.network, args.route_km * 1000.0)
    else:
        spec = find_lesson(args.lesson)
    return spec.with_overrides(
        driver=args.driver,
        car=args.car,
        engine=args.engine,
        gearbox=args.gearbox,
        seed=args.seed,
        traffic_seed=args.seed,
        duration=args.duration,
        misbehave=tuple(spec.misbehave) + tuple(args.misbehave) if args.misbehave else None,
        candidate=args.candidate,
    )


def run_lesson_command(args: argparse.Namespace) -> int:
    """Run one lesson, in a window with a wheel when there is a display (unless --headless or
    a --driver is given), headless with the lesson's driver otherwise; say where its files
    are."""
    spec = lesson_from_args(args)
    stamp = datetime.now(UTC).strftime("%Y%m%dT%H%M%S")
    out = args.out or Path("lesson-out") / f"{Path(str(spec.source or spec.network)).stem}-{stamp}"
    if (out / LOG_NAME).exists() and not args.force:
        raise ValueError(f"{out} already holds a lesson: give another --out, or --force")
    if args.device is not None:
        if args.headless:
            raise ValueError("--device drives in a window: it cannot go with --headless")
        if args.device != KEYBOARD:
            find_profile(args.device)  # an unknown one is refused, naming the profiles
    print(
        f"lesson '{spec.name}': car {spec.car}, engine {spec.engine}, seed {spec.seed}", flush=True
    )
    db = None
    if args.candidate and not args.no_history:
        db = args.db or default_db_path()
    elif not args.no_history:
        print("not recorded in the history: give --candidate NAME to record the lesson")
    reporter = ReportListener(db=db, say=lambda line: print(line, file=sys.stderr))
    # The server takes the lesson's control when the lesson starts (LessonInfo.control).
    server = start_serving(args, None)
    listeners = [reporter] if server is None else [server, reporter]
    try:
        outcome = _drive(spec, out, args, listeners)
    finally:
        if server is not None:
            server.stop()
    print(
        f"ended after {outcome.simulated_seconds:.1f} s and {outcome.distance:.0f} m: "
        f"{outcome.reason}"
    )
    verdict = json.loads((outcome.out_dir / "violations.json").read_text())["verdict"]
    print(f"verdict ({spec.profile}): {verdict_title(verdict)}, {verdict['reason']}")
    print(f"log, lesson, summary, violations and report in {outcome.out_dir}")
    if reporter.error is not None:
        return 1
    if reporter.report is not None and reporter.report.recorded is not None:
        print(f"recorded in the history of {spec.candidate} in {db}")
    return 0 if outcome.completed or outcome.timed_out else 1


def _drive(spec, out: Path, args: argparse.Namespace, listeners: list) -> LessonOutcome:
    """Run the lesson with a person at the wheel when there can be one, else headless."""
    say = lambda line: print(line, flush=True)  # noqa: E731
    if not args.headless and args.driver is None:
        try:
            return run_interactive_lesson(
                spec.with_overrides(driver=f"person:{args.device or 'auto'}"),
                out,
                device_profile=args.device,
                progress=say,
                warn=say,
                extra_listeners=listeners,
                speed=args.speed or 1.0,
                camera=args.camera,
            )
        except NoDisplayError as error:
            if args.device is not None:
                raise ValueError(f"--device {args.device}: {error}") from None
            print(f"{error}: running headless with the {spec.driver}", file=sys.stderr)
    # offscreen: no window, only the pictures of the faults for the report
    pictures = ViewerListener(out)
    return run_lesson(
        spec,
        out,
        progress=say,
        warn=say,
        listeners=[pictures, *listeners],
        speed=lesson_speed(args),
    )
