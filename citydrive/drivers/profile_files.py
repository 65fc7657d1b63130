"""Reading device profile files: the shipped ones, one named on the command line, the one that
matches a device. Every key is checked; a bad file raises `DeviceProfileError` naming the file,
the key and what was expected."""

from __future__ import annotations

import os
import re
from collections.abc import Mapping
from importlib import resources
from pathlib import Path
from typing import Any

import yaml

from citydrive.drivers.device_profile import (
    BUTTON_ACTIONS,
    BUTTON_TEXT,
    TOP_KEYS,
    ButtonRef,
    CombinedPedals,
    DeviceProfile,
    DeviceProfileError,
    PedalInput,
    SteeringAxis,
)


def devices_folder() -> Path:
    """The folder of the shipped profiles."""
    return Path(str(resources.files("citydrive.drivers") / "devices"))


def user_devices_folder() -> Path:
    """The user's own profiles (written by `citydrive joystick calibrate`):
    $XDG_CONFIG_HOME/citydrive/devices, else ~/.config/citydrive/devices."""
    base = os.environ.get("XDG_CONFIG_HOME") or str(Path.home() / ".config")
    return Path(base) / "citydrive" / "devices"


def known_profiles() -> dict[str, DeviceProfile]:
    """The user's own profiles and the shipped ones by id, highest priority first (a user's
    profile with a shipped id replaces it)."""
    own = user_devices_folder()
    mine = [load_profile(path) for path in sorted(own.glob("*.yaml"))] if own.is_dir() else []
    profiles = {**shipped_profiles(), **{p.id: p for p in mine}}
    ordered = sorted(profiles.values(), key=lambda p: (-p.priority, p.id))
    return {p.id: p for p in ordered}


def shipped_profiles() -> dict[str, DeviceProfile]:
    """Every shipped profile by id, highest priority first."""
    profiles = [load_profile(path) for path in sorted(devices_folder().glob("*.yaml"))]
    profiles.sort(key=lambda p: (-p.priority, p.id))
    return {p.id: p for p in profiles}


def find_profile(name_or_path: str | Path) -> DeviceProfile:
    """A known profile by id (e.g. 'logitech-g29', or one of the user's own), or a profile
    file by path."""
    text = str(name_or_path)
    shipped = known_profiles()
    if text in shipped:
        return shipped[text]
    path = Path(text)
    if path.suffix in (".yaml", ".yml") or path.exists():
        return load_profile(path)
    raise DeviceProfileError(
        text, None, f"a profile file or one of the shipped profiles: {', '.join(shipped)}"
    )


def match_profile(
    device_name: str, profiles: Mapping[str, DeviceProfile] | None = None
) -> DeviceProfile | None:
    """The highest-priority profile whose patterns match `device_name`, None if none does."""
    candidates = [p for p in (profiles or known_profiles()).values() if p.matches(device_name)]
    if not candidates:
        return None
    return min(candidates, key=lambda p: (-p.priority, p.id))


def load_profile(path: str | Path) -> DeviceProfile:
    """Read and validate a profile file."""
    path = Path(path)
    if not path.is_file():
        raise DeviceProfileError(path, None, "an existing device profile file")
    try:
        document = yaml.safe_load(path.read_text(encoding="utf-8"))
    except yaml.YAMLError as error:
        raise DeviceProfileError(path, None, f"valid YAML ({error})") from error
    return parse_profile(document, path)


