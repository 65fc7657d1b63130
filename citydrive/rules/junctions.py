"""Junction rules: stop signs, giving way, and stopping inside a junction."""

from __future__ import annotations

import math
from typing import Any

from citydrive.physics.types import Controls
from citydrive.rules.base import Rule, RuleEvent
from citydrive.rules.thresholds import KM_PER_HOUR, METRES, METRES_PER_S2, SECONDS, Threshold
from citydrive.world import link_states
from citydrive.world.snapshot import WorldSnapshot


class StopSignRule(Rule):
    """At a stop sign or all-way stop the car must come to a full stop within `STOP_ZONE`
    before the line; checked when it enters the junction."""

    rule_id = "stop_sign"
    default_severity = "serious"
    STOP_ZONE = 4.0
    """The full stop must happen this close to the line [m]."""
    STOPPED_SPEED = 0.1
    """A full stop [m/s]."""
    tunables = (
        Threshold("stop_zone", METRES, "STOP_ZONE", "the full stop must be this close to the line"),
        Threshold("stopped_speed", KM_PER_HOUR, "STOPPED_SPEED", "this slow is a full stop"),
    )

    def __init__(self, *args: Any, **kwargs: Any):
        super().__init__(*args, **kwargs)
        self._junction: str | None = None
        self._slowest = math.inf

    def check(self, snapshot: WorldSnapshot, controls: Controls) -> list[RuleEvent]:
        stop = snapshot.next_stop
        if (
            stop is not None
            and stop.link_state in link_states.STOP_SIGN
            and stop.distance <= self.STOP_ZONE
        ):
            if stop.junction_id != self._junction:
                self._junction, self._slowest = stop.junction_id, math.inf
            self._slowest = min(self._slowest, abs(snapshot.ego.speed))
        entry = snapshot.junction_entry
        if entry is None or entry.link_state not in link_states.STOP_SIGN:
            return []
        slowest = self._slowest if self._junction == entry.junction_id else abs(snapshot.ego.speed)
        self._junction, self._slowest = None, math.inf
        if slowest <= self.STOPPED_SPEED:
            return []
        kind = "all-way stop" if entry.link_state == "w" else "stop sign"
        violation = self.violation(
            snapshot,
            measured=slowest,
            threshold=self.STOPPED_SPEED,
            context={
                "junction": entry.junction_id,
                "sign": kind,
                "unit": "m/s, slowest at the line",
            },
            message=f"You did not stop at the {kind} of "
            f"{self.facts.places.junction(entry.junction_id)}.",
        )
        return [RuleEvent(violation, final=True)]


