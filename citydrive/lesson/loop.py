"""The lesson loop: controls -> engine -> city -> snapshot -> rules -> log and listeners, ten
times a simulated second (the paper's dt)."""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from datetime import UTC, datetime
from pathlib import Path

import numpy as np

from citydrive.cars import load_car
from citydrive.cars.spec import CarSpec
from citydrive.city import City
from citydrive.city.director import check_set_piece, check_set_piece_on_route
from citydrive.city.ego import CONTEXT_RANGE
from citydrive.drivers.autopilot import Autopilot
from citydrive.drivers.base import ControlSource
from citydrive.drivers.misbehaviour import parse_knob, wrong_turn_route
from citydrive.drivers.script import ScriptSource
from citydrive.lesson.control import DrillRequest, InstructorMessage, LessonControl, Pacer
from citydrive.lesson.drills import DRILL_SOURCE, DrillUnavailable, plan_drill
from citydrive.lesson.engines import make_engine
from citydrive.lesson.facts import lesson_facts
from citydrive.lesson.listeners import LessonInfo, LessonListener, TickReport
from citydrive.lesson.log import LessonLog
from citydrive.lesson.records import message_events, tick_record, write_json
from citydrive.lesson.spec import LessonFileError, LessonSpec
from citydrive.lesson.world_log import WorldLog
from citydrive.rules import RuleBook, Verdict, judge, load_profile
from citydrive.units import to_kmh
from citydrive.world import CityError, RoadGeometry, turnaround
from citydrive.world.drive_graph import TURNAROUNDS
from citydrive.world.route_path import RoutePath, RouteProgress, path_turn_radius
from citydrive.world.set_pieces import describe_set_piece, set_piece_document

STEP = 0.1
"""The loop's tick, the paper's dt [s]."""
MAX_ROUTE_LESSON = 3600.0
"""A lesson driven to the end of its route stops after this much simulated time [s]."""
OFF_ROUTE_LIMIT = 50.0
"""Farther than this from the route's path ends the lesson [m]."""
LONG_SIGNAL_PHASE = 300.0
"""A traffic-light phase longer than this gets a notice at the start [s]."""
TIME_UP = "lesson time of"
"""How the reason of a lesson whose time ran out begins."""
PAUSED_POLL = 1 / 60
"""How often listeners hear from a paused lesson [s]."""


@dataclass
class RoomTimes:
    """Wall time spent in each room over a lesson [s]."""

    driver: float = 0.0
    engine: float = 0.0
    city_move: float = 0.0
    city_step: float = 0.0
    snapshot: float = 0.0
    rules: float = 0.0
    log: float = 0.0
    ticks: int = 0


@dataclass(frozen=True)
class LessonOutcome:
    """How a lesson went."""

    simulated_seconds: float
    distance: float
    """Distance driven [m]."""
    completed: bool
    """True only when the route was driven to its end."""
    reason: str
    out_dir: Path
    times: RoomTimes
    timed_out: bool = False
    """True when the lesson's time ran out before the end of the route."""
    open_at_end: tuple = ()
    """Violations still open when the lesson ended, decided then (`rules.Violation`)."""
    verdict: Verdict | None = None
    """The verdict written to violations.json; None if the lesson ended before it."""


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


def _context_range(path: RoutePath) -> float:
    """How far off the car sees other vehicles [m]: farther on a route with a U-turn."""
    if any(turn.direction in TURNAROUNDS for turn in path.turns):
        return max(CONTEXT_RANGE, turnaround.LOOK_RANGE)
    return CONTEXT_RANGE


