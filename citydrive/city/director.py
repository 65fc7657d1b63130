"""`SetPieceDirector` puts a lesson's set pieces into the running SUMO: the standing cars when
the lesson starts, the others once, the first tick the learner's car reaches their trigger.
Everything is placed from the learner's position, so the same lesson and seed give the same
set piece, whatever the timing of the signals or the traffic.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from typing import Any

from citydrive.city._libsumo import libsumo as ls
from citydrive.world import link_states
from citydrive.world.errors import CityError
from citydrive.world.geometry import RoadGeometry
from citydrive.world.set_pieces import (
    HOLD_DISTANCE,
    AmberOnApproach,
    PriorityCar,
    SetPiece,
    SlowCar,
    StoppedCar,
    amber_follows_green,
)
from citydrive.world.snapshot import HAZARD_BIT, STANDING_SPEED

HELD_FOR = 1.0e6
"""How long a held phase lasts unless the set piece ends it [s]."""
SLOW_CAR_LENGTH = 5.0
"""Length of a slow car, SUMO's default vehicle type [m]."""


class SetPieceDirector:
    """Puts a lesson's set pieces into the running SUMO.

    Args:
        pieces: the set pieces.
        geometry: the network, to check the pieces against it.
        call: runs one libsumo function, turning its errors into `CityError`
            (`SumoProcess.call`).
        route: the learner's route (a slow car drives on along it).

    Raises:
        CityError: a set piece names an edge, lane or junction the network lacks.
    """

    def __init__(
        self,
        pieces: Sequence[SetPiece],
        geometry: RoadGeometry,
        call: Callable[..., Any],
        route: Sequence[str] = (),
    ):
        self.geometry = geometry
        self._call = call
        self._route = tuple(route)
        self._pieces: list[SetPiece] = []
        self._state: list[str] = []
        """Per piece: waiting, hurrying (an amber piece moving its signal on to the learner's
        green), held (holding that green) or done."""
        for piece in pieces:
            self._take(piece)

    def add(self, piece: SetPiece) -> str | None:
        """Add a set piece to the running lesson (a standing car enters with the next step;
        the others wait for their trigger); returns the id of the car it puts in at once,
        None for the others.

        Raises:
            CityError: the piece does not fit the network, or clashes with one already there
                (a second amber for the same signal, a second car on the same spot).
        """
        index = self._take(piece)
        if not isinstance(piece, StoppedCar):
            return None
        self._add_stopped_car(index, piece)
        self._state[index] = "done"
        return self.vehicle_id(index)

    def _take(self, piece: SetPiece) -> int:
        check_set_piece(piece, self.geometry)
        for other, state in zip(self._pieces, self._state, strict=True):
            if _clash(piece, other, state):
                raise CityError(f"set piece {piece.kind}: one like it is already there")
        self._pieces.append(piece)
        self._state.append("waiting")
        return len(self._pieces) - 1

    def vehicle_id(self, index: int) -> str:
        """The SUMO id of the car set piece `index` puts in."""
        return f"set_piece_{index}_{self._pieces[index].kind}"

    def begin(self) -> None:
        """Add the standing cars of the lesson (they enter with the next step)."""
        for index, piece in enumerate(self._pieces):
            if isinstance(piece, StoppedCar) and self._state[index] == "waiting":
                self._add_stopped_car(index, piece)
                self._state[index] = "done"

    def before_step(self, snapshot: Any) -> None:
        """Start the pieces whose trigger the learner has reached (`snapshot`: the last one,
        None before the first step)."""
        if snapshot is None:
            return
        for index, piece in enumerate(self._pieces):
            if self._state[index] == "done":
                continue
            if isinstance(piece, AmberOnApproach):
                self._amber(index, piece, snapshot)
            elif isinstance(piece, PriorityCar):
                stop = snapshot.next_stop
                if (
                    stop is not None
                    and stop.junction_id == piece.junction
                    and stop.distance <= piece.trigger_distance
                ):
                    self._add_priority_car(index, piece)
                    self._state[index] = "done"
            elif (
                isinstance(piece, SlowCar)
                and snapshot.edge_id == piece.edge
                and snapshot.lane_pos is not None
            ):
                self._add_slow_car(index, piece, snapshot)
                self._state[index] = "done"

    def _add_stopped_car(self, index: int, piece: StoppedCar) -> None:
        vid = self.vehicle_id(index)

        def add() -> None:
            ls.route.add(f"{vid}_route", [piece.edge])
            ls.vehicle.add(
                vid,
                f"{vid}_route",
                depart="now",
                departLane=str(piece.lane),
                departPos=f"{piece.position:.2f}",
                departSpeed="0",
            )
            ls.vehicle.setSpeed(vid, 0.0)
            ls.vehicle.setLaneChangeMode(vid, 0)  # standing, it would still move to keep right
            ls.vehicle.setSignals(vid, HAZARD_BIT)

        self._call(f"adding the stopped car of set piece {index}", add)

    def _add_priority_car(self, index: int, piece: PriorityCar) -> None:
        vid = self.vehicle_id(index)
        first = piece.route[0]
        speed = self.geometry.speed_limit(self.geometry.start_lane(first))
        position = max(self.geometry.edge_length(first) - speed * piece.arrival_time, 0.0)

        def add() -> None:
            ls.route.add(f"{vid}_route", list(piece.route))
            ls.vehicle.add(
                vid,
                f"{vid}_route",
                depart="now",
                departLane="best",
                departPos=f"{position:.2f}",
                departSpeed=f"{speed:.2f}",
            )

        self._call(f"adding the car with priority of set piece {index}", add)

    def _add_slow_car(self, index: int, piece: SlowCar, snapshot: Any) -> None:
        """Put the slow car in ahead of the learner, unless that is beyond its edge."""
        vid = self.vehicle_id(index)
        lanes = self.geometry.edge_lanes(piece.edge)
        lane = lanes.index(snapshot.lane_id) if snapshot.lane_id in lanes else 0
        position = snapshot.lane_pos + piece.ahead + SLOW_CAR_LENGTH
        if position > self.geometry.edge_length(piece.edge):
            return
        onward = self._route[self._route.index(piece.edge) :] if piece.edge in self._route else ()

        def add() -> None:
            ls.route.add(f"{vid}_route", list(onward or (piece.edge,)))
            ls.vehicle.add(
                vid,
                f"{vid}_route",
                depart="now",
                departLane=str(lane),
                departPos=f"{position:.2f}",
                departSpeed=f"{piece.speed:.2f}",
            )
            ls.vehicle.setMaxSpeed(vid, piece.speed)

        self._call(f"adding the slow car of set piece {index}", add)

    def _amber(self, index: int, piece: AmberOnApproach, snapshot: Any) -> None:
        """Hurry the plan (through its ambers) to the learner's green, hold it, and turn it
        amber at the trigger; let go if the learner stands or is past the signal."""
        tls, state = piece.junction, self._state[index]
        signal = snapshot.next_signal
        if signal is None or signal.tls_id != tls:
            if state != "waiting":
                self._let_go(index, tls)
            return
        if state == "waiting":
            if signal.distance > HOLD_DISTANCE:
                return
            state = self._state[index] = "hurrying"
        speed = snapshot.ego.speed
        if speed < STANDING_SPEED:
            self._let_go(index, tls)  # held up (a queue, a red it met): no drill this time
            return
        if state == "hurrying":
            if signal.state not in link_states.GREEN:
                self._call(f"hurrying {tls} on", _hurry, tls)
                return
            self._call(f"holding {tls} green", ls.trafficlight.setPhaseDuration, tls, HELD_FOR)
            state = self._state[index] = "held"
        if signal.distance / speed <= piece.time_to_line:
            amber = self._call(f"reading the plan of {tls}", _amber_after, tls, signal.link_index)
            if amber is not None:  # None: no longer green (checked against the plan before)
                self._call(f"turning {tls} amber", _set_phase, tls, amber, piece.amber_duration)
            self._state[index] = "done"

    def _let_go(self, index: int, tls: str) -> None:
        if self._state[index] == "held":
            self._call(f"letting {tls} go", ls.trafficlight.setPhaseDuration, tls, 0.0)
        self._state[index] = "done"


