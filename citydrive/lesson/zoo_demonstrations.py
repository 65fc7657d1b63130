"""Demonstrations of the misbehaviour knobs on any network, placed from a careful lesson.

For a network and a seed the careful lesson (`spot_lesson`, no knob) is driven first. Its
log says where the car stood at a red, which edges end at a stop sign, which straight edges
it drove at the limit, which junctions it crossed straight on, ... `plan_demonstration`
reads it and returns the same lesson (the same seed: the same route and traffic up to the
place) with one knob placed there, and a set piece where the fault needs another road user.
Every place is an edge or junction the route passes once, so the fault happens once; the
lesson ends `SETTLE` after the careful run left the place, and before the careful run's own
first fault if it has one. `tools/rule_matrix.py --zoo` drives them.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable
from dataclasses import replace
from pathlib import Path
from typing import Any, NamedTuple

from citydrive.drivers.misbehaviour import parse_knob, wrong_turn_route
from citydrive.lesson.careful_run import (
    EARLIEST,
    FAULT_MARGIN,
    QUIET_GAP,
    STANDING,
    STEP,
    CarefulRun,
    Visit,
    longest,
)
from citydrive.lesson.demonstrations import DEMONSTRATIONS
from citydrive.lesson.spec import LessonSpec, spot_lesson
from citydrive.rules.control import HesitationRule
from citydrive.world import link_states
from citydrive.world.curvature import LOOKAHEAD as CURVE_LOOKAHEAD
from citydrive.world.set_pieces import (
    AmberOnApproach,
    PriorityCar,
    SetPiece,
    SlowCar,
    StoppedCar,
    amber_follows_green,
)

KNOB_RULES = {parse_knob(demo.knob).name: demo.rule for demo in DEMONSTRATIONS}
"""Each knob and the rule whose fault it must give."""
SETTLE = 40.0
"""A demonstration goes on this long after the careful run left the place [s]."""
LONG_EDGE = 120.0
"""A long edge [m]."""
CRUISE_SHARE, CRUISE_TIME = 0.97, 5.0
"""speeding: the careful run kept to the limit (this share of it) this long on the edge,
so with the knob there is room to go over it and come back [-, s]."""
CLEAR_OF_INDICATOR, DRIFT_TIME = 3.0, 3.0
"""drift: at speed this long after the last indicator (the lane-keeping rule rests that
long), for this long [s]."""
HESITATE_SHARE, HESITATE_WINDOW, PLANNED_DECELERATION = 0.3, 11.0, 2.0
"""hesitate: the knob's share of the limit [-], the time the fault needs [s], and how the
car slows down to it [m/s^2] ..."""
JUNCTION_CLEAR = max(HesitationRule.JUNCTION_CLEAR, CURVE_LOOKAHEAD)
"""... where no stop line and no curve ahead excuses slow driving [m]."""
SLOW_CAR_SHARE, SLOW_CAR_AHEAD, SLOW_CAR_OVERTAKE = 0.6, 20.0, 2.0
"""tailgate: a slow car (this share of the limit) pulls in this far ahead [m] as the car
comes onto a long straight edge at least this much faster [m/s]: the zoo's traffic seldom
gives a leader to close up on (a careful run follows one within 4 s for a few seconds in
about one lesson of eight)."""
BRAKE_SPEED, BRAKE_CLEAR = 8.0, 3.0
"""harsh_brake: at least this fast [m/s], steadily for this long either side [s]."""
JUNCTION_STOP_DECELERATION, JUNCTION_STOP_ROOM = 2.5, 4.0
"""stop_in_junction: with this braking [m/s^2] the car stops this far inside [m]."""
DETOUR_AWAY = 80.0
"""wrong_turn: the detour leads at least this far off the route [m]."""
STOPPED_CAR_AHEAD, STOPPED_CAR_EDGE = 60.0, 90.0
"""ignore_leader: the broken-down car stands this far along an edge at least this long [m]."""
AMBER_TIME_TO_LINE, AMBER_DURATION = 3.5, 4.0
"""run_amber: the light turns amber 3.5 s from the line and stays amber 4 s (at 50 km/h a
3 s amber leaves no room between "could stop" and "crosses on amber") [s] ..."""
AMBER_SPEED_SHARE, AMBER_APPROACH = 0.6, 150.0
"""... where the careful run crossed the line at this share of the limit at least [-] and
did not stand in the last 150 m before it (the set piece would let go) [m]."""
PRIORITY_TRIGGER, PRIORITY_AFTER = 30.0, 1.0
"""no_yield: the car with priority is put in when the learner is 30 m from the line, to
reach the junction 1 s after the learner would at its speed on the edge: then the car is in
its way and it brakes hard [m, s]."""
GIVE_WAY = ("m", "=")
"""Link states where the autopilot gives way (at a stop sign it stops whatever the knob)."""


class NoPlace(ValueError):
    """The careful run has no place that fits the knob; the message says why."""


class ZooDemonstration(NamedTuple):
    """One knob placed on a careful lesson's route, and the fault it must give."""

    knob: str
    rule: str
    place: str
    """The edge or junction of the fault."""
    until: float
    """The lesson ends at this time at the latest [s]."""
    set_pieces: tuple[SetPiece, ...] = ()

    def lesson_spec(self, network: Path, route_length: float, seed: int) -> LessonSpec:
        """The careful lesson (`spot_lesson`) with this knob, its set pieces and its end."""
        spec = spot_lesson(network, route_length, seed).with_overrides(
            duration=self.until, misbehave=(self.knob,)
        )
        return replace(spec, set_pieces=self.set_pieces)


