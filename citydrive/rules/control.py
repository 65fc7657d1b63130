"""Car control: harsh braking, stalling, undue hesitation, leaving the lesson route."""

from __future__ import annotations

import math
from typing import Any

from citydrive.physics.types import Controls
from citydrive.rules.base import Rule, RuleEvent, WindowRule, _Window
from citydrive.rules.thresholds import (
    DEGREES,
    KM_PER_HOUR,
    METRES,
    METRES_PER_S2,
    PERCENT,
    SECONDS,
    Threshold,
)
from citydrive.units import to_kmh, wrap_angle
from citydrive.world.snapshot import WorldSnapshot


class HarshBrakingRule(Rule):
    """Deceleration over a speed-banded limit without the hazard lights, once per stop."""

    rule_id = "harsh_braking"
    default_severity = "minor"
    LIMIT_SLOW = 5.0
    """Allowed deceleration below `SLOW_BELOW` [m/s^2]."""
    LIMIT = 4.0
    """Allowed deceleration in between [m/s^2]."""
    LIMIT_FAST = 3.5
    """Allowed deceleration above `FAST_ABOVE` [m/s^2]."""
    SLOW_BELOW = 5.0
    """[m/s]"""
    FAST_ABOVE = 20.0
    """[m/s]"""
    RELEASED = 1.5
    """The episode ends once the deceleration falls under this [m/s^2]."""
    tunables = (
        Threshold("limit_slow", METRES_PER_S2, "LIMIT_SLOW", "allowed braking when slow"),
        Threshold("limit", METRES_PER_S2, "LIMIT", "allowed braking in between"),
        Threshold("limit_fast", METRES_PER_S2, "LIMIT_FAST", "allowed braking when fast"),
        Threshold("slow_below", KM_PER_HOUR, "SLOW_BELOW", "slower than this is slow"),
        Threshold("fast_above", KM_PER_HOUR, "FAST_ABOVE", "faster than this is fast"),
        Threshold("released", METRES_PER_S2, "RELEASED", "braking under this ends the stop"),
    )

    def __init__(self, *args: Any, **kwargs: Any):
        super().__init__(*args, **kwargs)
        self._braking = False

    def limit(self, speed: float) -> float:
        """Allowed deceleration at `speed` [m/s^2]."""
        if speed < self.SLOW_BELOW:
            return self.LIMIT_SLOW
        return self.LIMIT_FAST if speed > self.FAST_ABOVE else self.LIMIT

    def check(self, snapshot: WorldSnapshot, controls: Controls) -> list[RuleEvent]:
        ego = snapshot.ego
        deceleration = -ego.acceleration if ego.speed >= 0 else ego.acceleration
        if deceleration < self.RELEASED:
            self._braking = False
            return []
        speed_before = abs(ego.speed) + deceleration * 0.1
        allowed = self.limit(speed_before)
        if self._braking or deceleration <= allowed or controls.indicator == "hazard":
            return []
        self._braking = True
        violation = self.violation(
            snapshot,
            measured=deceleration,
            threshold=allowed,
            context={"speed_kmh": round(to_kmh(speed_before), 1), "unit": "m/s^2"},
            message=f"You braked harshly ({deceleration:.1f} m/s²) at "
            f"{to_kmh(speed_before):.0f} km/h.",
        )
        return [RuleEvent(violation, final=True)]


class StallRule(Rule):
    """The engine stalled."""

    rule_id = "stall"
    default_severity = "minor"

    def __init__(self, *args: Any, **kwargs: Any):
        super().__init__(*args, **kwargs)
        self._running = True

    def check(self, snapshot: WorldSnapshot, controls: Controls) -> list[RuleEvent]:
        was_running, self._running = self._running, snapshot.ego.engine_running
        if self._running or not was_running:
            return []
        violation = self.violation(
            snapshot, context={"unit": ""}, message="You stalled the engine."
        )
        return [RuleEvent(violation, final=True)]


