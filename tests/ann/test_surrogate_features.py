"""The closed-form parts around the ANN engine's network: shared gear rules, the inverse
used for training targets, the data, and a reproducible training run."""

from __future__ import annotations

import numpy as np
import pytest

from citydrive.ann.surrogate.data import balanced_sample, car_variant, drive_fleet, plausible
from citydrive.ann.surrogate.driver import RandomDrivers
from citydrive.ann.surrogate.features import FEATURE_NAMES, step_end, step_start, targets
from citydrive.ann.surrogate.train import SurrogateSettings, train_surrogate
from citydrive.cars import load_cars
from citydrive.physics import PhysicsEngine, VehicleBatch
from citydrive.physics.mathops import ArrayMath

CARS = load_cars()
DT = 0.1


@pytest.mark.parametrize("gearbox", ["manual", "automatic"])
def test_gears_shift_timer_and_targets_agree_with_the_reference(gearbox):
    """On random drives: the closed-form gear, shift timer and restart rules give the
    reference's, and `targets` inverts `step_end` exactly."""
    rng = np.random.default_rng(2)
    fleet = [CARS[i % len(CARS)] for i in range(48)]
    engine = PhysicsEngine(fleet, gearbox=gearbox)
    drivers = RandomDrivers(engine.params, gearbox == "automatic", rng)
    states = VehicleBatch.from_states([engine.initial_state() for _ in fleet])
    for step in range(600):
        controls = drivers.controls(step * DT, states)
        new = engine.step_batch(states, controls, DT)
        start = step_start(
            engine.params,
            states,
            controls,
            controls.gear_request,
            gearbox == "automatic",
            DT,
            ArrayMath,
        )
        np.testing.assert_array_equal(start.gear, new.gear)
        np.testing.assert_allclose(start.shift_remaining, new.shift_remaining, atol=1e-12)
        drive_dv, slip_change = targets(start, new.speed, new.engine_speed, ArrayMath)
        speed, engine_speed, running, _ = step_end(start, drive_dv, slip_change, ArrayMath)
        np.testing.assert_allclose(speed, new.speed, atol=1e-9)
        np.testing.assert_allclose(engine_speed, new.engine_speed, atol=1e-9)
        np.testing.assert_array_equal(running, new.engine_running)
        states = new


def test_variants_are_plausible_and_seeded():
    first = [car_variant(car, np.random.default_rng(7)) for car in CARS]
    second = [car_variant(car, np.random.default_rng(7)) for car in CARS]
    assert first == second
    assert all(plausible(v) for v in first)
    assert any(v.mass != c.mass for v, c in zip(first, CARS, strict=True))


def test_recorded_steps_are_finite_and_balanced():
    data = drive_fleet(CARS, False, 400, np.random.default_rng(3))
    assert data.inputs.shape[1] == len(FEATURE_NAMES)
    assert np.all(np.isfinite(data.inputs)) and np.all(np.isfinite(data.targets))
    chosen = balanced_sample(data.regime, 200, np.random.default_rng(0))
    assert len(set(chosen.tolist())) == len(chosen) <= len(data)


def test_training_is_reproducible_from_its_seed():
    tiny = SurrogateSettings(seed=5, fleet_size=12, steps=150, samples=300, epochs=3)
    first = train_surrogate(CARS[:2], tiny).model
    second = train_surrogate(CARS[:2], tiny).model
    np.testing.assert_array_equal(first.weights, second.weights)
    np.testing.assert_array_equal(first.input_min, second.input_min)
    assert first.info["cars"] == ["accent", "astra"]
    other = train_surrogate(CARS[:2], SurrogateSettings(**{**tiny.__dict__, "seed": 6})).model
    assert not np.array_equal(first.weights, other.weights)
