"""The lesson report of a real lesson with known faults: exactly those faults in report.json
and in the HTML table, markers on the map where they happened, the same bytes every time."""

from __future__ import annotations

import argparse
import base64
import io
import json
import re

import numpy as np
import pytest
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from report_lessons import EXPECTED_RULES

from citydrive.cli import report_command
from citydrive.report import SCHEMA_VERSION, build_report, validate
from citydrive.report.schema import REPORT_SCHEMA


def _violations_file(lesson_dir):
    return json.loads((lesson_dir / "violations.json").read_text())


def test_report_has_exactly_the_scripted_faults(lesson_copy):
    report = build_report(lesson_copy)
    document = json.loads(report.json_path.read_text())
    assert document == report.document
    assert validate(document) == []
    assert document["schema_version"] == SCHEMA_VERSION
    assert [v["rule"] for v in document["violations"]] == EXPECTED_RULES
    assert [v["number"] for v in document["violations"]] == [1, 2]
    logged = _violations_file(lesson_copy)["violations"]
    for mine, theirs in zip(document["violations"], logged, strict=True):
        for key in ("rule", "severity", "t_start", "t_end", "x", "y", "edge", "measured"):
            assert mine[key] == theirs[key], key
    speeding, indicator = document["violations"]
    assert speeding["edge"] == "J1_J2" and speeding["category"] == "use of speed"
    assert indicator["category"] == "signals" and indicator["context"]["junction"] == "J2"
    assert document["candidate"] == "unknown"
    assert document["complete"] and document["completed"] is True
    assert document["verdict"] == _violations_file(lesson_copy)["verdict"]
    assert document["verdict"]["assessed"] is True
    assert document["verdict"]["passed"] is False
    assert document["score"]["counts"]["dangerous"] == 1
    assert document["score"]["counts"]["minor"] == 1
    assert document["score"]["driving_score"] == pytest.approx(0.60 * 0.95, abs=1e-3)
    assert document["route_completion"] == 1.0
    grid = {row["category"]: row["faults"] for row in document["categories"]}
    assert grid["use of speed"] == 1 and grid["signals"] == 1 and sum(grid.values()) == 2
    assert {"control", "junctions", "awareness and planning"} <= set(grid)
    assert [a["category"] for a in document["advice"]] == ["signals", "use of speed"]


def test_map_markers_sit_on_the_violations(lesson_copy):
    report = build_report(lesson_copy)
    assert len(report.markers) == len(report.violations) == 2
    for marker, violation in zip(report.markers, report.violations, strict=True):
        assert marker.number == violation["number"]
        assert (marker.x, marker.y) == (violation["x"], violation["y"])
        x0, y0, x1, y1 = report.map_bounds
        assert x0 < marker.x < x1 and y0 < marker.y < y1


def test_html_lists_the_numbered_faults_and_is_self_contained(lesson_copy):
    report = build_report(lesson_copy)
    html = report.html_path.read_text()
    for violation in report.violations:
        row = re.search(
            rf'<tr id="fault-{violation["number"]}" data-rule="{violation["rule"]}">(.*?)</tr>',
            html,
        )
        assert row, violation["rule"]
        assert f"<td>{violation['number']}</td>" in row.group(1)
        assert violation["message"] in row.group(1)
    assert html.count('<tr id="fault-') == 2
    assert "Not passed" in html and "Incomplete lesson" not in html
    for category in ("control", "signals", "use of speed", "awareness and planning"):
        assert f"<td>{category}</td>" in html
    sources = re.findall(r'(?:src|href)="([^"]*)"', html)
    # three figures and the close map of each of the two faults, all inline
    assert len(sources) == 5 and all(s.startswith("data:image/png;base64,") for s in sources)
    assert html.count('class="spot"') == 2
    assert "http://" not in html and "https://" not in html


def test_same_lesson_gives_the_same_bytes(lesson_copy):
    first = build_report(lesson_copy)
    json_bytes, html_bytes = first.json_path.read_bytes(), first.html_path.read_bytes()
    second = build_report(lesson_copy)
    assert second.json_path.read_bytes() == json_bytes
    assert second.html_path.read_bytes() == html_bytes
    no_html = build_report(lesson_copy, html=False)
    assert no_html.html_path is None and no_html.json_path.read_bytes() == json_bytes


def test_turkish_profile_judges_by_marks(lesson_copy):
    document = build_report(lesson_copy, profile="tr", html=False).document
    assert validate(document) == []
    assert document["profile"]["scheme"] == "tr" and document["profile"]["lesson_profile"] == "uk"
    assert [v["mark"] for v in document["violations"]] == ["yellow", "yellow"]
    assert document["verdict"]["counts"] == {"red": 0, "yellow": 2, "blue": 0}
    assert document["verdict"]["passed"] is False
    grid = {row["category"]: row["counts"] for row in document["categories"]}
    assert grid["speed"]["yellow"] == 1 and grid["signalling"]["yellow"] == 1


