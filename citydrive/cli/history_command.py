"""`citydrive history CANDIDATE [--html FILE] [--db PATH] [--json]`: a candidate's lessons,
faults per km by category over time, and what improved."""

from __future__ import annotations

import argparse
import json
import sqlite3
import sys
from pathlib import Path

from citydrive.report import formatting
from citydrive.report.history import candidate_history, candidates
from citydrive.report.history_db import HistoryError, default_db_path
from citydrive.report.history_html import render_history


def register(commands) -> None:
    """Add the `history` subcommand."""
    parser = commands.add_parser("history", help="a candidate's lessons and progress")
    parser.add_argument("candidate", metavar="CANDIDATE", help="the candidate's name")
    parser.add_argument("--html", type=Path, metavar="FILE", help="also write an HTML page")
    parser.add_argument(
        "--db", type=Path, metavar="PATH", help=f"history database (default: {default_db_path()})"
    )
    parser.add_argument("--json", action="store_true", help="print JSON for machines")
    parser.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    """Print the candidate's history; 1 if the database or the candidate is not there, 2 if
    the database cannot be read."""
    db = args.db or default_db_path()
    if not db.is_file():
        print(f"citydrive: no history database at {db}", file=sys.stderr)
        return 1
    try:
        history = candidate_history(db, args.candidate)
        known = ", ".join(candidates(db)) or "none"
    except (HistoryError, sqlite3.Error) as error:
        print(f"citydrive: error: history database {db}: {error}", file=sys.stderr)
        return 2
    if not history.lessons:
        print(f"citydrive: no lessons of '{args.candidate}' (candidates: {known})", file=sys.stderr)
        return 1
    if args.html is not None:
        args.html.parent.mkdir(parents=True, exist_ok=True)
        args.html.write_text(render_history(history), encoding="utf-8")
    if args.json:
        print(json.dumps(history.to_dict(), indent=2))
        return 0
    print(f"{history.candidate}: {len(history.lessons)} lesson(s)")
    print(f"{'date':<26} {'lesson':<36} {'verdict':<25} {'distance':>9} {'faults':>6}")
    for e in history.lessons:
        verdict = e.verdict_title + ("" if e.complete else "*")
        print(
            f"{e.date:<26} {e.name[:36]:<36} {verdict:<25} "
            f"{formatting.km(e.distance_m):>9} {e.faults:>6}"
        )
    for t in history.trends:
        earlier = "-" if t.earlier_per_km is None else f"{t.earlier_per_km:.2f}"
        recent = "-" if t.recent_per_km is None else f"{t.recent_per_km:.2f}"
        print(f"  {t.category:<32} faults/km {earlier:>6} -> {recent:>6}  {t.change}")
    if args.html is not None:
        print(f"history page: {args.html}")
    return 0
