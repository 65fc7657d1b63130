"""`RuleBook`: runs a profile's rules over each snapshot and keeps the lesson's violations;
turns them into live warnings, each with the severity that will be recorded (shown again the
moment an open fault becomes more severe), and gives advice with a cool-down."""

from __future__ import annotations

from dataclasses import dataclass

from citydrive.physics.types import Controls
from citydrive.rules.base import LessonFacts, Rule
from citydrive.rules.profile import Profile
from citydrive.rules.registry import RULE_CLASSES
from citydrive.rules.violation import Violation
from citydrive.world import link_states
from citydrive.world.snapshot import WorldSnapshot

MOVED_OFF = 0.5
"""The car has moved off once it went this fast [m/s], or once its engine stalled (which
takes a gear: an attempt to move off). Nothing decided before is a fault: a candidate preparing at
the start, in neutral."""
WARNING_COOL_DOWN = 5.0
"""Advice is given again no sooner than this [s]."""
RED_AHEAD_MARGIN = 1.5
"""Warn of a red light when the room to stop is under this many comfortable stops [-]."""
COMFORT_DECELERATION = 2.5
"""[m/s^2]"""


@dataclass(frozen=True)
class Warning:
    """One line to show the candidate now."""

    t: float
    rule: str
    severity: str
    message: str
    escalated: bool = False
    """An open fault became more severe than it was shown."""


class RuleBook:
    """The rules of `profile` for one lesson."""

    def __init__(self, profile: Profile, facts: LessonFacts):
        self.profile = profile
        self.rules: list[Rule] = [
            RULE_CLASSES[rule_id](facts, setting.severity, **setting.thresholds)
            for rule_id, setting in profile.rules.items()
        ]
        self.violations: list[Violation] = []
        self._warned_at: dict[str, float] = {}
        self._shown: set[tuple[str, float]] = set()
        self._moved_off_at: float | None = None
        """When the car first moved off [s]; None before."""
        self._engine_was_running = True
        """Faults open and shown: (rule, start [s]); a fault decided without having been
        shown open is shown when it is decided."""

    def check(self, snapshot: WorldSnapshot, controls: Controls) -> list[Warning]:
        """Run every rule on one tick; returns the warnings to show now."""
        warnings = []
        ego = snapshot.ego
        stalled = self._engine_was_running and not ego.engine_running
        self._engine_was_running = ego.engine_running
        if self._moved_off_at is None and (abs(ego.speed) >= MOVED_OFF or stalled):
            self._moved_off_at = snapshot.t
        for rule in self.rules:
            for event in rule.check(snapshot, controls):
                violation = event.violation
                if self._moved_off_at is None:
                    continue  # before the first move-off: preparing, not driving
                if event.final:
                    self.violations.append(violation)
                key = (violation.rule, violation.t_start)
                if event.escalated:
                    message = f"{violation.message} It is now a {violation.severity} fault."
                    warnings.append(
                        Warning(snapshot.t, violation.rule, violation.severity, message, True)
                    )
                elif not event.final or key not in self._shown:
                    warnings.append(
                        Warning(snapshot.t, violation.rule, violation.severity, violation.message)
                    )
                if event.final:
                    self._shown.discard(key)
                else:
                    self._shown.add(key)
        warnings += self._advice(snapshot)
        return warnings

    def finish(self, snapshot: WorldSnapshot | None) -> list[Violation]:
        """Close open windows at the end of the lesson; returns all violations by start."""
        if snapshot is not None and self._moved_off_at is not None:
            for rule in self.rules:
                self.violations += [event.violation for event in rule.finish(snapshot)]
        self.violations.sort(key=lambda v: (v.t_start, v.rule))
        return self.violations

    def _advise(self, t: float, rule: str, message: str) -> list[Warning]:
        last = self._warned_at.get(rule)
        if last is not None and t - last < WARNING_COOL_DOWN:
            return []
        self._warned_at[rule] = t
        return [Warning(t, rule, "advice", message)]

    def _advice(self, snapshot: WorldSnapshot) -> list[Warning]:
        stop = snapshot.next_stop
        speed = snapshot.ego.speed
        if stop is None or not stop.tls_id or stop.link_state not in link_states.RED or speed < 3.0:
            return []
        needed = speed * speed / (2 * COMFORT_DECELERATION)
        if stop.distance > RED_AHEAD_MARGIN * needed:
            return []
        return self._advise(snapshot.t, "advice_red_ahead", "Red light ahead: slow down.")