def _demo(careful: CarefulRun, name: str, visit: Visit, knob: str | None = None, *pieces):
    """Knob `name` at the visit's place (or as `knob`), with set pieces `pieces`."""
    until = round(min(visit.t_out + SETTLE, careful.clear_until), 1)
    knob = knob or f"{name}@edge={visit.place}"
    return ZooDemonstration(knob, KNOB_RULES[name], visit.place, until, pieces)


Finder = Callable[[CarefulRun, Any], Iterable[ZooDemonstration]]
FINDERS: dict[str, tuple[Finder, str]] = {}
"""Knob -> (its places on a careful run, best first; what a place needs, for `NoPlace`)."""


def finder(name: str, needs: str) -> Callable[[Finder], Finder]:
    """Register the place finder of knob `name`; `needs` says what a place must have."""

    def register(function: Finder) -> Finder:
        FINDERS[name] = (function, needs)
        return function

    return register


def plan_demonstration(name: str, careful: CarefulRun, geometry: Any) -> ZooDemonstration:
    """The demonstration of knob `name` on the careful run's route.

    Raises:
        NoPlace: nothing on the route fits the knob (the message says what was looked for).
    """
    function, needs = FINDERS[name]
    for demonstration in function(careful, geometry):
        return demonstration
    raise NoPlace(f"no {needs}")


@finder("speeding", f"straight edge driven once without a leader, {CRUISE_TIME:.0f} s at its limit")
def _speeding(careful, geometry):
    for v in careful.clear_edges(geometry, LONG_EDGE):
        if longest(t["speed"] >= CRUISE_SHARE * (t["limit"] or 99) for t in v.ticks) >= CRUISE_TIME:
            yield _demo(careful, "speeding", v, f"speeding=20@edge={v.place}")


@finder("off_road", f"straight edge of {LONG_EDGE:.0f} m driven once on its right-most car lane")
def _off_road(careful, geometry):
    for v in careful.clear_edges(geometry, LONG_EDGE):
        if all(t["lane"] == geometry.start_lane(v.place) for t in v.ticks):  # beside it: off
            yield _demo(careful, "off_road", v)


@finder("wrong_way", f"straight road of {LONG_EDGE:.0f} m with one lane each way, driven once")
def _wrong_way(careful, geometry):
    yield from (
        _demo(careful, "wrong_way", v)
        for v in careful.clear_edges(geometry, LONG_EDGE)
        if geometry.passable(v.place)
    )


@finder("drift", f"straight edge driven once {DRIFT_TIME:.0f} s at speed clear of the indicator")
def _drift(careful, geometry):
    since = careful.since_indicator()
    for v in careful.clear_edges(geometry, 60.0):
        quiet = [since[t["t"]] >= CLEAR_OF_INDICATOR and t["speed"] > 4.0 for t in v.ticks]
        if longest(quiet) >= DRIFT_TIME:
            yield _demo(careful, "drift", v)


@finder("hesitate", "straight edge driven once, long enough for 10 s at a third of its limit")
def _hesitate(careful, geometry):
    for v in careful.clear_edges(geometry, 80.0):
        slowing = max(v.ticks[0]["speed"] ** 2 - (0.4 * v.limit) ** 2, 0.0) / (
            2 * PLANNED_DECELERATION
        )
        if (
            geometry.edge_length(v.place)
            >= slowing + HESITATE_WINDOW * HESITATE_SHARE * v.limit + JUNCTION_CLEAR
        ):
            yield _demo(careful, "hesitate", v)


