"""Indicators: before turns at junctions, before lane changes, and when moving off."""

from __future__ import annotations

from typing import Any

from citydrive.physics.types import TURN_SIDES, Controls
from citydrive.rules.base import Rule, RuleEvent
from citydrive.rules.thresholds import KM_PER_HOUR, METRES, SECONDS, Threshold
from citydrive.world.snapshot import WorldSnapshot


class IndicatorRule(Rule):
    """The matching indicator must be on for `MIN_TIME` (or `MIN_DISTANCE`) before a turn,
    a lane change, or moving off from standing at the side of the road."""

    rule_id = "indicator"
    default_severity = "minor"
    MIN_TIME = 1.0
    """[s]"""
    MIN_DISTANCE = 30.0
    """[m]"""
    MOVE_OFF_STANDING = 3.0
    """Standing this long away from junctions and traffic, then moving, is moving off [s]:
    the first time in the lesson, and from the kerb (pulled over) later; not after a stall
    in the middle of the road."""
    KERB_OFFSET = 0.5
    """Standing this far right of the centre of the right-most lane is pulled over [m]."""
    MOVING_SPEED = 0.5
    """[m/s]"""
    LANE_CHANGE_HYSTERESIS = 0.5
    """A lane change counts once the front bumper is this far inside the new lane [m]."""
    SWERVE_TIME = 5.0
    """Back into the lane left without signalling within this is one swerve, one fault [s]."""
    tunables = (
        Threshold("min_time", SECONDS, "MIN_TIME", "indicate at least this long before ..."),
        Threshold("min_distance", METRES, "MIN_DISTANCE", "... or this far before"),
        Threshold(
            "move_off_standing",
            SECONDS,
            "MOVE_OFF_STANDING",
            "standing this long, then going, is moving off",
        ),
        Threshold(
            "kerb_offset", METRES, "KERB_OFFSET", "this far right of the lane centre is pulled over"
        ),
        Threshold("moving_speed", KM_PER_HOUR, "MOVING_SPEED", "faster than this is moving"),
        Threshold(
            "lane_change_hysteresis",
            METRES,
            "LANE_CHANGE_HYSTERESIS",
            "a lane change counts this far inside the new lane",
        ),
        Threshold(
            "swerve_time", SECONDS, "SWERVE_TIME", "back within this is one swerve, one fault"
        ),
    )

    def __init__(self, *args: Any, **kwargs: Any):
        super().__init__(*args, **kwargs)
        self._side = "off"
        self._since: tuple[float, float] = (0.0, 0.0)
        self._at_entry: tuple[str, float, float] | None = None
        self._last_lane: tuple[str, str, int] | None = None
        """The lane the car is counted in: (lane id, edge, index)."""
        self._crossing: tuple[str, bool] | None = None
        """The lane the front has crossed into, and whether the change was signalled then."""
        self._swerve: tuple[tuple[str, int, int], float] | None = None
        """The last unsignalled change ((edge, from index, to index), when [s])."""
        self._standing_since: float | None = 0.0
        self._moved_off = False
        """The car has moved off once in the lesson."""
        self._at_kerb = False
        """The car stands pulled over at the kerb."""

    def _held(self, side: str, t: float, odometer: float) -> bool:
        if self._side != side:
            return False
        return (
            t - self._since[0] >= self.MIN_TIME - 1e-9
            or odometer - self._since[1] >= self.MIN_DISTANCE
        )

    def check(self, snapshot: WorldSnapshot, controls: Controls) -> list[RuleEvent]:
        t, ego = snapshot.t, snapshot.ego
        events: list[RuleEvent] = []
        if snapshot.junction_entry is not None:
            self._at_entry = (self._side, t - self._since[0], ego.odometer - self._since[1])
        exit_ = snapshot.junction_exit
        if exit_ is not None and exit_.direction in TURN_SIDES and self._at_entry is not None:
            needed = TURN_SIDES[exit_.direction]
            side, held_time, held_distance = self._at_entry
            ok = side == needed and (
                held_time >= self.MIN_TIME - 1e-9 or held_distance >= self.MIN_DISTANCE
            )
            if not ok:
                what = "a U-turn" if exit_.direction in ("t", "T") else f"a {needed} turn"
                events.append(
                    self._fault(
                        snapshot,
                        held_time if side == needed else 0.0,
                        f"You did not indicate {needed} before {what} at "
                        f"{self.facts.places.junction(exit_.junction_id)}.",
                        {"junction": exit_.junction_id, "movement": exit_.direction},
                    )
                )
        if exit_ is not None:
            self._at_entry = None
        events += self._lane_change(snapshot)
        events += self._moving_off(snapshot)
        if controls.indicator != self._side:
            self._side, self._since = controls.indicator, (t, ego.odometer)
        return events

    def _lane_change(self, snapshot: WorldSnapshot) -> list[RuleEvent]:
        """A lane change counts once the front is `LANE_CHANGE_HYSTERESIS` inside the new
        lane, judged by the indicator when it crossed the line; going back to the lane just
        left within `SWERVE_TIME` of an unsignalled change is the same swerve."""
        lane = snapshot.lane_id
        if lane is None or snapshot.in_junction:
            return []
        edge, index = lane.rsplit("_", 1)
        if not index.isdigit():
            return []
        current = (lane, edge, int(index))
        committed = self._last_lane
        if committed is None or committed[1] != edge or committed[2] == current[2]:
            self._last_lane, self._crossing = current, None
            return []
        needed = "left" if current[2] > committed[2] else "right"
        if self._crossing is None or self._crossing[0] != lane:
            self._crossing = (lane, self._held(needed, snapshot.t, snapshot.ego.odometer))
        offset, width = snapshot.lateral_offset, snapshot.lane_width
        if offset is not None and width and abs(offset) > width / 2 - self.LANE_CHANGE_HYSTERESIS:
            return []  # not yet well into the new lane
        signalled = self._crossing[1]
        self._last_lane, self._crossing = current, None
        swerve, self._swerve = self._swerve, None
        back = swerve is not None and swerve[0] == (edge, current[2], committed[2])
        if signalled or (back and snapshot.t - swerve[1] <= self.SWERVE_TIME + 1e-9):
            return []
        self._swerve = ((edge, committed[2], current[2]), snapshot.t)
        return [
            self._fault(
                snapshot,
                0.0,
                f"You changed lanes to the {needed} on {self.facts.places.place(edge)} "
                "without indicating.",
                {"from_lane": committed[0], "to_lane": lane},
            )
        ]

    def _moving_off(self, snapshot: WorldSnapshot) -> list[RuleEvent]:
        speed = abs(snapshot.ego.speed)
        quiet = (
            not snapshot.in_junction
            and (snapshot.next_stop is None or snapshot.next_stop.distance > 15.0)
            and (snapshot.leader is None or snapshot.leader.gap > 15.0)
        )
        if speed < self.MOVING_SPEED:
            if not quiet:
                self._standing_since = None
            elif self._standing_since is None:
                self._standing_since = snapshot.t
            self._at_kerb = self._pulled_over(snapshot)
            return []
        standing, self._standing_since = self._standing_since, None
        first, self._moved_off = not self._moved_off, True
        if standing is None or snapshot.t - standing < self.MOVE_OFF_STANDING:
            return []
        if not (first or self._at_kerb):
            return []  # moving on after a stop in the lane (a stall, a wait) is no move-off
        if self._held("left", snapshot.t, snapshot.ego.odometer) or self._side == "left":
            return []
        return [
            self._fault(
                snapshot, 0.0, "You moved off without indicating.", {"manoeuvre": "moving off"}
            )
        ]

    def _pulled_over(self, snapshot: WorldSnapshot) -> bool:
        """Standing at the right-hand kerb: in the right-most lane (or off it), well right
        of its centre."""
        lane, offset = snapshot.lane_id, snapshot.lateral_offset
        if lane is None:
            return True
        index = lane.rsplit("_", 1)[-1]
        return index == "0" and offset is not None and offset <= -self.KERB_OFFSET

    def _fault(
        self, snapshot: WorldSnapshot, held: float, message: str, context: dict
    ) -> RuleEvent:
        violation = self.violation(
            snapshot,
            measured=round(held, 2),
            threshold=self.MIN_TIME,
            context={**context, "indicator": self._side, "unit": "s indicated"},
            message=message,
        )
        return RuleEvent(violation, final=True)
