"""`City`: the SUMO city of one lesson, behind one small facade.

`City` starts SUMO with background traffic, puts the learner's car in as a real vehicle,
and each tick moves it, steps the simulation and returns a `WorldSnapshot`. `bare_run` runs
the same set-up without a learner, to measure what the learner adds.
"""

from __future__ import annotations

import math
import statistics
import time
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

from citydrive.cars.spec import CarSpec
from citydrive.city._libsumo import LIBSUMO_ERRORS
from citydrive.city._libsumo import libsumo as ls
from citydrive.city.director import SetPieceDirector
from citydrive.city.ego import CONTEXT_RANGE, EGO_ID, EgoBridge
from citydrive.city.observer import SnapshotBuilder
from citydrive.city.sumo_process import STEP_LENGTH, SumoProcess
from citydrive.city.traffic import TrafficSpec, traffic_file, without_departures_from
from citydrive.physics.types import Indicator, VehicleState
from citydrive.world.errors import CityError
from citydrive.world.geometry import RoadGeometry
from citydrive.world.pose import Pose
from citydrive.world.routes import start_pose
from citydrive.world.set_pieces import SetPiece
from citydrive.world.snapshot import WorldSnapshot

INSERTION_CLEARANCE = 15.0
"""A background car inserted with its front bumper this close to the learner's car's centre
is taken out again [m]."""

TRAFFIC_END = 3600.0
"""Last background departure [s] unless told otherwise."""


@dataclass
class TickCosts:
    """Wall-clock time spent per part of `City.tick`, summed over all ticks [s]."""

    ticks: int = 0
    move: float = 0.0
    """Placing the ego (moveToXY, setSpeed, setSignals) and starting set pieces."""
    step: float = 0.0
    """SUMO's simulationStep."""
    snapshot: float = 0.0
    """Reading the world back and keeping the ego's route ahead."""

    def per_tick(self) -> dict[str, float]:
        """Mean cost per tick of each part [s]."""
        n = max(self.ticks, 1)
        return {"move": self.move / n, "step": self.step / n, "snapshot": self.snapshot / n}


