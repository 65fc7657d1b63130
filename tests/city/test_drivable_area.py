"""The drivable area on real netgenerate networks: car lanes and junctions count, sidewalks,
bike lanes and walking areas do not; the distance beyond it is measured from the car's
footprint; and the query is cheap."""

from __future__ import annotations

import math
import random
import subprocess
import time
from pathlib import Path

import pytest

from citydrive.city._sumo_home import sumo_binary
from citydrive.world import RoadGeometry
from citydrive.world.curvature import (
    MAX_SWEEP,
    WHEELBASE,
    CurvatureAhead,
    polyline_curvature,
    sweep,
)
from citydrive.world.drivable_area import MAX_DISTANCE, DrivableArea, drivable_area
from citydrive.world.footprint import footprint
from citydrive.world.junction_links import JunctionLinks

LENGTH, WIDTH = 4.4, 1.8
"""The car [m]."""
REPO_ROOT = Path(__file__).resolve().parents[2]
CITY_NET = REPO_ROOT / "networks" / "artificial-city" / "artificial-city.net.xml"


def _build(folder: Path, name: str, *options: str, number: int = 3) -> RoadGeometry:
    path = folder / f"{name}.net.xml"
    command = [str(sumo_binary("netgenerate")), "--grid", "--grid.number", str(number)]
    command += ["--grid.length", "100", *options, "--seed", "1", "--output-file", str(path)]
    subprocess.run(command, check=True, capture_output=True, timeout=60)
    return RoadGeometry.load(path)


@pytest.fixture(scope="module")
def sidewalks(tmp_path_factory) -> RoadGeometry:
    return _build(tmp_path_factory.mktemp("nets"), "sidewalks", "--sidewalks.guess")


@pytest.fixture(scope="module")
def bike_lanes(tmp_path_factory) -> RoadGeometry:
    folder = tmp_path_factory.mktemp("nets")
    return _build(folder, "bikes", "--sidewalks.guess", "--bikelanes.guess")


def _lane(geometry: RoadGeometry, edge: str, allows_cars: bool) -> str:
    return next(
        lane
        for lane in geometry.edge_lanes(edge)
        if geometry.lane_allows_passenger_cars(lane) == allows_cars
    )


def _beyond(area: DrivableArea, x: float, y: float, heading: float = 0.0) -> float:
    return area.footprint_beyond(footprint(x, y, heading, LENGTH, WIDTH))


def test_car_lane_junction_and_sidewalk(sidewalks):
    area = drivable_area(sidewalks)
    assert area is drivable_area(sidewalks)  # built once per network
    car = sidewalks.lane(_lane(sidewalks, "A1B1", True))
    walk = sidewalks.lane(_lane(sidewalks, "A1B1", False))
    (x0, y), (x1, _) = car.shape[0], car.shape[-1]
    middle = 0.5 * (x0 + x1)
    assert _beyond(area, middle, y) == 0.0  # centred on the car lane
    edge = y - car.width / 2  # the car lane's right edge, the sidewalk beyond it
    # drifting right: 0 until the outer corners leave the lane
    assert _beyond(area, middle, edge + WIDTH / 2 + 0.05) == 0.0
    assert _beyond(area, middle, edge + WIDTH / 2 - 0.3) == pytest.approx(0.3, abs=1e-6)
    # on the sidewalk: its outer corners are beyond the car lane's edge
    on_sidewalk = _beyond(area, middle, walk.shape[0][1])
    assert on_sidewalk == pytest.approx(edge - (walk.shape[0][1] - WIDTH / 2), abs=1e-6)
    assert on_sidewalk > 0.0
    # inside the junction, at any heading
    bx, by = sidewalks.junction_position("B1")
    for heading in (0.0, 0.7, 1.6):
        assert _beyond(area, bx, by, heading) == 0.0


def test_three_metres_beyond_the_outer_edge(sidewalks):
    """The car's centre 3 m beyond the road's edge, heading along the road: its near side is
    3 - w/2 beyond the edge, its far corners (the footprint's worst) 3 + w/2."""
    area = drivable_area(sidewalks)
    car = sidewalks.lane(_lane(sidewalks, "A1B1", True))
    (x0, y), (x1, _) = car.shape[0], car.shape[-1]
    middle, edge = 0.5 * (x0 + x1), y - car.width / 2
    centre = edge - 3.0
    corners = footprint(middle, centre, 0.0, LENGTH, WIDTH)
    near = min(area.distance_beyond(cx, cy) for cx, cy in corners)
    assert near == pytest.approx(3.0 - WIDTH / 2, abs=1e-6)
    assert area.distance_beyond(middle, centre) == pytest.approx(3.0, abs=1e-6)
    assert _beyond(area, middle, centre) == pytest.approx(3.0 + WIDTH / 2, abs=1e-6)
    # outside the grid, beyond its outermost road (A0B0 along y = 0)
    outer = sidewalks.lane(_lane(sidewalks, "A0B0", True))
    (ox0, oy), (ox1, _) = outer.shape[0], outer.shape[-1]
    outside = _beyond(area, 0.5 * (ox0 + ox1), oy - outer.width / 2 - 3.0)
    assert outside == pytest.approx(3.0 + WIDTH / 2, abs=1e-6)
    assert _beyond(area, 5000.0, 5000.0) == MAX_DISTANCE  # far away


