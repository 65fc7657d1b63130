"""`LessonRecorder`: the lesson's own files, written by one more listener of the session —
`lesson.json` (the resolved lesson), the lesson log, the world log, and at the end
`violations.json` and `summary.json`."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from citydrive.lesson.listeners import LessonInfo, TickReport
from citydrive.lesson.log import LessonLog
from citydrive.lesson.records import tick_record, write_json
from citydrive.lesson.world_log import WorldLog


class LessonRecorder:
    """Writes a lesson's files into `out_dir`; the log lines are flushed as the lesson runs,
    so a lesson that stops keeps everything up to then.

    Args:
        step: the lesson's tick, written in the log's header [s].
    """

    def __init__(self, out_dir: Path, step: float):
        self.out_dir = out_dir
        self.step = step
        self._info: LessonInfo | None = None
        self._log: LessonLog | None = None
        self._world_log: WorldLog | None = None

    def lesson_started(self, info: LessonInfo) -> None:
        """Write `lesson.json` and the log's header; open the world log."""
        self._info = info
        spec = info.spec
        write_json(
            self.out_dir / "lesson.json", {**spec.to_document(), "route_edges": list(info.route)}
        )
        self._log = LessonLog(self.out_dir)
        self._world_log = WorldLog(self.out_dir)
        self._log.header(
            {
                "lesson": spec.to_document(),
                "route_edges": list(info.route),
                "car": info.car.name,
                "engine": spec.engine,
                "step_s": self.step,
                **({"notices": list(info.notices)} if info.notices else {}),
            }
        )

    def lesson_tick(self, tick: TickReport) -> None:
        """One line in the lesson log and one in the world log."""
        assert self._log is not None and self._world_log is not None, "lesson_started first"
        self._log.tick(tick_record(tick))
        self._world_log.tick(tick.to_record())

    def lesson_paused(self, t: float, paused_by: tuple[str, ...]) -> None:
        """Nothing is written while the lesson is paused."""

    def lesson_ended(self, outcome: Any) -> None:
        """The log's end line, `violations.json` and `summary.json`."""
        if self._log is None or self._world_log is None or self._info is None:
            return
        end: dict[str, Any] = {"t": outcome.simulated_seconds, "reason": outcome.reason}
        end["completed"] = outcome.completed
        if outcome.late_events:
            end["events"] = list(outcome.late_events)
        if outcome.city_notes:
            end["city_notes"] = list(outcome.city_notes)
        self._log.end(end)
        self._world_log.close()
        info = self._info
        write_json(
            self.out_dir / "violations.json",
            {
                "profile": info.profile.name,
                "verdict": outcome.verdict.to_dict(),
                "violations": [v.to_dict() for v in outcome.violations],
            },
        )
        write_json(
            self.out_dir / "summary.json",
            {
                "lesson": info.spec.name,
                "car": info.car.name,
                "engine": info.spec.engine,
                "seed": info.spec.seed,
                "simulated_seconds": round(outcome.simulated_seconds, 3),
                "distance_m": round(outcome.distance, 2),
                "completed": outcome.completed,
                "reason": outcome.reason,
                "started_at": outcome.started_at,
            },
        )
