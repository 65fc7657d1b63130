"""Road geometry from sumolib on the artificial city: lanes, stop lines, junctions, links and
routes."""

from __future__ import annotations

import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from citydrive.world import CityError, RoadGeometry
from citydrive.world.route_path import RoutePath

REPO_ROOT = Path(__file__).resolve().parents[2]
NET_FILE = REPO_ROOT / "networks" / "artificial-city" / "artificial-city.net.xml"
SIGNALS_AND_STOPS = ["J17_J14", "J14_J11", "J11_J6", "J6_J5", "J5_J10", "J10_J11"]


@pytest.fixture(scope="module")
def geometry() -> RoadGeometry:
    return RoadGeometry.load(NET_FILE)


def test_loading_keeps_sumo_home_out_of_the_environment():
    # The package's imports of sumo and libsumo set SUMO_HOME as a side effect; citydrive
    # takes it back out. Checked in a fresh interpreter so other tests cannot interfere.
    code = (
        "import os; os.environ.pop('SUMO_HOME', None)\n"
        "import citydrive.city.city, citydrive.city.traffic\n"
        "print(os.environ.get('SUMO_HOME'))"
    )
    result = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, check=True, timeout=60
    )
    assert result.stdout.strip() == "None"


def test_lanes_have_shape_width_speed_limit_and_stop_line(geometry):
    lane = geometry.lane("J9_J10_1")
    assert lane.edge_id == "J9_J10" and lane.index == 1 and not lane.is_internal
    assert lane.junction_id == "J10"
    assert geometry.speed_limit("J9_J10_1") == pytest.approx(13.89, abs=0.01)
    assert geometry.lane_width("J9_J10_1") == pytest.approx(3.2)
    shape = geometry.lane_shape("J9_J10_1")
    assert shape.shape[1] == 2 and len(shape) >= 2
    assert geometry.stop_line("J9_J10_1") == tuple(shape[-1])
    # the stop line lies at the edge of J10's outline, close to its centre
    x, y = geometry.stop_line("J9_J10_1")
    cx, cy = geometry.junction_position("J10")
    assert 5.0 < math.hypot(x - cx, y - cy) < 25.0
    assert geometry.speed_limit("J12_J15_0") == pytest.approx(25.0, abs=0.01)


def test_internal_lane_belongs_to_its_junction(geometry):
    lane = geometry.lane(":RB_N_0_0") if geometry.has_edge(":RB_N_0") else None
    if lane is None:  # the roundabout junction's first internal edge has another index
        internal = next(e for e in geometry.net.getEdges() if e.getID().startswith(":RB_N_"))
        lane = geometry.lane(internal.getLanes()[0].getID())
    assert lane.is_internal and lane.junction_id == "RB_N"
    assert geometry.edge_function(lane.edge_id) == "internal"


def test_junction_types_and_shapes(geometry):
    assert geometry.junction_type("J10") == "traffic_light"
    assert geometry.junction_type("J14") == "allway_stop"
    assert geometry.junction_type("J6") == "priority_stop"
    assert geometry.junction_type("J4") == "right_before_left"
    outline = geometry.junction_shape("J10")
    assert outline.shape[1] == 2 and len(outline) >= 4
    assert geometry.point_in_junction("J10", *geometry.junction_position("J10"))
    assert not geometry.point_in_junction("J10", 800.0, 1300.0)


def test_connections_carry_direction_state_and_signal(geometry):
    links = {c.to_lane: c for c in geometry.connections("J5_J10_1")}
    left = links["J10_J11_1"]
    assert left.direction == "l" and left.tls_id == "J10" and left.tls_link_index == 2
    assert left.via_lane is not None and left.via_lane.startswith(":J10_")
    assert {c.direction for c in geometry.connections("J5_J10_0")} == {"r", "s"}
    stop = geometry.connections("J11_J6_0")
    assert {c.state for c in stop} == {"s"} and all(c.tls_id is None for c in stop)
    assert dict(geometry.next_edges("J4_J1")) == {"J1_J2": "r", "J1_J3": "l", "J1_J4": "t"}


def test_choose_next_edge_follows_the_indicator_else_goes_straight(geometry):
    assert geometry.choose_next_edge("J1_J3", "off") == "J3_J8"
    assert geometry.choose_next_edge("J1_J3", "left") == "J3_J4"
    assert geometry.choose_next_edge("J9_J10", "off") == "J10_J11"
    assert geometry.choose_next_edge("J9_J10", "right") == "J10_RB_N"
    assert geometry.choose_next_edge("J9_J10", "left") == "J10_J5"
    # a one-way street is never offered against its direction
    assert "J6_J11" not in dict(geometry.next_edges("J5_J6"))