@finder("tailgate", f"straight edge of {LONG_EDGE:.0f} m driven once, entered at speed")
def _tailgate(careful, geometry):
    for v in careful.clear_edges(geometry, LONG_EDGE):
        slow = round(SLOW_CAR_SHARE * v.limit, 2)
        if v.ticks[0]["speed"] >= slow + SLOW_CAR_OVERTAKE:  # it closes up from the start
            yield _demo(careful, "tailgate", v, None, SlowCar(v.place, slow, SLOW_CAR_AHEAD))


@finder("ignore_leader", f"straight edge of {STOPPED_CAR_EDGE:.0f} m driven once without a leader")
def _ignore_leader(careful, geometry):
    for v in careful.clear_edges(geometry, STOPPED_CAR_EDGE):
        near = min(v.ticks, key=lambda t: abs((t["lane_pos"] or 0.0) - STOPPED_CAR_AHEAD))
        lane = geometry.edge_lanes(v.place).index(near["lane"])
        yield _demo(careful, "ignore_leader", v, None, StoppedCar(v.place, STOPPED_CAR_AHEAD, lane))


@finder("no_indicator", "edge driven once, in one lane, before a left or right turn")
def _no_indicator(careful, geometry):
    for index, v in careful.single(edges_only=True):
        _, _, exit_ = careful.junction_after(index)
        turns = exit_ is not None and exit_["direction"] in ("l", "r", "L", "R")
        waits = all(t["speed"] > 0.5 or (t["stop"] and t["stop"][0] < 15) for t in v.ticks)
        if turns and waits and len({t["lane"] for t in v.ticks}) == 1:  # no lane change
            yield _demo(careful, "no_indicator", v)


@finder("harsh_brake", f"{2 * BRAKE_CLEAR:.0f} s of steady driving at {BRAKE_SPEED:.0f} m/s")
def _harsh_brake(careful, geometry):
    ticks = careful.ticks
    steady = [
        EARLIEST <= t["t"] <= careful.clear_until - FAULT_MARGIN
        and t["speed"] >= BRAKE_SPEED
        and t["edge"] in careful.route
        and (t["leader_gap"] is None or t["leader_gap"] > QUIET_GAP)
        and (t["stop"] is None or t["stop"][0] > 50.0)
        for t in ticks
    ]
    reach = round(BRAKE_CLEAR / STEP)
    for i in range(reach, len(ticks) - reach):
        if all(steady[i - reach : i + reach]):
            yield _demo(
                careful,
                "harsh_brake",
                Visit(ticks[i]["edge"], (ticks[i],), 0.0),
                f"harsh_brake@t={ticks[i]['t']:g}",
            )


@finder("stop_in_junction", "junction crossed once with room to stop inside")
def _stop_in_junction(careful, geometry):
    options = []
    for index, v in careful.single():
        _, entry, _ = careful.junction_after(index - 1)
        if v.place in careful.route or entry is None:
            continue
        inside = sum(max(t["speed"], 0.0) * STEP for t in v.ticks)
        room = inside - v.ticks[0]["speed"] ** 2 / (2 * JUNCTION_STOP_DECELERATION)
        options.append((entry["link_state"] not in ("M", "G", "g"), -room, index))  # priority first
    for _, room, index in sorted(options):
        if -room > JUNCTION_STOP_ROOM:
            yield _demo(careful, "stop_in_junction", careful.visits[index])


@finder("stall", "edge driven once where the car stood at a line or in a queue")
def _stall(careful, geometry):
    for _, v in careful.single(edges_only=True):
        waiting = [
            (t["stop"] and t["stop"][0] < 15.0) or (t["leader_gap"] or 99.0) < 15.0 for t in v.ticks
        ]
        if any(
            t["speed"] < STANDING and t["gear"] >= 1 and w
            for t, w in zip(v.ticks, waiting, strict=True)
        ):
            yield _demo(careful, "stall", v)


@finder("run_red", "edge driven once where the car stood at a red it saw from the edge's start")
def _run_red(careful, geometry):
    for _, v in careful.single(edges_only=True):
        # red from the first sight of the line until the car stood at it, no queue ahead:
        # driving on, it meets the red anyway
        for t in (t for t in v.ticks if t["stop"] is not None):
            if t["stop"][1] not in link_states.RED or (t["leader_gap"] or 99.0) < QUIET_GAP / 2:
                break
            if t["speed"] < STANDING and t["stop"][0] < 5.0:
                yield _demo(careful, "run_red", v)
                break


@finder("roll_stop", "edge driven once that ends at a stop sign or all-way stop")
def _roll_stop(careful, geometry):
    for _, v in careful.single(edges_only=True):
        if any(t["stop"] and t["stop"][1] in ("s", "w") and t["stop"][0] < 5.0 for t in v.ticks):
            yield _demo(careful, "roll_stop", v)


