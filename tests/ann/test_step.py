"""The formulation of the ANN engine's step (`surrogate.step`): its closed-form rules agree
with the reference, and its outputs and discrete rules give back the reference's step; its
training data (`step_data`)."""

from __future__ import annotations

import numpy as np
import pytest

from citydrive.ann.surrogate.driver import RandomDrivers
from citydrive.ann.surrogate.step import (
    FEATURE_NAMES,
    LOCK_SLIP,
    LOCKED,
    SLIPPING,
    STEP,
    clutch_holds,
    phase_of,
    step_end,
    step_start,
    targets,
    torque_slope,
)
from citydrive.ann.surrogate.step_data import (
    REGIMES,
    balanced_sample,
    car_variant,
    plausible,
    record_fleet,
)
from citydrive.ann.surrogate.tables import FleetTables, OneCarTables
from citydrive.cars import load_car, load_cars
from citydrive.physics import PhysicsEngine, VehicleBatch
from citydrive.physics.mathops import ArrayMath, ScalarMath
from citydrive.physics.powertrain import engine_torque
from citydrive.physics.types import KEEP_GEAR, Controls, VehicleState

CARS = load_cars()


@pytest.mark.parametrize("gearbox", ["manual", "automatic"])
def test_the_reference_step_comes_back_from_its_targets(gearbox):
    """On random drives: gear and shift timer are the reference's, and the targets put
    through `step_end` give the reference's speed, engine speed and running flag (the clutch
    lock only moves an engine that the reference left within `LOCK_SLIP` of the driveline;
    the coasting rule never clips the reference); a clutch the reference kept locked passes
    the capacity rule."""
    automatic = gearbox == "automatic"
    rng = np.random.default_rng(2)
    fleet = [CARS[i % len(CARS)] for i in range(36)]
    engine = PhysicsEngine(fleet, gearbox=gearbox)
    tables = FleetTables(fleet, automatic)
    drivers = RandomDrivers(engine.params, automatic, rng)
    states = VehicleBatch.from_states([engine.initial_state() for _ in fleet])
    for step in range(500):
        controls = drivers.controls(step * STEP, states)
        new = engine.step_batch(states, controls, STEP)
        start = step_start(
            engine.params, tables, states, controls, controls.gear_request, automatic, ArrayMath
        )
        np.testing.assert_array_equal(start.gear, new.gear)
        np.testing.assert_allclose(start.shift_remaining, new.shift_remaining, atol=1e-12)
        acceleration, engine_change, _ = targets(start, new.speed, new.engine_speed, ArrayMath)
        phase = phase_of(start, ArrayMath)
        along = start.sign * new.speed
        kept = np.abs(new.engine_speed - along * start.rho) <= LOCK_SLIP
        phase = np.where((phase == LOCKED) & ~kept, SLIPPING, phase)
        speed, engine_speed, running = step_end(
            engine.params, start, phase, acceleration, engine_change, ArrayMath
        )
        np.testing.assert_allclose(speed, new.speed, atol=1e-9)
        np.testing.assert_allclose(engine_speed, new.engine_speed, atol=LOCK_SLIP + 1e-9)
        np.testing.assert_array_equal(running, new.engine_running)
        holds = clutch_holds(start, acceleration, ArrayMath)
        assert np.all(holds[phase == LOCKED])
        states = new


def test_one_car_and_a_batch_see_the_same_inputs():
    car = load_car("megane")
    one = OneCarTables(car, automatic=False)
    many = FleetTables([car, car], automatic=False)
    state = VehicleState(speed=8.0, gear=2, engine_speed=260.0, acceleration=1.0)
    control = Controls(throttle=0.6, clutch=0.2)
    single = step_start(one.params, one, state, control, KEEP_GEAR, False, ScalarMath)
    batch = step_start(
        many.params,
        many,
        VehicleBatch.from_states([state, state]),
        _batch([control, control]),
        np.full(2, KEEP_GEAR),
        False,
        ArrayMath,
    )
    for value, values in zip(single.inputs, batch.inputs, strict=True):
        assert np.broadcast_to(values, (2,)) == pytest.approx([value, value], rel=1e-12)
    np.testing.assert_allclose(many.constant_inputs(np.array([2, 2]))[0], one.constants[2])


def _batch(controls):
    from citydrive.physics.types import ControlsBatch

    return ControlsBatch.from_controls(controls)


@pytest.mark.parametrize("throttle", [0.0, 0.3, 1.0])
def test_the_torque_slope_is_the_torque_curve_s(throttle):
    p = OneCarTables(load_car("civic"), automatic=False).params
    for w in np.linspace(0.5 * p.idle_speed, p.redline_speed - 1.0, 40):
        h = 1e-4
        numeric = (
            engine_torque(p, w + h, throttle, True, ScalarMath)
            - engine_torque(p, w - h, throttle, True, ScalarMath)
        ) / (2 * h)
        assert torque_slope(p, w, throttle, True, ScalarMath) == pytest.approx(
            numeric, rel=1e-4, abs=1e-4
        ), w


def test_recorded_steps_hold_every_step_and_are_finite():
    data = record_fleet(CARS, automatic=False, steps=120, rng=np.random.default_rng(3))
    assert len(data) == 120 * len(CARS)
    assert data.inputs.shape == (len(data), len(FEATURE_NAMES))
    assert np.all(np.isfinite(data.inputs)) and np.all(np.isfinite(data.targets))
    assert data.censored.any() and not data.censored.all()


def test_variants_are_plausible_and_seeded():
    first = [car_variant(car, np.random.default_rng(7)) for car in CARS]
    second = [car_variant(car, np.random.default_rng(7)) for car in CARS]
    assert first == second
    assert all(plausible(v) for v in first)
    assert any(v.mass != c.mass for v, c in zip(first, CARS, strict=True))


def test_the_balanced_sample_takes_every_kind_of_step_without_repeats():
    data = record_fleet(CARS, automatic=False, steps=200, rng=np.random.default_rng(3))
    chosen = balanced_sample(data.regime, 300, np.random.default_rng(0))
    assert len(set(chosen.tolist())) == len(chosen) <= len(data)
    assert abs(len(chosen) - 300) <= len(REGIMES)
    present = set(np.unique(data.regime).tolist())
    assert set(np.unique(data.regime[chosen]).tolist()) == present
