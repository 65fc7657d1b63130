"""The learner's car as a real SUMO vehicle: `EgoBridge` adds it, moves it every tick to where
the engine says, and keeps a route ahead of it so SUMO traffic reacts to it.

SUMO's own driving for the ego is switched off (speed mode 0, lane-change mode 0), so the
learner can commit every fault; SUMO only learns where the car is and how fast it goes.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import NamedTuple

from citydrive.cars.spec import CarSpec
from citydrive.city._libsumo import LIBSUMO_ERRORS, tc
from citydrive.city._libsumo import libsumo as ls
from citydrive.city.sumo_process import SumoProcess
from citydrive.physics.types import Indicator, VehicleState
from citydrive.units import wrap_angle
from citydrive.world.geometry import RoadGeometry

EGO_ID = "ego"
"""SUMO vehicle id of the learner's car."""

EGO_TYPE_ID = "citydrive_ego"
"""SUMO vehicle type of the learner's car."""

EGO_SPEED_FACTOR = 5.0
"""Speed factor of the ego's type, so SUMO never caps the learner's speed at the limit [-]."""

EGO_MAX_SPEED = 100.0
"""Top speed SUMO allows the ego [m/s]."""

EGO_MAX_ACCELERATION = 20.0
"""Acceleration and deceleration bounds SUMO assumes for the ego [m/s^2]; it is moved by
the engine, these only stop SUMO from clipping a hard stop."""

MATCH_THRESHOLD = 10.0
"""How far from a lane the ego may be and still be matched onto it [m]."""

MIN_EDGES_AHEAD = 2
"""Edges kept on the ego's route beyond its current one."""

CONTEXT_RANGE = 100.0
"""Radius of the context subscription that reads nearby vehicles [m]."""

SIGNAL_RIGHT, SIGNAL_LEFT, SIGNAL_HAZARD, SIGNAL_BACKDRIVE = 1 << 0, 1 << 1, 1 << 2, 1 << 7
"""SUMO vehicle signal bits (TraCI "Vehicle Signalling")."""

SIGNAL_BITS: dict[str, int] = {
    "off": 0,
    "right": SIGNAL_RIGHT,
    "left": SIGNAL_LEFT,
    # SUMO itself shows hazard lights as left + right (a car stopped out of the right-most
    # lane); the GUI also draws the emergency bit as both sides. Set all three so every
    # reader sees hazard lights.
    "hazard": SIGNAL_RIGHT | SIGNAL_LEFT | SIGNAL_HAZARD,
}
"""SUMO signal bits for each indicator position."""

EGO_READING_VARIABLES = (
    tc.VAR_LANE_ID,
    tc.VAR_LANEPOSITION,
    tc.VAR_LANEPOSITION_LAT,
    tc.VAR_ROAD_ID,
    tc.VAR_ROUTE_INDEX,
    tc.VAR_ROUTE_ID,
)
"""The ego's variables read after every step (its route itself only when its id changes)."""

CONTEXT_VARIABLES = (tc.VAR_POSITION, tc.VAR_ANGLE, tc.VAR_SPEED, tc.VAR_SIGNALS)
"""Variables of nearby vehicles read after every step (sizes are read once per vehicle)."""


def front_bumper(x: float, y: float, heading: float, length: float) -> tuple[float, float]:
    """SUMO's reference point of a car: the middle of its front bumper, from its centre
    (x, y) [m], heading [rad, CCW from east] and length [m]."""
    half = 0.5 * length
    return x + half * math.cos(heading), y + half * math.sin(heading)


def sumo_angle(heading: float) -> float:
    """SUMO angle [deg, clockwise from north, 0..360) of a heading [rad, CCW from east]."""
    return (90.0 - math.degrees(heading)) % 360.0


def heading_from_sumo_angle(angle: float) -> float:
    """Heading [rad, CCW from east, -pi..pi] of a SUMO angle [deg, clockwise from north]."""
    return wrap_angle(math.radians(90.0 - angle))


def signal_bits(indicator: Indicator, reversing: bool = False) -> int:
    """SUMO signal bits for an indicator position, with the reversing light if asked."""
    return SIGNAL_BITS[indicator] | (SIGNAL_BACKDRIVE if reversing else 0)


class EgoReading(NamedTuple):
    """What SUMO says about the ego after a step (a tuple: made every tick)."""

    lane_id: str
    """'' off road."""
    lane_pos: float
    """Front bumper along the lane [m]; -1073741824 off road."""
    lateral_offset: float
    """[m]; -1073741824 off road."""
    road_id: str
    """Edge, or internal edge; stale (the last edge) off road."""
    route_index: int
    route: tuple[str, ...]


