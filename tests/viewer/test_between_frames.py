"""In-between frames: a frame carried forward by dead reckoning, the pacer calling back while
it waits, and a real paced lesson drawing about 60 frames a second in a window."""

from __future__ import annotations

import dataclasses
import math
import time
from types import SimpleNamespace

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


FRAMES_PER_TICK = 6
"""60 frames a second between 10 Hz ticks."""
STRETCH = 30
"""Ticks of the recorded lesson drawn [-]."""


def _steps(poses) -> tuple[list[float], list[float]]:
    """How far the camera moved from frame to frame [m, plus rad times 10 m], split into the
    steps onto a tick's own frame and the steps onto in-between frames."""
    onto_tick, onto_between = [], []
    for k in range(1, len(poses)):
        (x0, y0, h0), (x1, y1, h1) = poses[k - 1], poses[k]
        turn = abs((h1 - h0 + math.pi) % (2 * math.pi) - math.pi)
        step = math.hypot(x1 - x0, y1 - y0) + 10.0 * turn
        (onto_tick if k % FRAMES_PER_TICK == 0 else onto_between).append(step)
    return onto_tick, onto_between


def _smooth(poses) -> bool:
    """No step onto a tick's frame is much larger than the usual step between frames."""
    onto_tick, onto_between = _steps(poses)
    usual = sorted(onto_between)[len(onto_between) // 2]
    return usual > 0.05 and max(onto_tick) <= 1.6 * usual + 0.03


@pytest.mark.parametrize("kind", ["chase", "first-person"])
def test_the_camera_moves_smoothly_across_the_ticks_through_the_in_between_frames(recorded, kind):
    """The recorded lesson's ticks drawn in a window with five in-between frames after
    each, as the pacer asks for them: the camera (the car's place on screen, the direction
    that points up) moves on by about the same step every sixtieth of a second, and does
    not wait for the next tick to jump there. The stretch is the one of the lesson's
    largest turn at some speed."""
    ticks = recorded.ticks
    moving = [
        k
        for k in range(len(ticks) - STRETCH)
        if min(t.state.speed for t in ticks[k : k + STRETCH]) > 4.0
    ]
    assert moving

    def turned(k):
        a, b = ticks[k].state.heading, ticks[k + STRETCH].state.heading
        return abs((b - a + math.pi) % (2 * math.pi) - math.pi)

    first = max(moving, key=turned)
    window = Window((1280, 720))
    try:
        viewer = ViewerListener(None, window=window, camera=kind)
        viewer.lesson_started(recorded.info)
        camera = viewer.camera
        drawn, held = [], []
        for tick in ticks[first : first + STRETCH]:
            viewer.lesson_tick(tick)
            drawn.append(_pose(camera))
            held.append(_pose(camera))
            for j in range(1, FRAMES_PER_TICK):
                viewer.lesson_between(j / 60)
                drawn.append(_pose(camera))
                held.append(held[-1])  # what frames held until the next tick would show
        viewer.lesson_ended(SimpleNamespace(reason="stretch drawn"))
    finally:
        window.close()
    assert viewer.frames_between == STRETCH * (FRAMES_PER_TICK - 1)
    assert _smooth(drawn), _steps(drawn)
    assert not _smooth(held), "the measure tells a camera that jumps at the ticks"


def _pose(camera) -> tuple[float, float, float]:
    """Where the camera is and where it looks [m, m, rad]."""
    x, y = camera.eye if camera.kind == "first-person" else camera.centre
    return x, y, camera.heading


def test_the_remote_view_reads_the_pace_of_the_stream_from_its_ticks():
    from citydrive.cli.view_command import StreamPace

    pace = StreamPace()
    assert pace.since(5.0) == 0.0
    pace.tick(10.0, 100.0)
    pace.tick(10.1, 100.2)  # a lesson served at half speed
    assert pace.speed == pytest.approx(0.5)
    assert pace.since(100.25) == pytest.approx(0.025)