class HesitationRule(WindowRule):
    """Far below the speed the road allows, for long, where nothing else sets the pace.

    The road allows the lower of the limit and the comfortable speed of the tightest curve
    ahead, sqrt(`LATERAL_ACCELERATION` / curvature). The rule rests where something else
    sets the pace: a leader within `LEADER_HEADWAY` at that speed, a junction or a stop line
    near; before the car's first move-off; while the engine is stalled (the stall is its own
    fault); and once the car has stopped on the last edge of the route. Slower traffic ahead
    going the car's way lowers the allowed speed to its own."""

    rule_id = "hesitation"
    default_severity = "minor"
    SPEED_SHARE = 0.4
    """Under this share of the speed the road allows is too slow [-]."""
    LATERAL_ACCELERATION = 2.0
    """Comfortable sideways acceleration in a curve [m/s^2]."""
    LEADER_HEADWAY = 4.0
    """A vehicle ahead closer than this many seconds at the allowed speed sets the pace [s]."""
    TRAFFIC_RANGE = 60.0
    """Vehicles going the car's way up to this far ahead are its traffic [m] ..."""
    TRAFFIC_SIDE = 8.0
    """... within this far to either side [m]."""
    TRAFFIC_HEADING = math.radians(45.0)
    """... and heading within this of the car's heading [rad]."""
    JUNCTION_CLEAR = 40.0
    """No stop line this close [m]."""
    MOVED_OFF = 0.5
    """The car has moved off once it went faster than this [m/s]."""
    ENTER_AFTER = 10.0
    EXIT_AFTER = 2.0
    tunables = (
        Threshold(
            "speed_share",
            PERCENT,
            "SPEED_SHARE",
            "under this share of the speed the road allows is too slow",
        ),
        Threshold(
            "lateral_acceleration",
            METRES_PER_S2,
            "LATERAL_ACCELERATION",
            "comfortable sideways in a curve: the speed allowed there",
        ),
        Threshold(
            "leader_headway",
            SECONDS,
            "LEADER_HEADWAY",
            "a vehicle this close ahead in time sets the pace",
        ),
        Threshold("traffic_range", METRES, "TRAFFIC_RANGE", "traffic this far ahead ..."),
        Threshold("traffic_side", METRES, "TRAFFIC_SIDE", "... this far to either side ..."),
        Threshold(
            "traffic_heading",
            DEGREES,
            "TRAFFIC_HEADING",
            "... heading within this of the car sets the pace",
        ),
        Threshold(
            "junction_clear", METRES, "JUNCTION_CLEAR", "the rule rests this close to a stop line"
        ),
        Threshold("moved_off", KM_PER_HOUR, "MOVED_OFF", "faster than this the car has moved off"),
        *WindowRule.tunables,
    )

    def __init__(self, *args: Any, **kwargs: Any):
        super().__init__(*args, **kwargs)
        self._moved_off = False
        self._arrived_on: str | None = None
        """The last route edge, once the car stopped on it."""
        self._allowed: float | None = None

    def allowed_speed(self, snapshot: WorldSnapshot) -> float | None:
        """The speed the road allows [m/s]: the limit, or less in a tight curve ahead."""
        limit = snapshot.speed_limit
        curvature = getattr(snapshot, "curvature_ahead", None)
        if limit is not None and curvature:
            limit = min(limit, math.sqrt(self.LATERAL_ACCELERATION / curvature))
        return limit

    def measure(self, snapshot: WorldSnapshot, controls: Controls) -> tuple[bool, bool, float]:
        speed = abs(snapshot.ego.speed)
        self._moved_off = self._moved_off or speed > self.MOVED_OFF
        if getattr(snapshot, "at_route_end", False) and speed < self.MOVED_OFF:
            self._arrived_on = snapshot.edge_id
        allowed = self.allowed_speed(snapshot)
        if allowed is not None:
            traffic = self._traffic_speed(snapshot)
            allowed = allowed if traffic is None else min(allowed, traffic)
        if allowed is None or self._resting(snapshot, allowed):
            return False, True, 0.0
        self._allowed = allowed
        share = speed / allowed
        return share < self.SPEED_SHARE, share >= self.SPEED_SHARE, self.SPEED_SHARE - share

    def _resting(self, snapshot: WorldSnapshot, allowed: float) -> bool:
        """True where the rule does not judge (see the class)."""
        stop, leader = snapshot.next_stop, snapshot.leader
        return (
            allowed <= 0.0
            or not self._moved_off
            or not snapshot.ego.engine_running
            or (self._arrived_on is not None and snapshot.edge_id == self._arrived_on)
            or snapshot.in_junction
            or snapshot.lane_id is None
            or (stop is not None and stop.distance < self.JUNCTION_CLEAR)
            or (leader is not None and leader.gap < self.LEADER_HEADWAY * allowed)
        )

    def _traffic_speed(self, snapshot: WorldSnapshot) -> float | None:
        """Mean speed of the vehicles ahead going the car's way [m/s], None if none."""
        ego = snapshot.ego
        c, s = math.cos(ego.heading), math.sin(ego.heading)
        speeds = []
        for v in snapshot.nearby:
            dx, dy = v.x - ego.x, v.y - ego.y
            ahead, side = dx * c + dy * s, -dx * s + dy * c
            turn = wrap_angle(v.heading - ego.heading)
            if (
                0.0 < ahead < self.TRAFFIC_RANGE
                and abs(side) < self.TRAFFIC_SIDE
                and abs(turn) < self.TRAFFIC_HEADING
            ):
                speeds.append(v.speed)
        return sum(speeds) / len(speeds) if speeds else None

    def threshold_value(self, snapshot: WorldSnapshot) -> float:
        return self.SPEED_SHARE

    def track(self, window: _Window, snapshot: WorldSnapshot) -> None:
        window.context["unit"] = "share of the allowed speed missing"
        if self._allowed is not None:
            window.context.setdefault("allowed_kmh", round(to_kmh(self._allowed), 1))

    def describe(self, window: _Window, end: Any) -> tuple[str, str]:
        return (
            self.severity,
            f"You drove far below the limit on {self.facts.places.place(window.started.edge_id)} "
            "with the road clear.",
        )


