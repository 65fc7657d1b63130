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
