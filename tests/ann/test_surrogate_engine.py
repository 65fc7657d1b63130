"""The ANN engine ("ann"): rollouts against the reference, batch against single steps, and
properties that must hold for any state and controls."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from citydrive.ann.surrogate.check import compare_acceleration
from citydrive.ann.surrogate.engine import AnnEngine
from citydrive.cars import load_car, load_cars
from citydrive.cli.main import main
from citydrive.lesson.engines import make_engine
from citydrive.physics import Controls, ControlsBatch, VehicleBatch, VehicleState
from citydrive.physics.types import KEEP_GEAR

CARS = load_cars()
ACCELERATION_TOLERANCE_PCT = 1.0
"""The goal: every 0-50/0-100/0-130 time within 1 % of PhysicsEngine's."""
DT = 0.1


@pytest.mark.parametrize("gearbox", ["manual", "automatic"])
@pytest.mark.parametrize("car", CARS, ids=lambda c: c.name)
def test_acceleration_times_within_one_percent_of_the_reference(car, gearbox):
    comparison = compare_acceleration(car, gearbox=gearbox)
    assert comparison.worst <= ACCELERATION_TOLERANCE_PCT, comparison


def test_make_engine_builds_the_ann_engine():
    engine = make_engine("ann", load_car("civic"), gearbox="automatic")
    assert isinstance(engine, AnnEngine)
    assert engine.name == "ann" and engine.car.name == "civic" and engine.cars == (engine.car,)
    assert engine.gearbox == "automatic"


def test_accel_command_runs_the_ann_engine(capsys):
    assert main(["accel", "--car", "civic", "--engine", "ann", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["engine"] == "ann" and out["car"] == "civic"
    physics = compare_acceleration(load_car("civic")).reference
    for key, value in out["times_s"].items():
        assert value == pytest.approx(physics[int(key)], rel=0.01)


def _random_batch(rng: np.random.Generator, size: int) -> tuple[VehicleBatch, ControlsBatch]:
    states = [
        VehicleState(
            heading=float(rng.uniform(-3, 3)),
            speed=float(rng.choice([0.0, rng.uniform(-5, 50)])),
            acceleration=float(rng.uniform(-8, 4)),
            engine_speed=float(rng.uniform(0, 750)),
            gear=int(rng.integers(-1, 6)),
            shift_remaining=float(rng.choice([0.0, 0.05, 0.2, 0.5])),
            engine_running=bool(rng.uniform() < 0.9),
        )
        for _ in range(size)
    ]
    controls = ControlsBatch(
        steer=rng.uniform(-1, 1, size),
        throttle=rng.uniform(0, 1, size) * (rng.uniform(size=size) < 0.7),
        brake=rng.uniform(0, 1, size) * (rng.uniform(size=size) < 0.3),
        clutch=np.where(rng.uniform(size=size) < 0.5, rng.uniform(0, 1, size), 0.0),
        gear_request=np.where(
            rng.uniform(size=size) < 0.2, rng.integers(-1, 6, size), KEEP_GEAR
        ).astype(np.int64),
    )
    return VehicleBatch.from_states(states), controls


def _control(controls: ControlsBatch, index: int) -> Controls:
    request = int(controls.gear_request[index])
    return Controls(
        steer=float(controls.steer[index]),
        throttle=float(controls.throttle[index]),
        brake=float(controls.brake[index]),
        clutch=float(controls.clutch[index]),
        gear_request=None if request == KEEP_GEAR else request,
    )


@pytest.mark.parametrize("gearbox", ["manual", "automatic"])
def test_batch_equals_single_steps(gearbox):
    rng = np.random.default_rng(4)
    size = 240
    fleet = [CARS[i % len(CARS)] for i in range(size)]
    states, controls = _random_batch(rng, size)
    batch = AnnEngine(fleet, gearbox=gearbox).step_batch(states, controls, DT)
    singles = {car.name: AnnEngine(car, gearbox=gearbox) for car in CARS}
    for index in range(size):
        single = singles[fleet[index].name].step(states.state(index), _control(controls, index), DT)
        together = batch.state(index)
        for name, value in single.__dict__.items():
            assert getattr(together, name) == pytest.approx(value, rel=1e-9, abs=1e-9), name


def test_a_step_of_several_ticks_is_those_ticks():
    engine = AnnEngine(load_car("focus"))
    state = engine.step(engine.initial_state(), Controls(clutch=1.0, gear_request=1), DT)
    go = Controls(throttle=0.5)
    twice = engine.step(engine.step(state, go, DT), go, DT)
    assert engine.step(state, go, 2 * DT) == twice
    with pytest.raises(ValueError, match=r"0\.1 s"):
        engine.step(state, go, 0.05)


ENGINES = [AnnEngine(car, gearbox=box) for car in CARS for box in ("manual", "automatic")]
states = st.builds(
    VehicleState,
    heading=st.floats(-math.pi, math.pi),
    speed=st.floats(-10.0, 55.0),
    lateral_speed=st.floats(-1.0, 1.0),
    yaw_rate=st.floats(-0.5, 0.5),
    acceleration=st.floats(-10.0, 5.0),
    engine_speed=st.floats(0.0, 800.0),
    gear=st.integers(-1, 5),
    shift_remaining=st.sampled_from([0.0, 0.05, 0.2]),
    engine_running=st.booleans(),
)
controls = st.builds(
    Controls,
    steer=st.floats(-1.0, 1.0),
    throttle=st.floats(0.0, 1.0),
    brake=st.floats(0.0, 1.0),
    clutch=st.floats(0.0, 1.0),
    gear_request=st.one_of(st.none(), st.integers(-1, 5)),
)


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
