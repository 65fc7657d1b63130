"""`citydrive report LESSON_DIR [--profile uk|tr] [--db PATH] [--no-html]`: the instructor's
report of a lesson, made again from its files at any time."""

from __future__ import annotations

import argparse
import sqlite3
import sys
from pathlib import Path

from citydrive.report import build_report
from citydrive.report.history_db import HistoryError
from citydrive.rules import verdict_title
from citydrive.rules.profile import profile_names


def register(commands) -> None:
    """Add the `report` subcommand."""
    parser = commands.add_parser(
        "report", help="make the report (report.json, report.html) of a lesson directory"
    )
    parser.add_argument("lesson_dir", type=Path, metavar="LESSON_DIR", help="a lesson's --out")
    parser.add_argument(
        "--profile", choices=profile_names(), help="marking scheme (default: the lesson's)"
    )
    parser.add_argument(
        "--db", type=Path, metavar="PATH", help="also record the lesson in this history database"
    )
    parser.add_argument("--no-html", action="store_true", help="write report.json only")
    parser.add_argument(
        "--rescore",
        action="store_true",
        help="judge the lesson again: run the rule book over its world log (under --profile)",
    )
    parser.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    """Build the report and print where it is and its verdict; 2 if the history database
    cannot take it (the report files are written first)."""
    try:
        report = build_report(
            args.lesson_dir,
            profile=args.profile,
            db=args.db,
            html=not args.no_html,
            rescore_log=args.rescore,
        )
    except (HistoryError, sqlite3.Error) as error:
        print(f"citydrive: error: history database {args.db}: {error}", file=sys.stderr)
        return 2
    document = report.document
    verdict = document["verdict"]
    state = "" if report.complete else " (INCOMPLETE: the log has no end)"
    print(f"lesson '{document['lesson']['name']}' of {document['candidate']}{state}")
    print(f"verdict ({document['profile']['name']}): {verdict_title(verdict)}, {verdict['reason']}")
    score = document["score"]["driving_score"]
    if score is not None:
        print(f"driving score {100 * score:.0f} / 100")
    for v in document["violations"]:
        print(f"  {v['number']:>3}  t={v['t_start']:7.1f} s  {v['severity']:<9} {v['message']}")
    print(f"report: {report.json_path}")
    if report.html_path is not None:
        print(f"report: {report.html_path}")
    if report.recorded is not None:
        what = "recorded" if report.recorded.inserted else "already recorded, brought up to date"
        print(f"history: {what} in {args.db}")
    return 0
