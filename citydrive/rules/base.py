"""The shape every rule shares: a small state machine over snapshots.

A rule is idle until its zone or condition arms it; it reports a fault once when the fault is
decided, and keeps a continuous fault (speeding, wrong way, ...) as one window with its start,
end, distance and worst value. After a window it cools down before it can open another.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, ClassVar

from citydrive.physics.types import Controls
from citydrive.rules.places import PlaceNames
from citydrive.rules.thresholds import SECONDS, Threshold
from citydrive.rules.violation import SEVERITIES, Violation
from citydrive.world.snapshot import WorldSnapshot


@dataclass(frozen=True)
class LessonFacts:
    """What rules need to know of the lesson beyond the snapshots."""

    car_length: float
    """[m]"""
    car_width: float
    """[m]"""
    route_edges: tuple[str, ...] = ()
    """The route's roads, both ways."""
    passable_roads: frozenset[str] = frozenset()
    """Those of them with one lane each way, where a broken-down car is passed on the other
    side."""
    places: PlaceNames = field(default_factory=PlaceNames)
    """How messages name roads, junctions and road users."""


@dataclass(frozen=True)
class RuleEvent:
    """A rule's output for one tick: a fault that started (`final` False: warn now, the
    window is still open) or a fault that is decided (`final` True: record it)."""

    violation: Violation
    final: bool
    escalated: bool = False
    """The fault's severity rose above the one last shown: show it again at once."""


class Rule:
    """Base of all rules. Subclasses set `rule_id`, `category`, their threshold constants
    (SI) and the `tunables` among them, and implement `check`."""

    rule_id: ClassVar[str] = ""
    default_severity: ClassVar[str] = "minor"
    tunables: ClassVar[tuple[Threshold, ...]] = ()
    """The thresholds a profile may set, by key with its unit."""

    def __init__(self, facts: LessonFacts, severity: str | None = None, **thresholds: float):
        self.facts = facts
        self.severity = severity or self.default_severity
        for name, value in thresholds.items():
            if not hasattr(type(self), name):
                raise ValueError(f"rule '{self.rule_id}': no threshold named '{name}'")
            setattr(self, name, value)

    def check(self, snapshot: WorldSnapshot, controls: Controls) -> list[RuleEvent]:
        """Look at one tick; return the events it decides."""
        raise NotImplementedError

    def finish(self, snapshot: WorldSnapshot | None) -> list[RuleEvent]:
        """Close whatever is still open at the end of the lesson."""
        return []

    def violation(self, snapshot: WorldSnapshot, **fields: Any) -> Violation:
        """A `Violation` of this rule at the ego's place in `snapshot`."""
        values = {
            "rule": self.rule_id,
            "severity": self.severity,
            "t_start": snapshot.t,
            "t_end": snapshot.t,
            "x": snapshot.ego.x,
            "y": snapshot.ego.y,
            "edge": snapshot.edge_id,
            "lane": snapshot.lane_id,
            "measured": None,
            "threshold": None,
        }
        values.update(fields)
        return Violation(**values)


@dataclass
class _Window:
    started: Any
    """The snapshot where the window opened."""
    odometer: float
    worst: float
    total: float = 0.0
    ticks: int = 0
    context: dict[str, Any] = field(default_factory=dict)
    shown: str = "advice"
    """The severity last shown to the candidate."""
    worst_t: float | None = None
    """When the measure was at its worst [s]."""


