"""What the lesson loop tells those who follow it (the view, the server, the console)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Protocol

from citydrive.lesson.control import InstructorMessage


@dataclass(frozen=True)
class LessonInfo:
    """Handed to listeners once, before the first tick."""

    spec: Any
    """The `LessonSpec`."""
    car: Any
    """The `CarSpec`."""
    geometry: Any
    """The network's `RoadGeometry`."""
    route: tuple[str, ...]
    control: Any
    """The `LessonControl` listeners may use to pause, resume or end the lesson."""


@dataclass(frozen=True)
class TickReport:
    """One tick of the lesson, after the rules have run."""

    t: float
    """[s]"""
    state: Any
    """The ego's `VehicleState`."""
    controls: Any
    snapshot: Any
    """The `WorldSnapshot`."""
    warnings: tuple[Any, ...]
    """Live warnings to show now (`rules.Warning`)."""
    violations: tuple[Any, ...]
    """Violations decided this tick."""
    messages: tuple[InstructorMessage, ...]
    """Instructor messages that arrived this tick."""
    record: dict
    """The tick's line in the lesson log."""


class LessonListener(Protocol):
    """Follows a lesson. Every method is called on the loop's thread and must be quick."""

    def lesson_started(self, info: LessonInfo) -> None: ...

    def lesson_tick(self, tick: TickReport) -> None: ...

    def lesson_paused(self, t: float, paused_by: tuple[str, ...]) -> None:
        """Called about 60 times a second while the lesson is paused."""
        ...

    def lesson_ended(self, outcome: Any) -> None: ...

    # Optional: a listener may also have `lesson_between(since: float) -> None`, called about
    # 60 times a second while a paced lesson waits for its next tick, with the simulated
    # time since the wait began, just after the last tick was handed out [s] (the view draws
    # in-between frames with it). Like `lesson_tick`, an exception in it ends the lesson.
