"""The view's tests run headless: SDL's dummy video and audio drivers, set before pygame is
imported. Shared here: the artificial city's geometry and one real lesson's ticks."""

from __future__ import annotations

import os

os.environ["SDL_VIDEODRIVER"] = "dummy"
os.environ["SDL_AUDIODRIVER"] = "dummy"
os.environ.setdefault("PYGAME_HIDE_SUPPORT_PROMPT", "1")

import pytest
from lesson_recorder import Recorder

from citydrive.lesson.catalogue import find_lesson
from citydrive.lesson.loop import run_lesson


@pytest.fixture(scope="session")
def recorded(tmp_path_factory):
    """120 s of the signals-and-stops lesson with a harsh brake at 15 s, as the view sees it
    (over J14's stop line and up to J11's traffic light)."""
    recorder = Recorder()
    spec = find_lesson("signals-and-stops").with_overrides(
        duration=120.0, misbehave=("harsh_brake@t=15",)
    )
    run_lesson(spec, tmp_path_factory.mktemp("recorded"), listeners=[recorder])
    return recorder


@pytest.fixture(scope="session")
def geometry(recorded):
    """The artificial city's `RoadGeometry`."""
    return recorded.info.geometry
