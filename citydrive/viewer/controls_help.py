"""What each control is on the keyboard or on a wheel, as (what, how) lines for the start
screen, the pause screen and F1: read from the keyboard source's own key table and from the
device's profile, so the help cannot drift from what the controls do."""

from __future__ import annotations

import pygame

from citydrive.drivers.keyboard import GEAR_KEYS, KEYS, PRESSES

WINDOW_KEYS = (
    ("pause / go on", "P"),
    ("camera: chase, first-person, map", "V"),
    ("zoom", "+ / -"),
    ("this help", "F1"),
    ("end the lesson", "Esc"),
)
"""The window's own keys (the view handles them, whatever drives)."""
ACTION_TEXT = {
    "left": "steer left",
    "right": "steer right",
    "throttle": "throttle",
    "brake": "brake",
    "clutch": "clutch",
    "gear_up": "gear up",
    "gear_down": "gear down",
    "reverse": "reverse",
    "neutral": "neutral",
    "indicator_left": "indicator left",
    "indicator_right": "indicator right",
    "hazard": "hazard lights",
    "horn": "horn",
    "pause": "pause / go on",
}
"""How the help names each control."""


def _key(code: int) -> str:
    name = pygame.key.name(code)
    return name.upper() if len(name) == 1 else name.title()


def keyboard_help() -> list[tuple[str, str]]:
    """The keyboard's controls, one (what, keys) line each, then the window's keys."""
    lines = [
        (ACTION_TEXT[what], " / ".join(_key(c) for c in codes)) for what, codes in KEYS.items()
    ]
    pressed: dict[str, list[str]] = {}
    for code, action in PRESSES.items():
        pressed.setdefault(action, []).append(_key(code))
    lines += [(ACTION_TEXT[action], " / ".join(keys)) for action, keys in pressed.items()]
    lines.append(("a gear", "-".join((_key(min(GEAR_KEYS)), _key(max(GEAR_KEYS))))))
    return lines + list(WINDOW_KEYS)


def device_help(profile) -> list[tuple[str, str]]:
    """A wheel's controls from its `DeviceProfile`, then the window's keys."""
    lines = [("steering", f"axis {profile.steering.axis}, {profile.steering.rotation_deg:g} deg")]
    if profile.combined is not None:
        lines.append(("throttle and brake", f"axis {profile.combined.axis} (one axis)"))
    for what in ("throttle", "brake", "clutch"):
        pedal = getattr(profile, what)
        if pedal is not None:
            where = f"axis {pedal.axis}" if pedal.axis is not None else f"button {pedal.button}"
            lines.append((what, where))
    lines += [(ACTION_TEXT[a], f"button {ref}") for a, ref in profile.buttons.items()]
    if profile.shifter:
        gears = ", ".join(
            f"{'R' if gear < 0 else gear}: {ref}" for gear, ref in sorted(profile.shifter.items())
        )
        lines.append(("shifter", gears))
    return lines + list(WINDOW_KEYS)
