"""Properties of the engines for any control input at any state (hypothesis)."""

from __future__ import annotations

import math

from engine_strategies import CONTROLS, vehicle_states
from hypothesis import given, settings
from hypothesis import strategies as st

from citydrive.cars import load_cars
from citydrive.physics import Controls, PaperEngine, PhysicsEngine, VehicleState
from citydrive.physics.params import DYNAMIC_ABOVE

CARS = load_cars()
ENGINES = [PhysicsEngine(car) for car in CARS] + [
    PhysicsEngine(car, gearbox="automatic") for car in CARS
]
ENGINES += [PaperEngine(car) for car in CARS]
DT = 0.1

states = vehicle_states()
controls = CONTROLS
engines = st.sampled_from(ENGINES)


@settings(max_examples=300, deadline=None)
@given(engines, states, controls)
def test_never_nan(engine, state, control):
    new = engine.step(state, control, DT)
    for value in (
        new.x,
        new.y,
        new.heading,
        new.speed,
        new.lateral_speed,
        new.yaw_rate,
        new.engine_speed,
    ):
        assert math.isfinite(value)
    assert new.engine_speed >= 0.0


@settings(max_examples=300, deadline=None)
@given(engines, states, controls)
def test_no_backward_creep_unless_in_reverse(engine, state, control):
    forward = VehicleState(
        **{**state.__dict__, "speed": abs(state.speed), "gear": max(state.gear, 0)}
    )
    control = Controls(**{**control.__dict__, "gear_request": None})
    assert engine.step(forward, control, DT).speed >= 0.0


@settings(max_examples=300, deadline=None)
@given(engines, states, controls)
def test_brakes_hold_a_standing_car(engine, state, control):
    standing = VehicleState(
        **{**state.__dict__, "speed": 0.0, "lateral_speed": 0.0, "yaw_rate": 0.0}
    )
    held = Controls(**{**control.__dict__, "brake": 1.0, "throttle": 0.0, "gear_request": None})
    assert engine.step(standing, held, DT).speed == 0.0


@settings(max_examples=300, deadline=None)
@given(states, controls, st.sampled_from(CARS))
def test_no_energy_gain_without_drive(state, control, car):
    """With the engine disconnected (neutral), nothing makes the car faster: the longitudinal
    speed grows by no more than the yaw turns sideways speed into it (r v_y, in the car's
    frame, at the larger yaw rate and side-slip of the step's start and end), and above the
    kinematic range the kinetic energy never grows."""
    engine = PhysicsEngine(car)
    free = VehicleState(**{**state.__dict__, "gear": 0})
    control = Controls(**{**control.__dict__, "gear_request": None})
    new = engine.step(free, control, DT)
    # the yaw the steering builds within the step turns side-slip into speed as well
    yaw = max(abs(free.yaw_rate), abs(new.yaw_rate))
    turned_in = DT * yaw * max(abs(free.lateral_speed), abs(new.lateral_speed))
    assert abs(new.speed) <= abs(free.speed) + turned_in + 1e-9
    if free.speed >= DYNAMIC_ABOVE and new.speed >= DYNAMIC_ABOVE:
        before = free.speed**2 + free.lateral_speed**2
        after = new.speed**2 + new.lateral_speed**2
        assert after <= before * (1 + 1e-6)