def _png(colour: str) -> bytes:
    figure = Figure(figsize=(2, 1.5))
    FigureCanvasAgg(figure)
    figure.patch.set_facecolor(colour)
    buffer = io.BytesIO()
    figure.savefig(buffer, format="png", metadata={"Software": None})
    return buffer.getvalue()


def test_pictures_of_the_moments_are_embedded(lesson_copy):
    """Pictures named as the viewer names them, at the tick each fault was decided."""
    pictures = lesson_copy / "pictures"
    pictures.mkdir()
    window, signal = _violations_file(lesson_copy)["violations"]
    speeding, indicator = _png("#ff8800"), _png("#00aa44")
    decided = f"{window['t_end'] + 0.3:05.1f}_speeding.png"  # decided just after its end
    signalled = f"{signal['t_start']:05.1f}_indicator.png"
    (pictures / decided).write_bytes(speeding)
    (pictures / signalled).write_bytes(indicator)
    (pictures / "012.0_stall.png").write_bytes(_png("#0088ff"))  # matches no violation
    (pictures / "030.0_speeding.png").write_bytes(_png("#8800ff"))  # before the window
    report = build_report(lesson_copy)
    assert [v["picture"] for v in report.violations] == [
        f"pictures/{decided}",
        f"pictures/{signalled}",
    ]
    html = report.html_path.read_text()
    for number, picture in ((1, speeding), (2, indicator)):
        row = re.search(rf'<tr id="fault-{number}"[^>]*>(.*?)</tr>', html).group(1)
        assert base64.b64encode(picture).decode() in row
    assert html.count('class="picture"') == 2


def test_the_picture_index_ties_pictures_to_their_violations(lesson_copy):
    pictures = lesson_copy / "pictures"
    pictures.mkdir()
    for name in ("082.4_speeding.png", "082.4_speeding_2.png"):
        (pictures / name).write_bytes(_png("#ff8800"))
    window = _violations_file(lesson_copy)["violations"][0]
    index = [
        {
            "file": "082.4_speeding_2.png",
            "rule": "speeding",
            "severity": "dangerous",
            "t": 82.4,
            "t_start": window["t_start"],
            "t_end": window["t_end"],
        },
        {"file": "../report.json", "rule": "indicator", "t": 87.0, "t_start": 87.0, "t_end": 87.0},
    ]
    (pictures / "index.json").write_text(json.dumps(index))
    document = build_report(lesson_copy, html=False).document
    assert [v["picture"] for v in document["violations"]] == [
        "pictures/082.4_speeding_2.png",
        None,
    ]


def test_validator_catches_a_bad_document(lesson_copy):
    document = build_report(lesson_copy, html=False).document
    broken = json.loads(json.dumps(document))
    broken["violations"][0]["severity"] = "awful"
    del broken["verdict"]
    broken["extra"] = 1
    problems = validate(broken, REPORT_SCHEMA)
    assert any("severity" in p for p in problems)
    assert any("missing key 'verdict'" in p for p in problems)
    assert any("unexpected key 'extra'" in p for p in problems)


def test_report_command(lesson_copy, tmp_path, capsys):
    parser = argparse.ArgumentParser()
    commands = parser.add_subparsers(dest="command", required=True)
    report_command.register(commands)
    db = tmp_path / "history.sqlite3"
    args = parser.parse_args(["report", str(lesson_copy), "--profile", "uk", "--db", str(db)])
    assert args.run(args) == 0
    out = capsys.readouterr().out
    assert "failed, 1 dangerous fault(s)" in out and "recorded in" in out
    assert (lesson_copy / "report.html").is_file() and db.is_file()
    (lesson_copy / "report.html").unlink()
    args = parser.parse_args(["report", str(lesson_copy), "--no-html"])
    assert args.run(args) == 0
    assert not (lesson_copy / "report.html").exists()


def test_speed_figure_marks_the_faults_where_they_were_driven(lesson_copy):
    document = build_report(lesson_copy, html=False).document
    speeding = document["violations"][0]
    ticks = [
        json.loads(line)
        for line in (lesson_copy / "lesson.jsonl").read_text().splitlines()
        if '"type":"tick"' in line
    ]
    driven = np.cumsum([abs(t["speed"]) * 0.1 for t in ticks if t["t"] <= speeding["t_start"]])
    assert speeding["distance_m"] == pytest.approx(driven[-1], abs=0.1)


NETWORK_ID = re.compile(r"\b(J\d+|RB_[NESW])\b|_")
"""The artificial city's junction and edge ids (edges are FROM_TO)."""


def test_messages_and_places_name_no_network_id(lesson_copy):
    document = build_report(lesson_copy, html=False).document
    assert document["violations"]
    for v in document["violations"]:
        for text in (v["message"], v["place"], v["evidence"]):
            assert not NETWORK_ID.search(text), text
    speeding, indicator = document["violations"]
    assert speeding["place"].startswith("Elm Street, ")  # J1_J2
    assert "km into the lesson" in speeding["place"]
    assert "the junction of Centre Street, Elm Street and Hill Road" in indicator["message"]
    assert "tolerated" in speeding["evidence"] and "km/h" in speeding["evidence"]
