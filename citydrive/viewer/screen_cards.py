"""What the start and end screens say, as plain data (no pygame): the lesson, its car and
gearbox, who drives and with what controls, the wheel and pedal check; at the end, why the
lesson ended, its verdict and where its report is."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

from citydrive.rules import verdict_title
from citydrive.viewer.axis_check import AxisRow


@dataclass(frozen=True)
class StartCard:
    """The start screen."""

    lesson: str
    car: str
    """The car's make and model."""
    gearbox: str
    """'manual' or 'automatic'."""
    driver: str = ""
    """What drives: 'keyboard', a wheel's name, or '' where not known (the remote view)."""
    controls: tuple[tuple[str, str], ...] = ()
    """(what, how) lines of the controls help."""
    axes: tuple[AxisRow, ...] = ()
    """The wheel and pedal check, live."""
    waiting: bool = False
    """True in a view that waits for the candidate to start (the remote view)."""


@dataclass(frozen=True)
class EndCard:
    """The end screen."""

    reason: str
    """Why the lesson ended."""
    verdict: str = ""
    """'Passed', 'Failed', 'Incomplete, not assessed', or '' before it was judged."""
    why: str = ""
    """The verdict's reason."""
    report: str = ""
    """The lesson's folder, where its report is ('' where not known)."""

    @property
    def passed(self) -> bool | None:
        """True passed, False failed, None not assessed or not judged."""
        return {"Passed": True, "Failed": False}.get(self.verdict)


def end_card(reason: str, verdict: Mapping[str, Any] | None, report: str = "") -> EndCard:
    """The end screen of a lesson that ended for `reason`, with its verdict's JSON mapping
    (None before it was judged) and the lesson's folder, where its report is."""
    if verdict is None:
        return EndCard(reason, report=report)
    return EndCard(reason, verdict_title(verdict).capitalize(), verdict.get("reason", ""), report)


def outcome_card(outcome: Any) -> EndCard:
    """The end screen of a `LessonOutcome` (or anything with its `reason`, `verdict` and
    `out_dir`)."""
    verdict = getattr(outcome, "verdict", None)
    if verdict is not None and not isinstance(verdict, Mapping):
        verdict = verdict.to_dict()
    out_dir = getattr(outcome, "out_dir", None)
    return end_card(outcome.reason, verdict, "" if out_dir is None else str(out_dir))


def lesson_name(spec: Any) -> str:
    """The lesson's name from a `LessonSpec` or a hello's lesson mapping ('' for none)."""
    name = spec.get("name") if isinstance(spec, Mapping) else getattr(spec, "name", "")
    return name or ""


def lesson_gearbox(spec: Any) -> str:
    """'manual' or 'automatic' from a `LessonSpec` or a hello's lesson mapping."""
    gearbox = spec.get("gearbox") if isinstance(spec, Mapping) else getattr(spec, "gearbox", "")
    return gearbox or "manual"
