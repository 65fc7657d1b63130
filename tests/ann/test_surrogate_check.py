"""Replaying recorded controls through both engines (the lesson-log check)."""

from __future__ import annotations

import math

import pytest

from citydrive.ann.surrogate.check import compare_replay, controls_from_ticks
from citydrive.cars import load_car
from citydrive.physics import Controls, PhysicsEngine


def test_gear_requests_appear_where_the_logged_gear_changes():
    ticks = [
        {"steer": 0.0, "throttle": 0.0, "brake": 0.3, "clutch": 1.0, "gear": 1},
        {"steer": 0.1, "throttle": 0.2, "brake": 0.0, "clutch": 0.5, "gear": 1},
        {"steer": 0.0, "throttle": 0.0, "brake": 0.0, "clutch": 1.0, "gear": 2},
    ]
    controls = controls_from_ticks(ticks)
    assert [c.gear_request for c in controls] == [1, None, 2]
    assert controls[1] == Controls(steer=0.1, throttle=0.2, clutch=0.5)


def _drive(car, steer: float) -> list[dict]:
    """A short scripted drive through the reference, logged as a lesson logs its ticks;
    `steer` is the amplitude of a weave in second gear [-]."""
    engine = PhysicsEngine(car)
    state = engine.initial_state(5.0, -3.0, 0.5)
    script = [Controls(clutch=1.0, gear_request=1)] + [Controls(throttle=0.7, clutch=1.0)] * 4
    script += [Controls(throttle=0.8, clutch=max(0.0, 1.0 - k / 15)) for k in range(40)]
    script += [Controls(clutch=1.0, gear_request=2)] * 6
    script += [Controls(throttle=0.5, steer=steer * math.sin(k / 12)) for k in range(120)]
    script += [Controls(brake=0.4, clutch=float(k > 20)) for k in range(60)]
    ticks = []
    for control in script:
        state = engine.step(state, control, 0.1)
        ticks.append(
            {
                "x": state.x,
                "y": state.y,
                "heading": state.heading,
                "steer": control.steer,
                "throttle": control.throttle,
                "brake": control.brake,
                "clutch": control.clutch,
                "gear": state.gear,
            }
        )
    ticks[0].update(x=5.0, y=-3.0, heading=0.5)
    return ticks


@pytest.mark.parametrize("name", ["civic", "megane"])
def test_a_scripted_straight_drive_replays_closely(name):
    car = load_car(name)
    result = compare_replay(car, _drive(car, 0.0))
    assert result.ticks == 231 and result.distance > 100.0
    assert result.speed_rms < 0.05 and result.speed_max < 0.1
    assert result.final_position_drift < 1.0
    assert result.gear_mismatch_ticks == 0 and result.stall_mismatch_ticks == 0


def test_a_weave_loses_a_little_more_speed_than_the_reference():
    """The steady-state turn misses the reference's lateral transients: through a weave at
    about 4 m/s^2 the ANN engine ends up to about 0.25 m/s slower."""
    car = load_car("civic")
    result = compare_replay(car, _drive(car, 0.15))
    assert result.speed_rms < 0.2 and result.speed_max < 0.3
    assert result.final_position_drift < 5.0 and abs(result.final_heading_difference) < 0.05
