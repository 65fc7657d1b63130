"""Re-scoring a recorded lesson: the rule book run again over its world log
(`lesson.world_log`), under the lesson's own profile or another, as it ran live — the same
facts (car, route, places), the same snapshots and controls tick by tick, the windows still
open closed at the last tick."""

from __future__ import annotations

from pathlib import Path

from citydrive.cars import load_car
from citydrive.lesson.facts import lesson_facts
from citydrive.lesson.world_log import WORLD_LOG, read_world_log
from citydrive.report.network import load_geometry
from citydrive.report.source import LessonSource
from citydrive.rules import Profile, RuleBook, Violation


class RescoreError(ValueError):
    """A lesson cannot be re-scored (no world log, no network, no car)."""


def rescore(source: LessonSource, profile: Profile) -> list[Violation]:
    """The violations the rule book of `profile` finds in the recorded lesson `source`, by
    start time."""
    directory = Path(source.directory)
    if not (directory / WORLD_LOG).is_file():
        raise RescoreError(
            f"{directory}: no {WORLD_LOG} (lessons recorded before it was kept cannot be re-scored)"
        )
    header, lesson = source.record.header, source.lesson
    geometry = load_geometry(lesson.get("network"))
    if geometry is None:
        raise RescoreError(f"{directory}: the network {lesson.get('network')} cannot be read")
    route = list(lesson.get("route_edges") or header.get("route_edges") or [])
    car = load_car(str(header.get("car") or lesson.get("car")))
    book = RuleBook(profile, lesson_facts(car, geometry, route))
    snapshot = None
    for _, snapshot, controls in read_world_log(directory):
        book.check(snapshot, controls)
    return book.finish(snapshot)
