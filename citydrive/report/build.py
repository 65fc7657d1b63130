"""`build_report`: a lesson directory -> `report.json` (and `report.html`), optionally
recorded in the history database."""

from __future__ import annotations

import json
import os
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from citydrive.cars import load_car
from citydrive.report.document import build_document, lesson_profile_name
from citydrive.report.history_db import RecordResult, record_lesson
from citydrive.report.network import load_geometry
from citydrive.report.plots import MapMarker, engine_figure, map_figure, speed_figure
from citydrive.report.report_html import Figures, render_report
from citydrive.report.rescore import rescore
from citydrive.report.source import read_lesson_dir
from citydrive.report.spots import others_at, spot_figure, worst_moment
from citydrive.report.trace import Trace
from citydrive.rules import Profile, load_profile

REPORT_JSON = "report.json"
REPORT_HTML = "report.html"
DEFAULT_PROFILE = "uk"
"""The profile of a lesson whose files name none."""


@dataclass(frozen=True)
class Report:
    """A lesson report as written."""

    document: dict[str, Any]
    """The content of report.json (see `citydrive/report/SCHEMA.md`)."""
    directory: Path
    """The lesson directory it was made from and written to."""
    json_path: Path
    html_path: Path | None
    """None when made without HTML."""
    markers: tuple[MapMarker, ...] = ()
    """The violation markers as drawn on the map, in data coordinates [m]."""
    map_bounds: tuple[float, float, float, float] | None = None
    """The part of the world the map shows (x min, y min, x max, y max) [m]."""
    recorded: RecordResult | None = None
    """How it went into the history database, if it did."""

    @property
    def complete(self) -> bool:
        """True if the lesson's log has its end line."""
        return bool(self.document["complete"])

    @property
    def passed(self) -> bool:
        """The verdict under the report's profile."""
        return bool(self.document["verdict"]["passed"])

    @property
    def violations(self) -> list[dict[str, Any]]:
        """The report's violations, numbered from 1 as on the map."""
        return self.document["violations"]


def report_bytes(document: dict[str, Any]) -> bytes:
    """report.json's exact bytes: indented, keys in the schema's order, final newline."""
    text = json.dumps(document, indent=2, ensure_ascii=False, allow_nan=False)
    return (text + "\n").encode("utf-8")


def _write_atomic(path: Path, data: bytes) -> None:
    """Write through a temporary file and a rename, so a reader never sees half a file."""
    partial = path.with_name(f".{path.name}.{os.getpid()}.partial")
    partial.write_bytes(data)
    os.replace(partial, path)


def _spots(source, trace: Trace, document: dict, geometry) -> dict[int, bytes]:
    """The close map of each fault (`report.spots`)."""
    violations = document["violations"]
    if not violations or len(trace) == 0:
        return {}
    moments = [worst_moment(v) for v in violations]
    others = others_at(source.directory, moments)
    size = _car_size(document["car"])
    return {
        v["number"]: spot_figure(trace, v, geometry, others[m], size)
        for v, m in zip(violations, moments, strict=True)
    }


def _car_size(name: str) -> tuple[float, float]:
    """(length, width) of the lesson's car [m]; a compact car's if its file is gone."""
    try:
        car = load_car(name)
    except ValueError:
        return 4.4, 1.7
    return car.length, car.width


def build_report(
    lesson_dir: str | Path,
    profile: str | Path | Profile | None = None,
    db: str | Path | None = None,
    html: bool = True,
    rescore_log: bool = False,
) -> Report:
    """Make the report of the lesson in `lesson_dir` from its files alone.

    Args:
        lesson_dir: a lesson directory (at least `lesson.jsonl`; a killed lesson's log works).
        profile: the marking scheme (name, profile file or `Profile`); by default the one the
            lesson ran under.
        db: a history database to record the lesson in.
        html: also write `report.html`.
        rescore_log: judge the lesson again: run the rule book of `profile` over its world
            log (`report.rescore`) instead of taking the violations it recorded.

    Writes `report.json` (and `report.html`) into `lesson_dir`; the same files and profile
    give the same bytes.
    """
    source = read_lesson_dir(lesson_dir)
    if not isinstance(profile, Profile):
        profile = load_profile(profile or lesson_profile_name(source) or DEFAULT_PROFILE)
    trace = Trace.from_ticks(source.record.ticks, source.step)
    geometry = load_geometry(source.lesson.get("network"))
    rescored = rescore(source, profile) if rescore_log else None
    document, _ = build_document(source, profile, trace, geometry, rescored)
    json_path = source.directory / REPORT_JSON
    _write_atomic(json_path, report_bytes(document))
    html_path = None
    markers: tuple[MapMarker, ...] = ()
    bounds = None
    if html:
        drawn = map_figure(trace, document["violations"], geometry)
        markers, bounds = drawn.markers, drawn.bounds
        figures = Figures(
            drawn.png,
            speed_figure(trace, document["violations"]),
            engine_figure(trace),
            _spots(source, trace, document, geometry),
        )
        html_path = source.directory / REPORT_HTML
        page = render_report(document, figures, source.directory)
        _write_atomic(html_path, page.encode("utf-8"))
    recorded = record_lesson(db, document) if db is not None else None
    return Report(document, source.directory, json_path, html_path, markers, bounds, recorded)