class EgoBridge:
    """The learner's car in SUMO.

    Args:
        process: the running simulation.
        geometry: the network's geometry, for route upkeep.
        car: the learner's car (length and width are given to SUMO).
        route_edges: the lesson route, followed while the learner is on it.
        vehicle_id: the SUMO id of the ego.
        context_range: radius for reading nearby vehicles [m].
    """

    def __init__(
        self,
        process: SumoProcess,
        geometry: RoadGeometry,
        car: CarSpec,
        route_edges: Sequence[str],
        vehicle_id: str = EGO_ID,
        context_range: float = CONTEXT_RANGE,
    ):
        self.process = process
        self.geometry = geometry
        self.car = car
        self.lesson_route = tuple(route_edges)
        self.vehicle_id = vehicle_id
        self.context_range = context_range
        self.present = False
        """True while the ego is in the simulation (False after it vanished, until re-added)."""
        self.insertions = 0
        """How often the ego was added (1 + re-additions)."""
        self.route_refusals: list[str] = []
        """Route extensions SUMO refused (the lesson goes on with the route it had)."""
        self._lesson_cursor = 0
        self._indicator: Indicator = "off"
        self._last_edge = self.lesson_route[0]
        self._route: tuple[str, ...] = ()
        self._route_id: str | None = None
        self._ahead: tuple[str, ...] = ()

    # --- adding -------------------------------------------------------------------------

    def insert(self, state: VehicleState, indicator: Indicator = "off") -> None:
        """Add the ego at `state` (enters the network with the next step)."""
        self.process.call("defining the ego's vehicle type", self._define_type)
        route = self._route_from(self._last_edge, indicator)
        route_id = f"{self.vehicle_id}_route_{self.insertions}"
        vid = self.vehicle_id

        def add() -> None:
            ls.route.add(route_id, route)
            ls.vehicle.add(vid, route_id, typeID=EGO_TYPE_ID, depart="now", departSpeed="0")
            ls.vehicle.setSpeedMode(vid, 0)
            ls.vehicle.setLaneChangeMode(vid, 0)
            ls.vehicle.setColor(vid, (230, 30, 30, 255))
            ls.vehicle.subscribe(vid, EGO_READING_VARIABLES)
            ls.vehicle.subscribeContext(
                vid, tc.CMD_GET_VEHICLE_VARIABLE, self.context_range, CONTEXT_VARIABLES
            )

        self.process.call(f"adding the ego '{vid}'", add)
        self._route_id = None
        self.insertions += 1
        self.present = True
        self.move(state, indicator)

    def _define_type(self) -> None:
        if EGO_TYPE_ID in ls.vehicletype.getIDList():
            return
        ls.vehicletype.copy("DEFAULT_VEHTYPE", EGO_TYPE_ID)
        ls.vehicletype.setVehicleClass(EGO_TYPE_ID, "passenger")
        ls.vehicletype.setLength(EGO_TYPE_ID, self.car.length)
        ls.vehicletype.setWidth(EGO_TYPE_ID, self.car.width)
        ls.vehicletype.setMinGap(EGO_TYPE_ID, 0.0)
        # Deviation first: a speed factor above 2 with deviation left on made the next
        # vehicle.add hang in SUMO 1.28.
        ls.vehicletype.setSpeedDeviation(EGO_TYPE_ID, 0.0)
        ls.vehicletype.setSpeedFactor(EGO_TYPE_ID, EGO_SPEED_FACTOR)
        ls.vehicletype.setMaxSpeed(EGO_TYPE_ID, EGO_MAX_SPEED)
        ls.vehicletype.setAccel(EGO_TYPE_ID, EGO_MAX_ACCELERATION)
        ls.vehicletype.setDecel(EGO_TYPE_ID, EGO_MAX_ACCELERATION)
        ls.vehicletype.setEmergencyDecel(EGO_TYPE_ID, EGO_MAX_ACCELERATION)
        ls.vehicletype.setImperfection(EGO_TYPE_ID, 0.0)

    # --- every tick ---------------------------------------------------------------------

    def move(self, state: VehicleState, indicator: Indicator = "off") -> None:
        """Place the ego where the engine says (before the step).

        An ego SUMO deleted during a step (it arrived or was teleported away) is added
        again; one removed by someone else between steps is an error (`CityError`).
        """
        if not self.present:
            self.insert(state, indicator)
            return
        self._indicator = indicator
        x, y = front_bumper(state.x, state.y, state.heading, self.car.length)
        angle = sumo_angle(state.heading)
        vid = self.vehicle_id
        try:
            ls.vehicle.moveToXY(vid, "", -1, x, y, angle, 2, MATCH_THRESHOLD)
            # setSpeed(-1) would hand the car back to SUMO: a reversing car is sent as 0.
            ls.vehicle.setSpeed(vid, state.speed if state.speed > 0.0 else 0.0)
            ls.vehicle.setSignals(vid, signal_bits(indicator, state.speed < 0.0))
        except LIBSUMO_ERRORS as error:
            if self._deleted_in_a_step():
                self.present = False
                self.insert(state, indicator)
                return
            raise self.process.error(error, f"moving the ego '{vid}'") from error

    def _deleted_in_a_step(self) -> bool:
        """True if SUMO itself deleted the ego during a step (someone stepped without moving
        it): its subscription results are then empty, while a vehicle removed through the
        API between steps keeps its last ones."""
        try:
            return not ls.vehicle.getSubscriptionResults(self.vehicle_id) and (
                self.vehicle_id not in ls.vehicle.getIDList()
            )
        except LIBSUMO_ERRORS:
            return False

    def read(self) -> EgoReading | None:
        """The ego as SUMO has it after the step; None (and `present` False) if it vanished."""
        values = ls.vehicle.getSubscriptionResults(self.vehicle_id)
        if not values:
            self.present = False
            return None
        route_id = values[tc.VAR_ROUTE_ID]
        if route_id != self._route_id:
            # SUMO gives the ego a new route id whenever its route changes: ours or its own
            # (moveToXY re-routes a car that leaves its route).
            self._route = ls.vehicle.getRoute(self.vehicle_id)
            self._route_id = route_id
        return EgoReading(
            values[tc.VAR_LANE_ID],
            values[tc.VAR_LANEPOSITION],
            values[tc.VAR_LANEPOSITION_LAT],
            values[tc.VAR_ROAD_ID],
            values[tc.VAR_ROUTE_INDEX],
            self._route,
        )

    def context(self) -> dict[str, dict[int, object]]:
        """Vehicles within `context_range` of the ego (the ego included), by id."""
        return ls.vehicle.getContextSubscriptionResults(self.vehicle_id)

    # --- the route ahead ----------------------------------------------------------------

    def keep_route_ahead(self, reading: EgoReading) -> tuple[str, ...]:
        """Make sure the ego's route goes on beyond its current edge; returns the route from
        the current edge on. Only changes the route while the ego is on a normal road."""
        route, index = reading.route, reading.route_index
        edge = reading.road_id
        if not reading.lane_id:
            return self._ahead  # off road SUMO's route index is stale: keep the last known
        if edge.startswith(":") or not 0 <= index < len(route) or route[index] != edge:
            return route[max(index, 0) :]
        self._last_edge = edge
        ahead = route[index:]
        wanted = self._wanted_next(edge)
        if len(ahead) - 1 >= MIN_EDGES_AHEAD and (wanted is None or ahead[1] == wanted):
            self._ahead = ahead
            return ahead
        new_route = self._route_from(edge, self._indicator)
        if len(new_route) < 2 or tuple(new_route) == ahead:
            self._ahead = ahead
            return ahead
        try:
            ls.vehicle.setRoute(self.vehicle_id, new_route)
        except LIBSUMO_ERRORS as error:
            # SUMO refuses a route it cannot join to where it has mapped the car (say onto a
            # bike-only internal lane during a wide turn): keep its route, try next tick.
            note = f"SUMO refused to extend the ego's route from '{edge}': {error}"
            if not self.route_refusals or self.route_refusals[-1] != note:
                self.route_refusals.append(note)
            self._ahead = ahead
            return ahead
        self._route_id = None  # read the route back after the next step
        self._ahead = tuple(new_route)
        return self._ahead

    def _wanted_next(self, edge: str) -> str | None:
        """The edge the ego should take after `edge`: the lesson's next edge while on the
        lesson route (an indicator there may mean a lane change, not a turn), off it the
        indicated turn or else the straight-most edge; None for no preference."""
        position = self._lesson_position(edge)
        if position is not None:
            return (
                self.lesson_route[position + 1] if position + 1 < len(self.lesson_route) else None
            )
        return self.geometry.choose_next_edge(edge, self._indicator)

    def _lesson_position(self, edge: str) -> int | None:
        """Index of `edge` in the lesson route at or after the cursor, None if off it."""
        lesson = self.lesson_route
        cursor = self._lesson_cursor
        if cursor < len(lesson) and lesson[cursor] == edge:
            return cursor
        for i in range(cursor, len(lesson)):
            if lesson[i] == edge:
                self._lesson_cursor = i
                return i
        return None

    def _route_from(self, edge: str, indicator: Indicator) -> list[str]:
        """A route starting at `edge`: the rest of the lesson when on it, else the indicated
        or straight-most edges; at least `MIN_EDGES_AHEAD` edges beyond `edge` where the
        network allows."""
        position = self._lesson_position(edge)
        route = list(self.lesson_route[position:]) if position is not None else [edge]
        choice: Indicator = indicator if position is None else "off"
        while len(route) - 1 < MIN_EDGES_AHEAD:
            following = self.geometry.choose_next_edge(route[-1], choice)
            if following is None:
                break
            route.append(following)
            choice = "off"
        return route