def run_lesson(
    spec: LessonSpec,
    out_dir: Path,
    progress: Callable[[str], None] | None = None,
    warn: Callable[[str], None] | None = None,
    driver: ControlSource | None = None,
    listeners: Sequence[LessonListener] = (),
    control: LessonControl | None = None,
    speed: float | None = None,
) -> LessonOutcome:
    """Run `spec` to its end.

    `out_dir` receives the log, the resolved lesson, `summary.json` and `violations.json`.
    Live warnings go to `warn` as one line each, progress lines to `progress`.

    Args:
        driver: who drives; by default the lesson's (the autopilot or a script).
        listeners: followers of the lesson (view, server), told of every tick.
        control: where pause, resume, end and instructor messages come from.
        speed: real-time factor to hold the lesson to (1.0 for a person driving); None runs
            as fast as possible.

    A libsumo error ends the lesson with its message; the log up to that tick is kept.
    """
    out_dir.mkdir(parents=True, exist_ok=True)
    started_at = datetime.now(UTC).isoformat(timespec="seconds")
    car = load_car(spec.car)
    engine = make_engine(spec.engine, car, gearbox=spec.gearbox)
    geometry = RoadGeometry.load(spec.network)
    route = resolve_route(spec, geometry, car)
    _check_set_pieces(spec, geometry, route)
    _check_knobs(spec, geometry, route)
    path = RoutePath(geometry, route, path_turn_radius(car), car)
    along_route = RouteProgress(path, car)
    if driver is None:
        driver = _lesson_driver(spec, car, path, along_route, geometry)
    control = control or LessonControl()
    write_json(out_dir / "lesson.json", {**spec.to_document(), "route_edges": route})
    profile = load_profile(spec.profile)
    book = RuleBook(profile, lesson_facts(car, geometry, route))
    notices = _network_notices(geometry)
    for notice in notices:
        if warn:
            warn(f"note: {notice}")
    log = LessonLog(out_dir)
    world_log = WorldLog(out_dir)
    log.header(
        {
            "lesson": spec.to_document(),
            "route_edges": route,
            "car": car.name,
            "engine": spec.engine,
            "step_s": STEP,
            **({"notices": list(notices)} if notices else {}),
        }
    )
    info = LessonInfo(spec, car, geometry, tuple(route), control)
    for listener in listeners:
        listener.lesson_started(info)

    limit = spec.duration if spec.duration is not None else MAX_ROUTE_LESSON
    times = RoomTimes()
    clock = time.perf_counter
    pacer = Pacer(speed)
    between = _between_ticks(listeners)
    t, reason, completed = 0.0, "", False
    city_notes: tuple[str, ...] = ()
    open_at_end: tuple = ()
    verdict: Verdict | None = None
    state = snapshot = None
    try:
        city = City(
            spec.network,
            spec.seed,
            spec.traffic_vph,
            car,
            route,
            geometry=geometry,
            traffic_seed=spec.traffic_seed,
            set_pieces=spec.set_pieces,
            context_range=_context_range(path),
        )
        with city:
            state = engine.initial_state(*city.start_pose())
            city.start(state)
            while True:
                if control.paused:
                    _wait_while_paused(control, listeners, t)
                    pacer.restart(t)
                if control.end_reason is not None:
                    reason = control.end_reason
                    break
                drilled = _place_drills(control.take_drills(), city, snapshot, geometry, route)
                began = clock()
                controls = driver.next_controls(t, state, snapshot)
                driven = clock()
                state = engine.step(state, controls, STEP)
                stepped = clock()
                t = round(t + STEP, 6)
                snapshot = city.tick(state, controls.indicator, t)
                ticked = clock()
                decided = len(book.violations)
                warnings = tuple(book.check(snapshot, controls))
                new = tuple(book.violations[decided:])
                ruled = clock()
                messages = tuple(note for note, _ in drilled) + tuple(control.take_messages())
                record = tick_record(
                    t, state, controls, snapshot, warnings, new, messages, [e for _, e in drilled]
                )
                log.tick(record)
                world_log.tick(t, snapshot, controls)
                logged = clock()
                report = TickReport(t, state, controls, snapshot, warnings, new, messages, record)
                for listener in listeners:
                    listener.lesson_tick(report)
                if warn:
                    for w in warnings:
                        warn(f"t={t:6.1f} s  {w.severity.upper():<9} {w.message}")
                times.driver += driven - began
                times.engine += stepped - driven
                times.rules += ruled - ticked
                times.log += logged - ruled
                along_route.update(state)
                reason, completed = _end_of_lesson(along_route, t, limit)
                if reason:
                    break
                if progress and round(t / STEP) % 100 == 0:
                    progress(_progress_line(t, state, snapshot))
                pacer.wait_until(t, between)
            costs = city.costs
            times.city_move, times.city_step, times.snapshot = (
                costs.move,
                costs.step,
                costs.snapshot,
            )
            times.ticks = costs.ticks
            city_notes = city.notes
    except CityError as error:
        reason = f"the simulation failed: {error}"
    finally:
        # Messages and drills sent after the last tick (say, just before "end") still reach
        # the log.
        late = message_events(control.take_messages()) + [
            {
                "type": "drill",
                "kind": r.kind,
                "from": r.source,
                "placed": False,
                "why": "the lesson ended",
            }
            for r in control.take_drills()
        ]
        end: dict = {"t": t, "reason": reason, "completed": completed}
        if late:
            end["events"] = late
        if city_notes:
            end["city_notes"] = list(city_notes)
        log.end(end)
        world_log.close()
        already = {id(v) for v in book.violations}
        violations = book.finish(snapshot)
        open_at_end = tuple(v for v in violations if id(v) not in already)
        verdict = judge(violations, profile, completed=completed)
        write_json(
            out_dir / "violations.json",
            {
                "profile": profile.name,
                "verdict": verdict.to_dict(),
                "violations": [v.to_dict() for v in violations],
            },
        )
    distance = 0.0 if state is None else state.odometer
    timed_out = reason.startswith(TIME_UP)
    outcome = LessonOutcome(
        t, distance, completed, reason, out_dir, times, timed_out, open_at_end, verdict
    )
    write_json(
        out_dir / "summary.json",
        {
            "lesson": spec.name,
            "car": car.name,
            "engine": spec.engine,
            "seed": spec.seed,
            "simulated_seconds": round(t, 3),
            "distance_m": round(distance, 2),
            "completed": completed,
            "reason": reason,
            "started_at": started_at,
        },
    )
    for listener in listeners:
        listener.lesson_ended(outcome)
    return outcome


