"""The keyboard source, fed real pygame key events through pygame's event queue: smooth ramps
for held keys, gear and indicator presses."""

from __future__ import annotations

import os

os.environ["SDL_VIDEODRIVER"] = "dummy"
os.environ["SDL_AUDIODRIVER"] = "dummy"

import pygame
import pytest

from citydrive.drivers.keyboard import (
    BRAKE_CREEP_RATE,
    BRAKE_FIRM,
    BRAKE_HARD,
    BRAKE_RATES,
    STEER_RATE,
    STEER_RETURN_RATE,
    THROTTLE_RATES,
    KeyboardSource,
)
from citydrive.physics.types import VehicleState


@pytest.fixture
def keyboard():
    pygame.display.init()
    pygame.event.get()
    source = KeyboardSource(max_gear=5)
    yield source
    pygame.event.get()


def keys(source: KeyboardSource, *events: tuple[int, int]) -> None:
    """Post (type, key) events to pygame's queue and hand what comes out to `source`."""
    for kind, key in events:
        pygame.event.post(pygame.event.Event(kind, key=key, mod=0, unicode="", scancode=0))
    for event in pygame.event.get():
        source.handle_event(event)


def down(key: int) -> tuple[int, int]:
    return pygame.KEYDOWN, key


def up(key: int) -> tuple[int, int]:
    return pygame.KEYUP, key


def drive(source: KeyboardSource, start: float, seconds: float, state=None):
    """Ticks of 0.1 s from `start`; returns the last controls."""
    state = state or VehicleState()
    controls = None
    for k in range(round(seconds / 0.1) + 1):
        controls = source.next_controls(start + 0.1 * k, state, None)
    return controls


def test_held_keys_ramp_the_controls_smoothly(keyboard):
    drive(keyboard, 0.0, 0.0)
    keys(keyboard, down(pygame.K_UP), down(pygame.K_LEFT))
    half = drive(keyboard, 0.0, 0.4)
    assert half.throttle == pytest.approx(THROTTLE_RATES[0] * 0.4)
    assert half.steer == pytest.approx(STEER_RATE * 0.4)
    full = drive(keyboard, 0.4, 1.0)
    assert (full.throttle, full.steer) == (1.0, 1.0)
    keys(keyboard, up(pygame.K_UP), up(pygame.K_LEFT), down(pygame.K_s))
    released = drive(keyboard, 1.4, 0.2)
    assert released.throttle == pytest.approx(1.0 - THROTTLE_RATES[1] * 0.2)
    assert released.steer == pytest.approx(1.0 - STEER_RETURN_RATE * 0.2)
    assert released.brake == pytest.approx(
        BRAKE_FIRM + BRAKE_CREEP_RATE * (0.2 - BRAKE_FIRM / BRAKE_RATES[0])
    )


def test_a_brake_tap_brakes_like_a_foot_and_a_long_press_brakes_fully(keyboard):
    """A key has no pressure: 1.2 s on it gives a firm stop's pedal, about 2.3 s full braking."""
    drive(keyboard, 0.0, 0.0)
    keys(keyboard, down(pygame.K_DOWN))
    tap = drive(keyboard, 0.0, 1.2)
    assert BRAKE_FIRM < tap.brake <= BRAKE_HARD
    assert drive(keyboard, 1.2, 1.2).brake == 1.0
    keys(keyboard, up(pygame.K_DOWN))
    assert drive(keyboard, 2.4, 0.1).brake == pytest.approx(1.0 - BRAKE_RATES[1] * 0.1)


def test_clutch_goes_in_fast_and_out_gently(keyboard):
    drive(keyboard, 0.0, 0.0)
    keys(keyboard, down(pygame.K_c))
    assert drive(keyboard, 0.0, 0.2).clutch == 1.0
    keys(keyboard, up(pygame.K_c))
    assert 0.0 < drive(keyboard, 0.2, 0.3).clutch < 1.0


def test_gear_keys_shift_and_select(keyboard):
    neutral = VehicleState(gear=0)
    keys(keyboard, down(pygame.K_e), up(pygame.K_e))
    assert keyboard.next_controls(0.0, neutral, None).gear_request == 1
    keys(keyboard, down(pygame.K_3))
    assert keyboard.next_controls(0.1, neutral, None).gear_request == 3
    keys(keyboard, down(pygame.K_q))
    assert keyboard.next_controls(0.2, VehicleState(gear=3), None).gear_request == 2
    keys(keyboard, down(pygame.K_r))
    assert keyboard.next_controls(0.3, neutral, None).gear_request == -1
    keys(keyboard, down(pygame.K_n))
    assert keyboard.next_controls(0.4, VehicleState(gear=-1), None).gear_request == 0


def test_indicator_keys_toggle_and_self_cancel_after_the_turn(keyboard):
    drive(keyboard, 0.0, 0.0)
    keys(keyboard, down(pygame.K_x))
    assert drive(keyboard, 0.0, 0.1).indicator == "right"
    keys(keyboard, down(pygame.K_z))
    assert drive(keyboard, 0.1, 0.1).indicator == "left"
    keys(keyboard, down(pygame.K_h))
    assert drive(keyboard, 0.2, 0.1).indicator == "hazard"
    keys(keyboard, down(pygame.K_h), down(pygame.K_LEFT))
    assert drive(keyboard, 0.3, 0.6).indicator == "left"  # turning left
    keys(keyboard, up(pygame.K_LEFT))
    assert drive(keyboard, 0.9, 1.0).indicator == "off"  # the wheel came back


def test_a_brake_tap_at_50_kmh_is_not_harsh_braking_for_any_car():
    """1.2 s on the brake key at 50 km/h, through the reference engine, against the rule."""
    from citydrive.cars import load_car, load_cars
    from citydrive.drivers.keyboard import _brake_ramp
    from citydrive.physics.reference import PhysicsEngine
    from citydrive.physics.types import Controls
    from citydrive.rules.control import HarshBrakingRule

    for car in load_cars():
        engine = PhysicsEngine(load_car(car.name))
        state = VehicleState(speed=13.9, gear=3, engine_speed=250.0, engine_running=True)
        brake, worst = 0.0, 0.0
        for _ in range(12):
            brake = _brake_ramp(brake, True, 0.1)
            state = engine.step(state, Controls(brake=brake, clutch=1.0), 0.1)
            worst = max(worst, -state.acceleration)
        assert 2.5 < worst < HarshBrakingRule.LIMIT, car.name
