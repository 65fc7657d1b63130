"""The script source and the misbehaviour knobs (parsing, one knob on real SUMO, and the
knobs' fixes from the zoo demonstrations on the autopilot alone)."""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest

from citydrive.cars import load_car
from citydrive.drivers.autopilot import TAILGATE_GAP, TAILGATE_TIME_GAP, Autopilot
from citydrive.drivers.following import following_speed
from citydrive.drivers.misbehaviour import Misbehaviour, parse_knob
from citydrive.drivers.script import ScriptFileError, ScriptSource
from citydrive.lesson.catalogue import find_lesson
from citydrive.lesson.log import read_log
from citydrive.lesson.loop import run_lesson
from citydrive.physics import VehicleState
from citydrive.world import RoadGeometry
from citydrive.world.route_path import RoutePath, path_turn_radius
from citydrive.world.snapshot import NearbyVehicle


def test_script_holds_each_entry_until_the_next():
    script = ScriptSource(
        [
            {"t": 0, "clutch": 1.0, "gear": 1},
            {"t": 1.0, "throttle": 0.5, "indicator": "left"},
            {"t": 2.0, "brake": 1.0, "throttle": 0.0},
        ]
    )
    state = VehicleState()
    first = script.next_controls(0.0, state, None)
    assert first.clutch == 1.0 and first.gear_request == 1
    assert script.next_controls(0.5, state, None).gear_request is None
    held = script.next_controls(1.5, state, None)
    assert (held.throttle, held.indicator, held.clutch) == (0.5, "left", 1.0)
    last = script.next_controls(2.0, state, None)
    assert (last.brake, last.throttle, last.indicator) == (1.0, 0.0, "left")


@pytest.mark.parametrize(
    ("entries", "message"),
    [
        ([], "non-empty list"),
        ([{"t": 1}, {"t": 0.5}], "key 't'"),
        ([{"t": 0, "throttle": 2.0}], "throttle"),
        ([{"t": 0, "wings": 1}], "key 'wings'"),
        ([{"t": 0, "indicator": "up"}], "key 'indicator'"),
    ],
)
def test_bad_scripts_are_clear_errors(entries, message):
    with pytest.raises(ScriptFileError, match=message):
        ScriptSource(entries, "drive.yaml")


def test_knobs_parse_with_place():
    assert parse_knob("speeding=25@edge=J5_J6") == Misbehaviour("speeding", 25.0, None, "J5_J6")
    assert parse_knob("harsh_brake@t=40") == Misbehaviour("harsh_brake", None, 40.0, None)
    knob = parse_knob("harsh_brake@t=40")
    assert knob.active(40.5, None) and not knob.active(42.0, None)
    assert parse_knob("run_red").active(0.0, "anything")
    for bad in ("fly", "speeding=fast", "run_red@x=1"):
        with pytest.raises(ValueError, match="misbehave"):
            parse_knob(bad)


def test_speeding_knob_drives_over_the_limit_only_where_placed(tmp_path):
    spec = find_lesson("first-drive").with_overrides(
        duration=120.0, misbehave=("speeding=20@edge=J1_J2",)
    )
    run_lesson(spec, tmp_path)
    ticks = read_log(tmp_path).ticks
    excess = {}
    for tick in ticks:
        if tick["limit"] and tick["edge"] and not tick["edge"].startswith(":"):
            excess[tick["edge"]] = max(
                excess.get(tick["edge"], -99.0), (tick["speed"] - tick["limit"]) * 3.6
            )
    assert excess["J1_J2"] > 12.0
    assert all(value < 3.0 for edge, value in excess.items() if edge != "J1_J2")


# --- knob fixes found by demonstrating each knob on the network zoo ----------------------

NET_FILE = Path(__file__).resolve().parents[2] / "networks/artificial-city/artificial-city.net.xml"
ROUTE = ("J4_J1", "J1_J2", "J2_J5", "J5_J4", "J4_J3")


@pytest.fixture(scope="module")
def route_path():
    car = load_car("civic")
    return car, RoutePath(RoadGeometry.load(NET_FILE), ROUTE, path_turn_radius(car))