def parse_profile(document: Any, source: Path | str) -> DeviceProfile:
    """Validate a parsed profile document; `source` names it in errors (a path's stem is the
    profile's id)."""
    check = _Checker(source)
    doc = check.mapping(document, None, "a mapping of " + ", ".join(TOP_KEYS), TOP_KEYS)
    for key in ("name", "steering"):
        if key not in doc:
            raise DeviceProfileError(source, key, TOP_KEYS[key] + " (required)")
    name = doc["name"]
    if not isinstance(name, str) or not name.strip():
        raise DeviceProfileError(source, "name", TOP_KEYS["name"], name)
    match = doc.get("match", [])
    if not isinstance(match, list) or not all(isinstance(m, str) and m for m in match):
        raise DeviceProfileError(source, "match", TOP_KEYS["match"], match)
    pedals = _pedals(check, doc.get("pedals"))
    buttons_doc = check.mapping(doc.get("buttons", {}), "buttons", TOP_KEYS["buttons"])
    buttons = {}
    for action, value in buttons_doc.items():
        if action not in BUTTON_ACTIONS:
            raise DeviceProfileError(
                source, f"buttons.{action}", f"one of {', '.join(BUTTON_ACTIONS)}"
            )
        if value is not None:
            buttons[action] = check.button(value, f"buttons.{action}")
    shifter = {}
    shifter_doc = check.mapping(doc.get("shifter", {}), "shifter", TOP_KEYS["shifter"])
    for gear, value in shifter_doc.items():
        if gear in ("R", "r", -1):
            number = -1
        elif isinstance(gear, int) and not isinstance(gear, bool) and gear >= 1:
            number = gear
        else:
            raise DeviceProfileError(source, f"shifter.{gear}", "a gear 1..n or R")
        shifter[number] = check.button(value, f"shifter.{gear}")
    self_cancel = doc.get("self_cancel", True)
    if not isinstance(self_cancel, bool):
        raise DeviceProfileError(source, "self_cancel", TOP_KEYS["self_cancel"], self_cancel)
    description = doc.get("description", "")
    if not isinstance(description, str):
        raise DeviceProfileError(source, "description", TOP_KEYS["description"], description)
    return DeviceProfile(
        id=Path(str(source)).stem if isinstance(source, Path) else str(source),
        name=name.strip(),
        steering=_steering(check, doc["steering"]),
        buttons=buttons,
        shifter=shifter,
        match=tuple(match),
        priority=check.integer(doc.get("priority", 0), "priority", TOP_KEYS["priority"]),
        self_cancel=self_cancel,
        description=description.strip(),
        source=source if isinstance(source, Path) else None,
        **pedals,
    )


def _steering(check: _Checker, value: Any) -> SteeringAxis:
    keys = {
        "axis": "an axis number >= 0",
        "rotation_deg": "the lock-to-lock rotation in degrees (> 0)",
        "range": "[reading at one lock, reading at the other], each in -1..1",
        "invert": "true or false",
        "dead_zone": "a fraction 0 <= x < 1",
        "full_steer_deg": "the wheel angle of full steer in degrees (> 0)",
    }
    doc = check.mapping(value, "steering", "a mapping of " + ", ".join(keys), keys)
    for key in ("axis", "rotation_deg"):
        if key not in doc:
            raise DeviceProfileError(check.source, f"steering.{key}", keys[key] + " (required)")
    rotation = check.positive(doc["rotation_deg"], "steering.rotation_deg", keys["rotation_deg"])
    full = doc.get("full_steer_deg")
    return SteeringAxis(
        axis=check.integer(doc["axis"], "steering.axis", keys["axis"], low=0),
        rotation_deg=rotation,
        range=check.range(doc.get("range", [-1.0, 1.0]), "steering.range", keys["range"]),
        invert=check.boolean(doc.get("invert", False), "steering.invert"),
        dead_zone=check.fraction(doc.get("dead_zone", 0.0), "steering.dead_zone"),
        full_steer_deg=None
        if full is None
        else check.positive(full, "steering.full_steer_deg", keys["full_steer_deg"]),
    )


def _pedals(check: _Checker, value: Any) -> dict[str, Any]:
    keys = {
        "throttle": "a pedal: {axis, range, invert, dead_zone} or {button}",
        "brake": "a pedal: {axis, range, invert, dead_zone} or {button}",
        "clutch": "a pedal: {axis, range, invert, dead_zone} or {button}",
        "combined": "{axis, throttle_at, brake_at, dead_zone}",
    }
    if value is None:
        raise DeviceProfileError(check.source, "pedals", TOP_KEYS["pedals"] + " (required)")
    doc = check.mapping(value, "pedals", TOP_KEYS["pedals"], keys)
    separate = "throttle" in doc or "brake" in doc
    if separate == ("combined" in doc) or (separate and not {"throttle", "brake"} <= set(doc)):
        raise DeviceProfileError(
            check.source, "pedals", "either both 'throttle' and 'brake', or 'combined'", list(doc)
        )
    pedal_keys = ("throttle", "brake", "clutch")
    found: dict[str, Any] = {
        k: _pedal(check, doc[k], f"pedals.{k}") for k in pedal_keys if k in doc
    }
    if "combined" in doc:
        found["combined"] = _combined(check, doc["combined"])
    return found


