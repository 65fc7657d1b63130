"""Routes and paths on networks we did not draw: netgenerate grids with turnarounds at every
junction, sidewalks and bike lanes beside the car lanes, a dead-end stub, signals with
1000 s phases. Each network is built with the SUMO wheel's own tools."""

from __future__ import annotations

import itertools
import subprocess

import numpy as np
import pytest

from citydrive.cars import load_car
from citydrive.city.sumo_process import sumo_binary
from citydrive.city.traffic import without_departures_from
from citydrive.lesson.prepare import network_notices
from citydrive.world import CityError, RoadGeometry
from citydrive.world.drive_graph import TURNAROUNDS, turn_angle
from citydrive.world.route_path import RoutePath, path_turn_radius
from citydrive.world.routes import MIN_END_EDGE, MIN_START_EDGE, plan_lanes, start_pose


def _netgenerate(tmp_path, name: str, *options: str):
    net = tmp_path / f"{name}.net.xml"
    subprocess.run(
        [str(sumo_binary("netgenerate")), *options, "--seed", "1", "-o", str(net)],
        check=True,
        capture_output=True,
    )
    return RoadGeometry.load(net)


@pytest.fixture(scope="module")
def grid(tmp_path_factory):
    """netgenerate's default grid: a turnaround at every junction."""
    folder = tmp_path_factory.mktemp("grid")
    return _netgenerate(folder, "grid", "--grid", "--grid.number", "4", "--grid.length", "120")


@pytest.fixture(scope="module")
def walkable(tmp_path_factory):
    """A grid with a sidewalk and a bike lane on the right of every car lane."""
    folder = tmp_path_factory.mktemp("walkable")
    return _netgenerate(
        folder,
        "walkable",
        "--grid",
        "--grid.number",
        "4",
        "--grid.length",
        "120",
        "--sidewalks.guess",
        "--bikelanes.guess",
    )


def _is_turnaround(geometry: RoadGeometry, here: str, there: str) -> bool:
    links = [
        c for c in geometry.edge_connections(here) if geometry.lane(c.to_lane).edge_id == there
    ]
    return there == geometry.opposite_edge(here) or any(c.direction in TURNAROUNDS for c in links)


def test_the_grid_offers_turnarounds_but_no_route_takes_one(grid):
    turnarounds = [
        (edge, target)
        for edge in grid.passenger_edges
        for target, direction in grid.next_edges(edge)
        if direction in TURNAROUNDS
    ]
    assert turnarounds, "netgenerate's grid has turnarounds: the test needs them"
    for seed in range(1, 8):
        route = grid.route_of_length(2500.0, np.random.default_rng(seed))
        grid.check_route(route)
        assert grid.route_length(route) >= 2500.0
        for here, there in itertools.pairwise(route):
            assert not _is_turnaround(grid, here, there), (seed, here, there)
        assert grid.edge_length(route[0]) >= MIN_START_EDGE
        assert grid.edge_length(route[-1]) >= MIN_END_EDGE


def test_a_route_asking_for_a_turnaround_is_refused_naming_the_edges(grid):
    here, there = next(
        (edge, target)
        for edge in grid.passenger_edges
        for target, direction in grid.next_edges(edge)
        if direction in TURNAROUNDS
    )
    with pytest.raises(CityError, match=f"turns round from '{here}' into '{there}'"):
        grid.check_route([here, there])


def test_paths_never_use_a_sidewalk_or_a_bike_lane(walkable):
    lanes_of = {e: walkable.edge_lanes(e) for e in walkable.passenger_edges}
    assert any(
        not walkable.lane_allows_passenger_cars(lane) for ls in lanes_of.values() for lane in ls
    )
    car = load_car("civic")
    for seed in (1, 2, 3):
        route = walkable.route_of_length(2000.0, np.random.default_rng(seed))
        for step in plan_lanes(walkable, route):
            assert walkable.lane_allows_passenger_cars(step.entry_lane)
            assert walkable.lane_allows_passenger_cars(step.exit_lane)
            if step.link is not None:
                assert step.link.passenger
        path = RoutePath(walkable, route, path_turn_radius(car))
        x, y, _ = start_pose(walkable, route, car.length)
        first = walkable.lane(path.first_lane)
        assert walkable.lane_allows_passenger_cars(first.id)
        assert np.hypot(*(path.points[0] - first.shape[0])) < 0.5
        assert np.hypot(x - path.points[5][0], y - path.points[5][1]) < 5.0
        # no curve of the path is tighter than the car can follow
        assert path.curvature.max() <= 1.05 / path_turn_radius(car)