CLASH_DISTANCE = 10.0
"""Two standing cars closer than this on one lane clash [m]."""


def _clash(piece: SetPiece, other: SetPiece, state: str) -> bool:
    """Whether `piece` cannot go beside `other` (in `state`)."""
    if isinstance(piece, AmberOnApproach) and isinstance(other, AmberOnApproach):
        return state != "done" and piece.junction == other.junction
    if isinstance(piece, StoppedCar) and isinstance(other, StoppedCar):
        same_lane = (piece.edge, piece.lane) == (other.edge, other.lane)
        return same_lane and abs(piece.position - other.position) < CLASH_DISTANCE
    return False


def _amber_after(tls: str, link: int) -> int | None:
    """Index of the phase after the running one of `tls` where `link`'s green ends, if it
    ends in amber; None otherwise."""
    states = _plan_states(tls)
    phase = ls.trafficlight.getPhase(tls)
    for _ in range(len(states)):
        phase = (phase + 1) % len(states)
        if states[phase][link] not in link_states.GREEN:
            return phase if states[phase][link] in link_states.AMBER else None
    return None


def _hurry(tls: str) -> None:
    """End the running phase now unless it is an amber one (those run their full time)."""
    current = ls.trafficlight.getPhase(tls)
    if not any(c in link_states.AMBER for c in _plan_states(tls)[current]):
        ls.trafficlight.setPhaseDuration(tls, 0.0)


