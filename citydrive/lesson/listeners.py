"""What the lesson loop tells those who follow it (the view, the server, the console)."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any, Protocol

from citydrive.lesson.control import InstructorMessage
from citydrive.physics.types import Controls, VehicleState
from citydrive.rules import VIOLATION_RECORD_SCHEMA, Violation, Warning
from citydrive.world.records import (
    controls_from_record,
    record_schema,
    snapshot_from_record,
    to_record,
)
from citydrive.world.snapshot import WorldSnapshot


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
    profile: Any = None
    """The rule `Profile` the lesson is marked by."""
    notices: tuple[str, ...] = ()
    """What a candidate should know about the network before the lesson."""


@dataclass(frozen=True)
class TickReport:
    """One tick of the lesson, after the rules have run: the one record of a tick that the
    logs, the server's stream and its clients share (`to_record`, `from_record`)."""

    t: float
    """[s]"""
    state: VehicleState
    """The ego's state (the snapshot's `ego`)."""
    controls: Controls
    snapshot: WorldSnapshot
    warnings: tuple[Warning, ...]
    """Live warnings to show now."""
    violations: tuple[Violation, ...]
    """Violations decided this tick."""
    messages: tuple[InstructorMessage, ...]
    """Instructor messages that arrived this tick."""
    drills: tuple[dict[str, Any], ...] = ()
    """Log events of the drills placed (or refused) this tick."""

    def to_record(self) -> dict[str, Any]:
        """The tick as plain JSON data: the snapshot and controls exactly as the rules saw
        them (`world.records`), the warnings, the violations in their `violations.json`
        form, and the messages. `TICK_RECORD_SCHEMA` is its schema. Made once a tick and
        shared (the world log and the server's stream both write it): do not change it."""
        record = self.__dict__.get("_record")
        if record is None:
            record = {
                "t": self.t,
                "snapshot": to_record(self.snapshot),
                "controls": to_record(self.controls),
                "warnings": to_record(self.warnings),
                "violations": [v.to_dict() for v in self.violations],
                "messages": to_record(self.messages),
            }
            object.__setattr__(self, "_record", record)  # a frozen dataclass's own cache
        return record

    @classmethod
    def from_record(cls, record: Mapping[str, Any]) -> TickReport:
        """The tick that `to_record` wrote (drills are not part of the record)."""
        snapshot = snapshot_from_record(record["snapshot"])
        return cls(
            t=record["t"],
            state=snapshot.ego,
            controls=controls_from_record(record["controls"]),
            snapshot=snapshot,
            warnings=tuple(Warning(**w) for w in record["warnings"]),
            violations=tuple(Violation(**v) for v in record["violations"]),
            messages=tuple(InstructorMessage(**m) for m in record["messages"]),
        )


TICK_RECORD_SCHEMA: dict[str, Any] = {
    "type": "object",
    "properties": {
        "t": {"type": "number"},
        "snapshot": record_schema(WorldSnapshot),
        "controls": record_schema(Controls),
        "warnings": record_schema(tuple[Warning, ...]),
        "violations": {"type": "array", "items": VIOLATION_RECORD_SCHEMA},
        "messages": record_schema(tuple[InstructorMessage, ...]),
    },
    "required": ["t", "snapshot", "controls", "warnings", "violations", "messages"],
}
"""JSON Schema of `TickReport.to_record`, derived from the dataclasses themselves."""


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
