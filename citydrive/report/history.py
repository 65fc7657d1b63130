"""A candidate's history from the database: their lessons, faults per km by category over the
lessons, and what got better and what did not."""

from __future__ import annotations

from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

from citydrive.report.history_db import open_history
from citydrive.rules import verdict_title

FAULTS = ("minor", "serious", "dangerous")
"""Severities counted as faults."""
RECENT_LESSONS = 3
"""At most this many of the latest lessons are compared with the ones before."""
CHANGE_SHARE = 0.2
"""A change of faults per km smaller than this share of the earlier rate is no change [-]."""


@dataclass(frozen=True)
class LessonEntry:
    """One lesson in a candidate's history."""

    lesson_id: str
    started_at: str | None
    recorded_at: str
    name: str
    profile: str
    passed: bool
    verdict: str
    distance_m: float
    """[m]"""
    duration_s: float
    """[s]"""
    complete: bool
    """The log has its end line."""
    assessed: bool
    """The route was driven to its end; a lesson not assessed is listed but left out of the
    trends."""
    report_html: str | None
    """Where its report page was written, if known."""
    driving_score: float | None
    faults: int
    by_category: dict[str, int]
    """Faults per category."""

    @property
    def verdict_title(self) -> str:
        """'passed', 'failed' or 'incomplete, not assessed' (`rules.verdict_title`)."""
        return verdict_title({"assessed": self.assessed, "passed": self.passed})

    @property
    def date(self) -> str:
        """When it was driven (else recorded), as recorded (ISO 8601)."""
        return self.started_at or self.recorded_at

    def per_km(self, category: str) -> float | None:
        """Faults of `category` per km driven [1/km]; None for a lesson without distance."""
        if self.distance_m <= 0:
            return None
        return self.by_category.get(category, 0) / (self.distance_m / 1000.0)


@dataclass(frozen=True)
class Trend:
    """Faults per km of one category: the latest lessons against the earlier ones."""

    category: str
    earlier_per_km: float | None
    """[1/km]"""
    recent_per_km: float | None
    """[1/km]"""
    change: str
    """'improved', 'worse', 'no change', or 'not enough lessons'."""


@dataclass(frozen=True)
class CandidateHistory:
    """Everything `citydrive history` shows."""

    candidate: str
    lessons: list[LessonEntry]
    """Oldest first."""
    categories: list[str]
    """Categories with faults in any lesson, by the number of faults."""
    trends: list[Trend]

    def to_dict(self) -> dict[str, Any]:
        """Plain mapping for JSON."""
        return {
            "candidate": self.candidate,
            "lessons": [{**asdict(e), "date": e.date} for e in self.lessons],
            "categories": self.categories,
            "faults_per_km": {
                c: [_rounded(e.per_km(c)) for e in self.lessons] for c in self.categories
            },
            "trends": [
                {
                    **asdict(t),
                    "earlier_per_km": _rounded(t.earlier_per_km),
                    "recent_per_km": _rounded(t.recent_per_km),
                }
                for t in self.trends
            ],
        }


def _rounded(value: float | None) -> float | None:
    return None if value is None else round(value, 3)


def candidates(db_path: str | Path) -> list[str]:
    """Every candidate in the database, by name."""
    connection = open_history(db_path)
    try:
        return [row[0] for row in connection.execute("SELECT name FROM candidates ORDER BY name")]
    finally:
        connection.close()


def candidate_lessons(db_path: str | Path, candidate: str) -> list[LessonEntry]:
    """The candidate's lessons, oldest first (unknown start times by when recorded)."""
    connection = open_history(db_path)
    try:
        rows = connection.execute(
            "SELECT l.id, l.started_at, l.recorded_at, l.name, l.profile, l.passed, "
            "l.verdict_reason, l.distance_m, l.duration_s, l.complete, l.driving_score, "
            "l.assessed, l.report_html "
            "FROM lessons l JOIN candidates c ON c.id = l.candidate_id WHERE c.name = ? "
            "ORDER BY COALESCE(l.started_at, l.recorded_at), l.recorded_at, l.id",
            (candidate,),
        ).fetchall()
        counts: dict[str, dict[str, int]] = {}
        marks = ",".join("?" * len(FAULTS))
        for lesson_id, category, count in connection.execute(
            "SELECT v.lesson_id, v.category, COUNT(*) FROM violations v "
            "JOIN lessons l ON l.id = v.lesson_id JOIN candidates c ON c.id = l.candidate_id "
            f"WHERE c.name = ? AND v.severity IN ({marks}) GROUP BY v.lesson_id, v.category",
            (candidate, *FAULTS),
        ):
            counts.setdefault(lesson_id, {})[category] = count
    finally:
        connection.close()
    return [
        LessonEntry(
            lesson_id=row[0],
            started_at=row[1],
            recorded_at=row[2],
            name=row[3],
            profile=row[4],
            passed=bool(row[5]),
            verdict=row[6],
            distance_m=row[7],
            duration_s=row[8],
            complete=bool(row[9]),
            driving_score=row[10],
            assessed=bool(row[11]),
            report_html=row[12],
            faults=sum(counts.get(row[0], {}).values()),
            by_category=dict(sorted(counts.get(row[0], {}).items())),
        )
        for row in rows
    ]


def _rate(lessons: list[LessonEntry], category: str) -> float | None:
    km = sum(e.distance_m for e in lessons) / 1000.0
    if km <= 0:
        return None
    return sum(e.by_category.get(category, 0) for e in lessons) / km


def trends(lessons: list[LessonEntry], categories: list[str]) -> list[Trend]:
    """Per category: faults per km over the latest lessons (up to `RECENT_LESSONS`, at most
    half of them) against the lessons before."""
    if len(lessons) < 2:
        return [Trend(c, None, _rate(lessons, c), "not enough lessons") for c in categories]
    recent_count = min(RECENT_LESSONS, len(lessons) // 2)
    earlier, recent = lessons[:-recent_count], lessons[-recent_count:]
    found = []
    for category in categories:
        before, now = _rate(earlier, category), _rate(recent, category)
        if before is None or now is None:
            change = "not enough lessons"
        elif now < before * (1 - CHANGE_SHARE):
            change = "improved"
        elif now > before * (1 + CHANGE_SHARE) and now > 0:
            change = "worse"
        else:
            change = "no change"
        found.append(Trend(category, before, now, change))
    return found


def candidate_history(db_path: str | Path, candidate: str) -> CandidateHistory:
    """The candidate's lessons, categories with faults, and trends."""
    lessons = candidate_lessons(db_path, candidate)
    totals: dict[str, int] = {}
    for lesson in lessons:
        for category, count in lesson.by_category.items():
            totals[category] = totals.get(category, 0) + count
    order = sorted(totals, key=lambda c: (-totals[c], c))
    assessed = [lesson for lesson in lessons if lesson.assessed]
    return CandidateHistory(candidate, lessons, order, trends(assessed, order))