def pose_at(path: RoutePath, edge: str, from_end: float, rear: float = 1.2) -> VehicleState:
    """The car on `path`, its rear axle (`rear` [m] behind its centre) `from_end` [m]
    before the end of `edge`, at 12 m/s in third."""
    last = max(i for i, place in enumerate(path.places) if place == edge)
    index = int(np.searchsorted(path.distance, path.distance[last] - from_end))
    (x0, y0), (x1, y1) = path.points[index], path.points[index + 1]
    heading = math.atan2(y1 - y0, x1 - x0)
    return VehicleState(x=x0 + rear * math.cos(heading), y=y0 + rear * math.sin(heading),
                        heading=heading, speed=12.0, gear=3)  # fmt: skip


def test_harsh_braking_leaves_the_car_in_first_gear_to_move_off(route_path):
    # Braking fully with the clutch in, the knob once asked for no gear: at rest the car was
    # still in third and stalled moving off.
    car, path = route_path
    pilot = Autopilot(car, path, misbehaviours=(parse_knob("harsh_brake@t=5"),))
    slow = dataclasses.replace(pose_at(path, "J1_J2", 100.0), speed=1.0)
    controls = pilot.next_controls(5.0, slow, None)
    assert (controls.brake, controls.clutch, controls.gear_request) == (1.0, 1.0, 1)


@pytest.mark.parametrize("knob", ["wrong_way", "off_road", "drift"])
def test_a_sideways_knob_is_given_up_before_the_junction_at_the_end_of_its_edge(route_path, knob):
    car, path = route_path
    pilot = Autopilot(car, path, misbehaviours=(parse_knob(f"{knob}@edge=J1_J2"),))
    pilot.next_controls(5.0, pose_at(path, "J1_J2", 150.0), None)
    assert knob in pilot._active
    pilot.next_controls(5.1, pose_at(path, "J1_J2", 20.0), None)
    assert knob not in pilot._active, "no room left to come back before the junction"
    pilot.next_controls(5.2, pose_at(path, "J1_J2", 150.0), None)
    assert knob not in pilot._active, "given up for the rest of the visit"


def test_driving_the_wrong_way_gives_way_to_oncoming_traffic(route_path):
    car, path = route_path
    pilot = Autopilot(car, path, misbehaviours=(parse_knob("wrong_way@edge=J1_J2"),))
    state = pose_at(path, "J1_J2", 150.0)
    ahead = 60.0  # at 12 + 14 m/s: they would meet in 2.3 s
    oncoming = NearbyVehicle(
        "bg1", state.x + ahead * math.cos(state.heading), state.y + ahead * math.sin(state.heading),
        state.heading + math.pi, 14.0, 4.5, 1.8, 0,
    )  # fmt: skip
    snapshot = SimpleNamespace(
        ego=state, nearby=(oncoming,), lane_width=3.2, leader=None, next_stop=None,
        in_junction=False, edge_id="J1_J2", speed_limit=13.89, signals={}, junction_foes=(),
    )  # fmt: skip
    pilot.next_controls(5.0, state, snapshot)
    assert "wrong_way" not in pilot._active, "not over yet: it waits"
    assert pilot.memory.offset_given_up is None
    pilot._offset = 3.2  # over on the other side
    pilot.next_controls(5.1, state, snapshot)
    assert pilot.memory.offset_given_up == "J1_J2", "back to its lane, and stays there"


def test_tailgating_keeps_well_under_a_second_behind():
    # Counted from where the pedals' lag carries the car, the braking room kept a tailgater
    # about 0.9 s behind a slower car, not the knob's 0.4 s.
    leader = SimpleNamespace(gap=1.5 + 0.6 * 8.33, speed=8.33)  # 0.78 s behind at 8.33 m/s
    tailgating = following_speed(8.33, leader, TAILGATE_TIME_GAP, TAILGATE_GAP, TAILGATE_TIME_GAP)
    assert tailgating > 8.33, "still closing up"
    with_the_lag = following_speed(8.33, leader, TAILGATE_TIME_GAP, TAILGATE_GAP)
    assert with_the_lag == pytest.approx(8.33), "comes no closer"