def _pedal(check: _Checker, value: Any, key: str) -> PedalInput:
    keys = {
        "axis": "an axis number >= 0",
        "button": BUTTON_TEXT,
        "range": "[reading at rest, reading fully pressed], each in -1..1",
        "invert": "true or false",
        "dead_zone": "a fraction 0 <= x < 1",
    }
    doc = check.mapping(value, key, "a mapping with 'axis' or 'button'", keys)
    if ("axis" in doc) == ("button" in doc):
        raise DeviceProfileError(check.source, key, "exactly one of 'axis' or 'button'", value)
    if "button" in doc:
        return PedalInput(button=check.button(doc["button"], f"{key}.button"))
    return PedalInput(
        axis=check.integer(doc["axis"], f"{key}.axis", keys["axis"], low=0),
        range=check.range(doc.get("range", [-1.0, 1.0]), f"{key}.range", keys["range"]),
        invert=check.boolean(doc.get("invert", False), f"{key}.invert"),
        dead_zone=check.fraction(doc.get("dead_zone", 0.0), f"{key}.dead_zone"),
    )


def _combined(check: _Checker, value: Any) -> CombinedPedals:
    keys = {
        "axis": "an axis number >= 0",
        "throttle_at": "the reading at full throttle, -1..1",
        "brake_at": "the reading at full brake, -1..1",
        "dead_zone": "a fraction 0 <= x < 1",
    }
    doc = check.mapping(value, "pedals.combined", "a mapping of " + ", ".join(keys), keys)
    for key in ("axis", "throttle_at", "brake_at"):
        if key not in doc:
            raise DeviceProfileError(
                check.source, f"pedals.combined.{key}", keys[key] + " (required)"
            )
    throttle_at = check.reading(doc["throttle_at"], "pedals.combined.throttle_at")
    brake_at = check.reading(doc["brake_at"], "pedals.combined.brake_at")
    if throttle_at == brake_at:
        raise DeviceProfileError(
            check.source, "pedals.combined.brake_at", "a reading other than throttle_at", brake_at
        )
    return CombinedPedals(
        axis=check.integer(doc["axis"], "pedals.combined.axis", keys["axis"], low=0),
        throttle_at=throttle_at,
        brake_at=brake_at,
        dead_zone=check.fraction(doc.get("dead_zone", 0.0), "pedals.combined.dead_zone"),
    )


_HAT = re.compile(r"^hat(\d+)-(left|right|up|down)$")


class _Checker:
    """Type checks that name the file and the key."""

    def __init__(self, source: Path | str):
        self.source = source

    def fail(self, key: str | None, expected: str, got: Any) -> DeviceProfileError:
        return DeviceProfileError(self.source, key, expected, got)

    def mapping(
        self, value: Any, key: str | None, expected: str, allowed: Mapping[str, str] | None = None
    ) -> dict:
        if not isinstance(value, dict):
            raise self.fail(key, expected, value)
        for name in value:
            if allowed is not None and name not in allowed:
                inner = f"{key}.{name}" if key else str(name)
                raise DeviceProfileError(self.source, inner, f"one of {', '.join(allowed)}")
        return value

    def integer(self, value: Any, key: str, expected: str, low: int | None = None) -> int:
        whole = isinstance(value, int) and not isinstance(value, bool)
        if not whole or (low is not None and value < low):
            raise self.fail(key, expected, value)
        return value

    def number(self, value: Any, key: str, expected: str) -> float:
        if isinstance(value, bool) or not isinstance(value, int | float):
            raise self.fail(key, expected, value)
        return float(value)

    def positive(self, value: Any, key: str, expected: str) -> float:
        number = self.number(value, key, expected)
        if number <= 0:
            raise self.fail(key, expected, value)
        return number

    def reading(self, value: Any, key: str) -> float:
        number = self.number(value, key, "an axis reading -1..1")
        if not -1.0 <= number <= 1.0:
            raise self.fail(key, "an axis reading -1..1", value)
        return number

    def range(self, value: Any, key: str, expected: str) -> tuple[float, float]:
        if not isinstance(value, list | tuple) or len(value) != 2:
            raise self.fail(key, expected, value)
        low, high = (self.reading(v, key) for v in value)
        if low == high:
            raise self.fail(key, expected + " (two different readings)", value)
        return low, high

    def fraction(self, value: Any, key: str) -> float:
        number = self.number(value, key, "a fraction 0 <= x < 1")
        if not 0.0 <= number < 1.0:
            raise self.fail(key, "a fraction 0 <= x < 1", value)
        return number

    def boolean(self, value: Any, key: str) -> bool:
        if not isinstance(value, bool):
            raise self.fail(key, "true or false", value)
        return value

    def button(self, value: Any, key: str) -> ButtonRef:
        if isinstance(value, int) and not isinstance(value, bool) and value >= 0:
            return ButtonRef(button=value)
        hat = _HAT.match(value) if isinstance(value, str) else None
        if hat is None:
            raise self.fail(key, BUTTON_TEXT, value)
        return ButtonRef(hat=int(hat.group(1)), direction=hat.group(2))
