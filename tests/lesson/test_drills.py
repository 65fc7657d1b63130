"""Drills an instructor asks for during a lesson: where `plan_drill` puts them (real network,
hand-made snapshots), and on real SUMO a lesson that gets a broken-down car (passed), a
refused amber, an amber at J11, a car with priority at J5 and a refused breakdown, all in
its log, driven without a fault."""

from __future__ import annotations

import itertools
import json
from pathlib import Path
from types import SimpleNamespace

import pytest

from citydrive.lesson.catalogue import find_lesson
from citydrive.lesson.control import DrillRequest, LessonControl
from citydrive.lesson.drills import (
    AMBER_TIME_TO_LINE,
    BREAKDOWN_AHEAD,
    BREAKDOWN_START_MARGIN,
    PRIORITY_ARRIVAL,
    PRIORITY_TRIGGER,
    DrillUnavailable,
    plan_drill,
)
from citydrive.lesson.log import read_log
from citydrive.lesson.loop import run_lesson
from citydrive.server.console import parse_input
from citydrive.server.protocol import LineError, parse_client_line
from citydrive.world import RoadGeometry
from citydrive.world.set_pieces import AmberOnApproach, PriorityCar, StoppedCar

NET_FILE = Path(__file__).resolve().parents[2] / "networks/artificial-city/artificial-city.net.xml"
ROUTE = ("J17_J14", "J14_J11", "J11_J6", "J6_J5", "J5_J10", "J10_J11")


@pytest.fixture(scope="module")
def geometry():
    return RoadGeometry.load(NET_FILE)


def _snapshot(edge="J5_J10", lane_pos=20.0, lane=None, in_junction=False, signal=None, stop=None):
    lane = lane if lane is not None else f"{edge}_0"
    return SimpleNamespace(
        ego=SimpleNamespace(speed=10.0),
        edge_id=edge,
        lane_id=lane,
        lane_pos=lane_pos,
        in_junction=in_junction,
        next_signal=signal,
        next_stop=stop,
    )


def _give_way(distance=100.0, state="m", junction="J5"):
    return SimpleNamespace(distance=distance, link_state=state, junction_id=junction)


def _signal(distance, state="G"):
    return SimpleNamespace(tls_id="J10", link_index=2, distance=distance, state=state)


def test_amber_goes_to_the_next_green_light_on_the_route(geometry):
    piece = plan_drill("amber", _snapshot(signal=_signal(120.0)), geometry, ROUTE)
    assert piece == AmberOnApproach("J10", AMBER_TIME_TO_LINE)
    far_red = plan_drill("amber", _snapshot(signal=_signal(220.0, "r")), geometry, ROUTE)
    assert far_red.junction == "J10", "far off, the drill holds the light green first"


@pytest.mark.parametrize(
    ("snapshot", "why"),
    [
        (_snapshot(), "no traffic light"),
        (_snapshot(signal=_signal(400.0)), "no traffic light"),
        (_snapshot(signal=_signal(80.0, "r")), "not green"),
        (
            _snapshot(signal=SimpleNamespace(tls_id="J11", link_index=7, distance=90, state="G")),
            "never shows amber",
        ),
    ],
)
def test_amber_is_refused_without_a_green_light_near(geometry, snapshot, why):
    with pytest.raises(DrillUnavailable, match=why):
        plan_drill("amber", snapshot, geometry, ROUTE)


def test_a_breakdown_stands_ahead_on_a_road_with_one_lane_each_way(geometry):
    piece = plan_drill("breakdown", _snapshot("J17_J14"), geometry, ROUTE)
    assert piece == StoppedCar("J17_J14", 20.0 + BREAKDOWN_AHEAD, 0)
    near_end = plan_drill("breakdown", _snapshot("J17_J14", lane_pos=450.0), geometry, ROUTE)
    assert near_end == StoppedCar("J14_J11", BREAKDOWN_START_MARGIN, 0), "early on the next road"


def test_a_priority_car_comes_from_the_left_on_the_road_with_priority(geometry):
    snapshot = _snapshot("J6_J5", lane_pos=480.0, stop=_give_way())
    piece = plan_drill("priority", snapshot, geometry, ROUTE)
    assert piece == PriorityCar("J5", ("J10_J5", "J5_J2"), PRIORITY_TRIGGER, PRIORITY_ARRIVAL)


