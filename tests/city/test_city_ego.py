"""The learner's car in SUMO on the artificial city: placement, read-back, route upkeep,
stop lines and junction movements, other traffic, collisions, errors. Real SUMO, no fakes."""

from __future__ import annotations

import math
from collections.abc import Iterator
from pathlib import Path

import pytest

from citydrive.cars import load_car
from citydrive.city import City
from citydrive.city._libsumo import libsumo
from citydrive.city.ego import (
    EGO_TYPE_ID,
    front_bumper,
    heading_from_sumo_angle,
    signal_bits,
    sumo_angle,
)
from citydrive.physics.types import VehicleState
from citydrive.world import CityError, RoadGeometry, WorldSnapshot
from citydrive.world.route_path import RoutePath

REPO_ROOT = Path(__file__).resolve().parents[2]
NET_FILE = REPO_ROOT / "networks" / "artificial-city" / "artificial-city.net.xml"
FIRST_DRIVE = ["J4_J1", "J1_J2", "J2_J5", "J5_J4", "J4_J3"]
SIGNALS_AND_STOPS = ["J17_J14", "J14_J11", "J11_J6", "J6_J5", "J5_J10", "J10_J11"]
MAIN_AVENUE_EAST = ["J9_J10", "J10_J11", "J11_J12"]
CAR = load_car("civic")
STEP = 0.1


@pytest.fixture(scope="module")
def geometry() -> RoadGeometry:
    return RoadGeometry.load(NET_FILE)


@pytest.fixture
def make_city(geometry, tmp_path) -> Iterator:
    """Builds cities on the artificial city and always closes them."""
    cities: list[City] = []

    def make(route: list[str], vph: float = 0.0, **options) -> City:
        city = City(NET_FILE, 1, vph, CAR, route, geometry=geometry, cache_dir=tmp_path, **options)
        cities.append(city)
        return city

    yield make
    for city in cities:
        city.close()
    assert not libsumo.isLoaded()


def state_on(line: RoutePath, distance: float, speed: float) -> VehicleState:
    pose = line.pose_at(distance)
    return VehicleState(x=pose.x, y=pose.y, heading=pose.heading, speed=speed)


def drive(
    city: City, line: RoutePath, start: float, stop: float, speed: float, indicator: str = "off"
) -> Iterator[WorldSnapshot]:
    """Tick along `line` from `start` to `stop` [m] of centre distance at a constant speed."""
    distance = start
    while distance < stop:
        distance += speed * STEP
        yield city.tick(state_on(line, distance, speed), indicator)


def test_pose_conversions_to_and_from_sumo():
    assert sumo_angle(0.0) == pytest.approx(90.0)  # east
    assert sumo_angle(math.pi / 2) == pytest.approx(0.0)  # north
    assert sumo_angle(math.pi) == pytest.approx(270.0)  # west
    assert sumo_angle(-math.pi / 2) == pytest.approx(180.0)  # south
    for heading in (-3.0, -1.0, 0.0, 0.5, 2.0, 3.1):
        assert heading_from_sumo_angle(sumo_angle(heading)) == pytest.approx(heading)
    assert front_bumper(10.0, 20.0, math.pi / 2, 4.0) == pytest.approx((10.0, 22.0))
    assert signal_bits("off") == 0 and signal_bits("right") == 1 and signal_bits("left") == 2
    assert signal_bits("hazard") == 0b111
    assert signal_bits("off", reversing=True) == 1 << 7


def test_ego_is_a_sumo_vehicle_where_the_engine_puts_it(make_city):
    city = make_city(FIRST_DRIVE)
    start = city.start_pose()
    city.start()
    line = RoutePath(city.geometry, FIRST_DRIVE)
    first_lane = city.geometry.lane("J4_J1_0")
    assert (start.x, start.y) == pytest.approx(line.pose_at(5.0 + CAR.length / 2)[:2])
    snapshots = list(drive(city, line, 5.0 + CAR.length / 2, 150.0, speed=8.0))
    for snapshot in snapshots:
        centre_distance = math.hypot(
            snapshot.ego.x - first_lane.shape[0][0], snapshot.ego.y - first_lane.shape[0][1]
        )
        assert snapshot.lane_id == "J4_J1_0" and snapshot.edge_id == "J4_J1"
        assert not snapshot.in_junction
        assert snapshot.lane_pos == pytest.approx(centre_distance + CAR.length / 2, abs=0.01)
        assert snapshot.lateral_offset == pytest.approx(0.0, abs=0.01)
        assert snapshot.heading_error == pytest.approx(0.0, abs=1e-3)
        assert snapshot.speed_limit == pytest.approx(8.33, abs=0.01)
        assert snapshot.lane_width == pytest.approx(first_lane.width)
    assert snapshots[-1].t == pytest.approx(len(snapshots) * STEP)
    assert libsumo.vehicle.getSpeed("ego") == pytest.approx(8.0)
    assert libsumo.vehicle.getTypeID("ego") == EGO_TYPE_ID
    assert libsumo.vehicle.getLength("ego") == pytest.approx(CAR.length)
    assert libsumo.vehicle.getWidth("ego") == pytest.approx(CAR.width)
    assert libsumo.vehicle.getMinGap("ego") == 0.0
    x, y = libsumo.vehicle.getPosition("ego")
    ego = snapshots[-1].ego
    assert (x, y) == pytest.approx(front_bumper(ego.x, ego.y, ego.heading, CAR.length))


