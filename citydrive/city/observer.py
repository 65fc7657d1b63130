"""`SnapshotBuilder`: reads SUMO once after each step and builds the tick's `WorldSnapshot`.

Reads come from the ego's variable and context subscriptions wherever possible (one call
each), plus a handful of direct getters, so a snapshot costs a few tens of microseconds.
"""

from __future__ import annotations

import math

from citydrive.cars.spec import CarSpec
from citydrive.city._libsumo import libsumo as ls
from citydrive.city._libsumo import tc
from citydrive.city.ego import (
    EgoBridge,
    EgoReading,
    front_bumper,
    heading_from_sumo_angle,
    wrap_angle,
)
from citydrive.city.junction_foes import FOE_LOOKAHEAD, JunctionFoeReader
from citydrive.physics.types import Indicator, VehicleState
from citydrive.world.curvature import CurvatureAhead
from citydrive.world.drivable_area import drivable_area
from citydrive.world.footprint import footprint, footprints_overlap
from citydrive.world.geometry import DIRECTION_PREFERENCE, LaneInfo, RoadGeometry
from citydrive.world.junction_events import JunctionTracker, LinkSighting
from citydrive.world.junction_links import JunctionLinks
from citydrive.world.snapshot import (
    JunctionFoe,
    Leader,
    NearbyVehicle,
    NextSignal,
    NextStop,
    WorldSnapshot,
)

SIGNAL_RADIUS = 150.0
"""Traffic lights within this distance of the ego go into `WorldSnapshot.signals` [m]."""

LEADER_LOOKAHEAD = 100.0
"""How far ahead SUMO looks for the ego's leader [m]."""

LEADER_CONE_HALF_ANGLE = math.radians(5.0)
"""Off the lane or driving the wrong way, a vehicle is ahead if it lies in the ego's path
(its width plus the other's) widened by this half angle [rad]."""

WRONG_WAY_HEADING_ERROR = 0.5 * math.pi
"""Beyond this heading error [rad] SUMO's lane-direction leader is behind the car."""

TWO_PI = 2.0 * math.pi
POSITION, ANGLE, SPEED, SIGNALS = tc.VAR_POSITION, tc.VAR_ANGLE, tc.VAR_SPEED, tc.VAR_SIGNALS