class RouteRule(Rule):
    """Leaving the lesson route (advice: the instructor re-plans or ends the lesson)."""

    rule_id = "off_route"
    default_severity = "advice"
    GRACE = 2.0
    """Off the route this long counts [s]."""
    tunables = (Threshold("grace", SECONDS, "GRACE", "off the route this long counts"),)

    def __init__(self, *args: Any, **kwargs: Any):
        super().__init__(*args, **kwargs)
        self._off_since: Any = None
        self._reported = False
        self._route = set(self.facts.route_edges)

    def check(self, snapshot: WorldSnapshot, controls: Controls) -> list[RuleEvent]:
        edge = snapshot.edge_id
        if not self._route or edge is None or snapshot.in_junction or edge in self._route:
            self._off_since = None
            return []
        self._off_since = self._off_since or snapshot
        if self._reported or snapshot.t - self._off_since.t < self.GRACE:
            return []
        return [self._report(edge)]

    def finish(self, snapshot: WorldSnapshot | None) -> list[RuleEvent]:
        """A lesson that ends with the car off its route (it left the route too far) gets
        the advice even before `GRACE` is over."""
        if self._off_since is None or self._reported:
            return []
        return [self._report(self._off_since.edge_id)]

    def _report(self, edge: str) -> RuleEvent:
        self._reported = True
        violation = self.violation(
            self._off_since,
            context={"unit": ""},
            message=f"You left the lesson route onto {self.facts.places.place(edge)}.",
        )
        return RuleEvent(violation, final=True)
