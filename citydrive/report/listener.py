"""`ReportListener`: makes the lesson's report when the lesson ends (and records it in the
history), as one more follower of the lesson loop."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import replace
from pathlib import Path
from typing import Any

from citydrive.report.build import Report, build_report
from citydrive.report.history_db import record_lesson


class ReportListener:
    """A `LessonListener` whose `lesson_ended` builds the report in the lesson's directory.

    Args:
        db: history database to record the lesson in; None records nothing.
        profile: marking scheme; None for the lesson's own.
        html: also write report.html.
        say: where to tell of a report that could not be made (one line); without it the
            error is raised from `lesson_ended`. The lesson's log is written either way.
    """

    def __init__(
        self,
        db: str | Path | None = None,
        profile: str | None = None,
        html: bool = True,
        say: Callable[[str], None] | None = None,
    ):
        self.db = db
        self.profile = profile
        self.html = html
        self.say = say
        self.report: Report | None = None
        """The report of the last lesson that ended."""
        self.error: Exception | None = None
        """Why the last report could not be made."""

    def lesson_started(self, info: Any) -> None:
        """Forget the previous lesson's report."""
        self.report, self.error = None, None

    def lesson_tick(self, tick: Any) -> None:
        """Nothing to do while the lesson runs: the report reads the files at the end."""

    def lesson_paused(self, t: float, paused_by: tuple[str, ...]) -> None:
        """Nothing to do while paused."""

    def lesson_ended(self, outcome: Any) -> None:
        """Build the report of the lesson in `outcome.out_dir`, then record it in the
        history; either failure is told apart and kept in `error`."""
        try:
            self.report = build_report(outcome.out_dir, profile=self.profile, html=self.html)
        except Exception as error:
            self._failed(error, f"the lesson report could not be made: {error}")
            return
        if self.db is None:
            return
        try:
            recorded = record_lesson(self.db, self.report)
        except Exception as error:
            self._failed(
                error,
                f"the report is in {self.report.json_path}, but the lesson could not be "
                f"recorded in the history database {self.db}: {error}",
            )
            return
        self.report = replace(self.report, recorded=recorded)

    def _failed(self, error: Exception, line: str) -> None:
        self.error = error
        if self.say is None:
            raise error
        self.say(line)
