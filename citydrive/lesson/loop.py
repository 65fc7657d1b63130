"""The lesson session: controls -> engine -> city -> snapshot -> rules -> listeners, ten
times a simulated second (the paper's dt). Everything a lesson gives out — its files, the
console lines, the view, the server, the report — is a listener of the session."""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from datetime import UTC, datetime
from pathlib import Path
from typing import Any

from citydrive.cars import load_car
from citydrive.city import City
from citydrive.drivers.base import ControlSource
from citydrive.lesson.control import LessonControl, Pacer
from citydrive.lesson.echo import ConsoleEcho
from citydrive.lesson.engines import make_engine
from citydrive.lesson.facts import lesson_facts
from citydrive.lesson.listeners import LessonInfo, LessonListener, TickReport
from citydrive.lesson.prepare import (
    check_knobs,
    check_set_pieces,
    context_range,
    lesson_driver,
    network_notices,
    place_drills,
    resolve_route,
)
from citydrive.lesson.recorder import LessonRecorder
from citydrive.lesson.records import message_events
from citydrive.lesson.spec import LessonSpec
from citydrive.rules import RuleBook, Verdict, Violation, judge, load_profile
from citydrive.world import CityError, RoadGeometry
from citydrive.world.route_path import RoutePath, RouteProgress, path_turn_radius

STEP = 0.1
"""The loop's tick, the paper's dt [s]."""
MAX_ROUTE_LESSON = 3600.0
"""A lesson driven to the end of its route stops after this much simulated time [s]."""
OFF_ROUTE_LIMIT = 50.0
"""Farther than this from the route's path ends the lesson [m]."""
TIME_UP = "lesson time of"
"""How the reason of a lesson whose time ran out begins."""
PAUSED_POLL = 1 / 60
"""How often listeners hear from a paused lesson [s]."""
ROOMS = ("driver", "engine", "rules", "listeners")
"""The session's own rooms, timed tick by tick; the city's (move, step, snapshot) are timed
inside `City.tick`."""


@dataclass
class RoomTimes:
    """Wall time spent in each room over a lesson [s]."""

    driver: float = 0.0
    engine: float = 0.0
    city_move: float = 0.0
    city_step: float = 0.0
    snapshot: float = 0.0
    rules: float = 0.0
    listeners: float = 0.0
    """Every listener's `lesson_tick`: the logs, and the view or server if any."""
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
    open_at_end: tuple[Violation, ...] = ()
    """Violations still open when the lesson ended, decided then."""
    verdict: Verdict | None = None
    """The verdict written to violations.json."""
    violations: tuple[Violation, ...] = ()
    """Every violation of the lesson, in the order decided."""
    late_events: tuple[dict[str, Any], ...] = ()
    """Log events that came after the last tick (messages, drills not placed)."""
    city_notes: tuple[str, ...] = ()
    """What the city recovered from (`City.notes`)."""
    started_at: str = ""
    """Wall-clock start, ISO 8601 UTC."""


@dataclass
class _Clock:
    """Times the rooms of one tick: `lap(room)` adds the time since the last lap."""

    times: RoomTimes
    last: float = field(default_factory=time.perf_counter)

    def lap(self, room: str) -> None:
        now = time.perf_counter()
        setattr(self.times, room, getattr(self.times, room) + now - self.last)
        self.last = now


