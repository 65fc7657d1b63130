"""Drills an instructor asks for while the lesson runs: the next signal turns amber as the
learner comes up to it, a car has broken down ahead, or a car with priority comes at the
next junction where the learner must give way. `plan_drill` turns the request into
a set piece placed from where the learner is now; the loop hands it to the city."""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

from citydrive.units import wrap_angle
from citydrive.world import link_states
from citydrive.world.set_pieces import (
    HOLD_DISTANCE,
    AmberOnApproach,
    PriorityCar,
    SetPiece,
    StoppedCar,
    amber_follows_green,
)

DRILLS = {
    "amber": "the next traffic light turns amber when the car is 3 s from its line",
    "breakdown": "a broken-down car stands in the learner's lane about 80 m ahead, or early "
    "on the next road (one with one lane each way, where it is passed on the other side)",
    "priority": "a car with priority comes straight across the next junction where the "
    "learner must give way, 6.5 s after the learner is 30 m from the line",
}
"""The drills and what each does."""
DRILL_SOURCE = "citydrive"
"""Who the notes about placed drills come from."""
AMBER_TIME_TO_LINE = 3.0
"""The amber drill's light turns amber this long before the car reaches the line [s]."""
AMBER_NOTICE = 1.0
"""The amber drill is refused when the car is less than this longer from the light [s]."""
AMBER_RANGE = 250.0
"""The amber drill needs a traffic light this close along the route [m]."""
BREAKDOWN_AHEAD = 80.0
"""How far ahead of the learner's front the broken-down car stands [m]."""
BREAKDOWN_START_MARGIN = 40.0
"""The broken-down car stands at least this far from the start of its road [m] ..."""
BREAKDOWN_END_MARGIN = 100.0
"""... and this far from its end, so it can be passed before the junction [m]."""
PRIORITY_TRIGGER = 30.0
"""The priority drill's car is put in when the learner is this far from the line [m]..."""
PRIORITY_ARRIVAL = 6.5
"""... to reach the junction this much later [s]."""
PRIORITY_RANGE = (40.0, 250.0)
"""The priority drill needs the give-way line this far ahead [m] (nearer, too late to set)."""
GIVE_WAY_STATES = ("m", "=", "s", "w")
"""Link states at which the learner must give way (minor road, equal, stop sign, all-way)."""


class DrillUnavailable(ValueError):
    """The drill cannot be placed where the learner is now; the message says why."""


def plan_drill(kind: str, snapshot: Any, geometry: Any, route: Sequence[str]) -> SetPiece:
    """The set piece of drill `kind` for the learner as `snapshot` shows it.

    Raises:
        DrillUnavailable: an unknown drill, or none fits here (the message says why).
    """
    if kind not in DRILLS:
        raise DrillUnavailable(f"unknown drill {kind!r}; expected one of {', '.join(DRILLS)}")
    if snapshot is None:
        raise DrillUnavailable("the lesson has not started yet")
    if kind == "amber":
        return _amber(snapshot, geometry)
    if kind == "priority":
        return _priority(snapshot, geometry)
    return _breakdown(snapshot, geometry, route)


def _amber(snapshot: Any, geometry: Any) -> AmberOnApproach:
    signal = snapshot.next_signal
    if signal is None or signal.distance > AMBER_RANGE:
        raise DrillUnavailable(f"no traffic light within {AMBER_RANGE:.0f} m on the route")
    if signal.distance <= HOLD_DISTANCE and signal.state not in link_states.GREEN:
        raise DrillUnavailable(f"the light at {signal.tls_id} ahead is not green")
    if signal.distance < (AMBER_TIME_TO_LINE + AMBER_NOTICE) * max(snapshot.ego.speed, 0.0):
        raise DrillUnavailable(f"the light at {signal.tls_id} is too close: ask earlier")
    if not amber_follows_green(geometry.signal_plan(signal.tls_id), signal.link_index):
        raise DrillUnavailable(f"the light at {signal.tls_id} never shows amber for this lane")
    return AmberOnApproach(signal.tls_id, AMBER_TIME_TO_LINE)


def _breakdown(snapshot: Any, geometry: Any, route: Sequence[str]) -> StoppedCar:
    edge, lane_pos = snapshot.edge_id, snapshot.lane_pos
    if edge is None or lane_pos is None:
        raise DrillUnavailable("the car is off the road")
    if snapshot.in_junction:
        raise DrillUnavailable("the car is in a junction: ask again once it is through")
    if edge not in route:
        raise DrillUnavailable("the car is off the lesson route")
    position = lane_pos + BREAKDOWN_AHEAD
    if _fits(geometry, edge, position):
        return StoppedCar(
            edge, round(position, 2), geometry.edge_lanes(edge).index(snapshot.lane_id)
        )
    following = route[route.index(edge) + 1 : route.index(edge) + 2]
    remaining = geometry.edge_length(edge) - lane_pos
    position = max(BREAKDOWN_AHEAD - remaining, BREAKDOWN_START_MARGIN)
    if following and _fits(geometry, following[0], position):
        return StoppedCar(following[0], round(position, 2), 0)
    raise DrillUnavailable(
        "no road just ahead where a broken-down car can be passed (one lane each way, "
        f"{BREAKDOWN_END_MARGIN:.0f} m clear of the next junction)"
    )


def _fits(geometry: Any, edge: str, position: float) -> bool:
    """A broken-down car can stand at `position` on `edge` and be passed before the junction."""
    end = geometry.edge_length(edge) - BREAKDOWN_END_MARGIN
    return geometry.passable(edge) and BREAKDOWN_START_MARGIN <= position <= end


def _priority(snapshot: Any, geometry: Any) -> PriorityCar:
    stop = snapshot.next_stop
    if stop is None or stop.link_state not in GIVE_WAY_STATES:
        raise DrillUnavailable("the learner has priority at the next junction")
    near, far = PRIORITY_RANGE
    if not near <= stop.distance <= far:
        raise DrillUnavailable(
            f"the next give-way line is {stop.distance:.0f} m ahead; ask {near:.0f}-{far:.0f} m "
            "before it"
        )
    learner = geometry.lane_pose(snapshot.lane_id, geometry.lane(snapshot.lane_id).length)[2]
    candidates = []
    for edge in geometry.incoming_edges(stop.junction_id):
        if edge == snapshot.edge_id:
            continue
        lane = geometry.start_lane(edge)
        if geometry.edge_length(edge) / geometry.speed_limit(lane) < PRIORITY_ARRIVAL:
            continue  # too short to come from far enough
        heading = geometry.lane_pose(lane, geometry.lane(lane).length)[2]
        turn = wrap_angle(heading - learner)
        if not math.radians(45) < abs(turn) < math.radians(135):
            continue  # the same way or the opposite way: not across the learner's path
        for connection in geometry.edge_connections(edge):
            if connection.direction == "s" and connection.state == "M":
                onward = geometry.lane(connection.to_lane).edge_id
                candidates.append((turn > 0, edge, onward))  # from the left first
                break
    if not candidates:
        raise DrillUnavailable(f"no road with priority crosses junction {stop.junction_id}")
    _, edge, onward = min(candidates)
    return PriorityCar(stop.junction_id, (edge, onward), PRIORITY_TRIGGER, PRIORITY_ARRIVAL)
