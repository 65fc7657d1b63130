"""Scoring a lesson under a profile: severities and categories re-read from the profile, the
verdict (`rules.judge`), the categories by severity or mark, and a CARLA-style driving score.

The driving score is completion x the product of one penalty factor per fault, as in the
CARLA Leaderboard (a vehicle collision 0.60, a red light 0.70, a stop sign 0.80); the rules
CARLA does not score take a factor from their severity.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass, replace
from typing import Any

from citydrive.rules import Profile, Verdict, Violation, judge
from citydrive.rules.profile import MARKS
from citydrive.rules.violation import SEVERITIES

RULE_PENALTIES = {"collision": 0.60, "red_light": 0.70, "stop_sign": 0.80}
"""Penalty factor of one fault of these rules (CARLA Leaderboard values) [-]."""
SEVERITY_PENALTIES = {"dangerous": 0.60, "serious": 0.70, "minor": 0.95, "advice": 1.0}
"""Penalty factor of one fault of any other rule, by its severity [-]."""
FAULT_SEVERITIES = ("minor", "serious", "dangerous")
"""Severities that count as faults (advice does not)."""
DL25_ORDER = (
    "control",
    "move off",
    "use of mirrors",
    "signals",
    "response to signs and signals",
    "use of speed",
    "following distance",
    "progress",
    "junctions",
    "judgement",
    "positioning",
    "pedestrian crossings",
    "awareness and planning",
)
"""The order of the DVSA DL25 marking sheet."""
OTHER_CATEGORY = "other"
"""Category of a rule the profile does not list."""


@dataclass(frozen=True)
class Scored:
    """A violation as judged under the report's profile."""

    violation: Violation
    """With the profile's severity."""
    category: str
    mark: str | None
    """The Turkish form's colour, None under other schemes."""
    penalty: float
    """Its factor in the driving score [-]."""


def score_violations(
    violations: Iterable[Violation], profile: Profile, recorded_under: Profile | None = None
) -> list[Scored]:
    """Each violation with the severity, category and mark `profile` gives its rule.

    A rule with a fixed severity in the profile takes it; a rule whose severity is its own
    (speeding, banded by the excess) keeps the one it was logged with, and so does a fault
    the rule itself made worse than the severity of `recorded_under` (the profile it was
    recorded under: a failure to yield that made the other brake very hard is dangerous,
    as it was shown).
    """
    scored = []
    for violation in violations:
        setting = profile.rules.get(violation.rule)
        base = recorded_under.rules.get(violation.rule) if recorded_under else None
        escalated = (
            base is not None
            and base.severity is not None
            and SEVERITIES.index(violation.severity) > SEVERITIES.index(base.severity)
        )
        if setting is not None and setting.severity is not None and not escalated:
            violation = replace(violation, severity=setting.severity)
        penalty = RULE_PENALTIES.get(violation.rule, SEVERITY_PENALTIES[violation.severity])
        if violation.severity == "advice":
            penalty = 1.0
        scored.append(
            Scored(
                violation=violation,
                category=setting.category if setting else OTHER_CATEGORY,
                mark=setting.mark if setting and profile.scheme == "tr" else None,
                penalty=penalty,
            )
        )
    return scored


def verdict_of(scored: Sequence[Scored], profile: Profile, completed: bool) -> Verdict:
    """The verdict of the faults under `profile` (`rules.judge`): not assessed unless the
    lesson was `completed`."""
    return judge([s.violation for s in scored], profile, completed=completed)


def categories(profile: Profile) -> list[str]:
    """The profile's categories, in the marking sheet's order (DL25 for the UK scheme, the
    profile file's order otherwise)."""
    names = list(dict.fromkeys(setting.category for setting in profile.rules.values()))
    if profile.scheme == "uk":
        rank = {name: i for i, name in enumerate(DL25_ORDER)}
        listed = {name: i for i, name in enumerate(names)}
        names.sort(key=lambda name: (rank.get(name, len(rank)), listed[name]))
    return names


def grid_columns(profile: Profile) -> tuple[str, ...]:
    """The columns of the category grid: the marks (tr) or the fault severities."""
    return MARKS if profile.scheme == "tr" else FAULT_SEVERITIES


def category_grid(scored: Sequence[Scored], profile: Profile) -> list[dict[str, Any]]:
    """One row per category: counts per grid column and the total of faults."""
    columns = grid_columns(profile)
    rows = {name: dict.fromkeys(columns, 0) for name in categories(profile)}
    for s in scored:
        if s.violation.severity not in FAULT_SEVERITIES:
            continue
        key = s.mark if profile.scheme == "tr" else s.violation.severity
        row = rows.setdefault(s.category, dict.fromkeys(columns, 0))
        if key in row:
            row[key] += 1
    return [
        {"category": name, "counts": counts, "faults": sum(counts.values())}
        for name, counts in rows.items()
    ]


def severity_counts(scored: Sequence[Scored]) -> dict[str, int]:
    """Number of violations per severity, every severity listed."""
    counts = dict.fromkeys(SEVERITIES, 0)
    for s in scored:
        counts[s.violation.severity] += 1
    return counts


def driving_score(
    scored: Sequence[Scored], completion: float | None, assessed: bool
) -> dict[str, Any]:
    """The CARLA-style score: completion [0, 1] x the product of the penalties, given only
    to an assessed lesson (one that reached its route's end).

    `completion` is None when it cannot be known (no route geometry); the score is then None,
    as it is for a lesson not `assessed`.
    """
    penalty = 1.0
    for s in scored:
        penalty *= s.penalty
    score = round(completion * penalty, 4) if assessed and completion is not None else None
    return {
        "driving_score": score,
        "completion": None if completion is None else round(completion, 4),
        "penalty": round(penalty, 4),
        "counts": severity_counts(scored),
    }
