"""Following distance: less than a second's gap to the vehicle ahead, at speed, for long."""

from __future__ import annotations

from typing import Any

from citydrive.physics.types import Controls
from citydrive.rules.base import WindowRule, _Window
from citydrive.rules.thresholds import KM_PER_HOUR, SECONDS, Threshold
from citydrive.world.snapshot import WorldSnapshot


class FollowingDistanceRule(WindowRule):
    """Time headway to the leader under `MIN_HEADWAY` above `MIN_SPEED` for `ENTER_AFTER`."""

    rule_id = "following_distance"
    default_severity = "minor"
    MIN_HEADWAY = 1.0
    """[s]"""
    MIN_SPEED = 5.0
    """[m/s]"""
    ENTER_AFTER = 2.0
    EXIT_AFTER = 1.0
    tunables = (
        Threshold("min_headway", SECONDS, "MIN_HEADWAY", "time gap to the vehicle ahead, at least"),
        Threshold("min_speed", KM_PER_HOUR, "MIN_SPEED", "slower the rule rests", positive=True),
        *WindowRule.tunables,
    )

    def measure(self, snapshot: WorldSnapshot, controls: Controls) -> tuple[bool, bool, float]:
        speed = snapshot.ego.speed
        leader = snapshot.leader
        if leader is None or speed < self.MIN_SPEED:
            return False, True, 0.0
        headway = leader.gap / speed
        shortfall = self.MIN_HEADWAY - headway
        return headway < self.MIN_HEADWAY, headway >= self.MIN_HEADWAY, shortfall

    def threshold_value(self, snapshot: WorldSnapshot) -> float:
        return self.MIN_HEADWAY

    def track(self, window: _Window, snapshot: WorldSnapshot) -> None:
        window.context["unit"] = "s of headway missing"
        if snapshot.leader is not None:
            window.context.setdefault("other_vehicle", snapshot.leader.vehicle_id)

    def describe(self, window: _Window, end: Any) -> tuple[str, str]:
        headway = self.MIN_HEADWAY - window.worst
        return (
            self.severity,
            f"You followed too close: {headway:.1f} s behind the vehicle ahead (keep at least "
            f"{self.MIN_HEADWAY:.0f} s, better 2 s).",
        )
