"""The report's content (`report.json`) from a lesson directory's files and a profile.

Everything comes from the files, so the same files give the same document, byte for byte:
no wall clock, no absolute path that is not already in the log.
"""

from __future__ import annotations

import dataclasses
from pathlib import Path
from typing import Any

from citydrive.lesson.place_names import place_names
from citydrive.report import formatting
from citydrive.report.advice import advice
from citydrive.report.network import route_edge_lengths
from citydrive.report.schema import SCHEMA_ID, SCHEMA_VERSION
from citydrive.report.scoring import (
    Scored,
    categories,
    category_grid,
    driving_score,
    score_violations,
    verdict_of,
)
from citydrive.report.source import LessonSource
from citydrive.report.trace import Trace, route_progress
from citydrive.rules import Profile, Violation, load_profile
from citydrive.rules.places import PlaceNames
from citydrive.world.geometry import RoadGeometry

UNKNOWN_CANDIDATE = "unknown"
"""The candidate of a lesson that names none."""
_VIOLATION_FIELDS = tuple(f.name for f in dataclasses.fields(Violation))


def lesson_violations(source: LessonSource) -> tuple[list[Violation], str]:
    """The lesson's violations and where they came from.

    `violations.json` when it is there (it also holds the windows the loop closed at the
    end); otherwise the violation events of the log, which a killed lesson still has up to
    its last second.
    """
    listed = (source.violations_file or {}).get("violations")
    if isinstance(listed, list):
        found, origin = listed, "violations.json"
    else:
        found = [
            event
            for tick in source.record.ticks
            for event in tick.get("events", ())
            if event.get("type") == "violation"
        ]
        origin = "log"
    violations = [
        Violation(
            **{
                **{k: item.get(k) for k in _VIOLATION_FIELDS},
                "context": item.get("context") or {},
                "message": item.get("message") or "",
            }
        )
        for item in found
    ]
    violations.sort(key=lambda v: (v.t_start, v.rule))
    return violations, origin


def _recorded_profile(source: LessonSource) -> Profile | None:
    """The profile the lesson's faults were recorded under, None if unknown."""
    name = lesson_profile_name(source)
    try:
        return load_profile(name) if name else None
    except ValueError:
        return None


def lesson_profile_name(source: LessonSource) -> str | None:
    """The profile the lesson ran under, as its files record it."""
    return source.lesson.get("profile") or (source.violations_file or {}).get("profile")


def candidate_of(source: LessonSource) -> str:
    """The candidate's name from lesson.json, summary.json or the log; else 'unknown'."""
    for document in (source.lesson, source.summary or {}, source.record.header.get("lesson", {})):
        name = document.get("candidate")
        if isinstance(name, str) and name.strip():
            return name.strip()
    return UNKNOWN_CANDIDATE


