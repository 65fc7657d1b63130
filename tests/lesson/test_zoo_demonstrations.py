"""Placing the misbehaviour knobs from a careful lesson's log: hand-made logs for what each
place needs, and on real SUMO a careful lesson on a zoo network whose places give exactly
their fault."""

from __future__ import annotations

import json
from types import SimpleNamespace

import numpy as np
import pytest

from citydrive.city.zoo import ZOO, build_network
from citydrive.lesson.careful_run import CarefulRun, longest
from citydrive.lesson.loop import run_lesson
from citydrive.lesson.spec import spot_lesson
from citydrive.lesson.zoo_demonstrations import (
    FINDERS,
    KNOB_RULES,
    SETTLE,
    NoPlace,
    plan_demonstration,
)
from citydrive.world import RoadGeometry
from citydrive.world.set_pieces import SlowCar

ROUTE = ("A", "B", "C", "D")


def tick(t, edge, speed=10.0, stop=None, leader=None, lane=None, events=(), **more):
    """One logged tick of the careful run."""
    record = {
        "t": round(t, 1), "edge": edge, "lane": lane or (f"{edge}_0" if edge else None),
        "speed": speed, "limit": 13.89, "stop": stop, "leader_gap": leader,
        "indicator": "off", "gear": 3, "lane_pos": 0.0, "events": list(events),
    }  # fmt: skip
    return record | more


def drive(*legs):
    """Ticks for legs of (edge, seconds, tick fields): 10 a second, one after the other."""
    ticks, t = [], 0.0
    for edge, seconds, fields in legs:
        for _ in range(round(seconds * 10)):
            t += 0.1
            ticks.append(tick(t, edge, **fields))
    return ticks


GEOMETRY = SimpleNamespace(
    edge_length=lambda edge: 200.0,
    edge_lanes=lambda edge: (f"{edge}_0",),
    start_lane=lambda edge: f"{edge}_0",
    lane_shape=lambda lane: np.array([[0.0, 0.0], [100.0, 1.0], [200.0, 0.0]]),
)
"""Every edge 200 m long, nearly straight, one lane."""


def test_a_careful_run_is_read_as_visits_of_places():
    legs = [("A", 12, {}), ("J1", 1, {}), (None, 0.1, {}), ("J1", 1, {}), ("B", 12, {})]
    run = CarefulRun(ROUTE, drive(*legs, ("J2", 0.1, {})))
    assert [v.place for v in run.visits] == ["A", "J1", "B", "J2"], "off the road is left out"
    assert run.visits[2].along == pytest.approx(10.0 * 14.2), "driven up to its first tick"
    assert [v.place for _, v in run.single()] == ["J1", "B", "J2"], "not the route's first edge"
    assert [v.place for _, v in run.single(edges_only=True)] == ["B"]
    assert longest([True, True, False, True]) == pytest.approx(0.2)


def test_the_exit_of_a_junction_is_found_on_the_tick_after_it():
    exit_ = {"type": "junction_exit", "junction": "J1", "direction": "r"}
    ticks = drive(("A", 11, {}), ("J1", 1, {}))
    ticks[-10]["events"].append({"type": "junction_entry", "junction": "J1", "link_state": "M"})
    ticks += [tick(12.1, "B", events=[exit_]), tick(12.2, "B")]
    junction, entry, found = CarefulRun(ROUTE, ticks).junction_after(0)
    assert junction.place == "J1" and entry["link_state"] == "M" and found == exit_


def red_light_run(first_state: str) -> CarefulRun:
    """On B, the stop line in sight from the start in `first_state`, then red, standing."""
    approach = [
        ("A", 12, {}),
        ("B", 3, {"stop": [60.0, first_state]}),
        ("B", 4, {"stop": [30.0, "r"]}),
    ]
    approach += [("B", 5, {"speed": 0.0, "stop": [1.5, "r"]}), ("J2", 1, {}), ("C", 10, {})]
    return CarefulRun(ROUTE, drive(*approach))


