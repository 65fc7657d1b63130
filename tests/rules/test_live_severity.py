"""A fault shown live carries the severity that will be recorded: an open fault that becomes
more severe is shown again at once, and the last severity shown is the one recorded; on a
real lesson too."""

from __future__ import annotations

import json

from rule_snapshots import snap

from citydrive.lesson.catalogue import find_lesson
from citydrive.lesson.log import read_log
from citydrive.lesson.loop import run_lesson
from citydrive.physics import Controls
from citydrive.rules import RuleBook, load_profile
from citydrive.rules.base import LessonFacts

KMH = 1 / 3.6
FACTS = LessonFacts(4.5, 1.7, frozenset({"E"}), frozenset())


def _speeding_run(speeds_kmh: list[float]) -> tuple[list, list]:
    """Warnings and violations of the UK rule book over one tick per speed [km/h] on a
    50 km/h road."""
    book = RuleBook(load_profile("uk"), FACTS)
    shown = []
    for n, kmh in enumerate(speeds_kmh, start=1):
        shown += [
            w for w in book.check(snap(0.1 * n, kmh * KMH), Controls()) if w.rule == "speeding"
        ]
    recorded = [
        v for v in book.finish(snap(0.1 * (len(speeds_kmh) + 1), 40 * KMH)) if v.rule == "speeding"
    ]
    return shown, recorded


def test_an_open_fault_is_shown_again_each_time_it_becomes_more_severe():
    # 56 km/h (minor), then 70 (over 30 %: serious), then 80 (over 50 %: dangerous), then back
    speeds = [56.0] * 15 + [70.0] * 15 + [80.0] * 15 + [45.0] * 10
    shown, recorded = _speeding_run(speeds)
    assert [w.severity for w in shown] == ["minor", "serious", "dangerous"]
    assert [w.escalated for w in shown] == [False, True, True]
    assert "It is now a serious fault." in shown[1].message
    assert [v.severity for v in recorded] == ["dangerous"]


def test_a_fault_that_stays_as_it_was_shown_is_shown_once():
    shown, recorded = _speeding_run([58.0] * 30 + [45.0] * 10)
    assert [w.severity for w in shown] == ["minor"] and [v.severity for v in recorded] == ["minor"]


def test_on_a_lesson_the_last_severity_shown_of_each_fault_is_the_one_recorded(tmp_path):
    spec = find_lesson("first-drive").with_overrides(
        traffic_vph=0.0, engine="physics", misbehave=("speeding=20@edge=J1_J2",)
    )
    run_lesson(spec, tmp_path)
    recorded = json.loads((tmp_path / "violations.json").read_text())["violations"]
    assert [v["rule"] for v in recorded] == ["speeding"]
    warnings = [
        (tick["t"], event)
        for tick in read_log(tmp_path).ticks
        for event in tick["events"]
        if event["type"] == "warning" and event["rule"] == "speeding"
    ]
    fault = recorded[0]
    during = [e["severity"] for t, e in warnings if fault["t_start"] <= t <= fault["t_end"] + 0.5]
    assert len(during) >= 2, "shown when it opened and again when it grew"
    assert during[-1] == fault["severity"] == "dangerous"


def test_a_fault_decided_after_it_began_is_shown_when_it_is_decided():
    """A rule that decides a fault over a span (stopping in a junction) and never showed it
    open: the book shows it the tick it is decided, with its severity."""
    from citydrive.rules.base import Rule, RuleEvent

    class Spanning(Rule):
        rule_id = "stop_in_junction"
        default_severity = "minor"

        def check(self, snapshot, controls):
            if abs(snapshot.t - 2.0) > 1e-9:
                return []
            return [RuleEvent(self.violation(snapshot, t_start=1.0, message="Stopped."), True)]

    book = RuleBook(load_profile("uk"), FACTS)
    book.rules = [Spanning(FACTS)]
    shown = [w for n in range(1, 31) for w in book.check(snap(0.1 * n), Controls())]
    assert [(w.t, w.severity, w.message) for w in shown] == [(2.0, "minor", "Stopped.")]
    assert [v.t_start for v in book.violations] == [1.0]
