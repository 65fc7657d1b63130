"""Turnarounds a lesson asks for: Dubins' paths, the room check, and the route check that
accepts a U-turn only where the car can make it."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from citydrive.cars import load_car
from citydrive.city.zoo import ZOO, build_network
from citydrive.resources import data_folder
from citydrive.world import CityError, RoadGeometry
from citydrive.world.drivable_area import drivable_area
from citydrive.world.routes import check_route
from citydrive.world.turnaround import (
    FIT_MARGIN,
    dubins_paths,
    turnaround_links,
    turnaround_path,
    uturn_radius,
)

U_TURN = ["A0A1", "A1B1", "B1A1", "A1A2", "A2A3"]
"""Up the grid's west side, right into the first block, round at junction B1, back and on
north."""


@pytest.fixture(scope="module")
def grid(tmp_path_factory) -> RoadGeometry:
    recipe = next(r for r in ZOO if r.name == "grid-turnarounds")
    return RoadGeometry.load(build_network(recipe, tmp_path_factory.mktemp("grid")))


def test_every_dubins_path_ends_at_the_goal_with_no_curve_tighter_than_its_radius():
    rng = np.random.default_rng(7)
    radius = 4.0
    for _ in range(50):
        start = (0.0, 0.0, float(rng.uniform(-math.pi, math.pi)))
        goal = (*rng.uniform(-12.0, 12.0, 2), float(rng.uniform(-math.pi, math.pi)))
        paths = dubins_paths(start, goal, radius)
        assert paths, "LSL and RSR always exist"
        lengths = [
            float(np.hypot(*np.diff(np.array([q[:2] for q in p]), axis=0).T).sum()) for p in paths
        ]
        assert np.all(np.diff(lengths) >= -0.01), "shortest first"
        for poses in paths:
            x, y, h = poses[-1]
            assert math.hypot(x - goal[0], y - goal[1]) < 0.01
            assert abs(math.remainder(h - goal[2], 2 * math.pi)) < 1e-3
            turns = np.abs(np.diff(np.unwrap([p[2] for p in poses])))
            steps = np.hypot(*np.diff(np.array([p[:2] for p in poses]), axis=0).T)
            assert np.all(turns <= 1.001 * steps / radius)  # chords a little shorter than arcs


def test_a_u_turn_across_from_the_next_lane_is_a_bulb_of_curves(grid):
    """Lanes 3.2 m apart and a 4.6 m radius: the path swings right, then round to the left."""
    link = turnaround_links(grid, "A1B1", "B1A1")[0]
    car = load_car("civic")
    path = turnaround_path(grid, link, car)
    ends = (grid.lane_shape(link.from_lane)[-1], grid.lane_shape(link.to_lane)[0])
    assert np.allclose(path[0], ends[0]) and np.allclose(path[-1], ends[1], atol=0.01)
    area = drivable_area(grid)
    assert max(area.distance_beyond(*p) for p in path) == 0.0
    assert uturn_radius(car) > car.wheelbase / math.tan(car.max_road_wheel_angle)
    assert FIT_MARGIN < 0.5, "under the examiner's off-road margin"


def test_the_route_check_allows_a_turnaround_only_for_a_car_that_fits(grid):
    civic = load_car("civic")
    check_route(grid, U_TURN, civic)
    with pytest.raises(CityError, match="only a lesson's own car may turn round"):
        check_route(grid, U_TURN)
    lorry_lock = dataclasses.replace(civic, max_road_wheel_angle=math.radians(20.0))
    with pytest.raises(CityError, match=r"cannot turn round at junction 'B1'.* m off the road"):
        check_route(grid, U_TURN, lorry_lock)


def test_a_turnaround_where_the_network_has_none_is_refused_naming_the_edges():
    """The artificial city has no turnaround from J10_J11 into J11_J10 (at J11)."""
    city = RoadGeometry.load(
        data_folder("networks") / "artificial-city" / "artificial-city.net.xml"
    )
    assert not turnaround_links(city, "J10_J11", "J11_J10")
    with pytest.raises(CityError, match=r"'J10_J11' into 'J11_J10'.*no turnaround open to cars"):
        check_route(city, ["J10_J11", "J11_J10"], load_car("civic"))
