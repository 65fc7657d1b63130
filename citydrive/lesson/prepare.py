"""Getting a lesson ready: its route, its checks before SUMO starts, its driver, what a
candidate should be told first, and the instructor's drills placed as it runs."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from citydrive.cars.spec import CarSpec
from citydrive.city import City
from citydrive.city.director import check_set_piece, check_set_piece_on_route
from citydrive.city.ego import CONTEXT_RANGE
from citydrive.drivers.autopilot import Autopilot
from citydrive.drivers.base import ControlSource
from citydrive.drivers.misbehaviour import parse_knob, wrong_turn_route
from citydrive.drivers.script import ScriptSource
from citydrive.lesson.control import DrillRequest, InstructorMessage
from citydrive.lesson.drills import DRILL_SOURCE, DrillUnavailable, plan_drill
from citydrive.lesson.spec import LessonFileError, LessonSpec
from citydrive.world import CityError, RoadGeometry, turnaround
from citydrive.world.drive_graph import TURNAROUNDS
from citydrive.world.route_path import RoutePath, RouteProgress, path_turn_radius
from citydrive.world.set_pieces import describe_set_piece, set_piece_document

LONG_SIGNAL_PHASE = 300.0
"""A traffic-light phase longer than this gets a notice at the start [s]."""


def resolve_route(spec: LessonSpec, geometry: RoadGeometry, car: CarSpec) -> list[str]:
    """The lesson's route edges: as given (a turnaround only where `car` can make it),
    between from/to, or drawn from the seed."""
    if spec.route_edges is not None:
        try:
            geometry.check_route(list(spec.route_edges), car)
        except CityError as error:
            raise LessonFileError(
                spec.source or spec.network, "route.edges", f"a route a car may drive ({error})"
            ) from None
        return list(spec.route_edges)
    if spec.route_length is not None:
        return geometry.route_of_length(spec.route_length, np.random.default_rng(spec.seed))
    route = geometry.shortest_route(spec.route_from, spec.route_to)
    if route is None:
        raise CityError(f"no route from '{spec.route_from}' to '{spec.route_to}' in {spec.network}")
    return route


def context_range(path: RoutePath) -> float:
    """How far off the car sees other vehicles [m]: farther on a route with a U-turn."""
    if any(turn.direction in TURNAROUNDS for turn in path.turns):
        return max(CONTEXT_RANGE, turnaround.LOOK_RANGE)
    return CONTEXT_RANGE


def lesson_driver(
    spec: LessonSpec, car, path: RoutePath, along_route: RouteProgress, geometry: RoadGeometry
) -> ControlSource:
    """The lesson's own driver: its script, or the autopilot on the route (on a detour of
    its own for the wrong-turn knob) with the lesson's misbehaviour knobs."""
    if spec.driver.startswith("script:"):
        return ScriptSource.from_file(spec.driver.removeprefix("script:"))
    knobs = tuple(parse_knob(k) for k in spec.misbehave)
    automatic = spec.gearbox == "automatic"
    turn = next((k for k in knobs if k.name == "wrong_turn"), None)
    if turn is not None:
        # The autopilot follows a route of its own that turns off the lesson's.
        detour = wrong_turn_route(geometry, path.edges, turn.at_edge)
        own_path = RoutePath(geometry, detour, path_turn_radius(car), car)
        progress = RouteProgress(own_path, car)
        return Autopilot(car, own_path, automatic=automatic, misbehaviours=knobs, progress=progress)
    return Autopilot(car, path, automatic=automatic, misbehaviours=knobs, progress=along_route)


def place_drills(
    requests: Sequence[DrillRequest], city: City, snapshot, geometry: RoadGeometry, route
) -> list[tuple[InstructorMessage, dict]]:
    """Place the drills asked for; for each, a note for the instructor (what was placed, or
    why not) and its log event."""
    placed = []
    for request in requests:
        event: dict = {"type": "drill", "kind": request.kind, "from": request.source}
        try:
            piece = plan_drill(request.kind, snapshot, geometry, route)
            vehicle = city.add_set_piece(piece)
        except (DrillUnavailable, CityError) as why:
            event.update(placed=False, why=str(why))
            text = f"drill {request.kind} not placed: {why}"
        else:
            event.update(placed=True, set_piece=set_piece_document(piece))
            if vehicle is not None:
                event["vehicle"] = vehicle
            text = f"drill {request.kind}: {describe_set_piece(piece)}"
        text = f"{text} (asked by {request.source})"
        placed.append((InstructorMessage(text, source=DRILL_SOURCE, note=True), event))
    return placed


def check_set_pieces(spec: LessonSpec, geometry: RoadGeometry, route: Sequence[str]) -> None:
    """Raise `LessonFileError` naming the set piece that does not fit the network."""
    for index, piece in enumerate(spec.set_pieces):
        try:
            check_set_piece(piece, geometry)
            check_set_piece_on_route(piece, geometry, route)
        except CityError as error:
            raise LessonFileError(
                spec.source or spec.network,
                f"set_pieces[{index}]",
                f"a set piece that fits the network ({error})",
            ) from None


def check_knobs(spec: LessonSpec, geometry: RoadGeometry, route: Sequence[str]) -> None:
    """Raise `ValueError` naming a misbehaviour knob placed off the route (`@edge=` names a
    route edge, or a junction the route crosses)."""
    junctions = {geometry.net.getEdge(edge).getToNode().getID() for edge in route[:-1]}
    for text in spec.misbehave:
        knob = parse_knob(text)
        if knob.at_edge is not None and knob.at_edge not in (*route, *junctions):
            shown = ", ".join(route[:8]) + (", ..." if len(route) > 8 else "")
            raise ValueError(
                f"misbehave '{text}': '{knob.at_edge}' is neither an edge of the lesson's "
                f"route ({shown}) nor a junction it crosses"
            )


def network_notices(geometry: RoadGeometry) -> list[str]:
    """What a candidate should know about the network before the lesson: traffic lights with
    phases longer than `LONG_SIGNAL_PHASE`, where the car may wait at red for minutes."""
    return [
        f"traffic light '{tls}' has a phase of {longest:.0f} s (longer than "
        f"{LONG_SIGNAL_PHASE:.0f} s): a car may wait there for minutes; the network may be "
        "meant to switch its signal programs from outside"
        for tls, longest in geometry.long_signal_phases(LONG_SIGNAL_PHASE)
    ]
