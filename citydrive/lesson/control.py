"""`LessonControl`: what others may ask of a running lesson (pause, resume, end, a message to
the candidate, a drill), and `Pacer`, which holds the loop to real time or a multiple of it.

The loop reads the control once a tick; a server thread, the view or an input device may
write it. Nothing here steps the simulation.
"""

from __future__ import annotations

import threading
import time
from collections import deque
from collections.abc import Callable
from dataclasses import dataclass

FRAME_TIME = 1.0 / 60.0
"""Wall time between in-between frames while the pacer waits [s]."""


@dataclass(frozen=True)
class InstructorMessage:
    """A line for the candidate, from the instructor (shown in the HUD, kept in the log)."""

    text: str
    source: str = "instructor"
    note: bool = False
    """True for an instructor's note: logged, not shown to the candidate."""


@dataclass(frozen=True)
class DrillRequest:
    """An instructor's request for a drill (`lesson.drills.DRILLS`) at the next tick."""

    kind: str
    source: str = "instructor"


class LessonControl:
    """Thread-safe requests to a running lesson."""

    def __init__(self) -> None:
        self._lock = threading.Lock()
        self._paused_by: set[str] = set()
        self._end_reason: str | None = None
        self._messages: deque[InstructorMessage] = deque()
        self._drills: deque[DrillRequest] = deque()

    def pause(self, who: str = "user") -> None:
        """Hold the lesson until every party that paused it resumes."""
        with self._lock:
            self._paused_by.add(who)

    def resume(self, who: str = "user") -> None:
        """Lift `who`'s pause."""
        with self._lock:
            self._paused_by.discard(who)

    @property
    def paused(self) -> bool:
        """True while anyone holds the lesson."""
        with self._lock:
            return bool(self._paused_by)

    @property
    def paused_by(self) -> tuple[str, ...]:
        """Who holds the lesson, sorted."""
        with self._lock:
            return tuple(sorted(self._paused_by))

    def end(self, reason: str = "ended by the user") -> None:
        """End the lesson at the next tick."""
        with self._lock:
            self._end_reason = self._end_reason or reason

    @property
    def end_reason(self) -> str | None:
        """Why the lesson must end, None while it goes on."""
        with self._lock:
            return self._end_reason

    def send(self, message: InstructorMessage) -> None:
        """Queue a message for the next tick."""
        with self._lock:
            self._messages.append(message)

    def request_drill(self, request: DrillRequest) -> None:
        """Queue a drill for the next tick."""
        with self._lock:
            self._drills.append(request)

    def take_drills(self) -> list[DrillRequest]:
        """The drills requested since the last call."""
        with self._lock:
            taken = list(self._drills)
            self._drills.clear()
            return taken

    def take_messages(self) -> list[InstructorMessage]:
        """The messages queued since the last call."""
        with self._lock:
            taken = list(self._messages)
            self._messages.clear()
            return taken


class Pacer:
    """Holds simulated time to wall time x `speed`; `speed` None runs as fast as possible.
    Time spent paused does not count."""

    def __init__(self, speed: float | None):
        if speed is not None and speed <= 0:
            raise ValueError(f"speed: expected a factor > 0, got {speed}")
        self.speed = speed
        self._origin = time.perf_counter()
        self._simulated_at_origin = 0.0
        self._between_cost = 0.0
        """Wall time the last in-between call took [s]."""

    def restart(self, simulated: float) -> None:
        """Count from now on, `simulated` [s] due now (at the first tick, after a pause)."""
        self._origin = time.perf_counter()
        self._simulated_at_origin = simulated

    def wait_until(
        self,
        simulated: float,
        between: Callable[[float], None] | None = None,
        frame_time: float = FRAME_TIME,
    ) -> None:
        """Sleep until simulated time `simulated` [s] is due. While it waits, `between` is
        called every `frame_time` [s] of wall time with the simulated time gone by since the
        wait began [s] (for in-between frames of a view), but never when its last call took
        longer than the time left, so it does not make the next tick late."""
        if self.speed is None:
            return
        due = self._origin + (simulated - self._simulated_at_origin) / self.speed
        began = time.perf_counter()
        next_frame = began + frame_time
        while True:
            now = time.perf_counter()
            if now >= due:
                return
            if between is None:
                time.sleep(due - now)
                return
            if now >= next_frame:
                if due - now <= self._between_cost:
                    time.sleep(due - now)  # no time for another frame
                    return
                between((now - began) * self.speed)
                after = time.perf_counter()
                self._between_cost = min(after - now, frame_time)  # one slow frame: not forever
                next_frame = max(next_frame + frame_time, after)
            time.sleep(max(min(due, next_frame) - time.perf_counter(), 0.0))
