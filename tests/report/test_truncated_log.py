"""A lesson that was killed: no end line, a torn last line, no summary or violations file.
It still gives a report, marked incomplete, with the faults logged up to then."""

from __future__ import annotations

import json

from citydrive.report import build_report, validate


def _cut_log(lesson_dir, after_t: float) -> None:
    """Keep the log up to the tick at `after_t` [s] and half of the next line."""
    log = lesson_dir / "lesson.jsonl"
    lines = log.read_bytes().splitlines(keepends=True)
    keep = [i for i, line in enumerate(lines) if json.loads(line).get("t", 0.0) <= after_t]
    cut = lines[: keep[-1] + 1]
    torn = lines[keep[-1] + 1]
    log.write_bytes(b"".join(cut) + torn[: len(torn) // 2])


def test_killed_lesson_is_reported_incomplete(lesson_copy):
    for name in ("summary.json", "violations.json"):
        (lesson_copy / name).unlink()
    _cut_log(lesson_copy, after_t=85.0)  # after the speeding window, before the turn at J2
    report = build_report(lesson_copy)
    document = report.document
    assert validate(document) == []
    assert not report.complete and document["completed"] is False
    assert "no end line" in document["end_reason"]
    assert document["log"] == {
        **document["log"],
        "has_end": False,
        "torn_last_line": True,
        "summary_file": False,
        "violations_file": False,
        "violations_from": "log",
    }
    assert document["duration_s"] == 85.0
    assert document["started_at"] is None
    assert [v["rule"] for v in document["violations"]] == ["speeding"]
    assert document["verdict"]["passed"] is False and document["verdict"]["assessed"] is False
    assert document["score"]["driving_score"] is None
    assert 0.0 < document["score"]["completion"] < 1.0
    assert document["score"]["completion"] == document["route_completion"]
    html = report.html_path.read_text()
    assert "Incomplete, not assessed" in html and "driving score" not in html
    assert "Incomplete lesson" in html and '<tr id="fault-1" data-rule="speeding">' in html
    assert [(m.x, m.y) for m in report.markers] == [(v["x"], v["y"]) for v in report.violations]


def test_killed_lesson_without_lesson_json_uses_the_log_header(lesson_copy):
    for name in ("summary.json", "violations.json", "lesson.json"):
        (lesson_copy / name).unlink()
    _cut_log(lesson_copy, after_t=100.0)
    document = build_report(lesson_copy, html=False).document
    assert validate(document) == []
    assert document["lesson"]["name"] == "First drive in the 30 and 50 zones"
    assert document["lesson"]["route_edges"][0] == "J4_J1"
    assert [v["rule"] for v in document["violations"]] == ["speeding", "indicator"]
    assert document["profile"]["name"] == "uk"


def test_half_written_summary_is_ignored(lesson_copy):
    summary = lesson_copy / "summary.json"
    summary.write_text(summary.read_text()[:40])
    document = build_report(lesson_copy, html=False).document
    assert document["log"]["summary_file"] is False
    assert document["complete"] is True and len(document["violations"]) == 2
