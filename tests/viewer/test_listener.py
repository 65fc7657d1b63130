"""The view's window keys, through pygame's real event queue: zoom in and out (keys and
wheel), P pauses and resumes, Esc and the close button end the lesson; every event also
reaches the input sources."""

from __future__ import annotations

from dataclasses import replace
from types import SimpleNamespace

import pygame
import pytest

from citydrive.lesson.control import LessonControl
from citydrive.viewer.listener import WINDOW_CLOSED, ViewerListener
from citydrive.viewer.window import Window


class _Consumer:
    def __init__(self):
        self.seen = []

    def handle_event(self, event):
        self.seen.append(event.type)


@pytest.fixture
def viewer(recorded):
    window = Window((640, 480))
    consumer = _Consumer()
    listener = ViewerListener(None, window=window, consumers=[consumer])
    listener.lesson_started(replace(recorded.info, control=LessonControl()))
    pygame.event.get()
    yield listener, consumer
    listener.lesson_ended(SimpleNamespace(reason="test over"))
    window.close()


def post(*events):
    for event in events:
        pygame.event.post(event)


def key(code: int) -> pygame.event.Event:
    return pygame.event.Event(pygame.KEYDOWN, key=code, mod=0, unicode="", scancode=0)


def test_plus_and_minus_and_the_mouse_wheel_zoom(viewer, recorded):
    listener, consumer = viewer
    zoom = listener.camera.zoom
    post(key(pygame.K_PLUS))
    listener.lesson_tick(recorded.ticks[10])
    assert listener.camera.zoom > zoom
    post(key(pygame.K_MINUS), key(pygame.K_MINUS))
    listener.lesson_tick(recorded.ticks[11])
    assert listener.camera.zoom < zoom
    post(pygame.event.Event(pygame.MOUSEWHEEL, x=0, y=1, flipped=False))
    listener.lesson_tick(recorded.ticks[12])
    assert listener.camera.zoom == zoom
    assert consumer.seen.count(pygame.KEYDOWN) == 3  # the sources saw every key too


def test_p_pauses_and_resumes_and_the_pause_screen_is_drawn(viewer, recorded):
    listener, _ = viewer
    control = listener.control
    listener.lesson_tick(recorded.ticks[10])
    centre = (320, 100)
    before = tuple(listener.surface.get_at(centre))
    post(key(pygame.K_p))
    listener.lesson_tick(recorded.ticks[11])
    assert control.paused_by == ("user",)
    listener.lesson_paused(1.2, control.paused_by)
    shaded = tuple(listener.surface.get_at(centre))
    assert sum(shaded[:3]) < sum(before[:3])  # darkened by the pause screen
    post(key(pygame.K_p))
    listener.lesson_paused(1.2, control.paused_by)
    assert not control.paused


@pytest.mark.parametrize("event", [key(pygame.K_ESCAPE), pygame.event.Event(pygame.QUIT)])
def test_escape_and_the_close_button_end_the_lesson(viewer, recorded, event):
    listener, _ = viewer
    post(event)
    listener.lesson_tick(recorded.ticks[10])
    assert listener.control.end_reason == WINDOW_CLOSED


def test_v_switches_camera_while_driving(viewer, recorded):
    listener, _ = viewer
    assert listener.camera.kind == "map"
    seen = []
    for k in range(3):
        post(key(pygame.K_v))
        listener.lesson_tick(recorded.ticks[20 + k])
        seen.append(listener.camera.kind)
    assert seen == ["chase", "first-person", "map"]