class WindowRule(Rule):
    """A continuous fault: opens after `ENTER_AFTER` of the condition, closes after
    `EXIT_AFTER` of its end condition, then cools down for `COOL_DOWN`."""

    ENTER_AFTER: ClassVar[float] = 1.0
    """How long the condition must hold before the window opens [s]."""
    EXIT_AFTER: ClassVar[float] = 0.5
    """How long the end condition must hold before the window closes [s]."""
    COOL_DOWN: ClassVar[float] = 3.0
    """No new window this soon after one closed [s]."""
    tunables = (
        Threshold("enter_after", SECONDS, "ENTER_AFTER", "the fault must last this long to count"),
        Threshold("exit_after", SECONDS, "EXIT_AFTER", "the fault is over once clear this long"),
        Threshold("cool_down", SECONDS, "COOL_DOWN", "no new fault this soon after one ended"),
    )

    def __init__(self, facts: LessonFacts, severity: str | None = None, **thresholds: float):
        super().__init__(facts, severity, **thresholds)
        self._pending: Any = None
        self._pending_worst = 0.0
        self._pending_worst_t = 0.0
        """The worst value since the condition began to hold, before the window opened."""
        self._window: _Window | None = None
        self._clear_since: Any = None
        """The snapshot where the end condition began to hold."""
        self._cool_until = -1.0

    def measure(self, snapshot: WorldSnapshot, controls: Controls) -> tuple[bool, bool, float]:
        """(fault now, clearly over now, value now) for this tick."""
        raise NotImplementedError

    def threshold_value(self, snapshot: WorldSnapshot) -> float:
        """The allowed value the measure is compared with."""
        raise NotImplementedError

    def describe(self, window: _Window, end: Any) -> tuple[str, str]:
        """(severity, message) of a closed window."""
        raise NotImplementedError

    def check(self, snapshot: WorldSnapshot, controls: Controls) -> list[RuleEvent]:
        fault, over, value = self.measure(snapshot, controls)
        t = snapshot.t
        if self._window is None:
            if not fault or t < self._cool_until:
                self._pending = None
                return []
            if self._pending is None:
                self._pending, self._pending_worst, self._pending_worst_t = snapshot, value, t
            if value > self._pending_worst:
                self._pending_worst, self._pending_worst_t = value, t
            if t - self._pending.t < self.ENTER_AFTER - 1e-9:
                return []
            start = self._pending
            self._window = _Window(
                started=start,
                odometer=start.ego.odometer,
                worst=self._pending_worst,
                worst_t=self._pending_worst_t,
            )
            self._clear_since = None
            self._track(value, snapshot)
            opened = self._close(self._window, snapshot, final=False)
            self._window.shown = opened.severity
            return [RuleEvent(opened, final=False)]
        self._track(value, snapshot)
        if over:
            self._clear_since = self._clear_since or snapshot
            if t - self._clear_since.t >= self.EXIT_AFTER - 1e-9:
                return [self._end(self._clear_since, t)]
            return []
        self._clear_since = None
        now = self._close(self._window, snapshot, final=False)
        if SEVERITIES.index(now.severity) > SEVERITIES.index(self._window.shown):
            self._window.shown = now.severity
            return [RuleEvent(now, final=False, escalated=True)]
        return []

    def finish(self, snapshot: WorldSnapshot | None) -> list[RuleEvent]:
        if self._window is None:
            return []
        return [self._end(self._clear_since or snapshot, snapshot.t)]

    def _track(self, value: float, snapshot: WorldSnapshot) -> None:
        window = self._window
        if value > window.worst:
            window.worst, window.worst_t = value, snapshot.t
        window.total += value
        window.ticks += 1
        self.track(window, snapshot)

    def track(self, window: _Window, snapshot: WorldSnapshot) -> None:
        """Hook to gather more context while a window is open."""

    def _end(self, end: Any, now: float) -> RuleEvent:
        """Close the window as it stood at `end` (where it cleared), decided at `now` [s]."""
        window = self._window
        self._window = None
        self._pending = None
        self._cool_until = now + self.COOL_DOWN
        decided = self._close(window, end, final=True)
        rose = SEVERITIES.index(decided.severity) > SEVERITIES.index(window.shown)
        return RuleEvent(decided, final=True, escalated=rose)

    def _close(self, window: _Window, end: Any, final: bool) -> Violation:
        start = window.started
        severity, message = self.describe(window, end)
        context = {
            **window.context,
            "duration_s": round(end.t - start.t, 2),
            "distance_m": round(end.ego.odometer - window.odometer, 1),
            "mean": round(window.total / max(window.ticks, 1), 3),
            "t_worst": round(window.worst_t if window.worst_t is not None else start.t, 2),
        }
        return Violation(
            rule=self.rule_id,
            severity=severity,
            t_start=start.t,
            t_end=end.t if final else start.t,
            x=start.ego.x,
            y=start.ego.y,
            edge=start.edge_id,
            lane=start.lane_id,
            measured=round(window.worst, 3),
            threshold=round(self.threshold_value(start), 3),
            context=context,
            message=message,
        )