@finder("wrong_turn", f"edge driven once with another road off the route ({DETOUR_AWAY:.0f} m)")
def _wrong_turn(careful, geometry):
    roads = set(careful.route) | {geometry.opposite_edge(e) for e in careful.route} - {None}
    for _, v in careful.single(edges_only=True):
        try:
            away = wrong_turn_route(geometry, careful.route, v.place)[
                careful.route.index(v.place) + 1 :
            ]
        except ValueError:
            continue
        if not roads & set(away) and sum(geometry.edge_length(e) for e in away) >= DETOUR_AWAY:
            yield _demo(careful, "wrong_turn", v)


@finder("run_amber", "traffic light passed straight on, turning amber, without standing")
def _run_amber(careful, geometry):
    route = careful.route
    for index, v in careful.single(edges_only=True):
        tls = geometry.edge_end_junction(v.place)
        junction, _, exit_ = careful.junction_after(index)
        if (
            geometry.junction_type(tls) != "traffic_light"
            or exit_ is None
            or v.ticks[0]["stop"] is None
        ):
            continue
        # the piece acts at the first passage; the lesson checks every passage turns amber
        passages = [i for i, e in enumerate(route[:-1]) if geometry.edge_end_junction(e) == tls]
        line = v.along + v.ticks[0]["stop"][0]
        if (
            route[passages[0]] == v.place
            and exit_["direction"] == "s"  # a turn's slowing would bring it to the line on red
            and junction.ticks[0]["speed"] >= AMBER_SPEED_SHARE * v.limit  # so would a bend
            and all(turns_amber(geometry, tls, route[i], route[i + 1]) for i in passages)
            and not careful.stood_between(line - AMBER_APPROACH, line)
        ):
            yield _demo(
                careful,
                "run_amber",
                v,
                None,
                AmberOnApproach(tls, AMBER_TIME_TO_LINE, AMBER_DURATION),
            )


@finder("no_yield", "give-way junction passed once straight on with a priority road across")
def _no_yield(careful, geometry):
    once = {v.place for _, v in careful.single()}
    for index, v in careful.single(edges_only=True):
        junction, entry, exit_ = careful.junction_after(index)
        if junction is None or junction.place not in once or entry is None or exit_ is None:
            continue  # (the car with priority comes at the first passage)
        if entry["link_state"] not in GIVE_WAY or exit_["direction"] != "s":
            continue
        # without giving way the car keeps its speed to the line
        speed = min(max(t["speed"] for t in v.ticks), v.limit)
        arrival = round(PRIORITY_TRIGGER / max(speed, 1.0) + PRIORITY_AFTER, 1)
        road = priority_road(geometry, v.place, junction.place, arrival)
        if road is not None:
            yield _demo(
                careful,
                "no_yield",
                v,
                None,
                PriorityCar(junction.place, road, PRIORITY_TRIGGER, arrival),
            )


def turns_amber(geometry: Any, tls: str, edge: str, following: str) -> bool:
    """Whether the signal `tls` turns the way from `edge` to `following` from green to amber."""
    plan = geometry.signal_plan(tls)
    links = [
        c.tls_link_index
        for c in geometry.edge_connections(edge)
        if c.tls_id == tls and geometry.lane(c.to_lane).edge_id == following
    ]
    return bool(links) and all(amber_follows_green(plan, link) for link in links)


def priority_road(
    geometry: Any, edge: str, junction: str, arrival: float
) -> tuple[str, str] | None:
    """A road with priority straight across `junction` from the learner's `edge`, long
    enough to come from `arrival` [s] away at its limit (from the left first)."""
    lane = geometry.edge_lanes(edge)[0]
    learner = geometry.lane_pose(lane, geometry.lane(lane).length)[2]
    options = []
    for other in geometry.incoming_edges(junction):
        start = geometry.start_lane(other)
        if other == edge or geometry.edge_length(other) / geometry.speed_limit(start) < arrival:
            continue
        turn = math.remainder(
            geometry.lane_pose(start, geometry.lane(start).length)[2] - learner, math.tau
        )
        if not math.radians(45) < abs(turn) < math.radians(135):
            continue  # the same way or the opposite way: not across the learner's path
        for link in geometry.edge_connections(other):
            onward = geometry.lane(link.to_lane).edge_id
            if (
                link.direction == "s"
                and link.state == "M"
                and dict(geometry.next_edges(other)).get(onward) == "s"
            ):
                options.append((turn > 0, other, onward))
                break
    return min(options)[1:] if options else None