class SnapshotBuilder:
    """Builds `WorldSnapshot`s for one ego in the running simulation."""

    def __init__(self, geometry: RoadGeometry, ego: EgoBridge, car: CarSpec):
        self.geometry = geometry
        self.ego = ego
        self.car = car
        self.junctions = JunctionTracker(geometry)
        self.area = drivable_area(geometry)
        self.links = JunctionLinks(geometry)
        self.foes = JunctionFoeReader(geometry, self.links)
        self.curves = CurvatureAhead(geometry)
        self.withdrawn: set[str] = set()
        """Vehicles the city took out again as SUMO inserted them onto the ego: neither
        nearby nor in contact."""
        self._final_edge = ego.lesson_route[-1] if ego.lesson_route else None
        self._link_tls: dict[tuple[str, str], str | None] = {}
        self._sizes: dict[str, tuple[float, float]] = {}
        self._tls_grid: dict[tuple[int, int], list[tuple[str, float, float]]] = {}
        for tls_id, (x, y) in geometry.traffic_light_positions.items():
            cell = (math.floor(x / SIGNAL_RADIUS), math.floor(y / SIGNAL_RADIUS))
            self._tls_grid.setdefault(cell, []).append((tls_id, x, y))

    def build(
        self,
        t: float,
        state: VehicleState,
        indicator: Indicator,
        reading: EgoReading | None,
        route_ahead: tuple[str, ...],
    ) -> WorldSnapshot:
        """The snapshot of this tick, from the ego `reading` taken after the step."""
        lane = self._lane(reading)
        front_x, front_y = front_bumper(state.x, state.y, state.heading, self.car.length)
        signals = self._signals_near(front_x, front_y)
        nearby = self._nearby() if reading is not None else ()
        off_road = self.area.footprint_beyond(
            footprint(state.x, state.y, state.heading, self.car.length, self.car.width)
        )
        if lane is None or reading is None:
            entry, _ = self.junctions.update(t, None, 0.0, front_x, front_y, (), None, signals)
            return WorldSnapshot(
                t=t,
                ego=state,
                lane_id=None,
                edge_id=None,
                in_junction=False,
                lane_pos=None,
                lateral_offset=None,
                heading_error=None,
                lane_width=None,
                speed_limit=None,
                next_stop=None,
                next_signal=self._next_signal() if reading is not None else None,
                junction_entry=entry,
                junction_exit=None,
                leader=self._leader_in_path(state, nearby),
                nearby=nearby,
                collisions=self._collisions(state, nearby),
                signals=signals,
                route_edges_ahead=route_ahead,
                off_road_distance=off_road,
                past_stop_line=self.junctions.past_stop_line(front_x, front_y),
                junction_foes=self._foes(None, None, nearby, signals),
            )
        heading_error = wrap_angle(
            state.heading - heading_from_sumo_angle(ls.lane.getAngle(lane.id, reading.lane_pos))
        )
        links: tuple[LinkSighting, ...] = ()
        choice = None
        next_stop = None
        if not lane.is_internal:
            links = self._links(lane.id, signals)
            choice = self._choose_link(links, route_ahead, indicator)
            if choice is not None:
                next_stop = NextStop(
                    distance=lane.length - reading.lane_pos,
                    junction_id=lane.junction_id or "",
                    link_state=choice.state,
                    tls_id=self._tls_of(lane.id, choice.to_lane),
                    direction=choice.direction,
                    lane_after=choice.to_lane,
                    via_lane=choice.via_lane,
                )
        entry, exit_ = self.junctions.update(
            t, lane, reading.lane_pos, front_x, front_y, links, choice, signals
        )
        # SUMO's leader is ahead of the front bumper in the lane's direction: right only for
        # a car facing and driving that way.
        along_lane = abs(heading_error) < WRONG_WAY_HEADING_ERROR and state.speed >= 0.0
        if lane.is_internal:
            following = self.links.lanes_after(lane.id)
        elif choice is not None:
            following = (*self.links.chain(choice.via_lane), choice.to_lane)
        else:
            following = ()
        return WorldSnapshot(
            t=t,
            ego=state,
            lane_id=lane.id,
            edge_id=lane.junction_id if lane.is_internal else lane.edge_id,
            in_junction=lane.is_internal,
            lane_pos=reading.lane_pos,
            lateral_offset=reading.lateral_offset,
            heading_error=heading_error,
            lane_width=lane.width,
            speed_limit=self._limit(lane),
            next_stop=next_stop,
            next_signal=self._next_signal(),
            junction_entry=entry,
            junction_exit=exit_,
            leader=(
                self._sumo_leader(nearby) if along_lane else self._leader_in_path(state, nearby)
            ),
            nearby=nearby,
            collisions=self._collisions(state, nearby),
            signals=signals,
            route_edges_ahead=route_ahead,
            off_road_distance=off_road,
            past_stop_line=self.junctions.past_stop_line(front_x, front_y),
            junction_foes=self._foes(lane, next_stop, nearby, signals),
            curvature_ahead=self.curves.ahead(lane.id, reading.lane_pos, following),
            at_route_end=not lane.is_internal and lane.edge_id == self._final_edge,
        )

    # --- the ego's lane -----------------------------------------------------------------

    def _lane(self, reading: EgoReading | None) -> LaneInfo | None:
        if reading is None or not reading.lane_id:
            return None
        return self.geometry.lane(reading.lane_id)

    def _limit(self, lane: LaneInfo) -> float | None:
        """The lane's limit; inside a junction the higher of the limits of the link's
        incoming and outgoing lanes (SUMO's internal lane speed is a turn's design speed)."""
        if not lane.is_internal:
            return lane.speed_limit
        limit = self.links.speed_limit(lane.id)
        if limit is None:
            last = self.junctions.last_road_lane
            limit = last.speed_limit if last is not None else None
        return limit

    def _foes(
        self,
        lane: LaneInfo | None,
        next_stop: NextStop | None,
        nearby: tuple[NearbyVehicle, ...],
        signals: dict[str, str],
    ) -> tuple[JunctionFoe, ...]:
        """Junction foes near a stop line (for the link the ego will most likely use) and
        inside a junction (for the link it entered over)."""
        link, state, entry = None, None, self.junctions.entry
        if lane is not None and not lane.is_internal:
            if next_stop is None or next_stop.distance >= FOE_LOOKAHEAD:
                return ()
            link = next(
                (
                    c
                    for c in self.geometry.connections(lane.id)
                    if c.via_lane == next_stop.via_lane and c.to_lane == next_stop.lane_after
                ),
                None,
            )
            state = next_stop.link_state
        elif lane is not None:
            link = self.links.link_of(lane.id)
        elif entry is not None and entry.via_lane is not None:
            link = self.links.link_of(entry.via_lane)
        if link is None or not nearby:
            return ()
        if state is None and entry is not None and entry.junction_id == link.junction_id:
            state = entry.link_state
        return self.foes.read(link.junction_id, link, state, nearby, signals)

    def _links(self, lane_id: str, signals: dict[str, str]) -> tuple[LinkSighting, ...]:
        """Links leaving the lane with their current states: a signal's colour from its
        state string, any other link's fixed state from the net."""
        sightings = []
        for link in self.geometry.connections(lane_id):
            state = link.state
            if link.tls_id is not None:
                states = signals.get(link.tls_id)
                if states is None:
                    states = signals[link.tls_id] = ls.trafficlight.getRedYellowGreenState(
                        link.tls_id
                    )
                if 0 <= link.tls_link_index < len(states):
                    state = states[link.tls_link_index]
            sightings.append(LinkSighting(link.to_lane, link.via_lane, state, link.direction))
        return tuple(sightings)

    def _choose_link(
        self, links: tuple[LinkSighting, ...], route_ahead: tuple[str, ...], indicator: Indicator
    ) -> LinkSighting | None:
        """The link into the route's next edge; failing that the indicated or straight-most."""
        if not links:
            return None
        if len(route_ahead) > 1:
            next_edge = route_ahead[1]
            for link in links:
                if self.geometry.lane(link.to_lane).edge_id == next_edge:
                    return link
        rank = {d: i for i, d in enumerate(DIRECTION_PREFERENCE.get(indicator, ()))}
        return min(links, key=lambda link: rank.get(link.direction, len(rank)))

    def _tls_of(self, from_lane: str, to_lane: str) -> str | None:
        key = (from_lane, to_lane)
        if key not in self._link_tls:
            connection = self.geometry.connection_between(from_lane, to_lane)
            self._link_tls[key] = connection.tls_id if connection is not None else None
        return self._link_tls[key]

    def _next_signal(self) -> NextSignal | None:
        upcoming = ls.vehicle.getNextTLS(self.ego.vehicle_id)
        if not upcoming:
            return None
        tls_id, link_index, distance, state = upcoming[0]
        return NextSignal(tls_id=tls_id, link_index=link_index, distance=distance, state=state)

    def _signals_near(self, x: float, y: float) -> dict[str, str]:
        """States of the traffic lights within `SIGNAL_RADIUS`, from a grid of that size."""
        grid = self._tls_grid
        if not grid:
            return {}
        states: dict[str, str] = {}
        ci, cj = math.floor(x / SIGNAL_RADIUS), math.floor(y / SIGNAL_RADIUS)
        reach = SIGNAL_RADIUS * SIGNAL_RADIUS
        for i in (ci - 1, ci, ci + 1):
            for j in (cj - 1, cj, cj + 1):
                for tls_id, tx, ty in grid.get((i, j), ()):
                    if (tx - x) ** 2 + (ty - y) ** 2 <= reach:
                        states[tls_id] = ls.trafficlight.getRedYellowGreenState(tls_id)
        return states

    # --- other vehicles -----------------------------------------------------------------

    def _nearby(self) -> tuple[NearbyVehicle, ...]:
        ego_id = self.ego.vehicle_id
        sizes = self._sizes
        vehicles = []
        cos, sin, radians = math.cos, math.sin, math.radians
        withdrawn = self.withdrawn
        for vid, values in self.ego.context().items():
            if vid == ego_id or vid in withdrawn:
                continue
            size = sizes.get(vid)
            if size is None:
                size = sizes[vid] = (ls.vehicle.getLength(vid), ls.vehicle.getWidth(vid))
            fx, fy = values[POSITION]
            heading = radians(90.0 - values[ANGLE])
            half = 0.5 * size[0]
            vehicles.append(
                NearbyVehicle(
                    vid,
                    fx - half * cos(heading),
                    fy - half * sin(heading),
                    (heading + math.pi) % TWO_PI - math.pi,
                    values[SPEED],
                    size[0],
                    size[1],
                    values[SIGNALS],
                )
            )
        return tuple(vehicles)

    def _sumo_leader(self, nearby: tuple[NearbyVehicle, ...]) -> Leader | None:
        """SUMO's leader along the lanes ahead (it follows curves and the route)."""
        found = ls.vehicle.getLeader(self.ego.vehicle_id, LEADER_LOOKAHEAD)
        if not found or not found[0]:
            return None
        vid, gap = found
        other = next((v for v in nearby if v.id == vid), None)
        length = other.length if other is not None else self.car.length
        if gap < -(self.car.length + length):
            return None  # driven through it: SUMO still lists it ahead, with a growing overlap
        speed = other.speed if other is not None else None
        if speed is None:
            speed = ls.vehicle.getSpeed(vid)
        return Leader(vehicle_id=vid, gap=gap, speed=speed)

    def _leader_in_path(
        self, state: VehicleState, nearby: tuple[NearbyVehicle, ...]
    ) -> Leader | None:
        """The nearest vehicle in the ego's straight-line path, in its physical direction of
        travel (forwards, or backwards when reversing)."""
        direction = state.heading if state.speed >= 0.0 else state.heading + math.pi
        c, s = math.cos(direction), math.sin(direction)
        half_width = 0.5 * self.car.width
        best: Leader | None = None
        for v in nearby:
            dx, dy = v.x - state.x, v.y - state.y
            along = dx * c + dy * s
            if along <= 0.0:
                continue
            across = abs(-dx * s + dy * c)
            if across > half_width + 0.5 * v.width + along * math.tan(LEADER_CONE_HALF_ANGLE):
                continue
            relative = v.heading - direction
            extent = 0.5 * v.length * abs(math.cos(relative)) + 0.5 * v.width * abs(
                math.sin(relative)
            )
            gap = max(along - 0.5 * self.car.length - extent, 0.0)
            if best is None or gap < best.gap:
                best = Leader(vehicle_id=v.id, gap=gap, speed=v.speed)
        return best

    def _collisions(
        self, state: VehicleState, nearby: tuple[NearbyVehicle, ...]
    ) -> tuple[str, ...]:
        """Vehicles in contact with the ego: SUMO's report plus our own footprint check."""
        ego_id = self.ego.vehicle_id
        hits: set[str] = set()
        for collision in ls.simulation.getCollisions():
            if collision.collider == ego_id:
                hits.add(collision.victim)
            elif collision.victim == ego_id:
                hits.add(collision.collider)
        hits -= self.withdrawn
        length, width = self.car.length, self.car.width
        ego_reach = 0.5 * math.hypot(length, width)
        mine = None
        for v in nearby:
            reach = ego_reach + 0.5 * math.hypot(v.length, v.width)
            if (v.x - state.x) ** 2 + (v.y - state.y) ** 2 > reach * reach or v.id in hits:
                continue
            if mine is None:
                mine = footprint(state.x, state.y, state.heading, length, width)
            if footprints_overlap(mine, footprint(v.x, v.y, v.heading, v.length, v.width)):
                hits.add(v.id)
        return tuple(sorted(hits))
