"""`citydrive report DIR --rescore`: the rule book run again over a lesson's world log gives,
under the lesson's own profile, exactly the violations it recorded live (rule, severity,
start, end); under another profile its own verdict; a cut-off world log still reads."""

from __future__ import annotations

import json

import pytest

from citydrive.cli.main import main
from citydrive.lesson.demonstrations import DEMONSTRATIONS
from citydrive.lesson.loop import run_lesson
from citydrive.lesson.world_log import WORLD_LOG, read_world_log
from citydrive.report import build_report

KNOBS = ("run_red", "stop_in_junction", "no_yield", "tailgate", "wrong_way", "stall")
"""Demonstrations re-scored: signals, a fault over a span, a set piece with priority,
following, lanes, control."""


def _keys(violations):
    return [(v["rule"], v["severity"], v["t_start"], v["t_end"]) for v in violations]


@pytest.mark.parametrize(
    "demo", [d for d in DEMONSTRATIONS if d.knob.split("@")[0] in KNOBS], ids=lambda d: d.knob
)
def test_rescoring_a_lesson_gives_exactly_what_it_recorded(demo, tmp_path):
    run_lesson(demo.lesson_spec(), tmp_path)
    live = json.loads((tmp_path / "violations.json").read_text())["violations"]
    assert live, "the knob gave its fault"
    rescored = build_report(tmp_path, html=False, rescore_log=True).document
    assert rescored["log"]["violations_from"] == "rescore"
    assert _keys(rescored["violations"]) == _keys(live)


def test_rescore_on_the_command_line_under_another_profile(lesson_copy, capsys):
    assert main(["report", str(lesson_copy), "--rescore", "--profile", "tr", "--no-html"]) == 0
    assert "verdict (tr)" in capsys.readouterr().out
    document = json.loads((lesson_copy / "report.json").read_text())
    assert document["profile"]["name"] == "tr" and document["log"]["violations_from"] == "rescore"
    assert [v["rule"] for v in document["violations"]] == ["speeding", "indicator"]


def test_a_cut_off_world_log_reads_to_its_last_whole_tick(lesson_copy):
    path = lesson_copy / WORLD_LOG
    whole = list(read_world_log(lesson_copy))
    path.write_bytes(path.read_bytes()[: path.stat().st_size // 2])
    cut = list(read_world_log(lesson_copy))
    assert 0 < len(cut) < len(whole)
    assert [t for t, _, _ in cut] == [t for t, _, _ in whole[: len(cut)]]


def test_a_lesson_without_a_world_log_is_refused_clearly(lesson_copy, capsys):
    (lesson_copy / WORLD_LOG).unlink()
    assert main(["report", str(lesson_copy), "--rescore", "--no-html"]) == 2
    assert f"no {WORLD_LOG}" in capsys.readouterr().err