def test_run_red_goes_where_the_car_stood_at_a_red_it_saw_coming():
    demo = plan_demonstration("run_red", red_light_run("r"), GEOMETRY)
    assert (demo.knob, demo.rule, demo.place) == ("run_red@edge=B", "red_light", "B")
    assert demo.until == pytest.approx(24.0 + SETTLE)
    with pytest.raises(NoPlace, match="no edge driven once where the car stood at a red"):
        plan_demonstration("run_red", red_light_run("G"), GEOMETRY)  # it may come on green


def test_a_demonstration_ends_before_the_careful_runs_own_first_fault():
    run = CarefulRun(ROUTE, red_light_run("r").ticks, faults=[50.0])
    assert plan_demonstration("run_red", run, GEOMETRY).until == pytest.approx(45.0)
    early = CarefulRun(ROUTE, red_light_run("r").ticks, faults=[20.0])
    with pytest.raises(NoPlace):
        plan_demonstration("run_red", early, GEOMETRY)


def test_stop_signs_and_standing_in_a_queue():
    stop = drive(
        ("A", 12, {}), ("B", 6, {"stop": [20.0, "s"]}), ("B", 3, {"speed": 0.0, "stop": [1.0, "s"]})
    )
    stop += drive(("J2", 1, {}), ("C", 5, {}))
    run = CarefulRun(ROUTE, [{**t, "t": round(0.1 * (i + 1), 1)} for i, t in enumerate(stop)])
    assert plan_demonstration("roll_stop", run, GEOMETRY).knob == "roll_stop@edge=B"
    assert plan_demonstration("stall", run, GEOMETRY).knob == "stall@edge=B"
    queue = drive(
        ("A", 12, {}), ("B", 5, {"speed": 0.0, "leader": 6.0}), ("B", 9, {}), ("C", 5, {})
    )
    assert plan_demonstration("stall", CarefulRun(ROUTE, queue), GEOMETRY).place == "B"
    with pytest.raises(NoPlace, match="stop sign"):
        plan_demonstration("roll_stop", CarefulRun(ROUTE, queue), GEOMETRY)


def test_speeding_needs_an_edge_driven_at_the_limit_and_tailgating_a_slow_car():
    cruise = CarefulRun(ROUTE, drive(("A", 12, {}), ("B", 14, {"speed": 13.89}), ("C", 5, {})))
    demo = plan_demonstration("speeding", cruise, GEOMETRY)
    assert demo.knob == "speeding=20@edge=B" and demo.rule == "speeding"
    tailgate = plan_demonstration("tailgate", cruise, GEOMETRY)
    assert tailgate.set_pieces == (SlowCar("B", speed=round(0.6 * 13.89, 2), ahead=20.0),)
    slow = CarefulRun(ROUTE, drive(("A", 12, {}), ("B", 14, {"speed": 9.0}), ("C", 5, {})))
    with pytest.raises(NoPlace, match="at its limit"):
        plan_demonstration("speeding", slow, GEOMETRY)
    behind = CarefulRun(ROUTE, drive(("A", 12, {}), ("B", 14, {"leader": 30.0}), ("C", 5, {})))
    with pytest.raises(NoPlace):
        plan_demonstration("tailgate", behind, GEOMETRY)  # not without a clear road


SMALL = ("hesitate", "stop_in_junction", "harsh_brake", "no_indicator")


def test_the_places_on_a_zoo_network_give_exactly_their_fault(tmp_path):
    assert set(FINDERS) == set(KNOB_RULES)
    net = build_network(next(r for r in ZOO if r.name == "grid-turnarounds"), tmp_path / "nets")
    run_lesson(spot_lesson(net, 2000.0, seed=1), tmp_path / "careful")
    careful = CarefulRun.read(tmp_path / "careful")
    geometry = RoadGeometry.load(net)
    for knob in SMALL:
        demo = plan_demonstration(knob, careful, geometry)
        out = tmp_path / knob
        run_lesson(demo.lesson_spec(net, 2000.0, seed=1), out)
        found = json.loads((out / "violations.json").read_text())["violations"]
        assert [v["rule"] for v in found] == [demo.rule], (demo.knob, found)
