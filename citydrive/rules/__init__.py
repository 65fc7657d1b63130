"""Rules: traffic-rule checks over snapshots, violations, profiles and verdicts."""

from citydrive.rules.base import LessonFacts
from citydrive.rules.book import RuleBook, Warning
from citydrive.rules.profile import Profile, load_profile
from citydrive.rules.verdict import NOT_ASSESSED, Verdict, judge, verdict_title
from citydrive.rules.violation import VIOLATION_RECORD_SCHEMA, Violation

__all__ = [
    "NOT_ASSESSED",
    "VIOLATION_RECORD_SCHEMA",
    "LessonFacts",
    "Profile",
    "RuleBook",
    "Verdict",
    "Violation",
    "Warning",
    "judge",
    "load_profile",
    "verdict_title",
]
