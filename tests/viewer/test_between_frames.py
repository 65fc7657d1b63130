"""In-between frames: a frame carried forward by dead reckoning, the pacer calling back while
it waits, and a real paced lesson drawing about 60 frames a second in a window."""

from __future__ import annotations

import dataclasses
import math
import time

import pytest

from citydrive.lesson.catalogue import find_lesson
from citydrive.lesson.control import Pacer
from citydrive.lesson.loop import run_lesson
from citydrive.physics.types import VehicleState
from citydrive.viewer.frame import ViewFrame
from citydrive.viewer.listener import ViewerListener
from citydrive.viewer.motion import MAX_AHEAD, frame_ahead
from citydrive.viewer.window import Window
from citydrive.world.snapshot import NearbyVehicle

SNAPSHOT = dataclasses.make_dataclass("Snapshot", [("nearby", tuple)], frozen=True)
"""The one field of a `WorldSnapshot` the motion touches."""


def _frame() -> ViewFrame:
    other = NearbyVehicle("bg1", 50.0, 0.0, math.pi / 2, 8.0, 4.5, 1.8, 0)
    ego = VehicleState(x=10.0, y=5.0, heading=0.0, speed=12.0, yaw_rate=0.2)
    return ViewFrame(t=30.0, ego=ego, snapshot=SNAPSHOT((other,)))


def test_a_frame_carried_forward_moves_every_car_along_its_heading():
    ahead = frame_ahead(_frame(), 0.05)
    assert ahead.t == pytest.approx(30.05)
    assert ahead.ego.x == pytest.approx(10.0 + 12.0 * 0.05 * math.cos(0.005), abs=1e-9)
    assert ahead.ego.y == pytest.approx(5.0 + 12.0 * 0.05 * math.sin(0.005), abs=1e-9)
    assert ahead.ego.heading == pytest.approx(0.01)
    (other,) = ahead.snapshot.nearby
    assert (other.x, other.y) == pytest.approx((50.0, 0.4))
    assert ahead.ego.speed == 12.0 and other.speed == 8.0, "speeds are kept"


def test_a_frame_is_never_carried_far_or_backwards():
    frame = _frame()
    assert frame_ahead(frame, 5.0).ego.x == pytest.approx(frame_ahead(frame, MAX_AHEAD).ego.x)
    assert frame_ahead(frame, -1.0) is frame


def test_the_pacer_calls_back_while_it_waits():
    heard: list[float] = []
    pacer = Pacer(1.0)
    pacer.wait_until(0.12, heard.append)
    assert len(heard) >= 3, heard  # 60 a second for 0.12 s: about 7
    assert heard == sorted(heard) and 0.0 < heard[0] < heard[-1] <= 0.12
    unpaced: list[float] = []
    Pacer(None).wait_until(5.0, unpaced.append)
    assert unpaced == []


class _Recording(ViewerListener):
    def __init__(self, *args, **kwargs):
        super().__init__(*args, **kwargs)
        self.drawn: list[tuple[str, float, float, float]] = []
        self.ticks_at: list[tuple[float, float]] = []
        """Wall time [s] each tick began and ended being drawn."""
        self.between_at: list[float] = []
        """Wall time [s] of each in-between frame."""

    def lesson_tick(self, tick):
        began = time.perf_counter()
        super().lesson_tick(tick)
        self.drawn.append(("tick", tick.t, tick.state.x, tick.state.y))
        self.ticks_at.append((began, time.perf_counter()))

    def lesson_between(self, since):
        count = self.frames_between
        super().lesson_between(since)
        if self.frames_between > count:
            ego = frame_ahead(self.frame, since).ego
            self.drawn.append(("between", self.frame.t + since, ego.x, ego.y))
            self.between_at.append(time.perf_counter())


WAITED = 0.06
"""A gap between two ticks' frames this long [s] is the pacer waiting (the work of a tick
without drawing takes a few milliseconds on an idle machine): it must hold an in-between
frame."""


def test_a_paced_lesson_draws_in_between_frames_in_the_window(tmp_path):
    """Counted against the pacing achieved, so a loaded machine whose ticks run late (and
    leave the pacer little to wait for) does not fail it: every gap in which the pacer
    waited holds an in-between frame."""
    window = Window((640, 480))
    viewer = _Recording(tmp_path, window=window)
    spec = find_lesson("first-drive").with_overrides(duration=8.0, traffic_vph=0.0)
    try:
        run_lesson(spec, tmp_path, listeners=[viewer], speed=1.0)
    finally:
        window.close()
    ticks = [d for d in viewer.drawn if d[0] == "tick"]
    assert len(ticks) == 80
    ends = [end for _, end in viewer.ticks_at[:-1]]
    starts = [began for began, _ in viewer.ticks_at[1:]]
    waits = [(end, began) for end, began in zip(ends, starts, strict=True) if began - end > WAITED]
    assert waits, "a lesson at real time leaves the pacer time to wait"
    empty = [w for w in waits if not any(w[0] <= t <= w[1] for t in viewer.between_at)]
    assert not empty, f"{len(empty)} of {len(waits)} waits drew no in-between frame"
    # each in-between frame lies on the way from its tick to the next one
    checked = 0
    for index, drawn in enumerate(viewer.drawn[:-1]):
        if drawn[0] != "between":
            continue
        before = max((d for d in viewer.drawn[:index] if d[0] == "tick"), key=lambda d: d[1])
        after = next(d for d in viewer.drawn[index:] if d[0] == "tick")
        step = math.dist(before[2:], after[2:])
        if step < 0.2:
            continue  # standing: nothing to see
        travelled = math.dist(before[2:], drawn[2:])
        assert 0.0 < travelled <= 1.5 * step + 0.05
        checked += 1
    assert checked >= min(10, len(waits) // 2)


def test_the_remote_view_reads_the_pace_of_the_stream_from_its_ticks():
    from citydrive.cli.view_command import StreamPace

    pace = StreamPace()
    assert pace.since(5.0) == 0.0
    pace.tick(10.0, 100.0)
    pace.tick(10.1, 100.2)  # a lesson served at half speed
    assert pace.speed == pytest.approx(0.5)
    assert pace.since(100.25) == pytest.approx(0.025)
