"""Screenshots of the view through each camera on the artificial city, for the README.

Drives the long mixed lesson with the autopilot (with its own traffic) to a moment near a
junction, then draws that tick through the chase, first-person and map cameras in a
1280 x 720 window on SDL's dummy driver (the chase camera's look-ahead and the in-between
smoothing settled over the ticks before it) and saves each, scaled to 800 x 450, as
`docs/view-<camera>.png`. Then the same for the signals-and-stops lesson approaching the
traffic lights of a signalised junction (their traffic-signals-ahead sign still before the
car), through the first-person and chase cameras, as `docs/view-signals-<camera>.png`.

    .venv/bin/python tools/view_screenshots.py [--at 92] [--signals-at 96] [--out docs]
"""

from __future__ import annotations

import argparse
import os
from pathlib import Path
from tempfile import TemporaryDirectory

os.environ.setdefault("SDL_VIDEODRIVER", "dummy")
os.environ.setdefault("SDL_AUDIODRIVER", "dummy")
os.environ.setdefault("PYGAME_HIDE_SUPPORT_PROMPT", "1")

import pygame

from citydrive.lesson.catalogue import find_lesson
from citydrive.lesson.loop import run_lesson
from citydrive.viewer.cameras import CAMERA_NAMES
from citydrive.viewer.listener import ViewerListener
from citydrive.viewer.window import DEFAULT_SIZE, Window

SHOT_SIZE = (800, 450)
"""[px]"""
SIGNAL_CAMERAS = ("first-person", "chase")
"""The cameras pictured at the signalised junction."""


class TickRecorder:
    """A lesson listener that keeps the lesson's start and every tick in memory."""

    def __init__(self):
        self.info, self.ticks = None, []

    def lesson_started(self, info):
        self.info = info

    def lesson_tick(self, tick):
        self.ticks.append(tick)

    def lesson_paused(self, t, paused_by):
        pass

    def lesson_ended(self, outcome):
        pass


def shoot(lesson: str, at: float, cameras, out: Path, prefix: str) -> None:
    """Drive `lesson` to time `at` [s] and save its last tick through each of `cameras` as
    `<out>/<prefix><camera>.png`."""
    recorder = TickRecorder()
    spec = find_lesson(lesson).with_overrides(duration=at)
    with TemporaryDirectory() as scratch:
        run_lesson(spec, Path(scratch), listeners=[recorder])
    window = Window(DEFAULT_SIZE)
    for camera in cameras:
        viewer = ViewerListener(None, window=window, camera=camera)
        viewer.lesson_started(recorder.info)
        for tick in recorder.ticks[-100:]:
            viewer.lesson_tick(tick)
        shot = pygame.transform.smoothscale(viewer.surface, SHOT_SIZE)
        path = out / f"{prefix}{camera}.png"
        pygame.image.save(shot, str(path))
        print(path)
    window.close()


def main() -> int:
    """Save one screenshot per camera, and the signalised junction's."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--at", type=float, default=92.0, help="lesson time pictured [s]")
    parser.add_argument(
        "--signals-at",
        type=float,
        default=96.0,
        help="signals-and-stops lesson time pictured (before the lights) [s]",
    )
    parser.add_argument("--out", type=Path, default=Path("docs"))
    args = parser.parse_args()
    args.out.mkdir(parents=True, exist_ok=True)
    shoot("long-mixed", args.at, CAMERA_NAMES, args.out, "view-")
    shoot("signals-and-stops", args.signals_at, SIGNAL_CAMERAS, args.out, "view-signals-")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
