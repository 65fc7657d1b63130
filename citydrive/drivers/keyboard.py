"""`KeyboardSource`: the fallback when there is no wheel. Held keys move the controls along
smooth ramps, as a foot or hands would; single presses shift gears and work the indicators.

Keys: Left/Right or A/D steer; Up/W throttle; Down/S brake; C or left Shift clutch;
E/PageUp gear up, Q/PageDown gear down, 1-5 a gear, R reverse, N or 0 neutral; Z and X (or
, and .) the left and right indicator; H hazard lights. P (pause), Esc and +/- (zoom) belong
to the window.
"""

from __future__ import annotations

import os
from typing import Any

os.environ.setdefault("PYGAME_HIDE_SUPPORT_PROMPT", "1")
import pygame

from citydrive.drivers.device_controls import GearSelector, IndicatorStalk, apply_action
from citydrive.physics.types import Controls, VehicleState
from citydrive.world.snapshot import WorldSnapshot

STEER_RATE = 1.2
"""Steer moves toward a held lock this fast [1/s] (full lock in 0.8 s)."""
STEER_RETURN_RATE = 2.0
"""... and back to straight ahead when released [1/s]."""
THROTTLE_RATES = (1.5, 3.0)
"""Throttle pressed, released [1/s]."""
BRAKE_RATES = (2.0, 4.0)
"""Brake pressed, released [1/s]: pressed up to `BRAKE_FIRM`, and beyond `BRAKE_HARD`."""
BRAKE_FIRM = 0.25
"""A key has no pressure, so the brake first goes to a firm stop's pedal (about 3 m/s^2)..."""
BRAKE_HARD = 0.4
"""... then creeps to this while the key stays down (a 1.2 s tap brakes like a foot, not
like a stamp) ..."""
BRAKE_CREEP_RATE = 0.08
"""... at this rate [1/s], then goes on to full braking at `BRAKE_RATES` (an emergency
stop: full after about 2.3 s held)."""
CLUTCH_RATES = (5.0, 1.5)
"""Clutch pressed, released [1/s]: in quickly, out gently, so a start need not stall."""
MAX_STEP = 0.2
"""Longest time a ramp advances in one call [s] (after a pause, no jump)."""

KEYS = {
    "left": (pygame.K_LEFT, pygame.K_a),
    "right": (pygame.K_RIGHT, pygame.K_d),
    "throttle": (pygame.K_UP, pygame.K_w),
    "brake": (pygame.K_DOWN, pygame.K_s),
    "clutch": (pygame.K_c, pygame.K_LSHIFT),
}
"""Keys held for a control."""
PRESSES = {
    pygame.K_e: "gear_up",
    pygame.K_PAGEUP: "gear_up",
    pygame.K_q: "gear_down",
    pygame.K_PAGEDOWN: "gear_down",
    pygame.K_r: "reverse",
    pygame.K_n: "neutral",
    pygame.K_0: "neutral",
    pygame.K_z: "indicator_left",
    pygame.K_COMMA: "indicator_left",
    pygame.K_x: "indicator_right",
    pygame.K_PERIOD: "indicator_right",
    pygame.K_h: "hazard",
}
"""Keys pressed once for an action."""
GEAR_KEYS = {pygame.K_1: 1, pygame.K_2: 2, pygame.K_3: 3, pygame.K_4: 4, pygame.K_5: 5}


def _brake_ramp(value: float, held: bool, dt: float) -> float:
    """The brake moved for `dt` [s] with its key `held`: quickly to `BRAKE_FIRM`, slowly
    to `BRAKE_HARD`, quickly to full; released at `BRAKE_RATES`."""
    if not held:
        return _ramp(value, 0.0, BRAKE_RATES, dt)
    stages = ((BRAKE_FIRM, BRAKE_RATES[0]), (BRAKE_HARD, BRAKE_CREEP_RATE), (1.0, BRAKE_RATES[0]))
    for top, rate in stages:
        if dt <= 0.0:
            break
        if value >= top:
            continue
        step = min(dt, (top - value) / rate)
        value, dt = value + rate * step, dt - step
    return min(value, 1.0)


def _ramp(value: float, target: float, rates: tuple[float, float], dt: float) -> float:
    """`value` moved toward `target` at rates (up, down) [1/s] for `dt` [s]."""
    if target > value:
        return min(target, value + rates[0] * dt)
    return max(target, value - rates[1] * dt)


class KeyboardSource:
    """Controls from the keyboard, fed key events by the view (`handle_event`).

    Args:
        max_gear: the car's highest gear.
        self_cancel: indicators cancel when the wheel comes back after a turn.
    """

    name = "keyboard"

    def __init__(self, max_gear: int = 5, self_cancel: bool = True):
        self.gears = GearSelector(max_gear)
        self.stalk = IndicatorStalk(self_cancel)
        self.held: set[int] = set()
        """Keys held now."""
        self.steer = self.throttle = self.brake = self.clutch = 0.0
        self._last_t: float | None = None

    def handle_event(self, event: Any) -> None:
        """Take one pygame event."""
        if event.type == pygame.KEYDOWN:
            self.held.add(event.key)
            if event.key in GEAR_KEYS:
                self.gears.select(GEAR_KEYS[event.key])
            action = PRESSES.get(event.key)
            if action is not None:
                apply_action(action, self.gears, self.stalk)
        elif event.type == pygame.KEYUP:
            self.held.discard(event.key)
        elif event.type == pygame.WINDOWFOCUSLOST:
            self.held.clear()  # keys released elsewhere never send KEYUP here

    def _holding(self, control: str) -> bool:
        return any(key in self.held for key in KEYS[control])

    def next_controls(
        self, t: float, state: VehicleState, snapshot: WorldSnapshot | None
    ) -> Controls:
        """The ramps advanced to `t` [s] from the keys held."""
        dt = 0.0 if self._last_t is None else min(max(t - self._last_t, 0.0), MAX_STEP)
        self._last_t = t
        wanted = float(self._holding("left")) - float(self._holding("right"))
        if wanted == 0.0:
            self.steer = _ramp(self.steer, 0.0, (STEER_RETURN_RATE, STEER_RETURN_RATE), dt)
        else:
            self.steer = _ramp(self.steer, wanted, (STEER_RATE, STEER_RATE), dt)
        self.throttle = _ramp(self.throttle, float(self._holding("throttle")), THROTTLE_RATES, dt)
        self.brake = _brake_ramp(self.brake, self._holding("brake"), dt)
        self.clutch = _ramp(self.clutch, float(self._holding("clutch")), CLUTCH_RATES, dt)
        return Controls(
            steer=self.steer,
            throttle=self.throttle,
            brake=self.brake,
            clutch=self.clutch,
            gear_request=self.gears.request(state.gear),
            indicator=self.stalk.update(self.steer),
        )
