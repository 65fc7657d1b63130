"""Recorded controls replayed through the reference and the ANN engine (the lesson-log
check of `step_check`)."""

from __future__ import annotations

import math

import pytest

from citydrive.ann.surrogate.step_check import compare_replay, controls_from_ticks
from citydrive.ann.surrogate.step_engine import NetworkEngine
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


def test_the_reference_replays_itself_exactly_and_its_yardstick_barely_differs():
    car = load_car("civic")
    result = compare_replay(car, _drive(car, 0.15), PhysicsEngine(car))
    assert result.ticks == 231 and result.distance > 100.0
    assert result.speed_rms == 0.0 and result.horizon_speed_rms == 0.0
    assert result.max_position_drift == 0.0 and result.final_heading_difference == 0.0
    assert 0.0 < result.yardstick_speed_rms < 0.1


@pytest.mark.parametrize("steer", [0.0, 0.15], ids=["straight", "weave"])
def test_the_ann_engine_replays_a_scripted_drive_closely(steer):
    car = load_car("civic")
    result = compare_replay(car, _drive(car, steer), NetworkEngine(car))
    assert result.ticks == 231 and result.distance > 100.0
    assert result.speed_rms < 0.3 and result.speed_max < 0.5
    assert result.horizon_speed_rms <= result.speed_rms + 1e-12
    assert result.final_position_drift < 5.0 and abs(result.final_heading_difference) < 0.05
    assert result.gear_mismatch_ticks == 0 and result.stall_mismatch_ticks == 0
