"""The start, pause, end and help screens with real pygame and a real short lesson: the start
screen holds the lesson until Enter and checks a (virtual) wheel's axes, the end screen
shows the verdict and the lesson's folder, F1 shows the controls, and the remote view's feed
follows the server's pause lines."""

from __future__ import annotations

import threading

import numpy as np
import pygame
import pytest
from lesson_recorder import Recorder
from wheel_script import BRAKE, CLUTCH, G29_NAME, THROTTLE, WHEEL

from citydrive.drivers.joystick import JoystickSource, open_input
from citydrive.drivers.keyboard import KeyboardSource
from citydrive.drivers.virtual_joystick import VirtualJoystick
from citydrive.lesson.catalogue import find_lesson
from citydrive.lesson.control import LessonControl
from citydrive.lesson.loop import run_lesson
from citydrive.server.stream import RemoteFeed
from citydrive.viewer import palette
from citydrive.viewer.axis_check import AxisCheck
from citydrive.viewer.controls_help import keyboard_help
from citydrive.viewer.listener import ViewerListener
from citydrive.viewer.screens import VERDICT_COLOURS
from citydrive.viewer.start_screen import START_PARTY
from citydrive.viewer.window import Window


def shows(surface: pygame.Surface, colour) -> bool:
    """True if some pixel of `surface` has exactly `colour`."""
    pixels = pygame.surfarray.array3d(surface)
    return bool((pixels == np.array(colour)).all(axis=2).any())


def key(code: int) -> pygame.event.Event:
    return pygame.event.Event(pygame.KEYDOWN, key=code, mod=0, unicode="", scancode=0)


class _AtStart(Recorder):
    """Looks at the start screen on its third poll, then presses Enter; Enter again at the
    end (to close the end screen)."""

    def __init__(self, viewer_box: list):
        super().__init__()
        self.viewer_box = viewer_box
        self.card = None
        self.centre = None

    def lesson_paused(self, t, paused_by):
        super().lesson_paused(t, paused_by)
        if len(self.paused) == 3:
            viewer = self.viewer_box[0]
            self.card = viewer.start.card()
            surface = viewer.surface
            self.centre = tuple(surface.get_at((surface.get_width() // 2, 60)))[:3]
            pygame.event.post(key(pygame.K_RETURN))

    def lesson_ended(self, outcome):
        super().lesson_ended(outcome)
        pygame.event.post(key(pygame.K_RETURN))


def test_the_start_screen_holds_the_lesson_checks_the_wheel_and_the_end_screen_stays(tmp_path):
    open_input()
    pygame.event.get()
    wheel = VirtualJoystick(G29_NAME, axes=4, buttons=25)
    window = Window((1280, 720))
    try:
        wheel.set_axis(WHEEL, 0.0)
        for axis in (CLUTCH, THROTTLE):
            wheel.set_axis(axis, 1.0)  # a G29 pedal at rest reads +1
        wheel.set_axis(BRAKE, -1.0)  # ... and -1 fully pressed: the brake is "floored"
        control = LessonControl()
        source = JoystickSource(control=control)
        assert source.connected
        box: list = []
        script = _AtStart(box)
        viewer = ViewerListener(tmp_path, window=window, consumers=[source], hold=True)
        box.append(viewer)
        spec = find_lesson("first-drive").with_overrides(duration=2.0)
        outcome = run_lesson(
            spec, tmp_path, driver=source, listeners=[script, viewer], control=control
        )
        # held at the start (t = 0, by "start") until Enter, then driven to the time limit
        assert script.paused and all(p == (0.0, (START_PARTY,)) for p in script.paused)
        assert outcome.timed_out and len(script.ticks) == 20
        card = script.card
        assert card.lesson == spec.name and card.gearbox == "manual"
        assert card.driver == G29_NAME and card.car
        names = {row.name: row for row in card.axes}
        assert names["brake"].travel == pytest.approx(1.0) and "brake" in names["brake"].warning
        assert names["throttle"].travel == pytest.approx(0.0) and not names["throttle"].warning
        assert any("steering" in what for what, _ in card.controls)
        assert script.centre == palette.HUD_PANEL  # the start card over the shaded view
        # the end screen: verdict and folder, drawn, and closed by Enter
        ended = viewer.ended
        assert ended.verdict == "Incomplete, not assessed" and ended.report == str(tmp_path)
        assert viewer.closed
        assert shows(viewer.surface, VERDICT_COLOURS[None])
    finally:
        window.close()
        wheel.detach()


def test_the_axis_check_sees_each_axis_move_and_clears_the_warning():
    from citydrive.drivers.profile_files import find_profile

    check = AxisCheck(find_profile("logitech-g29"))
    check.rows([0.0, 0.0, 0.0, 0.0])  # not known yet (a driver's 0 before the first event)
    rows = check.rows([0.0, 1.0, 1.0, -1.0])
    assert [r.name for r in rows] == ["steering", "clutch", "throttle", "brake"]
    assert not any(r.moved for r in rows) and rows[3].warning
    rows = check.rows([0.3, 1.0, 0.2, 1.0])  # wheel turned, throttle pressed, brake let go
    assert [r.moved for r in rows] == [True, False, True, True]
    assert rows[2].travel == pytest.approx(0.4, abs=0.02) and not any(r.warning for r in rows)
    assert AxisCheck(None).rows([1.0])[0].warning  # an unknown axis at full travel at rest


def test_f1_shows_the_controls_and_the_pause_screen_lists_them(recorded):
    window = Window((1280, 720))
    try:
        viewer = ViewerListener(None, window=window, consumers=[KeyboardSource(5)])
        viewer.lesson_started(recorded.info)
        assert viewer.help == tuple(keyboard_help())
        assert ("pause / go on", "P") in viewer.help and ("this help", "F1") in viewer.help
        viewer.lesson_tick(recorded.ticks[10])
        assert viewer.frame.help == ()
        pygame.event.post(key(pygame.K_F1))
        viewer.lesson_tick(recorded.ticks[11])
        assert viewer.frame.help == viewer.help
        assert tuple(viewer.surface.get_at((170, 360)))[:3] == palette.HUD_PANEL
        viewer.lesson_paused(1.1, ("user",))
        assert tuple(viewer.surface.get_at((170, 360)))[:3] == palette.HUD_PANEL
    finally:
        window.close()


class _Stream:
    """A `StreamClient`'s reading side, fed by hand."""

    def __init__(self, lines):
        self.hello = {"type": "hello", "lesson": {"name": "x"}}
        self.end = None
        self.others = []
        self.lines = lines
        self.go = threading.Event()

    def messages(self):
        for line in self.lines:
            self.go.wait(5)
            yield line

    def close(self):
        pass


def test_the_remote_feed_follows_the_servers_pause_lines():
    stream = _Stream(
        [
            {"type": "pause", "t": 0.0, "paused_by": ["start"]},
            {"type": "pause", "t": 0.0, "paused_by": []},
            {"type": "pause", "t": 3.0, "paused_by": ["client:127.0.0.1:4"]},
        ]
    )
    feed = RemoteFeed(stream)
    assert feed.paused_by == ()
    stream.go.set()
    feed.close()
    assert feed.paused_by == ("client:127.0.0.1:4",)
    assert [m["paused_by"] for m in stream.others] == [["start"], [], ["client:127.0.0.1:4"]]