class YieldRule(Rule):
    """Entering a junction over a link that gives way (`link_states.YIELDING`) when a road user
    with priority over the car's way, on a way that crosses or merges with it and near the
    conflict, began to brake hard only after the car had crossed its stop line: the car made
    it brake. Foes and who gives way to whom come from the snapshot's `junction_foes`."""

    rule_id = "failure_to_yield"
    default_severity = "serious"
    FOE_DECELERATION = 3.0
    """A foe braking harder than this had to give way to the car [m/s^2]."""
    DANGEROUS_DECELERATION = 6.0
    """... and harder than this was put in danger [m/s^2]."""
    WATCH_TIME = 3.0
    """How long after entering the foes are watched [s]."""
    FOE_RANGE = 40.0
    """Foes this close to the conflict point, and not past it, count [m]."""
    tunables = (
        Threshold(
            "foe_deceleration",
            METRES_PER_S2,
            "FOE_DECELERATION",
            "a road user with priority braking harder had to give way",
        ),
        Threshold(
            "dangerous_deceleration",
            METRES_PER_S2,
            "DANGEROUS_DECELERATION",
            "... and braking harder than this was put in danger",
        ),
        Threshold(
            "watch_time", SECONDS, "WATCH_TIME", "how long after entering others are watched"
        ),
        Threshold("foe_range", METRES, "FOE_RANGE", "others this close to the conflict count"),
    )

    def __init__(self, *args: Any, **kwargs: Any):
        super().__init__(*args, **kwargs)
        self._watch: tuple[Any, float, frozenset[str]] | None = None
        """(entry snapshot, watched until [s], foes already braking hard at the entry)."""
        self._foes: dict[str, Any] = {}
        """Priority foes seen since the entry, by vehicle id: their latest record."""
        self._speeds: dict[str, float] = {}
        self._previous_t = 0.0

    def check(self, snapshot: WorldSnapshot, controls: Controls) -> list[RuleEvent]:
        dt = snapshot.t - self._previous_t
        self._previous_t = snapshot.t
        speeds = {v.id: v.speed for v in snapshot.nearby}
        previous, self._speeds = self._speeds, speeds
        braking = {
            vid: (previous[vid] - speed) / dt
            for vid, speed in speeds.items()
            if vid in previous and dt > 0
        }
        entry = snapshot.junction_entry
        if entry is not None and entry.link_state in link_states.YIELDING:
            already = frozenset(v for v, d in braking.items() if d > self.FOE_DECELERATION)
            self._watch, self._foes = (snapshot, snapshot.t + self.WATCH_TIME, already), {}
        if self._watch is None:
            return []
        entered, until, already = self._watch
        if snapshot.t > until + 1e-9:
            self._watch = None
            return []
        for foe in getattr(snapshot, "junction_foes", ()):
            if foe.ego_yields and not foe.foe_yields:
                self._foes[foe.vehicle_id] = foe
        worst, culprit = 0.0, None
        for vid, foe in self._foes.items():
            deceleration = braking.get(vid, 0.0)
            near = 0.0 <= foe.foe_distance < self.FOE_RANGE
            if near and vid not in already and deceleration > worst:
                worst, culprit = deceleration, foe
        if worst <= self.FOE_DECELERATION:
            return []
        self._watch = None
        junction = entered.junction_entry.junction_id
        violation = self.violation(
            entered,
            severity="dangerous" if worst > self.DANGEROUS_DECELERATION else self.severity,
            measured=worst,
            threshold=self.FOE_DECELERATION,
            context={
                "junction": junction,
                "other_vehicle": culprit.vehicle_id,
                "link_state": entered.junction_entry.link_state,
                "other_link_state": culprit.link_state,
                "unit": "m/s^2 the other braked",
            },
            message=f"You did not give way at {self.facts.places.junction(junction)}: "
            f"{self.facts.places.vehicle(culprit.vehicle_id)}, which had priority, had to "
            "brake hard.",
        )
        return [RuleEvent(violation, final=True)]


class JunctionStopRule(Rule):
    """Standing inside a junction with nothing blocking the way, once per junction."""

    rule_id = "stop_in_junction"
    default_severity = "minor"
    STOPPED_SPEED = 0.5
    """[m/s]"""
    MIN_TIME = 2.0
    """Standing this long counts [s]."""
    BLOCKED_GAP = 10.0
    """A leader this close means the car is held up, not at fault [m]."""
    tunables = (
        Threshold("stopped_speed", KM_PER_HOUR, "STOPPED_SPEED", "this slow is standing"),
        Threshold("min_time", SECONDS, "MIN_TIME", "standing this long counts"),
        Threshold(
            "blocked_gap", METRES, "BLOCKED_GAP", "a vehicle ahead this close holds the car up"
        ),
    )

    def __init__(self, *args: Any, **kwargs: Any):
        super().__init__(*args, **kwargs)
        self._since: Any = None
        self._reported: str | None = None

    def check(self, snapshot: WorldSnapshot, controls: Controls) -> list[RuleEvent]:
        if not snapshot.in_junction:
            self._since, self._reported = None, None
            return []
        blocked = snapshot.leader is not None and snapshot.leader.gap < self.BLOCKED_GAP
        if abs(snapshot.ego.speed) >= self.STOPPED_SPEED or blocked:
            self._since = None
            return []
        self._since = self._since or snapshot
        junction = snapshot.edge_id
        if snapshot.t - self._since.t < self.MIN_TIME or self._reported == junction:
            return []
        self._reported = junction
        violation = self.violation(
            self._since,
            t_end=snapshot.t,
            measured=snapshot.t - self._since.t,
            threshold=self.MIN_TIME,
            context={"junction": junction, "unit": "s standing"},
            message=f"You stopped inside {self.facts.places.junction(junction)} with the way "
            "clear.",
        )
        return [RuleEvent(violation, final=True)]
