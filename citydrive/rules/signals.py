"""Traffic lights: red (over the stop line on red) and amber when it could have stopped."""

from __future__ import annotations

from typing import Any

from citydrive.physics.types import Controls
from citydrive.rules.base import Rule, RuleEvent
from citydrive.rules.thresholds import METRES, METRES_PER_S2, SECONDS, TIMES, Threshold
from citydrive.world import link_states
from citydrive.world.snapshot import WorldSnapshot


class RedLightRule(Rule):
    """Crossing the stop line over a link showing red or red-amber: it counts once the
    front of the car is `OVER_LINE` beyond the line, moving or standing, or has crossed the
    junction (one event per signal passage). A car that creeps less far over the line and
    backs out, or waits there until its link is no longer red, is not at fault."""

    rule_id = "red_light"
    default_severity = "serious"
    OVER_LINE = 2.0
    """The front bumper this far beyond the stop line has crossed it [m]."""
    tunables = (
        Threshold(
            "over_line", METRES, "OVER_LINE", "the front this far over the stop line has crossed it"
        ),
    )

    def __init__(self, *args: Any, **kwargs: Any):
        super().__init__(*args, **kwargs)
        self._armed: tuple[Any, float] | None = None
        """(snapshot of the entry on red, odometer then [m])."""

    def check(self, snapshot: WorldSnapshot, controls: Controls) -> list[RuleEvent]:
        entry = snapshot.junction_entry
        if entry is not None and entry.tls_id and entry.link_state in link_states.RED:
            self._armed = (snapshot, snapshot.ego.odometer)
        if self._armed is None:
            return []
        entered, odometer = self._armed
        entry = entered.junction_entry
        exit_ = snapshot.junction_exit
        if exit_ is not None and exit_.to_lane == entry.from_lane:
            self._armed = None  # backed out onto its lane
            return []
        over = self._over_line(snapshot, odometer)
        if exit_ is None and (over is None or over < self.OVER_LINE):
            if over is None and not snapshot.in_junction:
                self._armed = None  # back behind the line
            elif not self._still_red(snapshot, entry):
                self._armed = None  # waited over the line until it could go
            return []
        self._armed = None
        return [
            RuleEvent(
                self.violation(
                    entered,
                    measured=entered.ego.speed,
                    context={
                        "junction": entry.junction_id,
                        "tls": entry.tls_id,
                        "signal": entry.link_state,
                        "over_line_m": None if over is None else round(over, 2),
                        "unit": "m/s when crossing",
                    },
                    message=f"You crossed the stop line at "
                    f"{self.facts.places.junction(entry.junction_id)} on red.",
                ),
                final=True,
            )
        ]

    @staticmethod
    def _over_line(snapshot: WorldSnapshot, odometer: float) -> float | None:
        """How far the front is beyond the line [m]: from the snapshot, or failing that (a
        snapshot that does not say) the distance driven since the entry inside the junction;
        None when neither tells."""
        over = getattr(snapshot, "past_stop_line", None)
        if over is None and snapshot.in_junction:
            over = abs(snapshot.ego.odometer - odometer)
        return over

    @staticmethod
    def _still_red(snapshot: WorldSnapshot, entry: Any) -> bool:
        """True unless the signal states show the entry's link no longer red."""
        index = getattr(entry, "tls_link_index", -1)
        states = snapshot.signals.get(entry.tls_id) if snapshot.signals else None
        if states is None or not 0 <= index < len(states):
            return True
        return states[index] in link_states.RED


class AmberRule(Rule):
    """Crossing on amber when the car could have stopped comfortably before the line."""

    rule_id = "amber"
    default_severity = "minor"
    DECELERATION = 2.8
    """Comfortable deceleration [m/s^2]."""
    REACTION_TIME = 0.5
    """[s]"""
    EASILY_FACTOR = 2.0
    """Serious when the room to stop was this many times what was needed [-]."""
    tunables = (
        Threshold(
            "deceleration",
            METRES_PER_S2,
            "DECELERATION",
            "comfortable braking to stop at the line",
            positive=True,
        ),
        Threshold("reaction_time", SECONDS, "REACTION_TIME", "before the braking begins"),
        Threshold(
            "serious_room", TIMES, "EASILY_FACTOR", "serious with this many times the room needed"
        ),
    )

    def __init__(self, *args: Any, **kwargs: Any):
        super().__init__(*args, **kwargs)
        self._onset: tuple[str, float, float] | None = None

    def check(self, snapshot: WorldSnapshot, controls: Controls) -> list[RuleEvent]:
        stop = snapshot.next_stop
        if stop is not None and stop.tls_id:
            if stop.link_state in link_states.AMBER:
                if self._onset is None or self._onset[0] != stop.junction_id:
                    self._onset = (stop.junction_id, stop.distance, max(snapshot.ego.speed, 0.0))
            else:
                self._onset = None
        entry = snapshot.junction_entry
        if entry is None or entry.link_state not in link_states.AMBER or self._onset is None:
            return []
        junction, distance, speed = self._onset
        self._onset = None
        needed = speed * self.REACTION_TIME + speed * speed / (2 * self.DECELERATION)
        if junction != entry.junction_id or distance <= needed:
            return []
        severity = "serious" if distance > self.EASILY_FACTOR * needed else self.severity
        violation = self.violation(
            snapshot,
            severity=severity,
            measured=distance,
            threshold=needed,
            context={
                "junction": junction,
                "tls": entry.tls_id,
                "signal": "y",
                "unit": "m to the line at amber",
            },
            message=(
                f"You went through amber at {self.facts.places.junction(junction)}: you had "
                f"{distance:.0f} m to stop "
                f"and needed {needed:.0f} m."
            ),
        )
        return [RuleEvent(violation, final=True)]
