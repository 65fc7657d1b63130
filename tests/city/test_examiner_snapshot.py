"""What the snapshot tells the examiner, on real SUMO: the car driven along the centre line of
the long mixed route of the artificial city (30 and 50 zones, a roundabout, signals, stop
signs) is never beyond the road, sees the junction limit as the higher of the roads in and
out (never SUMO's internal-lane speed), knows how far it is past the stop line it entered
over, and when it is on the route's last edge."""

from __future__ import annotations

from pathlib import Path

import pytest

from citydrive.cars import load_car
from citydrive.city import City
from citydrive.city._libsumo import libsumo
from citydrive.lesson.catalogue import find_lesson
from citydrive.physics.types import VehicleState
from citydrive.rules.lane_rules import OffRoadRule
from citydrive.world import RoadGeometry
from citydrive.world.route_path import RoutePath

REPO_ROOT = Path(__file__).resolve().parents[2]
NET_FILE = REPO_ROOT / "networks" / "artificial-city" / "artificial-city.net.xml"
CAR = load_car("civic")
STEP = 0.1
SPEED = 12.0
"""[m/s]"""


@pytest.fixture(scope="module")
def drive(tmp_path_factory) -> tuple[RoadGeometry, list[str], list]:
    geometry = RoadGeometry.load(NET_FILE)
    route = list(find_lesson("long-mixed").route_edges)
    line = RoutePath(geometry, route)
    snapshots = []
    city = City(
        NET_FILE, 1, 0.0, CAR, route, geometry=geometry, cache_dir=tmp_path_factory.mktemp("c")
    )
    try:
        city.start()
        distance = 5.0 + CAR.length / 2
        while distance < line.length - 5.0:
            distance += SPEED * STEP
            pose = line.pose_at(distance)
            snapshots.append(city.tick(VehicleState(*pose, speed=SPEED)))
        away = line.pose_at(distance)
        snapshots.append(city.tick(VehicleState(away.x + 30.0, away.y + 30.0, away.heading)))
    finally:
        city.close()
    assert not libsumo.isLoaded()
    return geometry, route, snapshots


def test_the_centre_line_stays_on_the_road_and_30_m_away_does_not(drive):
    _, _, snapshots = drive
    on_line, away = snapshots[:-1], snapshots[-1]
    assert all(s.off_road_distance is not None for s in snapshots)
    assert max(s.off_road_distance for s in on_line) < OffRoadRule.MARGIN
    assert away.off_road_distance > 25.0


def test_junction_limit_is_the_higher_of_the_roads_in_and_out(drive):
    geometry, _, snapshots = drive
    before, inside, passages, dips = None, [], 0, 0
    for s in snapshots[:-1]:
        if s.lane_id is None:
            continue
        if s.in_junction:
            inside.append(s)
            continue
        if before is not None and inside:
            expected = max(before, s.speed_limit)
            assert [x.speed_limit for x in inside] == pytest.approx([expected] * len(inside))
            dips += any(geometry.lane(x.lane_id).speed_limit < expected for x in inside)
            passages += 1
        before, inside = s.speed_limit, []
    assert passages > 10 and dips > 0  # SUMO's internal-lane speeds would have dipped


def test_past_the_stop_line_and_the_end_of_the_route(drive):
    _, route, snapshots = drive
    inside = [s for s in snapshots if s.in_junction]
    assert inside and all(s.past_stop_line is not None for s in inside)
    assert all(s.past_stop_line is None for s in snapshots if s.junction_exit is not None)
    entries = [i for i, s in enumerate(snapshots) if s.junction_entry is not None]
    first = snapshots[entries[0] : entries[0] + 3]
    assert first[0].past_stop_line < first[1].past_stop_line < first[2].past_stop_line
    assert first[1].past_stop_line - first[0].past_stop_line == pytest.approx(SPEED * STEP, abs=0.3)
    on_last = [s.at_route_end for s in snapshots[:-1] if s.edge_id == route[-1]]
    assert on_last and all(on_last)
    assert not any(s.at_route_end for s in snapshots if s.edge_id != route[-1])


def test_curvature_ahead_sees_the_roundabout(drive):
    _, _, snapshots = drive
    on_roundabout = [
        s.curvature_ahead for s in snapshots if s.edge_id and s.edge_id.startswith("RB_")
    ]
    assert on_roundabout and max(on_roundabout) > 0.03  # a circle of about 30 m or less
    assert min(s.curvature_ahead for s in snapshots if s.curvature_ahead is not None) == 0.0