@pytest.mark.parametrize(
    ("kind", "snapshot", "why", "route"),
    [
        ("priority", _snapshot("J6_J5", stop=_give_way(state="M")), "has priority", ROUTE),
        ("priority", _snapshot("J6_J5", stop=_give_way(distance=20.0)), "ask 40-250 m", ROUTE),
        ("priority", _snapshot("J6_J5"), "has priority", ROUTE),
        ("breakdown", _snapshot("J11_J6"), "one lane each way", ("J11_J6",)),
        ("breakdown", _snapshot("J5_J10"), "one lane each way", ROUTE),
        ("breakdown", _snapshot(":J10_2", in_junction=True), "in a junction", ROUTE),
        ("breakdown", _snapshot("J9_J10"), "off the lesson route", ROUTE),
        ("meteor", _snapshot(), "unknown drill", ROUTE),
    ],
)
def test_a_drill_that_cannot_be_placed_says_why(geometry, kind, snapshot, why, route):
    with pytest.raises(DrillUnavailable, match=why):
        plan_drill(kind, snapshot, geometry, route)


def test_the_console_and_the_protocol_ask_for_drills():
    assert parse_input("/amber").cmd == "drill" and parse_input("/amber").kind == "amber"
    assert parse_input("/breakdown").kind == "breakdown"
    assert parse_input("/priority").kind == "priority"
    command = parse_client_line(b'{"cmd": "drill", "kind": "breakdown"}')
    assert (command.cmd, command.kind) == ("drill", "breakdown")
    with pytest.raises(LineError, match="kind"):
        parse_client_line(b'{"cmd": "drill", "kind": "meteor"}')


class _Instructor:
    """Asks for a breakdown at 30 s (on J17_J14: one lane each way), an amber at 31 s (too
    far from a light) and 230 m before J11, a car with priority 130 m before J5, and a
    breakdown on Centre Avenue (two lanes each way: not a road for it)."""

    def __init__(self, control: LessonControl):
        self.control = control
        self.asked: set[str] = set()

    def lesson_started(self, info):
        pass

    def lesson_paused(self, t, paused_by):
        pass

    def lesson_ended(self, outcome):
        pass

    def _once(self, key: str, kind: str) -> None:
        if key not in self.asked:
            self.asked.add(key)
            self.control.request_drill(DrillRequest(kind, "examiner"))

    def lesson_tick(self, tick):
        snapshot, stop = tick.snapshot, tick.snapshot.next_stop
        timed = {30.0: "breakdown", 31.0: "amber"}
        if tick.t in timed:
            self._once(str(tick.t), timed[tick.t])
        if snapshot.edge_id == "J14_J11" and stop and stop.distance < 230:
            self._once("J11", "amber")
        if snapshot.edge_id == "J6_J5" and stop and stop.distance < 130:
            self._once("J5", "priority")
        if snapshot.edge_id == "J5_J10" and snapshot.lane_pos > 20.0:
            self._once("J5_J10", "breakdown")


def test_drills_asked_during_a_lesson_are_placed_logged_and_driven(tmp_path):
    control = LessonControl()
    spec = find_lesson("signals-and-stops").with_overrides(traffic_vph=0.0)
    run_lesson(spec, tmp_path, listeners=[_Instructor(control)], control=control)
    ticks = read_log(tmp_path).ticks
    drills = [(t["t"], e) for t in ticks for e in t["events"] if e["type"] == "drill"]
    notes = [e["text"] for t in ticks for e in t["events"] if e["type"] == "note"]
    assert [(e["kind"], e["placed"]) for _, e in drills] == [
        ("breakdown", True),
        ("amber", False),
        ("amber", True),
        ("priority", True),
        ("breakdown", False),
    ]
    assert all(e["from"] == "examiner" for _, e in drills)
    assert "no traffic light" in drills[1][1]["why"] and "one lane each way" in drills[4][1]["why"]
    assert any(n.startswith("drill amber not placed") and "(asked by examiner)" in n for n in notes)
    # the broken-down car on J17_J14 was passed on the other side of the road
    breakdown = drills[0][1]["set_piece"]
    assert breakdown["edge"] == "J17_J14"
    over = [t for t in ticks if t["lane"] == "J14_J17_0"]
    assert over and min(t["lane_pos"] for t in over) < 578.3 - breakdown["position_m"]
    # the amber came 3 s before the line, and the car stopped for it
    assert drills[2][1]["set_piece"]["junction"] == "J11"
    approach = [t for t in ticks if t["edge"] == "J14_J11" and t["stop"]]
    turns = [
        b for a, b in itertools.pairwise(approach) if (a["stop"][1], b["stop"][1]) == ("G", "y")
    ]
    onset = turns[-1]
    assert onset["stop"][0] == pytest.approx(AMBER_TIME_TO_LINE * onset["speed"], abs=3.0)
    assert min(t["speed"] for t in approach if t["t"] > onset["t"]) < 0.05
    # it gave way to the car with priority at J5
    assert drills[3][1]["set_piece"]["route"] == ["J10_J5", "J5_J2"]
    at_j5 = [t for t in ticks if t["edge"] == "J6_J5" and t["stop"] and t["stop"][0] < 5.0]
    assert min(t["speed"] for t in at_j5) < 0.05
    violations = json.loads((tmp_path / "violations.json").read_text())["violations"]
    assert violations == []