def _plan_states(tls: str) -> list[str]:
    program = ls.trafficlight.getProgram(tls)
    logic = next(p for p in ls.trafficlight.getAllProgramLogics(tls) if p.programID == program)
    return [phase.state for phase in logic.phases]


def _set_phase(tls: str, phase: int, duration: float | None) -> None:
    ls.trafficlight.setPhase(tls, phase)
    if duration is not None:
        ls.trafficlight.setPhaseDuration(tls, duration)


def check_set_piece(piece: SetPiece, geometry: RoadGeometry) -> None:
    """Raise `CityError` unless `piece` fits the network."""
    try:
        _check_on_network(piece, geometry)
    except CityError as error:
        raise CityError(f"set piece {piece.kind}: {error}") from None


def _check_on_network(piece: SetPiece, geometry: RoadGeometry) -> None:
    if isinstance(piece, StoppedCar):
        lanes = geometry.edge_lanes(piece.edge)
        if piece.lane >= len(lanes):
            raise CityError(f"edge '{piece.edge}' has {len(lanes)} lane(s), no lane {piece.lane}")
        length = geometry.edge_length(piece.edge)
        if piece.position > length:
            raise CityError(f"{piece.position} m is beyond edge '{piece.edge}' ({length:.1f} m)")
    elif isinstance(piece, SlowCar):
        geometry.edge_length(piece.edge)  # the edge exists
        if not (math.isfinite(piece.speed) and math.isfinite(piece.ahead)):
            raise CityError("the speed and the distance ahead must be finite numbers")
    elif isinstance(piece, AmberOnApproach):
        if geometry.junction_type(piece.junction) != "traffic_light":
            raise CityError(f"junction '{piece.junction}' has no traffic light")
        if not math.isfinite(piece.time_to_line):
            raise CityError("the time to the line must be a finite number of seconds")
    else:
        geometry.junction_type(piece.junction)  # the junction exists
        geometry.check_route(piece.route)
        first = piece.route[0]
        if geometry.edge_end_junction(first) != piece.junction:
            raise CityError(f"edge '{first}' does not lead into '{piece.junction}'")
        longest = geometry.edge_length(first) / geometry.speed_limit(geometry.start_lane(first))
        if piece.arrival_time > longest:
            raise CityError(
                f"an arrival time of {piece.arrival_time:g} s is more than the {longest:.1f} s "
                f"edge '{first}' takes at its speed limit"
            )


def check_set_piece_on_route(piece: SetPiece, geometry: RoadGeometry, route: Sequence[str]) -> None:
    """Raise `CityError` unless the learner meets `piece` on `route`: its junction is passed
    (a slow car's edge is on it), and an amber piece's signal turns the route's way through
    it from green to amber."""
    if isinstance(piece, StoppedCar):
        return
    if isinstance(piece, SlowCar):
        if piece.edge not in route:
            raise CityError(f"set piece {piece.kind}: edge '{piece.edge}' is not on the route")
        return
    passages = [
        i for i, edge in enumerate(route[:-1]) if geometry.edge_end_junction(edge) == piece.junction
    ]
    if not passages:
        raise CityError(
            f"set piece {piece.kind}: the route does not pass junction '{piece.junction}'"
        )
    if isinstance(piece, AmberOnApproach):
        plan = geometry.signal_plan(piece.junction)
        for i in passages:
            links = [
                c.tls_link_index
                for c in geometry.edge_connections(route[i])
                if c.tls_id == piece.junction and geometry.lane(c.to_lane).edge_id == route[i + 1]
            ]
            if not links or not all(amber_follows_green(plan, link) for link in links):
                raise CityError(
                    f"set piece {piece.kind}: the signal at '{piece.junction}' never turns the "
                    f"way from {route[i]} to {route[i + 1]} from green to amber"
                )