def test_lateral_offset_and_off_road(make_city):
    city = make_city(FIRST_DRIVE)
    city.start()
    line = RoutePath(city.geometry, FIRST_DRIVE)
    pose = line.pose_at(60.0)  # northbound on J4_J1: left is west (-x)
    snapshot = city.tick(VehicleState(x=pose.x - 1.0, y=pose.y, heading=pose.heading, speed=5.0))
    assert snapshot.lane_id == "J4_J1_0"
    assert snapshot.lateral_offset == pytest.approx(1.0, abs=0.01)
    off_road = city.tick(VehicleState(x=pose.x - 30.0, y=pose.y, heading=pose.heading))
    assert off_road.lane_id is None and off_road.edge_id is None and not off_road.on_road
    assert off_road.lane_pos is None and off_road.lateral_offset is None
    assert off_road.heading_error is None and off_road.speed_limit is None
    assert off_road.next_stop is None
    assert off_road.route_edges_ahead[0] == "J4_J1"  # the route is kept while off road
    back = city.tick(state_on(line, 62.0, 5.0))
    assert back.lane_id == "J4_J1_0"


def test_signals_and_stops_route_reports_stop_lines_and_movements(make_city):
    city = make_city(SIGNALS_AND_STOPS)
    city.start()
    line = RoutePath(city.geometry, SIGNALS_AND_STOPS)
    stops: dict[str, set[str]] = {}
    distances: dict[str, list[float]] = {}
    entries, exits = [], []
    for snapshot in drive(city, line, 5.0 + CAR.length / 2, line.length - 20.0, speed=15.0):
        if snapshot.lane_id is not None and not snapshot.in_junction:
            assert len(snapshot.route_edges_ahead) >= 2, "keep an edge beyond the current one"
            assert snapshot.route_edges_ahead[0] == snapshot.edge_id
        stop = snapshot.next_stop
        if stop is not None:
            stops.setdefault(stop.junction_id, set()).add(stop.link_state)
            distances.setdefault(stop.junction_id, []).append(stop.distance)
            if stop.junction_id in ("J10", "J11"):
                assert stop.tls_id == stop.junction_id
                assert snapshot.next_signal is not None
                assert snapshot.next_signal.tls_id == stop.tls_id
                assert snapshot.next_signal.distance == pytest.approx(stop.distance, abs=0.5)
                assert (
                    stop.link_state
                    == snapshot.signals[stop.tls_id][snapshot.next_signal.link_index]
                )
        if snapshot.junction_entry:
            entries.append(snapshot.junction_entry)
        if snapshot.junction_exit:
            exits.append(snapshot.junction_exit)
    assert stops["J14"] == {"w"} and stops["J6"] == {"s"} and stops["J5"] == {"m"}
    assert stops["J11"] <= set("rRyYgGuU") and stops["J10"] <= set("rRyYgGuU")
    assert all(a > b for a, b in zip(distances["J14"], distances["J14"][1:], strict=False))
    assert min(distances["J14"]) < 2.0
    assert [e.junction_id for e in entries] == ["J14", "J11", "J6", "J5", "J10"]
    assert [e.junction_id for e in exits] == ["J14", "J11", "J6", "J5", "J10"]
    assert [e.direction for e in exits] == ["s", "s", "l", "l", "l"]
    assert [e.link_state for e in exits][:1] + [e.link_state for e in exits][2:4] == ["w", "s", "m"]
    j10 = exits[-1]
    assert (j10.from_lane, j10.to_lane, j10.tls_id) == ("J5_J10_1", "J10_J11_1", "J10")
    assert j10.link_state in set("rRyYgGuU")
    assert entries[-1].link_state == j10.link_state  # the state seen before the stop line
    assert entries[-1].tls_id == "J10"


