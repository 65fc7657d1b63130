"""The ANN engine ("ann", `step_engine.NetworkEngine`): one car against a batch, rollouts
against the reference, properties that must hold for any state and controls, and its
training."""

from __future__ import annotations

import dataclasses
import json
import math
import warnings

import numpy as np
import pytest
from conftest import TINY
from engine_strategies import CONTROLS, vehicle_states
from hypothesis import given, settings
from hypothesis import strategies as st

from citydrive.ann.surrogate.step_check import compare_acceleration
from citydrive.ann.surrogate.step_engine import NetworkEngine
from citydrive.ann.surrogate.step_model import NET_NAMES, CarRangeWarning
from citydrive.ann.surrogate.step_train import train_step_model
from citydrive.cars import load_car, load_cars
from citydrive.cli.main import main
from citydrive.lesson.engines import make_engine
from citydrive.physics.acceleration import acceleration_run
from citydrive.physics.types import Controls, ControlsBatch, VehicleBatch, VehicleState

CARS = load_cars()
ACCELERATION_TOLERANCE_PCT = 4.0
"""Every 0-50/0-100/0-130 time within this of PhysicsEngine's: a guard against a broken
engine (the shipped nets' worst is 3.2 %, an automatic's 0-50 launch; the ablation is 70 %
and more off). `citydrive ann check` holds the engine to its goal of 0.5 %."""
DT = 0.1


def test_make_engine_builds_the_ann_engine():
    engine = make_engine("ann", load_car("civic"), gearbox="automatic")
    assert isinstance(engine, NetworkEngine)
    assert engine.name == "ann" and engine.car.name == "civic" and engine.cars == (engine.car,)
    assert engine.gearbox == "automatic"


def test_the_retired_engine_name_is_refused():
    with pytest.raises(ValueError, match="expected one of physics, paper, ann, got 'ann-step'"):
        make_engine("ann-step", load_car("civic"))


@pytest.mark.parametrize("gearbox", ["manual", "automatic"])
@pytest.mark.parametrize("car", CARS, ids=lambda c: c.name)
def test_acceleration_times_stay_near_the_reference(car, gearbox):
    comparison = compare_acceleration(car, NetworkEngine(car, gearbox), gearbox)
    assert comparison.worst <= ACCELERATION_TOLERANCE_PCT, comparison


def test_accel_command_runs_the_ann_engine(capsys):
    assert main(["accel", "--car", "civic", "--engine", "ann", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["engine"] == "ann" and out["car"] == "civic"
    times = acceleration_run(NetworkEngine(load_car("civic"))).times
    for key, value in out["times_s"].items():
        assert value == pytest.approx(times[int(key)], abs=0.005)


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


def test_training_is_reproducible_from_its_seed(tiny_model):
    again = train_step_model(CARS, TINY)
    for name in NET_NAMES:
        np.testing.assert_array_equal(again.nets[name].weights, tiny_model.nets[name].weights)
    record = tiny_model.info["nets"]["locked_acceleration"]
    assert {"lm_rms", "scg_rms", "linear_rms"} <= set(record)
    other = train_step_model(CARS, dataclasses.replace(TINY, seed=TINY.seed + 1))
    assert not np.array_equal(other.nets["open_engine"].weights, again.nets["open_engine"].weights)


def test_a_step_of_several_ticks_is_those_ticks():
    engine = NetworkEngine(load_car("focus"))
    state = engine.step(engine.initial_state(), Controls(clutch=1.0, gear_request=1), DT)
    go = Controls(throttle=0.5)
    twice = engine.step(engine.step(state, go, DT), go, DT)
    assert engine.step(state, go, 2 * DT) == twice
    with pytest.raises(ValueError, match=r"0\.1 s"):
        engine.step(state, go, 0.05)


ENGINES = [NetworkEngine(car, gearbox=box) for car in CARS for box in ("manual", "automatic")]
states = vehicle_states(shift_remaining=(0.0, 0.05, 0.2))
controls = CONTROLS


@settings(max_examples=300, deadline=None)
@given(st.sampled_from(ENGINES), states, controls)
def test_never_nan(engine, state, control):
    new = engine.step(state, control, DT)
    for value in (new.x, new.y, new.heading, new.speed, new.lateral_speed, new.yaw_rate):
        assert math.isfinite(value)
    assert math.isfinite(new.engine_speed) and new.engine_speed >= 0.0


@settings(max_examples=300, deadline=None)
@given(st.sampled_from(ENGINES), states, controls)
def test_brakes_never_reverse_the_car(engine, state, control):
    forward = VehicleState(
        **{**state.__dict__, "speed": abs(state.speed), "gear": max(state.gear, 0)}
    )
    braking = Controls(
        **{**control.__dict__, "brake": max(control.brake, 0.2), "gear_request": None}
    )
    assert engine.step(forward, braking, DT).speed >= 0.0


@settings(max_examples=300, deadline=None)
@given(st.sampled_from(ENGINES), states, controls)
def test_brakes_hold_a_standing_car(engine, state, control):
    """Gear changes under way, ending within the step and done alike."""
    standing = VehicleState(
        **{**state.__dict__, "speed": 0.0, "lateral_speed": 0.0, "yaw_rate": 0.0}
    )
    held = Controls(**{**control.__dict__, "brake": 1.0, "throttle": 0.0, "gear_request": None})
    assert engine.step(standing, held, DT).speed == 0.0


@settings(max_examples=300, deadline=None)
@given(st.sampled_from(ENGINES), states, controls)
def test_no_backward_creep_unless_in_reverse(engine, state, control):
    forward = VehicleState(
        **{**state.__dict__, "speed": abs(state.speed), "gear": max(state.gear, 0)}
    )
    control = Controls(**{**control.__dict__, "gear_request": None})
    assert engine.step(forward, control, DT).speed >= 0.0
