"""The lesson session on real SUMO: its own files come from a listener, a follower's
exception (or Ctrl-C) still leaves every file finished up to that tick, the rooms are
timed in one place, and a paced lesson counts its time from its first tick."""

from __future__ import annotations

import json
import time

import pytest

from citydrive.lesson.catalogue import find_lesson
from citydrive.lesson.log import read_log
from citydrive.lesson.loop import STEP, LessonSession
from citydrive.lesson.world_log import read_world_log


class _BreaksAt:
    """A follower that raises `error` at lesson time `t` [s]."""

    def __init__(self, t: float, error: BaseException):
        self.t, self.error = t, error
        self.ended = False

    def lesson_started(self, info):
        pass

    def lesson_tick(self, tick):
        if tick.t >= self.t:
            raise self.error

    def lesson_paused(self, t, paused_by):
        pass

    def lesson_ended(self, outcome):
        self.ended = True


@pytest.mark.parametrize(
    "error, reason",
    [
        (RuntimeError("the screen went away"), "stopped by an error: RuntimeError: the screen"),
        (KeyboardInterrupt(), "stopped from the keyboard (Ctrl-C)"),
    ],
)
def test_a_lesson_stopped_by_a_follower_keeps_every_file(tmp_path, error, reason):
    spec = find_lesson("first-drive").with_overrides(duration=30.0)
    follower = _BreaksAt(4.0, error)
    session = LessonSession(spec, tmp_path, listeners=[follower])
    with pytest.raises(type(error)):
        session.run()
    assert not follower.ended, "followers are not told of an outcome they broke"
    record = read_log(tmp_path)
    assert record.end is not None and record.end["reason"].startswith(reason)
    assert record.ticks[-1]["t"] == pytest.approx(4.0)
    assert [t for t, _, _ in read_world_log(tmp_path)] == [tick["t"] for tick in record.ticks]
    summary = json.loads((tmp_path / "summary.json").read_text())
    assert summary["completed"] is False and summary["reason"].startswith(reason)
    verdict = json.loads((tmp_path / "violations.json").read_text())["verdict"]
    assert verdict["assessed"] is False


def test_the_session_times_its_rooms(tmp_path):
    spec = find_lesson("first-drive").with_overrides(duration=5.0)
    outcome = LessonSession(spec, tmp_path).run()
    times = outcome.times
    assert times.ticks == 50
    rooms = (times.driver, times.engine, times.city_step, times.snapshot, times.rules)
    assert all(seconds > 0.0 for seconds in (*rooms, times.listeners))


START_DELAY = 0.5
"""A follower takes this long to get ready for the lesson [s]."""
SLACK = 0.02
"""A tick may end this much before its period is up: the moment the pacer starts counting
lies a little before the moment the test notes [s]."""


class _SlowToStart:
    """A follower that takes `START_DELAY` to get ready (a window opening, say)."""

    def lesson_started(self, info):
        time.sleep(START_DELAY)

    def lesson_tick(self, tick):
        pass

    def lesson_paused(self, t, paused_by):
        pass

    def lesson_ended(self, outcome):
        pass


def test_a_paced_lesson_counts_its_time_from_its_first_tick(tmp_path):
    """A lesson at real time does not make up the time its start took (SUMO, a slow
    follower) by running its first ticks back to back: the k-th tick ends k tick periods
    after the start at the earliest (a lower bound: a loaded machine only makes it later)."""
    spec = find_lesson("first-drive").with_overrides(duration=5.0, traffic_vph=0.0)
    session = LessonSession(spec, tmp_path, listeners=[_SlowToStart()], speed=1.0)
    session.start()
    try:
        started = time.perf_counter()
        ended = []
        for _ in range(4):
            assert session.tick()
            ended.append(time.perf_counter() - started)
    finally:
        session.city.close()
    earliest = [k * STEP - SLACK for k in range(1, 5)]
    assert all(e >= b for e, b in zip(ended, earliest, strict=True)), ended
