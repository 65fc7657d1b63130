"""Every misbehaviour knob, on real SUMO: exactly one violation of its rule, at the right
place and time, and no other violation. The careful runs (no knob) are in tests/lesson."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from citydrive.lesson.demonstrations import DEMONSTRATIONS
from citydrive.lesson.log import read_log
from citydrive.lesson.loop import run_lesson

KMH = 1 / 3.6


def first(ticks, condition) -> float:
    return next(t["t"] for t in ticks if condition(t))


def entry_time(ticks, junction: str) -> float:
    return first(
        ticks,
        lambda t: any(
            e["type"] == "junction_entry" and e["junction"] == junction for e in t["events"]
        ),
    )


def speeding_onset(ticks) -> float:
    over = lambda t: t["limit"] and t["speed"] - t["limit"] > max(3 * KMH, 0.05 * t["limit"])  # noqa: E731
    return first(ticks, over)


def exit_time(ticks, junction: str) -> float:
    return first(
        ticks,
        lambda t: any(
            e["type"] == "junction_exit" and e["junction"] == junction for e in t["events"]
        ),
    )


def tailgate_onset(ticks) -> float:
    return first(
        ticks,
        lambda t: (
            t["leader_gap"] is not None and t["speed"] > 5 and t["leader_gap"] / t["speed"] < 1.0
        ),
    )


def drift_onset(ticks, edge: str) -> float:
    """First tick off the lane centre by > 0.6 m, 3 s or more after the indicator was on (the
    rule rests during and just after signalled turns and lane changes)."""
    last_signal = -99.0
    for tick in ticks:
        if tick["indicator"] in ("left", "right"):
            last_signal = tick["t"]
        drifting = tick["edge"] == edge and abs(tick["offset"] or 0.0) > 0.6
        if drifting and tick["t"] - last_signal >= 3.0:
            return tick["t"]
    raise AssertionError("no drift found")


def sustained_onset(ticks, condition, duration: float) -> float:
    """Start of the first stretch of ticks meeting `condition` for at least `duration` [s]."""
    start = None
    for tick in ticks:
        if not condition(tick):
            start = None
            continue
        start = tick["t"] if start is None else start
        if tick["t"] - start >= duration - 1e-9:
            return start
    raise AssertionError("no such stretch")


# When each fault happens, read from the log independently of the rules.
ONSET = {
    "speeding": speeding_onset,
    "red_light": lambda ts: entry_time(ts, "J11"),
    "stop_sign": lambda ts: entry_time(ts, "J14"),
    "indicator": lambda ts: exit_time(ts, "J2"),
    "wrong_way": lambda ts: first(ts, lambda t: (t["lane"] or "").startswith("J2_J1")),
    "off_road": lambda ts: first(ts, lambda t: (t["off_road"] or 0.0) > 0.5),
    "following_distance": tailgate_onset,
    "harsh_braking": lambda ts: 40.0,
    "stop_in_junction": lambda ts: first(ts, lambda t: t["edge"] == "J2" and t["speed"] < 0.5),
    "lane_keeping": lambda ts: drift_onset(ts, "J2_J5"),
    "hesitation": lambda ts: sustained_onset(
        ts, lambda t: t["edge"] == "J1_J2" and t["limit"] and t["speed"] < 0.4 * t["limit"], 10.0
    ),
    "stall": lambda ts: first(ts, lambda t: not t["engine_running"]),
    "off_route": lambda ts: first(ts, lambda t: t["edge"] == "J2_J7"),
    "collision": lambda ts: first(
        ts, lambda t: t["leader_gap"] is not None and t["leader_gap"] <= 0
    ),
    "amber": lambda ts: entry_time(ts, "J11"),
    "failure_to_yield": lambda ts: entry_time(ts, "J5"),
}


def run_scenario(tmp_path: Path, demo) -> tuple[list, list]:
    run_lesson(demo.lesson_spec(), tmp_path)
    violations = json.loads((tmp_path / "violations.json").read_text())["violations"]
    return violations, read_log(tmp_path).ticks


@pytest.mark.parametrize("demo", DEMONSTRATIONS, ids=[d.knob for d in DEMONSTRATIONS])
def test_knob_gives_exactly_its_violation(tmp_path, demo):
    violations, ticks = run_scenario(tmp_path, demo)
    rule, place, when = demo.rule, demo.place, ONSET[demo.rule]
    assert [v["rule"] for v in violations] == [rule], violations
    violation = violations[0]
    assert place in (violation["edge"], violation["context"].get("junction")), violation
    assert violation["t_start"] == pytest.approx(when(ticks), abs=0.5)
    assert violation["message"]
    for key in (
        "rule",
        "severity",
        "t_start",
        "t_end",
        "x",
        "y",
        "edge",
        "lane",
        "measured",
        "threshold",
        "context",
    ):
        assert key in violation
