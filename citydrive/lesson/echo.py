"""`ConsoleEcho`: a lesson told as text lines — notices at the start, each live warning,
and a progress line every simulated ten seconds."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from citydrive.lesson.listeners import LessonInfo, TickReport
from citydrive.units import to_kmh

PROGRESS_EVERY = 10.0
"""Simulated time between progress lines [s]."""


class ConsoleEcho:
    """Says the lesson to `warn` (notices, warnings) and `progress` (where the car is);
    either may be None."""

    def __init__(self, warn: Callable[[str], None] | None, progress: Callable[[str], None] | None):
        self.warn, self.progress = warn, progress

    def lesson_started(self, info: LessonInfo) -> None:
        """The network's notices."""
        if self.warn:
            for notice in info.notices:
                self.warn(f"note: {notice}")

    def lesson_tick(self, tick: TickReport) -> None:
        """Each warning; a progress line every `PROGRESS_EVERY`."""
        if self.warn:
            for w in tick.warnings:
                self.warn(f"t={tick.t:6.1f} s  {w.severity.upper():<9} {w.message}")
        if self.progress and round(tick.t * 1e6) % round(PROGRESS_EVERY * 1e6) == 0:
            where = tick.snapshot.edge_id or "off road"
            state = tick.state
            self.progress(
                f"t={tick.t:6.1f} s  {to_kmh(state.speed):5.1f} km/h  "
                f"{state.odometer:7.0f} m  {where}"
            )

    def lesson_paused(self, t: float, paused_by: tuple[str, ...]) -> None:
        """Nothing to say while paused."""

    def lesson_ended(self, outcome: Any) -> None:
        """The caller prints the outcome."""