def test_bike_lanes_are_not_drivable(bike_lanes):
    area = drivable_area(bike_lanes)
    bike = next(
        bike_lanes.lane(lane)
        for lane in bike_lanes.edge_lanes("A1B1")
        if bike_lanes.net.getLane(lane).allows("bicycle")
        and not bike_lanes.lane_allows_passenger_cars(lane)
    )
    car = bike_lanes.lane(_lane(bike_lanes, "A1B1", True))
    (x0, y), (x1, _) = bike.shape[0], bike.shape[-1]
    on_bike_lane = _beyond(area, 0.5 * (x0 + x1), y)
    edge = car.shape[0][1] - car.width / 2
    assert on_bike_lane == pytest.approx(edge - (y - WIDTH / 2), abs=1e-6)


def test_walking_areas_inside_a_junction_are_not_drivable(sidewalks, tmp_path):
    path = tmp_path / "crossings.net.xml"
    command = [str(sumo_binary("netconvert")), "--sumo-net-file", str(sidewalks.net_path)]
    command += ["--crossings.guess", "--walkingareas", "--seed", "1", "-o", str(path)]
    subprocess.run(command, check=True, capture_output=True, timeout=60)
    geometry = RoadGeometry.load(path)
    area = DrivableArea(geometry)
    walking = [
        edge.getLanes()[0]
        for edge in geometry.net.getEdges(withInternal=True)
        if edge.getFunction() == "walkingarea" and edge.getID().startswith(":B1_")
    ]
    assert len(walking) == 4  # the corners of the four-way junction
    for corner in walking:
        shape = corner.getShape()
        cx = sum(p[0] for p in shape) / len(shape)
        cy = sum(p[1] for p in shape) / len(shape)
        assert geometry.point_in_junction("B1", cx, cy)  # inside the junction's outline
        assert area.distance_beyond(cx, cy) > 0.0
    bx, by = geometry.junction_position("B1")
    assert area.distance_beyond(bx, by) == 0.0


def test_off_road_query_is_cheap(tmp_path):
    """10000 footprints along and beside the lanes of a network of a few hundred edges."""
    geometry = _build(tmp_path, "big", "--sidewalks.guess", number=10)
    assert len(geometry.passenger_edges) >= 300
    area = DrivableArea(geometry)
    rng = random.Random(1)
    lanes = [lane for edge in geometry.passenger_edges for lane in geometry.edge_lanes(edge)]
    poses = []
    for _ in range(10000):
        lane = geometry.lane(rng.choice(lanes))
        x, y, heading = geometry.lane_pose(lane.id, rng.uniform(0.0, lane.length))
        side = rng.uniform(-4.0, 4.0)
        poses.append((x - side * math.sin(heading), y + side * math.cos(heading), heading))
    started = time.perf_counter()
    for x, y, heading in poses:
        area.footprint_beyond(footprint(x, y, heading, LENGTH, WIDTH))
    per_call = (time.perf_counter() - started) / len(poses)
    assert per_call < 0.5e-3


def test_junction_limit_is_the_higher_of_the_link_limits():
    geometry = RoadGeometry.load(CITY_NET)
    links = JunctionLinks(geometry)
    checked = 0
    for edge in geometry.passenger_edges:
        for lane in geometry.edge_lanes(edge):
            for link in geometry.connections(lane):
                for internal in links.chain(link.via_lane):
                    limit = max(
                        geometry.speed_limit(link.from_lane), geometry.speed_limit(link.to_lane)
                    )
                    assert links.speed_limit(internal) == pytest.approx(limit)
                    assert links.lanes_after(internal)[-1] == link.to_lane
                    checked += geometry.lane(internal).speed_limit < limit
    assert checked > 0  # SUMO's internal speeds are lower on some of them
    assert links.speed_limit("no_such_lane") is None


def test_curvature_of_the_road_ahead(sidewalks):
    circle = [
        (20 * math.cos(a / 200 * math.pi), 20 * math.sin(a / 200 * math.pi)) for a in range(101)
    ]
    assert polyline_curvature(circle) == pytest.approx(1 / 20, rel=0.05)
    assert polyline_curvature([(0, 0), (50, 0), (100, 0)]) == 0.0
    curves = CurvatureAhead(sidewalks)
    car = _lane(sidewalks, "A1B1", True)
    assert curves.ahead(car, 10.0, ()) == 0.0  # a straight lane
    left = next(c for c in sidewalks.connections(car) if c.direction == "l")
    turning = curves.ahead(car, sidewalks.lane(car).length - 5.0, (left.via_lane, left.to_lane))
    assert turning > 0.05  # the left turn across the junction ahead


def test_a_tight_bend_gets_the_room_a_car_sweeps_in_it():
    """A quarter circle of radius 4 m: a car sweeps up to `MAX_SWEEP` wider than itself, so
    the lane is that much wider on each side there; a straight lane is not."""
    assert sweep(0.0) == 0.0
    assert sweep(1 / 5) == pytest.approx(5 - math.sqrt(25 - WHEELBASE**2))
    assert sweep(1 / 4) == MAX_SWEEP  # 1.05 m, capped
    area = DrivableArea(None)
    steps = [k / 40 * math.pi / 2 for k in range(41)]
    area.add_lane([(4 * math.cos(a), 4 * math.sin(a)) for a in steps], 3.2)
    area.add_lane([(100.0, 0.0), (200.0, 0.0)], 3.2)
    middle = math.pi / 4
    for inside, expected in ((1.6 + MAX_SWEEP - 0.05, 0.0), (1.6 + MAX_SWEEP + 0.3, 0.3)):
        r = 4 - inside
        assert area.distance_beyond(r * math.cos(middle), r * math.sin(middle)) == pytest.approx(
            expected,
            abs=0.01,  # the polyline's chords lie inside the circle
        )
    assert area.distance_beyond(150.0, -1.9) == pytest.approx(0.3)
