"""The reference engine against magazine figures, and the `citydrive accel` command."""

from __future__ import annotations

import json

import pytest

from citydrive.cars import car_names, load_car, load_cars
from citydrive.cli.main import main
from citydrive.physics import PaperEngine, PhysicsEngine
from citydrive.physics.acceleration import acceleration_run

CIVIC_MAGAZINE_S = {50: 3.4, 100: 10.3, 130: 17.4}


def test_civic_within_3_percent_of_the_magazine():
    result = acceleration_run(PhysicsEngine(load_car("civic")))
    for target, magazine in CIVIC_MAGAZINE_S.items():
        assert result.times[target] == pytest.approx(magazine, rel=0.03), target


@pytest.mark.parametrize("engine_class", [PhysicsEngine, PaperEngine])
@pytest.mark.parametrize("car", load_cars(), ids=lambda c: c.name)
def test_every_car_reaches_130_without_stalling(car, engine_class):
    result = acceleration_run(engine_class(car))
    assert all(t is not None for t in result.times.values())
    assert all(s.engine_running for s in result.trace)
    assert 8.0 < result.times[100] < 16.0


def test_accel_json_has_the_documented_keys(capsys):
    assert main(["accel", "--car", "civic", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert set(out) >= {"car", "engine", "times_s", "reference_s", "deviation_pct"}
    assert out["car"] == "civic" and out["engine"] == "physics"
    assert set(out["times_s"]) == {"50", "100", "130"}
    assert out["reference_s"] == {"50": 3.4, "100": 10.3, "130": 17.4}
    expected = 100 * (out["times_s"]["100"] - 10.3) / 10.3
    assert out["deviation_pct"]["100"] == pytest.approx(expected, abs=0.1)


def test_accel_without_reference_prints_null(capsys):
    assert main(["accel", "--car", "megane", "--engine", "paper", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["reference_s"] is None and out["deviation_pct"] is None


def test_cars_command_lists_every_car(capsys):
    assert main(["cars", "--json"]) == 0
    rows = json.loads(capsys.readouterr().out)
    assert [r["name"] for r in rows] == car_names()
    civic = next(r for r in rows if r["name"] == "civic")
    assert civic["mass_kg"] == 1096 and civic["peak_torque_nm"] == 152
    assert main(["cars"]) == 0
    assert "Honda Civic" in capsys.readouterr().out


def test_unknown_car_is_a_clear_error(capsys):
    assert main(["accel", "--car", "trabant"]) == 2
    assert "trabant" in capsys.readouterr().err