def test_leaving_the_lesson_route_keeps_a_route_and_reports_the_real_turn(make_city):
    city = make_city(FIRST_DRIVE)  # turns right at J1
    city.start()
    line = RoutePath(city.geometry, ["J4_J1", "J1_J3", "J3_J8"])  # the learner turns left
    snapshots = list(drive(city, line, 5.0 + CAR.length / 2, 700.0, speed=10.0, indicator="left"))
    exit_ = next(s.junction_exit for s in snapshots if s.junction_exit)
    assert (exit_.junction_id, exit_.from_lane, exit_.to_lane) == ("J1", "J4_J1_0", "J1_J3_0")
    assert exit_.direction == "l" and exit_.link_state == "="
    on_new_road = [s for s in snapshots if s.edge_id == "J1_J3"]
    assert on_new_road and all(len(s.route_edges_ahead) >= 2 for s in on_new_road)
    # off the lesson route the indicator chooses the next turn: left at J3 is J3_J4
    assert on_new_road[-1].route_edges_ahead[:2] == ("J1_J3", "J3_J4")
    assert libsumo.vehicle.getSignals("ego") & 0b10
    straight = city.tick(state_on(line, 705.0, 10.0), "off")
    assert straight.route_edges_ahead[:2] == ("J1_J3", "J3_J8")


def test_collision_when_the_ego_is_put_on_a_sumo_car(make_city):
    city = make_city(MAIN_AVENUE_EAST)
    city.start()
    libsumo.route.add("parked_route", ["J10_J11", "J11_J12"])
    libsumo.vehicle.add("parked", "parked_route", departPos="200", departLane="0")
    libsumo.vehicle.setSpeedMode("parked", 0)
    libsumo.vehicle.setSpeed("parked", 0.0)
    for _ in range(3):
        snapshot = city.tick(VehicleState(*city.start_pose()))
    assert snapshot.collisions == ()
    centre = city.geometry.lane_pose("J10_J11_0", 200.0 - 2.5)  # the parked car's centre
    beside = VehicleState(x=centre.x, y=centre.y + 6.4, heading=0.0)  # two lanes to the left
    assert city.tick(beside).collisions == ()
    on_top = VehicleState(x=centre.x + 1.0, y=centre.y + 0.3, heading=0.2)
    snapshot = city.tick(on_top)
    assert snapshot.collisions == ("parked",)
    assert any(v.id == "parked" for v in snapshot.nearby)
    parked = next(v for v in snapshot.nearby if v.id == "parked")
    assert (parked.x, parked.y) == pytest.approx((centre.x, centre.y), abs=0.05)
    assert parked.heading == pytest.approx(0.0, abs=1e-3)


def test_sumo_follower_brakes_for_the_stopped_ego(make_city):
    city = make_city(MAIN_AVENUE_EAST)
    city.start()
    lane = "J10_J11_0"
    ego_pos = 150.0
    libsumo.route.add("follower_route", ["J10_J11", "J11_J12"])
    libsumo.vehicle.add(
        "follower", "follower_route", departPos="20", departLane="0", departSpeed="13"
    )
    libsumo.vehicle.setLaneChangeMode("follower", 0)
    speeds, gaps = [], []
    for k in range(300):
        pose = city.geometry.lane_pose(lane, ego_pos)
        snapshot = city.tick(VehicleState(x=pose.x, y=pose.y, heading=pose.heading, speed=0.0))
        assert "follower" not in snapshot.collisions
        if k > 1:
            speeds.append(libsumo.vehicle.getSpeed("follower"))
            follower_front = libsumo.vehicle.getLanePosition("follower")
            gaps.append(ego_pos - CAR.length / 2 - follower_front)
    assert max(speeds) > 10.0
    assert speeds[-1] < 0.1  # it stopped behind the learner
    assert 0.5 < gaps[-1] < 10.0
    assert min(gaps) > 0.0