def test_a_dead_end_stub_is_never_entered(tmp_path):
    """A square block with a spur to a dead end: the spur can only be left by turning
    around, so no drawn route goes into it."""
    nodes = tmp_path / "stub.nod.xml"
    edges = tmp_path / "stub.edg.xml"
    nodes.write_text(
        '<nodes><node id="a" x="0" y="0"/><node id="b" x="200" y="0"/>'
        '<node id="c" x="200" y="200"/><node id="d" x="0" y="200"/>'
        '<node id="spur" x="200" y="-150" type="dead_end"/></nodes>'
    )
    edges.write_text(
        "<edges>"
        + "".join(
            f'<edge id="{f}{t}" from="{f}" to="{t}" numLanes="1" speed="13.9"/>'
            f'<edge id="{t}{f}" from="{t}" to="{f}" numLanes="1" speed="13.9"/>'
            for f, t in (("a", "b"), ("b", "c"), ("c", "d"), ("d", "a"), ("b", "spur"))
        )
        + "</edges>"
    )
    net = tmp_path / "stub.net.xml"
    subprocess.run(
        [str(sumo_binary("netconvert")), "-n", str(nodes), "-e", str(edges), "-o", str(net)],
        check=True,
        capture_output=True,
    )
    geometry = RoadGeometry.load(net)
    assert "bspur" not in geometry.drive_graph.core and "bspur" in geometry.passenger_edges
    for seed in range(1, 6):
        route = geometry.route_of_length(3000.0, np.random.default_rng(seed))
        assert "bspur" not in route and "spurb" not in route


def test_no_link_of_a_drawn_route_is_a_hairpin(grid):
    route = grid.route_of_length(3000.0, np.random.default_rng(4))
    for step in plan_lanes(grid, route)[:-1]:
        assert abs(turn_angle(grid, step.link)) < np.radians(150.0)


def test_traffic_lights_with_phases_of_1000_s_are_named_at_the_start(tmp_path):
    slow = _netgenerate(
        tmp_path,
        "slow",
        "--grid",
        "--grid.number",
        "3",
        "--grid.length",
        "100",
        "--default-junction-type",
        "traffic_light",
        "--tls.cycle.time",
        "2400",
    )
    notices = network_notices(slow)
    assert notices and all("longer than 300 s" in n for n in notices)
    assert any(tls in notices[0] for tls, _ in slow.long_signal_phases(300.0))
    quick = _netgenerate(
        tmp_path,
        "quick",
        "--grid",
        "--grid.number",
        "3",
        "--default-junction-type",
        "traffic_light",
    )
    assert network_notices(quick) == []


def test_no_background_trip_departs_from_a_route_road(tmp_path):
    trips = tmp_path / "trips.rou.xml"
    trips.write_text(
        "<routes>\n"
        '    <trip id="bg0" depart="0.00" from="A" to="B"/>\n'
        '    <trip id="bg1" depart="1.00" from="C" to="A"/>\n'
        '    <trip id="bg2" depart="2.00" from="B" to="C"/>\n'
        "</routes>\n"
    )
    kept = without_departures_from(trips, {"A", "B"}).read_text()
    assert 'id="bg1"' in kept and 'id="bg0"' not in kept and 'id="bg2"' not in kept
    assert kept.startswith("<routes>") and kept.rstrip().endswith("</routes>")


def test_a_lesson_file_asking_for_a_turnaround_is_refused_before_sumo_starts(grid, tmp_path):
    from citydrive.lesson.loop import run_lesson
    from citydrive.lesson.spec import LessonFileError, load_lesson

    here, there = next(
        (edge, target)
        for edge in grid.passenger_edges
        for target, direction in grid.next_edges(edge)
        if direction in TURNAROUNDS
    )
    lesson = tmp_path / "u-turn.yaml"
    lesson.write_text(
        f"name: U-turn\nnetwork: {grid.net_path}\nroute: {{edges: [{here}, {there}]}}\ncar: civic\n"
    )
    with pytest.raises(LessonFileError, match=rf"u-turn.yaml: key 'route.edges'.*'{here}'"):
        run_lesson(load_lesson(lesson), tmp_path / "out")
    assert not (tmp_path / "out" / "lesson.jsonl").exists()
