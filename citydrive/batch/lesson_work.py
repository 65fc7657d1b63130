"""Running one batch lesson (inside its own process): the lesson with its report, read back
into the row's outcome fields. Never raises for a lesson that fails: its row says why."""

from __future__ import annotations

import json
import shutil
import time
import traceback
from collections import Counter
from dataclasses import replace
from pathlib import Path
from typing import Any

import numpy as np

from citydrive.batch.rows import empty_outcome
from citydrive.lesson.loop import run_lesson
from citydrive.lesson.spec import LessonSpec
from citydrive.report import ReportListener
from citydrive.report.build import REPORT_HTML
from citydrive.rules import verdict_title
from citydrive.world import CityError, RoadGeometry

ROUTE_SHARES = (1.0, 0.75, 0.5, 1 / 3, 1 / 6)
"""A lesson made on a network too small for its route drives the longest of these shares of
it that the network has [-]."""
FAULT_FIELDS = ("rule", "severity", "t_start", "t_end", "x", "y", "edge")
"""What the results keep of each violation."""


def outcome_fields(out_dir: Path) -> dict[str, Any]:
    """A row's outcome fields read from a lesson folder's files (`summary.json`,
    `violations.json`)."""
    summary = json.loads((out_dir / "summary.json").read_text(encoding="utf-8"))
    judged = json.loads((out_dir / "violations.json").read_text(encoding="utf-8"))
    return judged_outcome(summary, judged["violations"], judged["verdict"])


def judged_outcome(summary: dict, violations: list[dict], verdict: dict) -> dict[str, Any]:
    """A row's outcome fields from a lesson's summary, its violations and its verdict (as
    `summary.json` and `violations.json` have them)."""
    row = empty_outcome(None)
    row.update(
        distance_m=summary["distance_m"],
        simulated_s=summary["simulated_seconds"],
        completed=summary["completed"],
        reason=summary["reason"],
        violations=len(violations),
        rules=dict(sorted(Counter(v["rule"] for v in violations).items())),
        faults=[{k: v.get(k) for k in FAULT_FIELDS} for v in violations],
        verdict=verdict_title(verdict),
    )
    return row


def fit_route(spec: LessonSpec) -> LessonSpec:
    """A lesson made on a network with the longest share (`ROUTE_SHARES`) of its route
    length that the network has a route of, drawn as the lesson draws it (same seed)."""
    if spec.route_length is None:
        return spec
    geometry = RoadGeometry.load(spec.network)
    for share in ROUTE_SHARES:
        length = spec.route_length * share
        try:
            geometry.route_of_length(length, np.random.default_rng(spec.seed))
        except (CityError, ValueError) as why:
            no_route = why
            continue
        return replace(spec, route_length=length)
    raise no_route


def run_lesson_task(spec: LessonSpec, out_dir: Path) -> dict[str, Any]:
    """Run `spec` into `out_dir` (emptied first) with its report; the row's outcome fields,
    `report` the report page's name in `out_dir`, `wall_s` the lesson's own time [s]."""
    started = time.perf_counter()
    try:
        shutil.rmtree(out_dir, ignore_errors=True)
        reporter = ReportListener(say=lambda line: None)
        run_lesson(fit_route(spec), out_dir, listeners=[reporter])
        row = outcome_fields(out_dir)
        if reporter.error is not None:
            row["error"] = f"the report could not be made: {reporter.error}"
        elif (out_dir / REPORT_HTML).is_file():
            row["report"] = REPORT_HTML
    except Exception as error:
        row = empty_outcome(error_text(error))
    row["wall_s"] = time.perf_counter() - started
    return row


def error_text(error: BaseException) -> str:
    """``Type: message (file.py:line)`` of an exception, on one line."""
    where = traceback.extract_tb(error.__traceback__)
    place = f" ({Path(where[-1].filename).name}:{where[-1].lineno})" if where else ""
    return " ".join(f"{type(error).__name__}: {error}{place}".split())
