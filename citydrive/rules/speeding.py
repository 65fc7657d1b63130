"""Speeding: over the limit by more than max(3 km/h, 5 %) for at least a second."""

from __future__ import annotations

from typing import Any

from citydrive.physics.types import Controls
from citydrive.rules.base import WindowRule, _Window
from citydrive.rules.thresholds import KM_PER_HOUR, PERCENT, Threshold
from citydrive.units import KMH, from_kmh, to_kmh
from citydrive.world.snapshot import WorldSnapshot


class SpeedingRule(WindowRule):
    """One episode from the first second over the tolerance until back at the limit; the
    severity comes from the peak excess over the limit."""

    rule_id = "speeding"
    default_severity = "minor"
    TOLERANCE_ABSOLUTE = 3.0 * KMH
    """Excess ignored, at least [m/s]."""
    TOLERANCE_RELATIVE = 0.05
    """Excess ignored, as a share of the limit [-]."""
    SERIOUS_ABOVE = 0.30
    """Peak excess over the limit, as a share, from which the episode is serious [-]."""
    DANGEROUS_ABOVE = 0.50
    """... and dangerous [-]."""
    ENTER_AFTER = 1.0
    EXIT_AFTER = 0.3
    tunables = (
        Threshold(
            "tolerance",
            KM_PER_HOUR,
            "TOLERANCE_ABSOLUTE",
            "excess over the limit ignored, at least",
        ),
        Threshold(
            "tolerance", PERCENT, "TOLERANCE_RELATIVE", "... or this share of the limit if more"
        ),
        Threshold(
            "serious_above", PERCENT, "SERIOUS_ABOVE", "a peak this far over the limit is serious"
        ),
        Threshold(
            "dangerous_above", PERCENT, "DANGEROUS_ABOVE", "... and this far over, dangerous"
        ),
        *WindowRule.tunables,
    )

    def __init__(self, *args: Any, **kwargs: Any):
        super().__init__(*args, **kwargs)
        self._road_limit: float | None = None
        """The limit of the last road (not junction) the car was on [m/s]."""
        self._limit_now: float | None = None

    def _limit(self, snapshot: WorldSnapshot) -> float | None:
        """The limit now [m/s]. Inside a junction the snapshot gives the higher of the
        limits of the roads the car comes from and goes into; it is never taken below the
        limit of the road the car came from (a log that has SUMO's internal-lane speed, a
        turn's design speed, is no limit)."""
        limit = snapshot.speed_limit
        if snapshot.in_junction:
            if limit is None or (self._road_limit is not None and limit < self._road_limit):
                limit = self._road_limit
        elif limit is not None:
            self._road_limit = limit
        else:
            limit = self._road_limit
        self._limit_now = limit
        return limit

    def measure(self, snapshot: WorldSnapshot, controls: Controls) -> tuple[bool, bool, float]:
        limit = self._limit(snapshot)
        if limit is None:
            return False, True, 0.0
        excess = abs(snapshot.ego.speed) - limit
        return excess > self.tolerance(limit), excess <= 0.0, excess

    def tolerance(self, limit: float) -> float:
        """The excess over `limit` [m/s] that is tolerated [m/s]."""
        return max(self.TOLERANCE_ABSOLUTE, self.TOLERANCE_RELATIVE * limit)

    def threshold_value(self, snapshot: WorldSnapshot) -> float:
        """The excess over the limit that is tolerated [m/s], in the unit of `measured`."""
        return self.tolerance(self._limit_now or 0.0)

    def track(self, window: _Window, snapshot: WorldSnapshot) -> None:
        window.context.setdefault("limit_kmh", round(to_kmh(self._limit_now or 0.0), 1))
        window.context["unit"] = "m/s over the limit"

    def describe(self, window: _Window, end: Any) -> tuple[str, str]:
        limit = from_kmh(window.context.get("limit_kmh", 0.0))
        share = window.worst / limit if limit > 0 else 0.0
        severity = "minor"
        if share > self.DANGEROUS_ABOVE:
            severity = "dangerous"
        elif share > self.SERIOUS_ABOVE:
            severity = "serious"
        window.context["peak_kmh"] = round(to_kmh(limit + window.worst), 1)
        message = (
            f"You drove at up to {window.context['peak_kmh']:.0f} km/h where the limit is "
            f"{window.context['limit_kmh']:.0f} km/h."
        )
        return severity, message
