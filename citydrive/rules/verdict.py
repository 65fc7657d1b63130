"""The verdict of a lesson under a profile: a lesson that did not reach its route's end is
not assessed, whatever its faults."""

from __future__ import annotations

from collections import Counter
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

from citydrive.rules.profile import Profile
from citydrive.rules.violation import Violation

NOT_ASSESSED = "incomplete, not assessed"
"""How a lesson that did not reach its route's end is named everywhere."""


@dataclass(frozen=True)
class Verdict:
    """Passed or not, why, and the counts it was judged on; `passed` is never true for a
    lesson that was not assessed."""

    passed: bool
    reason: str
    counts: dict[str, int]
    assessed: bool = True
    """False for a lesson that did not reach its route's end."""

    def to_dict(self) -> dict[str, Any]:
        """Plain mapping for JSON."""
        return {
            "assessed": self.assessed,
            "passed": self.passed,
            "reason": self.reason,
            "counts": dict(self.counts),
        }


def verdict_title(verdict: Mapping[str, Any]) -> str:
    """'passed', 'failed' or `NOT_ASSESSED`, of a verdict's JSON mapping."""
    if not verdict.get("assessed", True):
        return NOT_ASSESSED
    return "passed" if verdict["passed"] else "failed"


def judge(violations: list[Violation], profile: Profile, *, completed: bool) -> Verdict:
    """Judge a lesson's violations under `profile`'s scheme; a lesson not `completed` (its
    route not driven to the end) is not assessed, its faults only counted."""
    verdict = _judge_faults(violations, profile)
    if completed:
        return verdict
    return Verdict(
        False,
        "the lesson did not reach the end of its route"
        + (f" ({verdict.reason})" if any(verdict.counts.values()) else ""),
        verdict.counts,
        assessed=False,
    )


def _judge_faults(violations: list[Violation], profile: Profile) -> Verdict:
    if profile.scheme == "tr":
        marks = Counter(profile.rules[v.rule].mark for v in violations if v.rule in profile.rules)
        counts = {mark: marks.get(mark, 0) for mark in ("red", "yellow", "blue")}
        for mark in ("red", "yellow", "blue"):
            limit = profile.limits[mark]
            if counts[mark] >= limit:
                return Verdict(
                    False, f"{counts[mark]} {mark} item(s): the exam ends at {limit}", counts
                )
        return Verdict(True, "no mark reached its limit", counts)
    severities = Counter(v.severity for v in violations)
    counts = {s: severities.get(s, 0) for s in ("minor", "serious", "dangerous")}
    if counts["dangerous"]:
        return Verdict(False, f"{counts['dangerous']} dangerous fault(s)", counts)
    if counts["serious"]:
        return Verdict(False, f"{counts['serious']} serious fault(s)", counts)
    limit = profile.limits["max_minor"]
    if counts["minor"] > limit:
        return Verdict(False, f"{counts['minor']} driving faults, more than {limit}", counts)
    return Verdict(True, f"{counts['minor']} driving fault(s), none serious or dangerous", counts)