class LessonSession:
    """One lesson, built from its spec: `run()` drives it to its end (or `start`, `tick`
    until it returns False, then `finish`).

    `out_dir` receives the lesson's files (`LessonRecorder`). Live warnings go to `warn` as
    one line each, progress lines to `progress` (`ConsoleEcho`).

    Args:
        driver: who drives; by default the lesson's (the autopilot or a script).
        listeners: followers of the lesson (view, server, report), told of every tick after
            the lesson's own files.
        control: where pause, resume, end and instructor messages come from.
        speed: real-time factor to hold the lesson to (1.0 for a person driving); None runs
            as fast as possible.

    Everything is checked before SUMO starts: the route, the set pieces and the knobs
    (`LessonFileError`, `ValueError`, `CityError` name what is wrong).
    """

    def __init__(
        self,
        spec: LessonSpec,
        out_dir: Path,
        progress: Callable[[str], None] | None = None,
        warn: Callable[[str], None] | None = None,
        driver: ControlSource | None = None,
        listeners: Sequence[LessonListener] = (),
        control: LessonControl | None = None,
        speed: float | None = None,
    ):
        out_dir.mkdir(parents=True, exist_ok=True)
        self.spec, self.out_dir = spec, out_dir
        self.started_at = datetime.now(UTC).isoformat(timespec="seconds")
        self.car = load_car(spec.car)
        self.engine = make_engine(spec.engine, self.car, gearbox=spec.gearbox)
        self.geometry = RoadGeometry.load(spec.network)
        self.route = resolve_route(spec, self.geometry, self.car)
        check_set_pieces(spec, self.geometry, self.route)
        check_knobs(spec, self.geometry, self.route)
        self.path = RoutePath(self.geometry, self.route, path_turn_radius(self.car), self.car)
        self.along_route = RouteProgress(self.path, self.car)
        self.driver = driver or lesson_driver(
            spec, self.car, self.path, self.along_route, self.geometry
        )
        self.control = control or LessonControl()
        self.profile = load_profile(spec.profile)
        self.book = RuleBook(self.profile, lesson_facts(self.car, self.geometry, self.route))
        own: list[Any] = [LessonRecorder(out_dir, STEP)]
        if warn or progress:
            own.append(ConsoleEcho(warn, progress))
        self.listeners: tuple[Any, ...] = (*own, *listeners)
        self._own = tuple(own)
        self.limit = spec.duration if spec.duration is not None else MAX_ROUTE_LESSON
        self.times = RoomTimes()
        self.pacer = Pacer(speed)
        self.t, self.reason, self.completed = 0.0, "", False
        self.state: Any = None
        self.snapshot: Any = None
        self.city: City | None = None
        self.city_notes: tuple[str, ...] = ()
        self._between = _between_ticks(self.listeners)

    def run(self) -> LessonOutcome:
        """Drive the lesson to its end; the outcome, also handed to every listener.

        A libsumo error ends the lesson with its message. Whatever stops it — an error, a
        listener's exception, Ctrl-C — the lesson's files are finished with everything up
        to that tick before the exception goes on."""
        try:
            try:
                self.start()
                while self.tick():
                    pass
            finally:
                self._close_city()
        except CityError as error:
            self.reason = f"the simulation failed: {error}"
        except BaseException as error:
            self.reason = self.reason or _stopped_by(error)
            self._finish(self._own)
            raise
        return self._finish(self.listeners)

    def start(self) -> None:
        """Start SUMO, place the car and tell the listeners the lesson begins."""
        notices = tuple(network_notices(self.geometry))
        info = LessonInfo(
            self.spec,
            self.car,
            self.geometry,
            tuple(self.route),
            self.control,
            profile=self.profile,
            notices=notices,
        )
        for listener in self.listeners:
            listener.lesson_started(info)
        self.city = City(
            self.spec.network,
            self.spec.seed,
            self.spec.traffic_vph,
            self.car,
            self.route,
            geometry=self.geometry,
            traffic_seed=self.spec.traffic_seed,
            set_pieces=self.spec.set_pieces,
            context_range=context_range(self.path),
        )
        self.state = self.engine.initial_state(*self.city.start_pose())
        self.city.start(self.state)
        self.pacer.restart(self.t)  # the start's time is not made up by the first ticks

    def tick(self) -> bool:
        """One tick of the lesson; False once it has ended (`reason` says why)."""
        control, city = self.control, self.city
        assert city is not None, "start() first"
        if control.paused:
            self._wait_while_paused()
            self.pacer.restart(self.t)
        if control.end_reason is not None:
            self.reason = control.end_reason
            return False
        drilled = place_drills(
            control.take_drills(), city, self.snapshot, self.geometry, self.route
        )
        clock = _Clock(self.times)
        controls = self.driver.next_controls(self.t, self.state, self.snapshot)
        clock.lap("driver")
        self.state = self.engine.step(self.state, controls, STEP)
        clock.lap("engine")
        self.t = round(self.t + STEP, 6)
        self.snapshot = city.tick(self.state, controls.indicator, self.t)
        clock.last = time.perf_counter()
        decided = len(self.book.violations)
        warnings = tuple(self.book.check(self.snapshot, controls))
        clock.lap("rules")
        report = TickReport(
            self.t,
            self.state,
            controls,
            self.snapshot,
            warnings,
            tuple(self.book.violations[decided:]),
            tuple(note for note, _ in drilled) + tuple(control.take_messages()),
            tuple(event for _, event in drilled),
        )
        for listener in self.listeners:
            listener.lesson_tick(report)
        clock.lap("listeners")
        self.along_route.update(self.state)
        self.reason, self.completed = _end_of_lesson(self.along_route, self.t, self.limit)
        if self.reason:
            return False
        self.pacer.wait_until(self.t, self._between)
        return True

    def _finish(self, listeners: Sequence[Any]) -> LessonOutcome:
        """Decide what is still open, judge, and tell `listeners` the outcome."""
        control = self.control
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
        already = {id(v) for v in self.book.violations}
        violations = tuple(self.book.finish(self.snapshot))
        outcome = LessonOutcome(
            simulated_seconds=self.t,
            distance=0.0 if self.state is None else self.state.odometer,
            completed=self.completed,
            reason=self.reason,
            out_dir=self.out_dir,
            times=self.times,
            timed_out=self.reason.startswith(TIME_UP),
            open_at_end=tuple(v for v in violations if id(v) not in already),
            verdict=judge(list(violations), self.profile, completed=self.completed),
            violations=violations,
            late_events=tuple(late),
            city_notes=self.city_notes,
            started_at=self.started_at,
        )
        for listener in listeners:
            listener.lesson_ended(outcome)
        return outcome

    def _close_city(self) -> None:
        """Keep the city's costs and notes, then close SUMO."""
        city = self.city
        if city is None:
            return
        costs = city.costs
        self.times.city_move, self.times.city_step = costs.move, costs.step
        self.times.snapshot, self.times.ticks = costs.snapshot, costs.ticks
        self.city_notes = city.notes
        city.close()

    def _wait_while_paused(self) -> None:
        control = self.control
        while control.paused and control.end_reason is None:
            for listener in self.listeners:
                listener.lesson_paused(self.t, control.paused_by)
            time.sleep(PAUSED_POLL)


def run_lesson(spec: LessonSpec, out_dir: Path, **options: Any) -> LessonOutcome:
    """Run `spec` to its end: `LessonSession(spec, out_dir, **options).run()`."""
    return LessonSession(spec, out_dir, **options).run()


def _stopped_by(error: BaseException) -> str:
    if isinstance(error, KeyboardInterrupt):
        return "stopped from the keyboard (Ctrl-C)"
    return f"stopped by an error: {type(error).__name__}: {error}"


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


def _between_ticks(listeners: Sequence[Any]) -> Callable[[float], None] | None:
    """What the pacer calls while it waits for the next tick: each listener's
    `lesson_between(since)` (those that have one), or None when none has."""
    followers = [listener for listener in listeners if hasattr(listener, "lesson_between")]
    if not followers:
        return None

    def between(since: float) -> None:
        for listener in followers:
            listener.lesson_between(since)

    return between