def test_leader_is_ahead_in_the_direction_the_ego_really_drives(make_city):
    city = make_city(MAIN_AVENUE_EAST)
    city.start()
    libsumo.route.add("parked_route", ["J10_J11", "J11_J12"])
    for vid, position in (("west_car", "160"), ("east_car", "240")):
        libsumo.vehicle.add(vid, "parked_route", departPos=position, departLane="1")
        libsumo.vehicle.setSpeedMode(vid, 0)
        libsumo.vehicle.setSpeed(vid, 0.0)
    forward = city.geometry.lane_pose("J10_J11_1", 200.0)
    state = VehicleState(x=forward.x, y=forward.y, heading=forward.heading, speed=1.0)
    for _ in range(3):
        snapshot = city.tick(state)
    assert snapshot.leader is not None and snapshot.leader.vehicle_id == "east_car"
    assert snapshot.leader.gap == pytest.approx(240 - 5.0 - (200 + CAR.length / 2), abs=0.1)
    wrong_way = VehicleState(x=forward.x, y=forward.y, heading=forward.heading + math.pi, speed=1.0)
    snapshot = city.tick(wrong_way)
    assert snapshot.lane_id == "J10_J11_1"
    assert abs(snapshot.heading_error) == pytest.approx(math.pi, abs=1e-3)
    assert snapshot.leader is not None and snapshot.leader.vehicle_id == "west_car"
    assert snapshot.leader.gap == pytest.approx(200 - CAR.length / 2 - 160, abs=0.1)
    assert snapshot.leader.speed == pytest.approx(0.0)
    reversing = VehicleState(x=forward.x, y=forward.y, heading=forward.heading, speed=-1.0)
    snapshot = city.tick(reversing)  # facing east, moving west: west_car is in its way
    assert snapshot.leader is not None and snapshot.leader.vehicle_id == "west_car"


def test_indicator_is_sent_every_tick(make_city):
    city = make_city(MAIN_AVENUE_EAST)
    city.start()
    line = RoutePath(city.geometry, MAIN_AVENUE_EAST)
    for indicator, bits in (("left", 0b10), ("right", 0b01), ("hazard", 0b111), ("off", 0)):
        city.tick(state_on(line, 20.0, 0.0), indicator)
        assert libsumo.vehicle.getSignals("ego") & 0b111 == bits
    city.tick(VehicleState(*line.pose_at(20.0), speed=-1.0))
    assert libsumo.vehicle.getSignals("ego") & (1 << 7)
    assert libsumo.vehicle.getSpeed("ego") == 0.0  # never -1, which would hand the car to SUMO


def test_an_ego_that_vanishes_in_sumo_is_added_again(make_city):
    city = make_city(MAIN_AVENUE_EAST)
    city.start()
    lane = city.geometry.lane("J10_J11_0")
    city.tick(VehicleState(*city.geometry.lane_pose(lane.id, lane.length - 30.0), speed=10.0))
    # Stepped without being moved, an ego at the end of its route drives on, arrives and
    # is deleted by SUMO (what happens if a paused lesson were stepped).
    libsumo.vehicle.setRoute("ego", ["J10_J11"])
    for _ in range(100):
        libsumo.simulationStep()
        if "ego" not in libsumo.vehicle.getIDList():
            break
    assert "ego" in libsumo.simulation.getArrivedIDList()
    back = city.tick(VehicleState(*city.geometry.lane_pose(lane.id, 100.0), speed=10.0))
    assert city.ego.present and city.ego.insertions == 2
    assert back.lane_id == lane.id and back.lane_pos == pytest.approx(100.0 + CAR.length / 2)
    assert len(back.route_edges_ahead) >= 2
    assert city.tick(VehicleState(*city.geometry.lane_pose(lane.id, 101.0))).lane_id == lane.id


def test_libsumo_errors_mid_run_raise_city_error(make_city):
    city = make_city(MAIN_AVENUE_EAST)
    city.start()
    state = VehicleState(*city.start_pose())
    city.tick(state)
    libsumo.vehicle.remove("ego")
    with pytest.raises(CityError, match=r"moving the ego 'ego': Vehicle 'ego' is not known"):
        city.tick(state)
    city.close()
    other = make_city(MAIN_AVENUE_EAST)
    other.start()
    libsumo.close()
    with pytest.raises(CityError, match=r"no longer running|not running"):
        other.tick(state)
    with pytest.raises(CityError, match="not running"):
        City(NET_FILE, 1, 0, CAR, MAIN_AVENUE_EAST).tick(state)


def test_bad_routes_and_times_are_refused(make_city):
    with pytest.raises(CityError, match="does not follow"):
        make_city(["J9_J10", "J11_J12"])
    city = make_city(MAIN_AVENUE_EAST)
    city.start()
    city.tick(VehicleState(*city.start_pose()), t=0.5)
    assert city.time == pytest.approx(0.5)
    with pytest.raises(CityError, match="already at"):
        city.tick(VehicleState(*city.start_pose()), t=0.5)


def test_a_city_can_be_started_again_after_closing(make_city):
    city = make_city(MAIN_AVENUE_EAST)
    for _ in range(2):
        city.start()
        first = city.tick(VehicleState(*city.start_pose()))
        assert first.t == pytest.approx(STEP) and first.lane_id == "J9_J10_0"
        city.close()
        assert not city.running and not libsumo.isLoaded()
