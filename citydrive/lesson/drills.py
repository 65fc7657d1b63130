"""Drills an instructor asks for while the lesson runs: the next signal turns amber as the
learner comes up to it, a car has broken down ahead, or a car with priority comes at the
next junction where the learner must give way. `plan_drill` turns the request into
a set piece placed from where the learner is now; the loop hands it to the city."""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

from citydrive.city.set_pieces import (
    GREEN,
    HOLD_DISTANCE,
    AmberOnApproach,
    PriorityCar,
    SetPiece,
    StoppedCar,
    amber_follows_green,
)

DRILLS = {
    "amber": "the next traffic light turns amber when the car is 3 s from its line",
    "breakdown": "a broken-down car stands in the learner's lane about 80 m ahead "
    "(on a road where it can be passed: two lanes in the learner's direction, or a lane the "
    "other way)",
    "priority": "a car with priority comes straight across the next junction where the "
    "learner must give way, 6.5 s after the learner is 30 m from the line",
}
"""The drills and what each does."""
DRILL_SOURCE = "citydrive"
"""Who the notes about placed drills come from."""
AMBER_TIME_TO_LINE = 3.0
"""The amber drill's light turns amber this long before the car reaches the line [s]."""
AMBER_RANGE = 250.0
"""The amber drill needs a traffic light this close along the route [m]."""
BREAKDOWN_AHEAD = 80.0
"""How far ahead of the learner's front the broken-down car stands [m]."""
BREAKDOWN_EDGE_MARGIN = 15.0
"""The broken-down car keeps this far from either end of its edge [m]."""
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
    if signal.distance <= HOLD_DISTANCE and signal.state not in GREEN:
        raise DrillUnavailable(f"the light at {signal.tls_id} ahead is not green")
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
    lanes = geometry.edge_lanes(edge)
    position = lane_pos + BREAKDOWN_AHEAD
    if _passable(geometry, edge) and position <= geometry.edge_length(edge) - BREAKDOWN_EDGE_MARGIN:
        return StoppedCar(edge, round(position, 2), lanes.index(snapshot.lane_id))
    ahead = route[route.index(edge) + 1 :]
    remaining = geometry.edge_length(edge) - lane_pos
    for following in ahead[:2]:
        length = geometry.edge_length(following)
        if _passable(geometry, following) and length > 2 * BREAKDOWN_EDGE_MARGIN:
            position = min(
                max(BREAKDOWN_AHEAD - remaining, BREAKDOWN_EDGE_MARGIN),
                length - BREAKDOWN_EDGE_MARGIN,
            )
            return StoppedCar(following, round(position, 2), 0)
        remaining += length
    raise DrillUnavailable(
        "the road just ahead is one-way with one lane: a broken-down car would block it"
    )


def _passable(geometry: Any, edge: str) -> bool:
    """Two lanes in the learner's direction, or a lane the other way to pass on."""
    return len(geometry.edge_lanes(edge)) >= 2 or geometry.opposite_edge(edge) is not None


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
        turn = math.atan2(math.sin(heading - learner), math.cos(heading - learner))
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
