"""The network engine (`step_engine.NetworkEngine`), its weight file and its training."""

from __future__ import annotations

import argparse
import dataclasses
import json
import warnings

import numpy as np
import pytest

from citydrive.ann.surrogate.model import CarRangeWarning, SurrogateFileError
from citydrive.ann.surrogate.step_engine import NetworkEngine
from citydrive.ann.surrogate.step_model import (
    NET_NAMES,
    check_step_fingerprints,
    load_step_model,
    shipped_step_model,
)
from citydrive.ann.surrogate.step_train import StepSettings, train_step_model
from citydrive.cars import load_car, load_cars
from citydrive.cli import ann_command
from citydrive.physics.acceleration import acceleration_run
from citydrive.physics.types import Controls, ControlsBatch, VehicleBatch

TINY = StepSettings(
    fleet_size=6,
    steps=120,
    samples=300,
    hidden=3,
    locked_samples=300,
    locked_hidden=3,
    slipping_samples=300,
    slipping_hidden=3,
    epochs=2,
    scg_epochs=2,
)


@pytest.fixture(scope="module")
def tiny_model():
    return train_step_model(load_cars(), TINY)


def _drive(engine, steps=120):
    """A launch, a cruise and a stop: the states after each step."""
    state = engine.initial_state()
    states = []
    for step in range(steps):
        t = step * 0.1
        controls = Controls(
            throttle=0.7 if t < 8 else 0.0,
            clutch=max(0.0, 1.0 - t / 1.5) if t < 8 else 1.0,
            brake=0.5 if t >= 9 else 0.0,
            steer=0.1 if 4 < t < 6 else 0.0,
            gear_request=1 if step == 0 else None,
        )
        state = engine.step(state, controls, 0.1)
        states.append(state)
    return states


@pytest.mark.parametrize("gearbox", ["manual", "automatic"])
def test_one_car_and_a_batch_give_the_same_steps(gearbox):
    cars = load_cars()
    singles = [NetworkEngine(c, gearbox) for c in cars]
    fleet = NetworkEngine(cars, gearbox)
    states = [e.initial_state() for e in singles]
    for step in range(80):
        controls = Controls(
            throttle=0.8, clutch=max(0.0, 1.0 - step / 15), gear_request=1 if step == 0 else None
        )
        batch = fleet.step_batch(
            VehicleBatch.from_states(states), ControlsBatch.from_controls([controls] * 6), 0.1
        )
        states = [e.step(s, controls, 0.1) for e, s in zip(singles, states, strict=True)]
        for field in ("speed", "engine_speed", "x", "gear"):
            got = getattr(batch, field)
            wanted = [getattr(s, field) for s in states]
            np.testing.assert_allclose(got, wanted, rtol=1e-9, atol=1e-9, err_msg=field)


def _random_controls(rng: np.random.Generator, step: int, gearbox: str) -> Controls:
    """Seeded random pedals, steering and gear requests (a launch first)."""
    if step < 20:
        return Controls(throttle=0.6, clutch=max(0.0, 1.0 - step / 12), gear_request=1)
    gears = [-1, 0, 1, 2, 3, 4, 5] if gearbox == "manual" else [-1, 0, 1]
    return Controls(
        throttle=float(rng.uniform(0.0, 1.0)) * (rng.random() < 0.7),
        brake=float(rng.uniform(0.0, 1.0)) * (rng.random() < 0.2),
        clutch=float(rng.uniform(0.0, 1.0)) * (rng.random() < 0.3),
        steer=float(rng.uniform(-1.0, 1.0)),
        gear_request=int(rng.choice(gears)) if rng.random() < 0.05 else None,
    )


@pytest.mark.parametrize("gearbox", ["manual", "automatic"])
def test_the_float_step_is_the_batch_step_under_random_drivers(gearbox):
    """Every field of every step, through stalls, reverse, shifts and skids."""
    rng = np.random.default_rng(7)
    cars = load_cars()
    singles = [NetworkEngine(c, gearbox) for c in cars]
    fleet = NetworkEngine(cars, gearbox)
    states = [e.initial_state() for e in singles]
    phases = set()
    for step in range(400):
        controls = [_random_controls(rng, step, gearbox) for _ in cars]
        batch = fleet.step_batch(
            VehicleBatch.from_states(states), ControlsBatch.from_controls(controls), 0.1
        )
        states = [e.step(s, c, 0.1) for e, s, c in zip(singles, states, controls, strict=True)]
        for field in dataclasses.fields(states[0]):
            got = np.asarray(getattr(batch, field.name), dtype=float)
            wanted = np.array([getattr(s, field.name) for s in states], dtype=float)
            np.testing.assert_allclose(got, wanted, rtol=1e-9, atol=1e-9, err_msg=field.name)
        phases |= {(s.gear, s.engine_running, s.speed < 0.0) for s in states}
    if gearbox == "manual":  # an automatic's clutch opens before the engine stalls
        assert {running for _, running, _ in phases} == {True, False}  # a stall happened
    assert any(backwards for *_, backwards in phases)  # and reverse


