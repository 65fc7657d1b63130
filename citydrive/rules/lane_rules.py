"""Where the car is on the road: wrong way, off road, lane keeping."""

from __future__ import annotations

import math
from typing import Any

from citydrive.physics.types import Controls
from citydrive.rules.base import WindowRule, _Window
from citydrive.rules.thresholds import DEGREES, KM_PER_HOUR, METRES, SECONDS, Threshold
from citydrive.world.snapshot import WorldSnapshot


class WrongWayRule(WindowRule):
    """Moving against the lane's direction on a normal lane, except to pass a broken-down
    vehicle (standing, hazard lights on) on the car's own side of the road."""

    rule_id = "wrong_way"
    default_severity = "serious"
    HEADING_AGAINST = math.radians(120.0)
    """Heading error from which the car faces against the lane [rad]."""
    MIN_SPEED = 0.5
    """Slower movement is not counted [m/s]."""
    ENTER_AFTER = 1.0
    EXIT_AFTER = 1.0
    PASSING_AHEAD = 45.0
    """A broken-down vehicle this far ahead of the car is being passed [m] ..."""
    PASSING_BEHIND = 30.0
    """... and still is until the car is this far beyond its front [m] ..."""
    PASSING_SIDE = (1.0, 1.6)
    """... when it stands this far to the car's right [m, m per m of lane width], and the car
    is on a road with one lane each way (`LessonFacts.passable_roads`)."""
    tunables = (
        Threshold(
            "heading_against",
            DEGREES,
            "HEADING_AGAINST",
            "facing this far from the lane's direction is against it",
        ),
        Threshold("min_speed", KM_PER_HOUR, "MIN_SPEED", "slower movement is not counted"),
        Threshold(
            "passing_ahead",
            METRES,
            "PASSING_AHEAD",
            "a broken-down car this far ahead is being passed",
        ),
        Threshold(
            "passing_behind",
            METRES,
            "PASSING_BEHIND",
            "... and still is until the car is this far past it",
        ),
        *WindowRule.tunables,
    )

    def measure(self, snapshot: WorldSnapshot, controls: Controls) -> tuple[bool, bool, float]:
        if snapshot.lane_id is None or snapshot.in_junction or snapshot.heading_error is None:
            return False, True, 0.0
        if self._passing(snapshot):
            return False, True, 0.0
        error = abs(snapshot.heading_error)
        # A car reversing while facing against the lane moves with it: judge the motion.
        along = snapshot.ego.speed * math.cos(snapshot.heading_error)
        against = error > self.HEADING_AGAINST and snapshot.ego.speed > self.MIN_SPEED
        return against and along < -self.MIN_SPEED, not against, error

    def threshold_value(self, snapshot: WorldSnapshot) -> float:
        return self.HEADING_AGAINST

    def _passing(self, snapshot: WorldSnapshot) -> bool:
        if snapshot.edge_id not in self.facts.passable_roads:
            return False
        ego = snapshot.ego
        cos_h, sin_h = math.cos(ego.heading), math.sin(ego.heading)
        near, far = self.PASSING_SIDE[0], self.PASSING_SIDE[1] * (snapshot.lane_width or 3.2)
        for other in snapshot.nearby:
            if not getattr(other, "broken_down", False):
                continue
            turn = math.atan2(
                math.sin(other.heading - ego.heading), math.cos(other.heading - ego.heading)
            )
            if abs(turn) > math.radians(30.0):
                continue
            dx, dy = other.x - ego.x, other.y - ego.y
            ahead, right = dx * cos_h + dy * sin_h, dx * sin_h - dy * cos_h
            if (
                -(other.length + self.PASSING_BEHIND) < ahead < self.PASSING_AHEAD
                and near < right < far
            ):
                return True
        return False

    def track(self, window: _Window, snapshot: WorldSnapshot) -> None:
        window.context["unit"] = "rad"

    def describe(self, window: _Window, end: Any) -> tuple[str, str]:
        where = self.facts.places.place(window.started.edge_id)
        return self.severity, f"You drove the wrong way on {where}."


class OffRoadRule(WindowRule):
    """Part of the car beyond the drivable area (lanes a passenger car may use and junction
    areas; not sidewalks, bike lanes or walking areas) by more than `MARGIN`; one episode
    with its worst distance, from the snapshot's `off_road_distance`."""

    rule_id = "off_road"
    default_severity = "serious"
    MARGIN = 0.5
    """The farthest corner of the car this far beyond the edge of the road counts [m]."""
    BACK_ON = 0.25
    """The episode ends once the car is back within this of the edge [m]."""
    ENTER_AFTER = 0.3
    EXIT_AFTER = 1.0
    tunables = (
        Threshold(
            "margin", METRES, "MARGIN", "a corner this far beyond the edge of the road counts"
        ),
        Threshold("back_on", METRES, "BACK_ON", "back within this of the edge ends the fault"),
        *WindowRule.tunables,
    )

    def measure(self, snapshot: WorldSnapshot, controls: Controls) -> tuple[bool, bool, float]:
        beyond = getattr(snapshot, "off_road_distance", None)
        if beyond is None:
            return False, True, 0.0  # not measured: nothing to judge
        return beyond > self.MARGIN, beyond <= self.BACK_ON, beyond

    def threshold_value(self, snapshot: WorldSnapshot) -> float:
        return self.MARGIN

    def track(self, window: _Window, snapshot: WorldSnapshot) -> None:
        window.context["unit"] = "m beyond the edge of the road"

    def describe(self, window: _Window, end: Any) -> tuple[str, str]:
        distance = end.ego.odometer - window.odometer
        return (
            self.severity,
            f"You drove {window.worst:.1f} m beyond the edge of the road for {distance:.0f} m.",
        )


