"""A lesson that did not reach the end of its route is "incomplete, not assessed" everywhere:
printed, in violations.json, in the report and in the history, which lists it but leaves it
out of the trends; it never passes and gets no driving score."""

from __future__ import annotations

import json
import re

from citydrive.cli.main import main
from citydrive.report.history import candidate_history
from citydrive.report.history_html import render_history


def test_a_clean_lesson_stopped_early_is_not_assessed_anywhere(tmp_path, capsys):
    db = tmp_path / "history.sqlite3"
    out = tmp_path / "short"
    command = ["lesson", "run", "first-drive", "--headless", "--engine", "physics"]
    assert (
        main(
            [*command, "--duration", "15", "--candidate", "Ann", "--db", str(db), "--out", str(out)]
        )
        == 0
    )
    printed = capsys.readouterr().out
    assert "verdict (uk): incomplete, not assessed" in printed
    assert "passed" not in printed.split("verdict (uk):")[1].splitlines()[0]

    verdict = json.loads((out / "violations.json").read_text())["verdict"]
    assert verdict["assessed"] is False and verdict["passed"] is False
    assert verdict["counts"] == {"minor": 0, "serious": 0, "dangerous": 0}

    report = json.loads((out / "report.json").read_text())
    assert report["verdict"] == verdict and report["score"]["driving_score"] is None
    html = (out / "report.html").read_text()
    assert "Incomplete, not assessed" in html
    assert "driving score" not in html and 'class="verdict pass"' not in html

    history = candidate_history(db, "Ann")
    (entry,) = history.lessons
    assert not entry.assessed and not entry.passed and entry.driving_score is None
    assert entry.verdict_title == "incomplete, not assessed"
    assert main(["history", "Ann", "--db", str(db)]) == 0
    assert "incomplete, not assessed" in capsys.readouterr().out
    assert entry.report_html == str((out / "report.html").resolve())
    page = render_history(history)
    assert f'<a href="{(out / "report.html").resolve().as_uri()}">report</a>' in page
    assert re.search(r"<td>\d{4}-\d\d-\d\d \d\d:\d\d</td>", page), "date and time"
    assert "Latest: the last 3 assessed lessons" in page and "left out here" in page


def test_the_history_leaves_lessons_not_assessed_out_of_the_trends(tmp_path, capsys):
    db = tmp_path / "history.sqlite3"
    command = ["lesson", "run", "first-drive", "--headless", "--engine", "physics"]
    for n, knob in enumerate(("speeding=20", "speeding=20", None)):
        extra = ["--misbehave", knob] if knob else []
        args = [*command, *extra, "--duration", "80", "--candidate", "Bo", "--db", str(db)]
        assert main([*args, "--out", str(tmp_path / f"l{n}")]) == 0
    capsys.readouterr()
    history = candidate_history(db, "Bo")
    assert [e.assessed for e in history.lessons] == [False, False, False]
    assert all(t.change == "not enough lessons" for t in history.trends)
    assert any(e.faults for e in history.lessons), "the faults are still listed"