def _progress_line(t: float, state, snapshot) -> str:
    where = snapshot.edge_id or "off road"
    return f"t={t:6.1f} s  {to_kmh(state.speed):5.1f} km/h  {state.odometer:7.0f} m  {where}"


def _lesson_driver(
    spec: LessonSpec, car, path: RoutePath, along_route: RouteProgress, geometry: RoadGeometry
) -> ControlSource:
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


def _end_of_lesson(along_route: RouteProgress, t: float, limit: float) -> tuple[str, bool]:
    """(why the lesson ends now, completed), or ("", False) while it goes on. A lesson is
    completed only when its route was driven to the end; its time is a maximum."""
    if along_route.finished:
        return "reached the end of the route", True
    if along_route.off_path > OFF_ROUTE_LIMIT:
        return f"left the lesson route by more than {OFF_ROUTE_LIMIT:.0f} m", False
    if t >= limit - 1e-9:
        return f"{TIME_UP} {limit:.0f} s is up before the end of the route", False
    return "", False


def _place_drills(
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


def _check_set_pieces(spec: LessonSpec, geometry: RoadGeometry, route: Sequence[str]) -> None:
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


def _check_knobs(spec: LessonSpec, geometry: RoadGeometry, route: Sequence[str]) -> None:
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


def _between_ticks(listeners: Sequence[LessonListener]) -> Callable[[float], None] | None:
    """What the pacer calls while it waits for the next tick: each listener's
    `lesson_between(since)` (those that have one), or None when none has."""
    followers = [listener for listener in listeners if hasattr(listener, "lesson_between")]
    if not followers:
        return None

    def between(since: float) -> None:
        for listener in followers:
            listener.lesson_between(since)

    return between


def _wait_while_paused(
    control: LessonControl, listeners: Sequence[LessonListener], t: float
) -> None:
    while control.paused and control.end_reason is None:
        for listener in listeners:
            listener.lesson_paused(t, control.paused_by)
        time.sleep(PAUSED_POLL)


def _network_notices(geometry: RoadGeometry) -> list[str]:
    """What a candidate should know about the network before the lesson: traffic lights with
    phases longer than `LONG_SIGNAL_PHASE`, where the car may wait at red for minutes."""
    return [
        f"traffic light '{tls}' has a phase of {longest:.0f} s (longer than "
        f"{LONG_SIGNAL_PHASE:.0f} s): a car may wait there for minutes; the network may be "
        "meant to switch its signal programs from outside"
        for tls, longest in geometry.long_signal_phases(LONG_SIGNAL_PHASE)
    ]
