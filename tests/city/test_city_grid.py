"""Any network: a netgenerate grid made here loads, gives a route of 1 km from a seed, and the
learner drives it; the same seed gives the same traffic and the same snapshots."""

from __future__ import annotations

import subprocess
from pathlib import Path

import numpy as np
import pytest

from citydrive.cars import load_car
from citydrive.city import City
from citydrive.city._libsumo import libsumo
from citydrive.city._sumo_home import sumo_binary
from citydrive.physics.types import VehicleState
from citydrive.world import RoadGeometry
from citydrive.world.route_path import RoutePath

REPO_ROOT = Path(__file__).resolve().parents[2]
CITY_NET = REPO_ROOT / "networks" / "artificial-city" / "artificial-city.net.xml"
CAR = load_car("focus")
STEP = 0.1


@pytest.fixture(scope="module")
def grid_net(tmp_path_factory) -> Path:
    path = tmp_path_factory.mktemp("grid") / "grid.net.xml"
    command = [str(sumo_binary("netgenerate")), "--grid", "--grid.number", "4", "--seed", "1"]
    subprocess.run(
        [*command, "--output-file", str(path)], check=True, capture_output=True, timeout=60
    )
    return path


@pytest.fixture(autouse=True)
def no_simulation_left_running():
    yield
    if libsumo.isLoaded():
        libsumo.close()
        pytest.fail("a test left a SUMO simulation running")


def test_grid_gives_a_seeded_route_the_learner_can_drive(grid_net, tmp_path):
    geometry = RoadGeometry.load(grid_net)
    route = geometry.route_of_length(1000.0, np.random.default_rng(11))
    assert route == geometry.route_of_length(1000.0, np.random.default_rng(11))
    assert geometry.route_length(route) >= 1000.0
    geometry.check_route(route)
    line = RoutePath(geometry, route)
    exits = []
    with City(grid_net, 5, 600, CAR, route, geometry=geometry, cache_dir=tmp_path) as city:
        city.start()
        distance, on_lane, ticks = 5.0 + CAR.length / 2, 0, 0
        while distance < line.length - 5.0:
            distance += 12.0 * STEP
            pose = line.pose_at(distance)
            snapshot = city.tick(VehicleState(*pose, speed=12.0))
            ticks += 1
            on_lane += snapshot.lane_id is not None
            if snapshot.lane_id is not None and not snapshot.in_junction:
                assert len(snapshot.route_edges_ahead) >= 2
            if snapshot.junction_exit is not None:
                exits.append(snapshot.junction_exit)
        assert city.ego.insertions == 1
    assert on_lane == ticks  # the centre line never leaves the road
    travelled = [e for e in route if e in {geometry.lane(x.to_lane).edge_id for x in exits}]
    assert travelled == route[1:]  # one exit onto every edge after the first, in order
    assert all(x.direction in set("slrLRt") for x in exits)


def run_lesson(seed: int, cache_dir: Path) -> tuple[bytes, list]:
    route = ["J9_J10", "J10_J11", "J11_J12"]
    city = City(CITY_NET, seed, 6000, CAR, route, cache_dir=cache_dir, warmup=90.0, traffic_end=300)
    line = RoutePath(city.geometry, route)
    snapshots = []
    try:
        city.start()
        assert city.traffic_file is not None
        trips = city.traffic_file.read_bytes()
        distance = 5.0 + CAR.length / 2
        for _ in range(150):
            distance += 10.0 * STEP
            snapshots.append(city.tick(VehicleState(*line.pose_at(distance), speed=10.0)))
    finally:
        city.close()
    return trips, snapshots


def test_same_seed_gives_the_same_traffic_and_the_same_snapshots(tmp_path):
    trips_a, run_a = run_lesson(21, tmp_path / "a")
    trips_b, run_b = run_lesson(21, tmp_path / "b")
    assert trips_a == trips_b
    assert run_a == run_b
    assert sum(len(s.nearby) for s in run_a) > 0  # there was traffic to compare
    assert run_a[0].t == pytest.approx(STEP) and run_a[-1].t == pytest.approx(150 * STEP)
    trips_c, run_c = run_lesson(22, tmp_path / "c")
    assert trips_c != trips_a and run_c != run_a