class City:
    """The simulated city around the learner's car.

    Only `tick` (and the warm-up in `start`) steps SUMO; a paused lesson simply stops
    calling `tick`. Use it as a context manager to be sure SUMO is closed:
    ``with City(...) as city: city.start(); ...``.

    Args:
        net_path: the SUMO network (`.net.xml`).
        seed: seed of SUMO and of the background traffic.
        traffic_vph: background departures per hour over the whole network; 0 for none.
        ego_car: the learner's car (its length and width go to SUMO).
        route_edges: the lesson route, an ordered chain of edge ids.
        extra_sumo_args: further SUMO options; one given here replaces the lesson default.
        geometry: the network's `RoadGeometry` if already loaded (saves a second read).
        traffic_end: last background departure [s].
        fringe_factor: randomTrips' weight of trips from and to the network's edge.
        warmup: simulated time [s] of background traffic before the learner appears.
        cache_dir: where background trip files are cached.
        ego_id: the learner's SUMO vehicle id.
        context_range: radius within which other vehicles are reported [m].
        traffic_seed: seed of the background trips if not `seed`.
        set_pieces: traffic arranged on purpose (`city.set_pieces`).
    """

    def __init__(
        self,
        net_path: str | Path,
        seed: int,
        traffic_vph: float,
        ego_car: CarSpec,
        route_edges: Sequence[str],
        extra_sumo_args: Sequence[str] = (),
        *,
        geometry: RoadGeometry | None = None,
        traffic_end: float = TRAFFIC_END,
        fringe_factor: float | None = None,
        warmup: float = 0.0,
        cache_dir: str | Path | None = None,
        ego_id: str = EGO_ID,
        context_range: float = CONTEXT_RANGE,
        traffic_seed: int | None = None,
        set_pieces: Sequence[SetPiece] = (),
    ):
        self.net_path = Path(net_path)
        self.geometry = geometry if geometry is not None else RoadGeometry.load(self.net_path)
        self.geometry.check_route(route_edges, ego_car)
        if warmup < 0:
            raise CityError(f"warm-up must be >= 0 s, got {warmup}")
        self.seed = int(seed)
        self.traffic = TrafficSpec(
            seed=self.seed if traffic_seed is None else int(traffic_seed),
            vehicles_per_hour=traffic_vph,
            end=traffic_end,
            fringe_factor=fringe_factor,
        )
        self.ego_car = ego_car
        self.extra_sumo_args = tuple(extra_sumo_args)
        self.warmup = float(warmup)
        self.cache_dir = cache_dir
        self.ego_id = ego_id
        self.context_range = context_range
        self._route = tuple(route_edges)
        self.set_pieces = tuple(set_pieces)
        self._director: SetPieceDirector | None = None
        self._last_snapshot: WorldSnapshot | None = None
        self._process: SumoProcess | None = None
        self._ego: EgoBridge | None = None
        self._snapshots: SnapshotBuilder | None = None
        self._step_length = STEP_LENGTH
        self._notes: list[str] = []
        self.traffic_file: Path | None = None
        """The background trip file of the running city (None without traffic)."""
        self.costs = TickCosts()
        """Where the time of the ticks went."""

    @property
    def route(self) -> tuple[str, ...]:
        """The lesson route (edge ids)."""
        return self._route

    @property
    def running(self) -> bool:
        """True between `start` and `close`."""
        return self._process is not None and self._process.running

    @property
    def ego(self) -> EgoBridge:
        """The learner's car in SUMO (only while running)."""
        if self._ego is None:
            raise CityError("the city is not running; call start() first")
        return self._ego

    def start_pose(self) -> Pose:
        """Where the lesson starts: on the centre line of the lane the route leaves its first
        edge by, rear bumper `routes.START_OFFSET` in, heading along the lane."""
        return start_pose(self.geometry, self._route, self.ego_car.length)

    def start(self, initial_state: VehicleState | None = None) -> None:
        """Start SUMO, run the warm-up and add the learner's car at `initial_state` (by
        default standing at `start_pose`). Nothing is stepped after the car is added: it
        enters the network with the first `tick`."""
        if self.running:
            raise CityError("the city is already running")
        trips = traffic_file(self.net_path, self.traffic, self.cache_dir)
        if trips is not None:
            trips = without_departures_from(trips, {self._route[0]})
        self.traffic_file = trips
        routes = [trips] if trips is not None else []
        process = SumoProcess(self.net_path, self.seed, routes, STEP_LENGTH, self.extra_sumo_args)
        process.start()
        self._process = process
        try:
            self._step_length = process.call("reading the step length", ls.simulation.getDeltaT)
            if self.warmup > 0:
                process.step(self.warmup)
            if initial_state is None:
                x, y, heading = self.start_pose()
                initial_state = VehicleState(x=x, y=y, heading=heading)
            self._ego = EgoBridge(
                process, self.geometry, self.ego_car, self._route, self.ego_id, self.context_range
            )
            self._ego.insert(initial_state)
            self._director = SetPieceDirector(
                self.set_pieces, self.geometry, process.call, self._route
            )
            self._director.begin()
            self._last_snapshot = None
            self._snapshots = SnapshotBuilder(self.geometry, self._ego, self.ego_car)
            self.costs = TickCosts()
        except BaseException:
            self.close()
            raise

    def tick(
        self, ego_state: VehicleState, indicator: Indicator = "off", t: float | None = None
    ) -> WorldSnapshot:
        """Move the learner's car to `ego_state`, step SUMO and return the new snapshot.

        Args:
            ego_state: the car as the engine computed it for the end of this tick.
            indicator: "off", "left", "right" or "hazard".
            t: lesson time [s] the tick ends at; SUMO steps until then. None: one step.
        """
        process, ego, snapshots = self._process, self._ego, self._snapshots
        if process is None or ego is None or snapshots is None or not process.running:
            raise CityError("the city is not running; call start() first")
        clock = time.perf_counter
        started = clock()
        ego.move(ego_state, indicator)
        if self._director is not None:
            self._director.before_step(self._last_snapshot)
        moved = clock()
        if t is None:
            process.step()
        else:
            now = self.time
            if t < now + 0.5 * self._step_length:
                raise CityError(f"tick to t={t:.3f} s: the lesson is already at {now:.3f} s")
            process.step(self.warmup + t)
        stepped = clock()
        try:
            self._withdraw_insertions_onto(ego_state)
            reading = ego.read()
            route_ahead = ego.keep_route_ahead(reading) if reading is not None else ()
            snapshot = snapshots.build(self.time, ego_state, indicator, reading, route_ahead)
            self._last_snapshot = snapshot
        except LIBSUMO_ERRORS as error:
            raise process.error(error, "reading the city after the step") from error
        done = clock()
        costs = self.costs
        costs.ticks += 1
        costs.move += moved - started
        costs.step += stepped - moved
        costs.snapshot += done - stepped
        return snapshot

    @property
    def notes(self) -> tuple[str, ...]:
        """What the city recovered from during the lesson: refused route extensions, and
        background cars SUMO inserted onto the learner's car."""
        refusals = tuple(self._ego.route_refusals) if self._ego is not None else ()
        return refusals + tuple(self._notes)

    def _withdraw_insertions_onto(self, ego_state: VehicleState) -> None:
        """Take out at once a background car SUMO has just inserted where the learner's car
        is: SUMO does not see a car on the junction before the edge it inserts onto."""
        snapshots = self._snapshots
        for vid in ls.simulation.getDepartedIDList():
            if vid == self.ego_id or snapshots is None:
                continue
            x, y = ls.vehicle.getPosition(vid)
            if math.hypot(x - ego_state.x, y - ego_state.y) < INSERTION_CLEARANCE:
                ls.vehicle.remove(vid)
                snapshots.withdrawn.add(vid)
                self._notes.append(
                    f"t={self.time:.1f} s: took out {vid}, inserted onto the learner's car"
                )

    def add_set_piece(self, piece: SetPiece) -> str | None:
        """Add a set piece while the lesson runs (an instructor's drill); returns the SUMO id
        of the car it puts in at once (None for a piece that waits for its trigger).

        Raises:
            CityError: the city is not running, the piece does not fit the network, or it
                clashes with one already there.
        """
        if self._director is None or not self.running:
            raise CityError("the city is not running; call start() first")
        return self._director.add(piece)

    @property
    def time(self) -> float:
        """Lesson time [s]: SUMO's time less the warm-up."""
        if not self.running:
            raise CityError("the city is not running")
        # rounded to the microsecond, so a warm-up leaves no float dust on the lesson clock
        return round(ls.simulation.getTime() - self.warmup, 6)

    def close(self) -> None:
        """Close SUMO; safe to call more than once."""
        process = self._process
        self._process = self._ego = self._snapshots = self._director = None
        if process is not None:
            process.close()

    def __enter__(self) -> City:
        return self

    def __exit__(self, *exc_info: object) -> None:
        self.close()