def test_shortest_route_and_route_check(geometry):
    route = geometry.shortest_route("J17_J14", "J10_J11")
    assert route is not None and route[0] == "J17_J14" and route[-1] == "J10_J11"
    geometry.check_route(route)
    geometry.check_route(SIGNALS_AND_STOPS)
    assert 2700 < geometry.route_length(SIGNALS_AND_STOPS) < 3400
    with pytest.raises(CityError, match="does not follow"):
        geometry.check_route(["J17_J14", "J10_J11"])
    with pytest.raises(CityError, match="not in the network"):
        geometry.check_route(["J17_J14", "nowhere"])


def test_route_of_length_is_long_enough_drivable_and_reproducible(geometry):
    first = geometry.route_of_length(4000.0, np.random.default_rng(7))
    again = geometry.route_of_length(4000.0, np.random.default_rng(7))
    other = geometry.route_of_length(4000.0, np.random.default_rng(8))
    assert first == again and first != other
    assert geometry.route_length(first) >= 4000.0
    geometry.check_route(first)


def test_centre_line_follows_the_route_through_junctions(geometry):
    line = RoutePath(geometry, SIGNALS_AND_STOPS)
    assert isinstance(line, RoutePath)
    assert geometry.route_length(SIGNALS_AND_STOPS) < line.length < 3500
    start = line.pose_at(0.0)
    assert (start.x, start.y) == pytest.approx(geometry.lane("J17_J14_0").shape[0])
    assert start.heading == pytest.approx(math.pi / 2, abs=1e-3)  # northbound
    # every point of the line lies on a lane of the route or inside one of its junctions
    junctions = {geometry.edge_end_junction(e) for e in SIGNALS_AND_STOPS}
    lanes = [lane for e in SIGNALS_AND_STOPS for lane in geometry.edge_lanes(e)]
    lanes += [
        lane.getID()
        for e in geometry.net.getEdges()
        if e.getFunction() == "internal" and e.getFromNode().getID() in junctions
        for lane in e.getLanes()
    ]
    samples = np.array([line.pose_at(d)[:2] for d in np.arange(0.0, line.length, 2.0)])
    assert distance_to_lanes(geometry, lanes, samples).max() < 1.7
    # the left turn at J10 is made from its left-turn lane
    index = int(np.argmin(np.hypot(*(line.points - geometry.stop_line("J5_J10_1")).T)))
    assert np.hypot(*(line.points[index] - geometry.stop_line("J5_J10_1"))) < 0.5


def test_lane_pose_and_start_lane(geometry):
    pose = geometry.lane_pose("J10_J11_0", 100.0)
    x0, y0 = geometry.lane("J10_J11_0").shape[0]
    assert math.hypot(pose.x - x0, pose.y - y0) == pytest.approx(100.0, abs=0.5)
    assert pose.heading == pytest.approx(0.0, abs=1e-3)  # eastbound
    assert geometry.start_lane("J10_J11") == "J10_J11_0"


def test_unknown_ids_and_files_raise_city_error(geometry, tmp_path):
    with pytest.raises(CityError, match="no lane 'nope_0'"):
        geometry.lane("nope_0")
    with pytest.raises(CityError, match="no junction"):
        geometry.junction_type("nope")
    with pytest.raises(CityError, match="not found"):
        RoadGeometry.load(tmp_path / "missing.net.xml")
    broken = tmp_path / "broken.net.xml"
    broken.write_text("<net><edge id=", encoding="utf-8")
    with pytest.raises(CityError, match="cannot read"):
        RoadGeometry.load(broken)


def distance_to_lanes(
    geometry: RoadGeometry, lane_ids: list[str], points: np.ndarray
) -> np.ndarray:
    """Distance of each point to the nearest centre line of the given lanes [m]."""
    starts, ends = [], []
    for lane_id in lane_ids:
        shape = geometry.lane_shape(lane_id)
        starts.append(shape[:-1])
        ends.append(shape[1:])
    a, b = np.concatenate(starts), np.concatenate(ends)
    ab = b - a
    ap = points[:, None, :] - a[None, :, :]
    f = np.clip((ap * ab).sum(-1) / np.maximum((ab * ab).sum(-1), 1e-12), 0.0, 1.0)
    nearest = a[None] + f[..., None] * ab[None]
    return np.hypot(*(points[:, None, :] - nearest).transpose(2, 0, 1)).min(axis=1)
