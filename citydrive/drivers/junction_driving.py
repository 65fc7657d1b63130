"""`JunctionDriving`: how the autopilot takes the junctions along its path: every stop line
within its stopping distance planned for by its link's state (a signal's colour, a stop
sign, a give-way line), amber decided once, stop signs waited at, and give-way lines
approached slowly enough to stop until the way is seen to be clear (`gap_acceptance`).
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from citydrive.cars.spec import CarSpec
from citydrive.drivers.gap_acceptance import (
    CAR_ACCELERATION,
    CLEARING_MARGIN,
    OTHER_ACCELERATION,
    OTHER_TOP_SPEED,
    SAFETY_MARGIN,
    SAME_WAY,
    STANDING_REACH,
    STANDING_SPEED,
    crossing_is_clear,
    time_to_cover,
)
from citydrive.units import from_kmh
from citydrive.world import link_states, turnaround
from citydrive.world.drive_graph import TURNAROUNDS
from citydrive.world.route_path import RoutePath, RouteProgress
from citydrive.world.snapshot import WorldSnapshot

COMFORT_DECELERATION = 2.0
"""Planned braking [m/s^2]."""
FIRM_DECELERATION = 3.5
"""Braking the autopilot still uses to stop at a give-way line for a vehicle with priority;
nearer than that it has committed and goes on [m/s^2]."""
PREVIEW_TIME = 0.7
"""Stop lines are planned from where the car will be this much later, so the pedal work's
lag does not carry it past them [s]."""
AMBER_STOP_DECELERATION = 3.0
"""Amber: the autopilot stops if this deceleration is enough (it needs no reaction time);
otherwise it goes on without slowing [m/s^2]."""
STOP_LINE_MARGIN = 1.5
"""Where the front bumper stops before a stop line [m]."""
STOP_SIGN_WAIT = 1.5
"""Standing time at a stop sign before moving on [s]."""
YIELD_SPEED = from_kmh(15.0)
"""Speed over a yield line [m/s]."""
YIELD_LOOK_FROM = 20.0
"""From this far before a give-way line the car looks for traffic with priority [m]."""
YIELD_COMMIT_DECELERATION = 2.5
"""Approaching a give-way line the car stays slow enough to stop at the line with this
much braking until it has seen the way is clear [m/s^2]."""
YIELD_DECIDE_AT = 4.0
"""This close to a give-way line, seen clear, the car goes [m]."""
YIELD_CREEP_SPEED = 1.5
"""The slowest a car creeps up to a give-way line [m/s]."""
STANDING_PATIENCE = 20.0
"""After waiting this long at a line the car no longer waits for standing vehicles (which
may be waiting for it) [s]."""
JUNCTION_HORIZON = 60.0
"""Stop lines at least this far along the path are planned for [m]."""
STOP_LINE_PASSED = 1.0
"""Past its stop line by this much a junction no longer slows the car [m]."""


class JunctionDriving:
    """The junction decisions of one autopilot along its path.

    Args:
        car: the car driven (its length, for gap acceptance).
        path: the route's path (its turns carry the links taken).
        progress: where the car is along the path.
    """

    def __init__(self, car: CarSpec, path: RoutePath, progress: RouteProgress):
        self.car = car
        self.path = path
        self.progress = progress
        self.waited_since: dict[int, float] = {}
        """When the car came to stand at each stop sign, by the index of the path's turn."""
        self.cleared: set[int] = set()
        """Turns the car has decided to go through (stop signs waited at, clear yields)."""
        self.amber_go: set[int] = set()
        """Turns the car goes through on amber: it does not slow down before their line."""
        self.amber_stop: set[int] = set()
        """Turns whose amber the car has decided to stop for."""

    def speed(self, t: float, v: float, snapshot: WorldSnapshot, active: set[str]) -> float:
        """The speed the junctions ahead allow: every stop line along the path within the
        stopping distance (and at least `JUNCTION_HORIZON`), each by its link's state now
        (a signal's colour from the snapshot, any other link's fixed state) [m/s]."""
        front = self.progress.front_along
        horizon = max(JUNCTION_HORIZON, v * v / (2 * COMFORT_DECELERATION) + 30.0)
        target = math.inf
        for index, turn in enumerate(self.path.turns):
            distance = turn.at - front
            if distance < -STOP_LINE_PASSED:
                continue
            if distance > horizon:
                break
            if distance < 0.0:
                self.cleared.discard(index)
                continue  # over the line: in the junction, on through it
            state = link_state(turn, snapshot)
            if state is None:
                continue
            if turn.direction in TURNAROUNDS and state in link_states.PRIORITY:
                state = "m"  # a car turning round gives way to everyone
            target = min(
                target, self._stop_line_speed(t, v, snapshot, active, index, distance, state)
            )
        return target

    def _stop_line_speed(
        self,
        t: float,
        v: float,
        snapshot: WorldSnapshot,
        active: set[str],
        index: int,
        to_line: float,
        state: str,
    ) -> float:
        """The speed one stop line `to_line` [m] ahead allows, its link in `state` [m/s]."""
        if index in self.cleared:
            return math.inf
        distance = to_line - STOP_LINE_MARGIN - v * PREVIEW_TIME
        if "run_red" in active and state in (*link_states.RED, *link_states.AMBER):
            return math.inf
        if "run_amber" in active and state in link_states.AMBER:
            return math.inf
        if "roll_stop" in active and state in link_states.STOP_SIGN:
            state = "m"
        if state in link_states.RED:
            self.amber_go.discard(index)
            return stop_speed(distance)
        if state in link_states.AMBER:
            if index in self.amber_go:
                return math.inf
            # a car standing or creeping at the line stops too: only one that cannot stop goes
            if index in self.amber_stop or to_line > v * v / (2 * AMBER_STOP_DECELERATION):
                self.amber_stop.add(index)  # decided to stop: it stops
                return stop_speed(distance)
            self.amber_go.add(index)  # too close to stop smoothly: go, keep going
            return math.inf
        self.amber_go.discard(index)
        self.amber_stop.discard(index)
        if state in link_states.STOP_SIGN:
            if v < 0.1 and distance < 3.0:
                since = self.waited_since.setdefault(index, t)
                patient = t - since < STANDING_PATIENCE
                reach = STANDING_REACH if patient else 0.0
                if t - since >= STOP_SIGN_WAIT and self.clear_to_go(
                    snapshot, index, to_line, standing_reach=reach
                ):
                    self.cleared.add(index)
                    return math.inf
            return stop_speed(distance)
        if state in link_states.GIVE_WAY:
            if "no_yield" in active:
                return math.inf
            room = to_line - STOP_LINE_MARGIN
            if room < YIELD_LOOK_FROM:
                if v < 0.1:
                    self.waited_since.setdefault(index, t)
                patient = t - self.waited_since.get(index, t) < STANDING_PATIENCE
                reach = STANDING_REACH if patient else 0.0
                if not self.clear_to_go(snapshot, index, to_line, standing_reach=reach):
                    return stop_speed(distance)
                if room < YIELD_DECIDE_AT or room < v * v / (2 * FIRM_DECELERATION):
                    self.cleared.add(index)  # clear at the line (or too late to stop): go
                    return math.inf
            # slow enough to stop gently at the line until it is seen to be clear
            return max(
                min(
                    math.sqrt(YIELD_SPEED**2 + 2 * COMFORT_DECELERATION * max(distance, 0.0)),
                    math.sqrt(2 * YIELD_COMMIT_DECELERATION * max(distance, 0.0)),
                ),
                YIELD_CREEP_SPEED,
            )
        return math.inf

    def going_on_amber(self) -> bool:
        """True while the next stop line is one the car goes over on amber: it keeps its
        speed there."""
        front = self.progress.front_along - STOP_LINE_PASSED
        upcoming = next((i for i, turn in enumerate(self.path.turns) if turn.at >= front), None)
        return upcoming is not None and upcoming in self.amber_go

    def clear_to_go(
        self,
        snapshot: WorldSnapshot,
        index: int,
        to_line: float,
        standing_reach: float = STANDING_REACH,
    ) -> bool:
        """No vehicle would reach the car's way through the junction of turn `index`, its
        line `to_line` [m] ahead, before the car has crossed it: neither one whose heading
        crosses the car's path (`gap_acceptance`) nor a junction foe with priority (from
        the net's junction logic, which also knows curved ways such as a roundabout's);
        standing vehicles count within `standing_reach` [m]."""
        ego = snapshot.ego
        speed = max(ego.speed, 0.0)
        turning_round = self.path.turns[index].direction in TURNAROUNDS
        top = turnaround.SPEED if turning_round else OTHER_TOP_SPEED
        if not crossing_is_clear(
            self.path,
            self.progress.front_along,
            speed,
            self.car.length,
            ego.heading,
            snapshot.nearby,
            0.0,
            standing_reach,
            top,
        ):
            return False
        if turning_round and not self._junction_clear(snapshot, index, to_line, standing_reach):
            return False
        return self._foes_clear(snapshot, index, to_line, speed, standing_reach, top)

    def _junction_clear(
        self, snapshot: WorldSnapshot, index: int, to_line: float, standing_reach: float
    ) -> bool:
        """For a U-turn, which sweeps across the whole junction at walking speed: no vehicle
        in the junction, and none heading for it that would get there before the car is
        round, with `SAFETY_MARGIN` to spare; vehicles behind the car, on its way, wait for
        it and do not count. Standing vehicles count only in the junction, and only while
        `standing_reach` [m] is above 0 (the car's patience has not run out)."""
        turn = self.path.turns[index]
        inside = (self.path.distance >= turn.at) & (self.path.distance <= turn.at + turn.crossing)
        sweep = self.path.points[inside]
        if not len(sweep):
            return True
        centre = sweep.mean(axis=0)
        radius = float(np.max(np.hypot(*(sweep - centre).T))) + 0.5 * self.car.length
        ego = snapshot.ego
        clear_after = time_to_cover(
            max(to_line, 0.0) + turn.crossing + self.car.length + CLEARING_MARGIN,
            max(ego.speed, 0.0),
            CAR_ACCELERATION,
            turnaround.SPEED,
        )
        ahead = np.array([math.cos(ego.heading), math.sin(ego.heading)])
        for other in snapshot.nearby:
            offset = centre - (other.x, other.y)
            gap = float(np.hypot(*offset)) - radius
            behind = float(np.dot((other.x - ego.x, other.y - ego.y), ahead)) < 0.0
            same_way = math.cos(other.heading - ego.heading) > math.cos(SAME_WAY)
            if behind and same_way:
                continue  # following the car: it waits
            if other.speed < STANDING_SPEED:
                if gap <= 0.0 and standing_reach > 0.0:
                    return False  # standing in the junction (until patience runs out)
                continue
            heading = (math.cos(other.heading), math.sin(other.heading))
            towards = float(np.dot(heading, offset)) > 0.0
            if gap <= 0.0:
                return False  # moving in the junction
            if not towards:
                continue
            arrives = time_to_cover(gap, other.speed, OTHER_ACCELERATION, OTHER_TOP_SPEED)
            if arrives < clear_after + SAFETY_MARGIN:
                return False
        return True

    def _foes_clear(
        self,
        snapshot: WorldSnapshot,
        index: int,
        to_line: float,
        speed: float,
        standing_reach: float,
        top: float,
    ) -> bool:
        """No junction foe with priority reaches its line before the car has crossed the
        whole junction, with `SAFETY_MARGIN` to spare."""
        turn = self.path.turns[index]
        stop = snapshot.next_stop
        foes = getattr(snapshot, "junction_foes", ())
        if not foes or stop is None or stop.junction_id != turn.junction_id:
            return True
        speeds = {other.id: other.speed for other in snapshot.nearby}
        clear_after = time_to_cover(
            max(to_line, 0.0) + turn.crossing + self.car.length + CLEARING_MARGIN,
            speed,
            CAR_ACCELERATION,
            top,
        )
        for foe in foes:
            if not foe.ego_yields:
                continue
            foe_speed = speeds.get(foe.vehicle_id, 0.0)
            if foe_speed < STANDING_SPEED and foe.foe_distance > standing_reach:
                continue
            arrives = time_to_cover(
                max(foe.foe_distance, 0.0), foe_speed, OTHER_ACCELERATION, OTHER_TOP_SPEED
            )
            if arrives < clear_after + SAFETY_MARGIN:
                return False
        return True


def link_state(turn: Any, snapshot: WorldSnapshot) -> str | None:
    """A turn's link state now: its signal's colour where it has one (None while the signal
    is out of sight), else the link's fixed state from the net."""
    link = turn.link
    if link is None:
        return None
    if link.tls_id is None:
        return link.state
    states = snapshot.signals.get(link.tls_id) if snapshot.signals else None
    if states is None or not 0 <= link.tls_link_index < len(states):
        return None
    return states[link.tls_link_index]


def stop_speed(distance: float) -> float:
    """Speed from which a comfortable stop ends `distance` [m] ahead [m/s]."""
    return math.sqrt(2 * COMFORT_DECELERATION * max(distance, 0.0))
