"""The careful autopilot on networks we did not draw: three zoo networks (a netgenerate grid
with a turnaround at every junction, a grid with sidewalks and bike lanes, roundabouts),
one seed each, a short route in traffic. Each lesson must end at the end of its route with
no error and no fault."""

from __future__ import annotations

import json

import pytest

from citydrive.city.zoo import ZOO, build_network
from citydrive.lesson.log import read_log
from citydrive.lesson.loop import run_lesson
from citydrive.lesson.spec import spot_lesson

SMALL_ZOO = ("grid-turnarounds", "sidewalks-bikelanes", "roundabouts")
ROUTE_LENGTH = 1200.0
"""[m]"""


@pytest.mark.parametrize("name", SMALL_ZOO)
def test_the_careful_autopilot_drives_a_zoo_network_without_a_fault(name, tmp_path):
    recipe = next(r for r in ZOO if r.name == name)
    net = build_network(recipe, tmp_path / "networks")
    out = tmp_path / "lesson"
    outcome = run_lesson(spot_lesson(net, ROUTE_LENGTH, seed=1), out)
    assert outcome.completed, outcome.reason
    assert outcome.reason == "reached the end of the route"
    violations = json.loads((out / "violations.json").read_text())["violations"]
    assert violations == [], [(v["rule"], v["t_start"], v["message"]) for v in violations]
    record = read_log(out)
    assert record.end["completed"] is True
    last = record.ticks[-1]
    assert abs(last["speed"]) < 0.5, "stopped at the end of the route"
    assert last["lane"] is not None and not last["lane"].startswith(":"), "clear of the junction"


def test_the_seed_draws_the_route_and_the_background_traffic(tmp_path):
    """`--seed` on a network lesson changes the traffic too; the header records both seeds."""
    from citydrive.cli.main import main

    net = build_network(next(r for r in ZOO if r.name == "grid-turnarounds"), tmp_path / "net")
    routes = {}
    for seed in (1, 2):
        out = tmp_path / f"s{seed}"
        command = ["lesson", "run", "--network", str(net), "--route-km", "0.6", "--headless"]
        assert main([*command, "--seed", str(seed), "--no-history", "--out", str(out)]) == 0
        header = read_log(out).header
        assert header["lesson"]["seed"] == seed
        assert header["lesson"]["traffic"]["seed"] == seed
        routes[seed] = json.loads((out / "lesson.json").read_text())["route_edges"]
    assert routes[1] != routes[2], "another seed draws another route"


def test_a_u_turn_the_lesson_asks_for_is_made_at_walking_speed_with_the_indicator(tmp_path):
    """Round at junction B1 of the netgenerate grid: left indicator from before the line
    until the car is round, no faster than a brisk walk, no fault, route completed."""
    from dataclasses import replace

    from citydrive.world.turnaround import SPEED

    net = build_network(next(r for r in ZOO if r.name == "grid-turnarounds"), tmp_path / "net")
    edges = ("A0A1", "A1B1", "B1A1", "A1A2", "A2A3")
    spec = replace(spot_lesson(net, 0.0, seed=1), route_edges=edges, route_length=None)
    out = tmp_path / "lesson"
    outcome = run_lesson(spec, out)
    assert outcome.completed, outcome.reason
    violations = json.loads((out / "violations.json").read_text())["violations"]
    assert violations == [], [(v["rule"], v["t_start"], v["message"]) for v in violations]
    ticks = read_log(out).ticks
    turning = [t for t in ticks if (t["lane"] or "").startswith(":B1_")]
    assert len(turning) > 50, "several seconds round the junction"
    assert all(t["indicator"] == "left" for t in turning)
    sweeping = [t["speed"] for t in turning if abs(t["steer"]) > 0.5]
    assert len(sweeping) > 30 and max(sweeping) < SPEED + 0.5, "round at near full lock"
    before = [t for t in ticks if t["lane"] == "A1B1_0" and t["lane_pos"] > 100.0]
    assert before and before[-1]["indicator"] == "left"
    assert any(t["lane"] == "B1A1_0" for t in ticks), "back along the street it came by"