@dataclass(frozen=True)
class BareRunResult:
    """How long SUMO alone took for a run."""

    steps: int
    wall_time: float
    """[s]"""
    mean_step: float
    """Mean time of one simulationStep [s]."""
    median_step: float
    """[s]"""
    mean_vehicles: float
    """Mean number of vehicles in the network after each step."""


def bare_run(
    net_path: str | Path,
    seed: int,
    traffic_vph: float,
    seconds: float,
    *,
    extra_sumo_args: Sequence[str] = (),
    traffic_end: float = TRAFFIC_END,
    cache_dir: str | Path | None = None,
) -> BareRunResult:
    """Step the same SUMO set-up as `City` (same options and traffic) for `seconds` of
    simulated time with no learner, timing each step."""
    spec = TrafficSpec(seed=int(seed), vehicles_per_hour=traffic_vph, end=traffic_end)
    trips = traffic_file(net_path, spec, cache_dir)
    process = SumoProcess(net_path, seed, [trips] if trips else [], STEP_LENGTH, extra_sumo_args)
    steps = round(seconds / STEP_LENGTH)
    durations: list[float] = []
    vehicles = 0
    process.start()
    try:
        clock = time.perf_counter
        began = clock()
        for _ in range(steps):
            before = clock()
            process.step()
            durations.append(clock() - before)
            vehicles += ls.vehicle.getIDCount()
        wall = clock() - began
    finally:
        process.close()
    return BareRunResult(
        steps=steps,
        wall_time=wall,
        mean_step=statistics.fmean(durations) if durations else 0.0,
        median_step=statistics.median(durations) if durations else 0.0,
        mean_vehicles=vehicles / steps if steps else 0.0,
    )