def test_a_fleet_of_one_steps_as_a_batch():
    car = load_car("civic")
    single, fleet = NetworkEngine(car), NetworkEngine([car])
    state = single.initial_state()
    controls = Controls(throttle=0.5, gear_request=1)
    batch = fleet.step_batch(
        VehicleBatch.from_states([state]), ControlsBatch.from_controls([controls]), 0.1
    )
    assert batch.gear[0] == single.step(state, controls, 0.1).gear == 1
    with pytest.raises(ValueError, match="several cars"):
        fleet.step(state, controls, 0.1)
    with pytest.raises(ValueError, match="one car"):
        single.step_batch(
            VehicleBatch.from_states([state]), ControlsBatch.from_controls([controls]), 0.1
        )


def test_the_car_moves_off_cruises_and_stops():
    states = _drive(NetworkEngine(load_car("civic")))
    assert max(s.speed for s in states) > 5.0
    assert states[-1].speed == 0.0
    assert all(s.engine_running for s in states)


def test_without_the_network_the_engine_is_far_off():
    car = load_car("focus")
    times = acceleration_run(NetworkEngine(car)).times
    ablated = acceleration_run(NetworkEngine(car, ablate=True)).times
    assert times[100] is not None
    assert ablated[100] is None or abs(ablated[100] - times[100]) > 0.05 * times[100]


def test_a_car_outside_the_training_range_is_named():
    heavy = dataclasses.replace(load_car("civic"), name="heavy", mass=4000.0)
    with pytest.warns(CarRangeWarning, match="heavy.*mass"):
        engine = NetworkEngine(heavy)
    assert any("mass" in p for p in engine.range_problems["heavy"])


def test_shipped_cars_are_inside_the_range():
    with warnings.catch_warnings():
        warnings.simplefilter("error", CarRangeWarning)
        NetworkEngine(load_cars())


def test_the_weight_file_round_trips(tmp_path, tiny_model):
    path = tmp_path / "step.npz"
    tiny_model.save(path)
    again = load_step_model(path)
    assert tuple(again.nets) == NET_NAMES
    for name in NET_NAMES:
        np.testing.assert_array_equal(again.nets[name].weights, tiny_model.nets[name].weights)
        assert again.nets[name].output_mean == tiny_model.nets[name].output_mean
    assert again.info["settings"]["seed"] == TINY.seed


def test_a_damaged_weight_file_is_an_error(tmp_path):
    path = tmp_path / "step.npz"
    path.write_bytes(b"not a weight file")
    with pytest.raises(SurrogateFileError, match="not a readable"):
        load_step_model(path)


def test_training_is_reproducible_from_its_seed(tiny_model):
    again = train_step_model(load_cars(), TINY)
    for name in NET_NAMES:
        np.testing.assert_array_equal(again.nets[name].weights, tiny_model.nets[name].weights)
    record = tiny_model.info["nets"]["locked_acceleration"]
    assert {"lm_rms", "scg_rms", "linear_rms"} <= set(record)


def test_the_shipped_nets_beat_their_linear_start():
    for name, record in shipped_step_model().info["nets"].items():
        assert record["lm_rms"] < record["linear_rms"], name


def _run(argv):
    parser = argparse.ArgumentParser(prog="citydrive")
    commands = parser.add_subparsers(dest="command", required=True)
    ann_command.register(commands)
    args = parser.parse_args(argv)
    return args.run(args)


def test_the_command_trains_the_network_engine_from_its_seed(tmp_path, capsys):
    out = tmp_path / "step.npz"
    tiny = ["--fleet", "6", "--steps", "120", "--samples", "300", "--epochs", "2"]
    argv = ["ann", "train", "--engine", "ann-step", "--seed", "4", "--out", str(out), *tiny]
    assert _run([*argv, "--leave-out", "megane"]) == 0
    model = load_step_model(out)
    assert "megane" not in model.info["cars"] and model.info["settings"]["seed"] == 4
    assert "slipping_engine" in capsys.readouterr().err


def test_the_command_checks_the_network_engine_with_its_ablation(capsys):
    argv = ["ann", "check", "--engine", "ann-step", "--car", "civic", "--gearbox", "manual"]
    _run([*argv, "--json"])
    report = json.loads(capsys.readouterr().out)
    assert {"acceleration_worst_pct", "ablation_acceleration_worst_pct"} <= set(report)
    assert "replay_worst_speed_rms_m_s" in report
    ablated = report["ablation_acceleration_worst_pct"]
    assert ablated == "inf" or ablated > 5.0
    (row,) = report["acceleration"]
    assert row["car"] == "civic" and row["worst_pct"] < 5.0


def test_the_shipped_weights_match_this_physics_and_these_cars():
    assert check_step_fingerprints(shipped_step_model(), "step.npz") == []