def build_document(
    source: LessonSource,
    profile: Profile,
    trace: Trace,
    geometry: RoadGeometry | None,
    rescored: list[Violation] | None = None,
) -> tuple[dict[str, Any], list[Scored]]:
    """The report.json document and the scored violations it lists: the recorded ones, or
    `rescored` (the rule book run again over the world log)."""
    header, end, summary = source.record.header, source.record.end, source.summary or {}
    lesson = source.lesson
    if rescored is None:
        violations, origin = lesson_violations(source)
    else:
        violations, origin = sorted(rescored, key=lambda v: (v.t_start, v.rule)), "rescore"
    recorded_under = profile if origin == "rescore" else _recorded_profile(source)
    scored = score_violations(violations, profile, recorded_under)
    route = list(lesson.get("route_edges") or header.get("route_edges") or [])
    planned = lesson.get("duration_s")

    if end is not None:
        completed, reason, duration = bool(end.get("completed")), str(end.get("reason")), end["t"]
    else:
        completed, duration = False, trace.duration
        reason = (
            f"the log stops at t = {trace.duration:.1f} s with no end line: "
            "the lesson was killed or crashed"
        )
    lengths = route_edge_lengths(geometry, route)
    progress = route_progress(trace, route, lengths)
    route_length = sum(lengths.values()) if progress is not None else None
    route_completion = None
    if progress is not None and route_length:
        start, reached = progress
        share = (reached - start) / (route_length - start) if route_length > start else 1.0
        route_completion = 1.0 if completed and planned is None else max(share, 0.0)
    completion = 1.0 if completed else route_completion
    verdict = verdict_of(scored, profile, completed)
    distance = summary.get("distance_m", round(trace.total_distance, 2))
    names = place_names(geometry, route) if geometry is not None and route else PlaceNames()
    network = str(lesson.get("network", ""))

    document = {
        "schema": SCHEMA_ID,
        "schema_version": SCHEMA_VERSION,
        "lesson_id": source.lesson_id,
        "candidate": candidate_of(source),
        "lesson": {
            "name": str(lesson.get("name") or summary.get("lesson") or "unnamed lesson"),
            "network": network,
            "network_name": Path(network).name,
            "route_edges": route,
            "driver": lesson.get("driver"),
            "misbehave": list(lesson.get("misbehave") or []),
            "planned_duration_s": planned,
            "traffic_vph": (lesson.get("traffic") or {}).get("vehicles_per_hour"),
            "set_pieces": list(lesson.get("set_pieces") or []),
        },
        "car": str(header.get("car") or lesson.get("car") or ""),
        "engine": str(header.get("engine") or lesson.get("engine") or ""),
        "gearbox": lesson.get("gearbox"),
        "seed": lesson.get("seed", summary.get("seed")),
        "started_at": summary.get("started_at"),
        "duration_s": round(float(duration), 3),
        "distance_m": round(float(distance), 2),
        "route_length_m": None if route_length is None else round(route_length, 2),
        "route_completion": None if route_completion is None else round(route_completion, 4),
        "complete": end is not None,
        "completed": completed,
        "end_reason": reason,
        "log": {
            "file": "lesson.jsonl",
            "sha256": source.log_sha256,
            "ticks": len(trace),
            "has_end": end is not None,
            "torn_last_line": source.torn_last_line,
            "summary_file": source.summary is not None,
            "violations_file": source.violations_file is not None,
            "violations_from": origin,
        },
        "profile": {
            "name": profile.name,
            "title": profile.title,
            "scheme": profile.scheme,
            "limits": dict(profile.limits),
            "lesson_profile": lesson_profile_name(source),
        },
        "verdict": verdict.to_dict(),
        "score": driving_score(scored, completion, verdict.assessed),
        "categories": category_grid(scored, profile),
        "violations": [
            _violation(n, s, source, trace, names) for n, s in enumerate(scored, start=1)
        ],
        "advice": advice(scored, categories(profile)),
        "instructor": instructor_entries(source),
    }
    return document, scored


def instructor_entries(source: LessonSource) -> list[dict[str, Any]]:
    """The instructor's messages to the candidate and notes, in order, with their time [s];
    those sent after the last tick are in the log's end record."""
    record = source.record
    timed = [(tick.get("t", 0.0), tick.get("events", ())) for tick in record.ticks]
    if record.end is not None:
        timed.append((record.end.get("t", 0.0), record.end.get("events", ())))
    return [
        {
            "t": float(t),
            "from": str(event.get("from", "")),
            "text": str(event.get("text", "")),
            "note": event["type"] == "note",
        }
        for t, events in timed
        for event in events
        if event.get("type") in ("message", "note")
    ]


def _violation(
    number: int, scored: Scored, source: LessonSource, trace: Trace, names: PlaceNames
) -> dict[str, Any]:
    v = scored.violation
    into = trace.distance_at(v.t_start)
    where = names.place(v.edge) if v.edge else "off the road"
    item = {
        "number": number,
        "rule": v.rule,
        "severity": v.severity,
        "category": scored.category,
        "mark": scored.mark,
        "t_start": v.t_start,
        "t_end": v.t_end,
        "x": v.x,
        "y": v.y,
        "edge": v.edge,
        "lane": v.lane,
        "distance_m": round(into, 1),
        "place": f"{where}, {into / 1000.0:.2f} km into the lesson",
        "measured": v.measured,
        "threshold": v.threshold,
        "unit": str(v.context.get("unit", "")),
        "context": v.context,
        "message": v.message,
        "penalty": scored.penalty,
        "picture": source.picture_for(v.rule, v.t_start, v.t_end),
    }
    item["evidence"] = formatting.evidence(item)
    return item
