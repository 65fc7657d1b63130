"""Interactive lessons in a (dummy-driver) window: display detection, a virtual G29 playing a
drive through the whole stack (unplugged and plugged back in on the way), the keyboard as the
fallback, and the window's own keys and close button."""

from __future__ import annotations

import sys
import time

import pygame
import pytest
from lesson_recorder import Recorder
from wheel_script import WheelScript

from citydrive.cli.interactive import (
    KEYBOARD,
    NoDisplayError,
    pick_driver,
    run_interactive_lesson,
)
from citydrive.drivers.joystick import open_input
from citydrive.drivers.keyboard import KeyboardSource
from citydrive.lesson.catalogue import find_lesson
from citydrive.lesson.control import LessonControl
from citydrive.lesson.log import read_log
from citydrive.viewer import palette
from citydrive.viewer.display import display_available, someone_watches


def test_a_display_is_an_x11_or_wayland_one_or_sdls_dummy_driver():
    assert someone_watches({"DISPLAY": ":0"}) and not someone_watches({"SDL_VIDEODRIVER": "dummy"})
    assert display_available({"DISPLAY": ":0"})
    assert display_available({"WAYLAND_DISPLAY": "wayland-0"})
    assert display_available({"SDL_VIDEODRIVER": "dummy"})
    if sys.platform.startswith("linux"):
        assert not display_available({})
        assert not display_available({"SDL_VIDEODRIVER": "x11"})


def test_without_a_display_the_lesson_refuses_clearly(monkeypatch, tmp_path):
    if not sys.platform.startswith("linux"):
        pytest.skip("Windows and macOS always have a display")
    for name in ("DISPLAY", "WAYLAND_DISPLAY"):
        monkeypatch.delenv(name, raising=False)
    monkeypatch.setenv("SDL_VIDEODRIVER", "x11")
    with pytest.raises(NoDisplayError, match="no display"):
        run_interactive_lesson(find_lesson("first-drive"), tmp_path)


def test_a_virtual_wheel_drives_a_lesson_to_its_end_through_the_window(tmp_path):
    open_input()
    pygame.event.get()
    script = WheelScript(unplug_at=6.0)
    said: list[str] = []
    spec = find_lesson("first-drive").with_overrides(duration=14.0)
    outcome = run_interactive_lesson(
        spec, tmp_path, progress=said.append, extra_listeners=[script], speed=None, hold=False
    )
    assert outcome.timed_out and outcome.simulated_seconds == pytest.approx(14.0)
    assert any("Logitech G29" in line and "logitech-g29" in line for line in said)
    assert set(script.paused_by) == {("wheel",)} and len(script.paused_by) >= 10
    ticks = read_log(tmp_path).ticks
    assert ticks[-1]["engine_running"]
    assert max(t["gear"] for t in ticks) == 1
    assert max(t["speed"] for t in ticks) > 3.0 and outcome.distance > 15.0
    moving_off = [t for t in ticks if 1.5 <= t["t"] <= 2.0]
    assert all(0.2 < t["clutch"] < 0.9 and t["throttle"] > 0.3 for t in moving_off)
    assert ticks[-1]["brake"] > 0.25
    # the window showed the car at its centre until the end
    width, height = script.last_surface.get_size()
    ego = tuple(script.last_surface.get_at((width // 2, height // 2)))[:3]
    assert ego != palette.BACKGROUND


def test_with_no_device_the_keyboard_drives():
    open_input()
    pygame.event.get()
    assert pygame.joystick.get_count() == 0
    said: list[str] = []
    driver = pick_driver(None, LessonControl(), 5, said.append)
    assert isinstance(driver, KeyboardSource) and "keyboard" in said[-1]
    assert isinstance(pick_driver(KEYBOARD, LessonControl(), 5), KeyboardSource)


class _Keys(Recorder):
    """Posts key events (or a window close) to pygame's queue at given times."""

    def __init__(self, at: dict[float, list], on_pause: list | None = None):
        super().__init__()
        self.at, self.on_pause = at, list(on_pause or [])

    def lesson_tick(self, tick):
        super().lesson_tick(tick)
        for event in self.at.get(round(tick.t, 1), []):
            pygame.event.post(event)

    def lesson_paused(self, t, paused_by):
        super().lesson_paused(t, paused_by)
        if len(self.paused) == 5 and self.on_pause:
            for event in self.on_pause:
                pygame.event.post(event)


def key(code: int) -> pygame.event.Event:
    return pygame.event.Event(pygame.KEYDOWN, key=code, mod=0, unicode="", scancode=0)


def test_keyboard_events_reach_the_driver_and_p_pauses_and_resumes(tmp_path):
    keys = _Keys(
        {0.5: [key(pygame.K_c)], 1.0: [key(pygame.K_e), key(pygame.K_p)]},
        on_pause=[key(pygame.K_p)],
    )
    spec = find_lesson("first-drive").with_overrides(duration=3.0)
    outcome = run_interactive_lesson(
        spec, tmp_path, KEYBOARD, extra_listeners=[keys], speed=None, hold=False
    )
    assert outcome.timed_out
    assert {who for _, who in keys.paused} == {("user",)}
    assert all(t == pytest.approx(1.0) for t, _ in keys.paused)
    ticks = read_log(tmp_path).ticks
    assert ticks[5]["clutch"] > 0.0  # C held from 0.5 s
    assert ticks[-1]["gear"] == 1  # E: first gear


def test_closing_the_window_ends_the_lesson(tmp_path):
    keys = _Keys({1.0: [pygame.event.Event(pygame.QUIT)]})
    spec = find_lesson("first-drive").with_overrides(duration=30.0)
    outcome = run_interactive_lesson(
        spec, tmp_path, KEYBOARD, extra_listeners=[keys], speed=None, hold=False
    )
    assert outcome.reason == "window closed" and not outcome.completed
    assert outcome.simulated_seconds == pytest.approx(1.0)  # the tick the event came in


def test_escape_ends_the_lesson_in_real_time(tmp_path):
    keys = _Keys({0.5: [key(pygame.K_ESCAPE)]})
    spec = find_lesson("first-drive").with_overrides(duration=30.0)
    began = time.perf_counter()
    outcome = run_interactive_lesson(spec, tmp_path, KEYBOARD, extra_listeners=[keys], hold=False)
    assert outcome.reason == "window closed"
    assert outcome.simulated_seconds == pytest.approx(0.5)
    assert time.perf_counter() - began >= 0.45  # held to real time