class LaneKeepingRule(WindowRule):
    """Drifting from the lane centre or across lanes outside a signalled lane change."""

    rule_id = "lane_keeping"
    default_severity = "minor"
    MAX_OFFSET = 0.6
    """Allowed offset from the lane centre [m]."""
    MAX_HEADING_ERROR = 0.5
    """Allowed angle to the lane [rad]."""
    MIN_SPEED = 3.0
    """Below this speed (manoeuvring) the rule rests [m/s]."""
    LANE_CHANGE_GRACE = 3.0
    """While and after indicating the rule rests this long [s]."""
    NEW_LANE_GRACE = 1.0
    """After the car's lane changes the rule rests this long [s]."""
    OFF_ROAD_GRACE = 3.0
    """After coming back onto the road the rule rests this long [s]."""
    OFF_ROAD_REST = 0.5
    """The car's footprint this far beyond the edge of the road is off the road, the
    off-road rule's fault, even while the snapshot still names a lane; the rule rests [m]."""
    ENTER_AFTER = 1.0
    EXIT_AFTER = 1.0
    tunables = (
        Threshold("max_offset", METRES, "MAX_OFFSET", "allowed offset from the lane centre"),
        Threshold("max_heading_error", DEGREES, "MAX_HEADING_ERROR", "allowed angle to the lane"),
        Threshold("min_speed", KM_PER_HOUR, "MIN_SPEED", "slower (manoeuvring) the rule rests"),
        Threshold(
            "lane_change_grace", SECONDS, "LANE_CHANGE_GRACE", "rests this long after indicating"
        ),
        Threshold("new_lane_grace", SECONDS, "NEW_LANE_GRACE", "rests this long on a new lane"),
        Threshold("off_road_grace", SECONDS, "OFF_ROAD_GRACE", "rests this long back on the road"),
        Threshold(
            "off_road_rest",
            METRES,
            "OFF_ROAD_REST",
            "rests this far beyond the edge (an off-road fault)",
        ),
        *WindowRule.tunables,
    )

    def __init__(self, *args: Any, **kwargs: Any):
        super().__init__(*args, **kwargs)
        self._grace_until = -1.0
        self._last_lane: str | None = None

    def measure(self, snapshot: WorldSnapshot, controls: Controls) -> tuple[bool, bool, float]:
        lane = snapshot.lane_id
        if controls.indicator in ("left", "right"):
            self._grace_until = snapshot.t + self.LANE_CHANGE_GRACE
        changed = lane != self._last_lane and lane is not None and not snapshot.in_junction
        if changed and self._last_lane is not None:
            # Crossing into another lane is judged by the indicator, wrong-way and off-road
            # rules; this rule restarts its count on the new lane.
            self._grace_until = max(self._grace_until, snapshot.t + self.NEW_LANE_GRACE)
        beyond = getattr(snapshot, "off_road_distance", None) or 0.0
        if lane is None or beyond > self.OFF_ROAD_REST:
            self._grace_until = max(self._grace_until, snapshot.t + self.OFF_ROAD_GRACE)
        if lane is not None and not snapshot.in_junction:
            self._last_lane = lane
        resting = (
            lane is None
            or snapshot.in_junction
            or snapshot.lateral_offset is None
            or abs(snapshot.ego.speed) < self.MIN_SPEED
            or snapshot.t < self._grace_until
        )
        if resting:
            return False, True, 0.0
        offset = abs(snapshot.lateral_offset)
        heading = abs(snapshot.heading_error or 0.0)
        fault = offset > self.MAX_OFFSET or self.MAX_HEADING_ERROR < heading < math.radians(120)
        return fault, offset <= self.MAX_OFFSET / 2, offset

    def threshold_value(self, snapshot: WorldSnapshot) -> float:
        return self.MAX_OFFSET

    def track(self, window: _Window, snapshot: WorldSnapshot) -> None:
        window.context["unit"] = "m from the lane centre"

    def describe(self, window: _Window, end: Any) -> tuple[str, str]:
        where = self.facts.places.place(window.started.edge_id)
        return (
            self.severity,
            f"You did not keep to your lane on {where} (off centre by {window.worst:.1f} m).",
        )
