"""`Autopilot`: drives the lesson route like a careful candidate, through the same engine and
the same pedals as a person: pure-pursuit steering on the lane centre, throttle, brake,
clutch and gears; it keeps to limits, stops for red, for amber it can stop for and at stop
signs, slows at yield lines, keeps a 2 s gap, indicates before turns and lane changes, and
passes a broken-down car on the other side of the road when it is clear.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from citydrive.cars.spec import CarSpec
from citydrive.drivers import passing
from citydrive.drivers.following import emergency, following_speed, path_leader
from citydrive.drivers.junction_driving import (
    COMFORT_DECELERATION,
    PREVIEW_TIME,
    JunctionDriving,
    stop_speed,
)
from citydrive.drivers.misbehaviour import Misbehaviour
from citydrive.drivers.passing import PassingPlan
from citydrive.drivers.pedals import PedalWork
from citydrive.physics.types import TURN_SIDES, Controls, VehicleState
from citydrive.units import from_kmh, wrap_angle
from citydrive.world.drive_graph import TURNAROUNDS
from citydrive.world.route_path import RoutePath, RouteProgress
from citydrive.world.snapshot import WorldSnapshot

TIME_GAP = 2.0
"""Gap kept to the vehicle ahead [s]."""
STANDSTILL_GAP = 4.0
"""Gap kept to a standing vehicle ahead [m]."""
END_STOP_MARGIN = 3.0
"""The car stops with its front bumper this far before the end of the route, clear of the
last junction [m]."""
INDICATE_BEFORE = 40.0
"""Indicate this far before a turn [m] (and at least 3 s before)."""
MOVE_OFF_SIGNAL = 2.0
"""At the start the car stands this long with the left indicator on before moving off [s]."""
OFF_ROAD_BEYOND = 2.5
"""The off_road knob steers the car's centre this far beyond the lane's right edge [m]."""
OFFSET_RATE = 2.0
"""How fast the knobs move the followed line sideways [m/s]."""
TAILGATE_TIME_GAP = 0.4
"""Gap kept with the `tailgate` knob [s]..."""
TAILGATE_GAP = 1.5
"""... plus this [m]."""
DRIFT_OFFSET = 1.0
"""The drift knob keeps the car this far right of the lane centre, inside the lane [m]."""
HESITATE_SHARE = 0.3
"""The hesitate knob drives at this share of the limit [-]."""
JUNCTION_STOP_TIME = 5.0
"""How long the `stop_in_junction` knob stands inside the junction [s]."""
OFFSET_KNOBS = ("wrong_way", "off_road", "drift")
"""Knobs that move the followed line sideways; each is given up, for the rest of the car's
visit to its place, where the car needs the room to come back to its lane before the end
of the place (the next junction, where the lane it follows ends) ..."""
OFFSET_BACK_MARGIN = 10.0
"""... with this much to spare beyond the look-ahead and the time moving back takes [m] ..."""
ONCOMING_MEETING_TIME = 4.0
"""... and `wrong_way` is given up when a vehicle coming the other way would meet the car
within this long (before the car has moved over, it waits for it instead) [s]."""


@dataclass
class _Memory:
    junction_stop_since: float | None = None
    stalled: bool = False
    """The stall knob has stalled the engine once (it acts once)."""
    offset_given_up: str | None = None
    """The place where a sideways knob was given up (see `OFFSET_KNOBS`)."""


class Autopilot:
    """Route follower for headless lessons.

    Args:
        car: the car driven (wheelbase, steering lock, idle speed).
        path: the route's centre-line path.
        automatic: True if the engine has an automatic gearbox (no clutch work then).
        misbehaviours: faults to commit on purpose (see `misbehaviour`).
        progress: the route progress to share with the lesson loop (made here if None).
    """

    name = "autopilot"

    def __init__(
        self,
        car: CarSpec,
        path: RoutePath,
        automatic: bool = False,
        misbehaviours: tuple[Misbehaviour, ...] = (),
        progress: RouteProgress | None = None,
    ):
        self.car = car
        self.misbehaviours = misbehaviours
        self._active: set[str] = set()
        self._offset = 0.0
        """How far left of the path the car is steered (knobs only) [m]."""
        self._last_t = 0.0
        self._place_ends: np.ndarray | None = None
        """Path distance where each path point's place ends [m], made on first use."""
        self.path = path
        self.automatic = automatic
        self.memory = _Memory()
        self.pedal_work = PedalWork(car, automatic)
        self.progress = progress or RouteProgress(path, car)
        self.junctions = JunctionDriving(car, path, self.progress)
        """Stop lines, signals and give-way lines along the path."""
        self.passing = PassingPlan(car.length)
        """Passing a broken-down car on a road with one lane each way."""

    def next_controls(
        self, t: float, state: VehicleState, snapshot: WorldSnapshot | None
    ) -> Controls:
        """Steer, pedals, gear and indicator for the tick starting at `t` [s]."""
        memory = self.memory
        progress = self.progress
        progress.update(state)
        along = progress.along
        rear_x = state.x - self.car.cg_to_rear_axle * math.cos(state.heading)
        rear_y = state.y - self.car.cg_to_rear_axle * math.sin(state.heading)
        edge = progress.place  # where on the route, even off its lane
        self._active = {m.name for m in self.misbehaviours if m.active(t, edge)}
        self._give_up_offset(state, snapshot, edge)
        self.passing.update(snapshot, along, *self._passing_room(snapshot, edge, along))
        self._move_offset(snapshot, t - self._last_t)
        self._last_t = t
        steer = self._steer(state, rear_x, rear_y, along)
        target = self._target_speed(t, state, snapshot, along)
        indicator = "off" if "no_indicator" in self._active else self._indicator(state, along)
        indicator = self._passing_indicator(snapshot, indicator)
        if "stop_in_junction" in self._active and snapshot is not None and snapshot.in_junction:
            since = memory.junction_stop_since = memory.junction_stop_since or t
            if t - since < JUNCTION_STOP_TIME:
                target = 0.0
        if "hesitate" in self._active and snapshot is not None and snapshot.speed_limit:
            target = min(target, HESITATE_SHARE * snapshot.speed_limit)
        if t < MOVE_OFF_SIGNAL:
            target, indicator = 0.0, "left"  # look and signal before moving off
        closing_in = (
            snapshot is not None
            and "ignore_leader" not in self._active
            and not self._passing_leader(snapshot)
            and emergency(state, path_leader(snapshot))
        )
        harsh = "harsh_brake" in self._active
        # braking harshly, the pedal work stops as in an emergency: it puts the clutch in and
        # first gear once slow, and moves off in first gear afterwards (not stalling in third)
        pedals = self.pedal_work.pedals(t, state, 0.0 if harsh else target, closing_in or harsh)
        if harsh:
            return Controls(
                steer=steer,
                brake=1.0,
                clutch=1.0,
                gear_request=pedals.gear_request,
                indicator=indicator,
            )
        if "stall" in self._active and not memory.stalled and state.speed < 0.1 and state.gear >= 1:
            memory.stalled = not state.engine_running
            return Controls(steer=steer, brake=1.0, clutch=0.0, indicator=indicator)
        return Controls(
            steer=steer,
            throttle=pedals.throttle,
            brake=pedals.brake,
            clutch=pedals.clutch,
            gear_request=pedals.gear_request,
            indicator=indicator,
        )

    def _give_up_offset(self, state: VehicleState, snapshot: WorldSnapshot, place: str) -> None:
        """Drop the sideways knobs for the rest of the visit to `place` once the car needs
        the room to come back before the place ends, and `wrong_way` also when a vehicle on
        the other side of the road comes close (see `OFFSET_KNOBS`)."""
        memory = self.memory
        if memory.offset_given_up is not None and memory.offset_given_up != place:
            memory.offset_given_up = None
        if memory.offset_given_up == place:
            self._active -= set(OFFSET_KNOBS)
            return
        if not self._active & set(OFFSET_KNOBS):
            return
        speed = max(state.speed, 0.0)
        lookahead = min(max(2.5 + 0.5 * speed, 4.0), 15.0)
        back = abs(self._offset) / OFFSET_RATE * speed + lookahead + OFFSET_BACK_MARGIN
        meeting = "wrong_way" in self._active and _oncoming_meeting(snapshot) < (
            ONCOMING_MEETING_TIME
        )
        if meeting and abs(self._offset) < 0.3:
            self._active.discard("wrong_way")  # not over yet: wait until the other side is clear
            meeting = False
        if self._to_place_end() < back or meeting:
            memory.offset_given_up = place
            self._active -= set(OFFSET_KNOBS)

    def _to_place_end(self) -> float:
        """From the front bumper to the end of the place (edge or junction) the car is at,
        along the path [m]."""
        if self._place_ends is None:
            places, ends = self.path.places, np.empty(len(self.path.places))
            end = float(self.path.distance[-1])
            for i in range(len(places) - 1, -1, -1):
                if i + 1 < len(places) and places[i + 1] != places[i]:
                    end = float(self.path.distance[i + 1])
                ends[i] = end
            self._place_ends = ends
        return float(self._place_ends[self.progress.index]) - self.progress.front_along

    def _move_offset(self, snapshot: WorldSnapshot | None, dt: float) -> None:
        """Move the followed line sideways for a pass and the wrong_way, off_road and drift
        knobs."""
        width = snapshot.lane_width if snapshot is not None and snapshot.lane_width else 3.2
        goal = 0.0
        if "wrong_way" in self._active or self._moving_over(snapshot):
            goal = width  # onto the lane of the opposite direction
        elif "off_road" in self._active:
            goal = -(width / 2.0 + OFF_ROAD_BEYOND)
        elif "drift" in self._active:
            goal = -DRIFT_OFFSET
        step = OFFSET_RATE * max(dt, 0.0)
        self._offset += max(-step, min(step, goal - self._offset))

    def _steer(self, state: VehicleState, rear_x: float, rear_y: float, along: float) -> float:
        lookahead = min(max(2.5 + 0.5 * abs(state.speed), 4.0), 15.0)
        target = self.path.point_at(along + lookahead, self._offset)
        dx, dy = target[0] - rear_x, target[1] - rear_y
        alpha = math.atan2(dy, dx) - state.heading
        alpha = wrap_angle(alpha)
        distance = max(math.hypot(dx, dy), 1.0)
        angle = math.atan(2.0 * self.car.wheelbase * math.sin(alpha) / distance)
        return max(-1.0, min(1.0, angle / self.car.max_road_wheel_angle))

    def _target_speed(
        self, t: float, state: VehicleState, snapshot: WorldSnapshot | None, along: float
    ) -> float:
        v = max(state.speed, 0.0)
        path = self.path
        first = self.progress.index
        last = int(np.searchsorted(path.distance, along + max(60.0, v * v / 2.0 + 30.0))) + 1
        ahead = slice(first, max(last, first + 1))
        excess = 0.0
        for knob in self.misbehaviours:
            if knob.name == "speeding" and knob.name in self._active:
                excess = from_kmh(knob.value if knob.value is not None else 20.0)
        gaps = np.maximum(path.distance[ahead] - along - v * PREVIEW_TIME, 0.0)
        room = 2 * COMFORT_DECELERATION * gaps
        curves = float(np.min(np.sqrt(path.curve_speed[ahead] ** 2 + room)))
        limits = float(np.min(np.sqrt((path.speed_limit[ahead] + excess) ** 2 + room)))
        target = min(limits, curves, stop_speed(self.progress.to_end - END_STOP_MARGIN))
        if snapshot is not None:
            target = min(target, self.junctions.speed(t, v, snapshot, self._active))
            if self.junctions.going_on_amber():
                target = min(max(target, v), curves)  # no slowing for the line, for curves yes
            if "tailgate" in self._active:
                # braking room counted from only the short gap ahead, not the pedals' lag:
                # with that margin the car would keep about 0.9 s behind, not 0.4 s
                following = following_speed(
                    v, path_leader(snapshot), TAILGATE_TIME_GAP, TAILGATE_GAP, TAILGATE_TIME_GAP
                )
            elif "ignore_leader" in self._active or self._passing_leader(snapshot):
                following = math.inf
            else:
                following = following_speed(v, path_leader(snapshot), TIME_GAP, STANDSTILL_GAP)
            target = min(target, following, self._passing_speed(snapshot))
            target = min(target, self._lane_change_speed(snapshot, along))
        return target

    def _passing_room(
        self, snapshot: WorldSnapshot | None, edge: str, along: float
    ) -> tuple[bool, float]:
        """Whether a pass may start here (not with the ignore_leader knob), and the room for
        it: to the next stop line or the route's end [m]."""
        if snapshot is None or "ignore_leader" in self._active:
            return False, 0.0
        on_passable = edge in self.path.passable and snapshot.edge_id in self.path.passable
        stop = snapshot.next_stop
        room = self.path.length - along
        return on_passable, room if stop is None else min(room, stop.distance)

    def _passing_leader(self, snapshot: WorldSnapshot | None) -> bool:
        """True while passing with the obstruction as the leader."""
        leader = snapshot.leader if snapshot is not None else None
        return leader is not None and leader.vehicle_id == self.passing.vehicle

    def _moving_over(self, snapshot: WorldSnapshot) -> bool:
        """While passing, once slowed down near the obstruction (or beside it)."""
        if not self.passing.active:
            return False
        gap = self.passing.gap(snapshot, self.car.length)
        return gap is None or gap <= passing.SLOW_BY

    def _passing_speed(self, snapshot: WorldSnapshot) -> float:
        """While passing: down to the passing speed by the obstruction, and slower still
        while moving out from close behind it [m/s]; no limit otherwise."""
        if not self.passing.active:
            return math.inf
        gap = self.passing.gap(snapshot, self.car.length)
        if gap is None or gap <= 0.0:
            return passing.SPEED
        width = snapshot.lane_width or 3.2
        if gap < 8.0 and self._offset < 0.6 * width:
            return passing.PULL_OUT_SPEED
        room = max(gap - passing.SLOW_BY, 0.0)
        return math.sqrt(passing.SPEED**2 + 2 * COMFORT_DECELERATION * room)

    def _passing_indicator(self, snapshot: WorldSnapshot | None, indicator: str) -> str:
        """Left while moving out for a pass, right while moving back in."""
        if "no_indicator" in self._active:
            return indicator
        width = snapshot.lane_width if snapshot is not None and snapshot.lane_width else 3.2
        if self.passing.active and self._offset < width - 0.3:
            return "left"
        if not self.passing.active and "wrong_way" not in self._active and self._offset > 0.3:
            return "right"
        return indicator

    def _indicator(self, state: VehicleState, along: float) -> str:
        """The side of the next turn or lane change within reach, whichever comes first
        (a lane change keeps its signal until the car is across)."""
        reach = max(INDICATE_BEFORE, 3.0 * abs(state.speed))
        upcoming: list[tuple[float, str]] = []
        for turn in self.path.turns:
            side = TURN_SIDES.get(turn.direction)
            # a U-turn keeps its signal until the car is round
            after = turn.crossing if turn.direction in TURNAROUNDS else 5.0
            if side is not None and -after <= turn.at - along <= reach:
                upcoming.append((turn.at - along, side))
                break
        for change in self.path.lane_changes:
            if -25.0 <= change.start - along <= reach:
                upcoming.append((change.start - along, change.side))
                break
        return min(upcoming)[1] if upcoming else "off"

    def _lane_is_free(self, snapshot: WorldSnapshot, side: str) -> bool:
        """No vehicle beside the car in the lane on `side` it wants to move into."""
        ego = snapshot.ego
        cos_h, sin_h = math.cos(ego.heading), math.sin(ego.heading)
        for other in snapshot.nearby:
            dx, dy = other.x - ego.x, other.y - ego.y
            ahead, left = dx * cos_h + dy * sin_h, -dx * sin_h + dy * cos_h
            turn = abs(
                math.atan2(
                    math.sin(other.heading - ego.heading), math.cos(other.heading - ego.heading)
                )
            )
            beside = 1.5 < (left if side == "left" else -left) < 5.5
            if beside and -25.0 < ahead < 12.0 and turn < math.radians(30):
                return False
        return True

    def _lane_change_speed(self, snapshot: WorldSnapshot, along: float) -> float:
        for change in self.path.lane_changes:
            to_start = change.start - along
            if -2.0 < to_start < 40.0 and not self._lane_is_free(snapshot, change.side):
                return stop_speed(to_start)
        return math.inf


def _oncoming_meeting(snapshot: WorldSnapshot | None) -> float:
    """How soon the nearest vehicle coming the other way in front of the car, less than a
    lane width to either side of it, would meet it [s] (inf if none)."""
    if snapshot is None:
        return math.inf
    ego = snapshot.ego
    width = snapshot.lane_width or 3.2
    cos_h, sin_h = math.cos(ego.heading), math.sin(ego.heading)
    soonest = math.inf
    for other in snapshot.nearby:
        turn = math.atan2(
            math.sin(other.heading - ego.heading), math.cos(other.heading - ego.heading)
        )
        dx, dy = other.x - ego.x, other.y - ego.y
        ahead, left = dx * cos_h + dy * sin_h, -dx * sin_h + dy * cos_h
        if abs(turn) > math.radians(150) and ahead > 0.0 and abs(left) < width:
            closing = max(ego.speed, 0.0) + max(other.speed, 0.0)
            soonest = min(soonest, ahead / max(closing, 0.1))
    return soonest
