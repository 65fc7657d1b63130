"""The wheel and pedal check of the start screen, without pygame: each axis of the device
with its reading and, for the axes its profile reads, the travel of the control; a warning
for a control that sits at full travel at rest (a pedal read the wrong way round, a pedal
unplugged, a wheel off centre), which would drive off with the brake on or the throttle
floored."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from citydrive.drivers.device_controls import pedal_travel

PEDALS = ("throttle", "brake", "clutch")
FULL_TRAVEL = 0.95
"""A pedal at rest reading this much travel or more is warned about [-]."""
FULL_LOCK = 0.98
"""A wheel or an unused axis at rest reading this far from its centre is warned about [-]."""
MOVED = 0.05
"""An axis counts as moved once its reading changed this much since its first reading [-]
(a pedal's first reading of exactly 0, where it rests elsewhere, is taken as not known yet:
some drivers report 0 until an axis first moves)."""


@dataclass(frozen=True)
class AxisRow:
    """One axis as the check shows it."""

    axis: int
    name: str
    """'steering', 'throttle', 'brake', 'clutch', or '' for an axis the profile does not read."""
    reading: float
    """The device's reading [-1, 1]."""
    travel: float | None
    """A pedal's travel [0, 1]; None for the wheel and unused axes."""
    moved: bool
    """True once it has moved since the check began."""
    warning: str = ""


class AxisCheck:
    """Follows the axes of one device while the start screen shows.

    Args:
        profile: the device's `DeviceProfile`; None reads no axis as a control.
    """

    def __init__(self, profile=None):
        self.profile = profile
        self._first: dict[int, float] = {}
        self._moved: set[int] = set()

    def _names(self) -> dict[int, str]:
        profile = self.profile
        if profile is None:
            return {}
        names = {profile.steering.axis: "steering"}
        if profile.combined is not None:
            names[profile.combined.axis] = "throttle and brake"
        for what in ("throttle", "brake", "clutch"):
            pedal = getattr(profile, what)
            if pedal is not None and pedal.axis is not None:
                names[pedal.axis] = what
        return names

    def rows(self, readings: Sequence[float]) -> list[AxisRow]:
        """The rows for the device's axis `readings` now [-1, 1]."""
        names = self._names()
        rows = []
        for axis, reading in enumerate(readings):
            name = names.get(axis, "")
            pedal = getattr(self.profile, name, None) if name in PEDALS else None
            unknown = reading == 0.0 and pedal is not None and _rest(pedal) != 0.0
            if axis not in self._first and not unknown:
                self._first[axis] = reading
            if axis in self._first and abs(reading - self._first[axis]) >= MOVED:
                self._moved.add(axis)
            moved = axis in self._moved
            travel = None if pedal is None else pedal_travel(pedal, reading)
            rows.append(
                AxisRow(axis, name, reading, travel, moved, _warning(name, reading, travel, moved))
            )
        return rows


def _rest(pedal) -> float:
    """A pedal axis's reading at rest [-1, 1]."""
    return pedal.range[1] if pedal.invert else pedal.range[0]


def _warning(name: str, reading: float, travel: float | None, moved: bool) -> str:
    if moved:
        return ""
    if travel is not None and travel >= FULL_TRAVEL:
        return f"{name} fully pressed at rest: check it and its profile"
    if travel is None and abs(reading) >= FULL_LOCK:
        what = "wheel at full lock" if name == "steering" else "axis at full travel"
        return f"{what} at rest: check it and its profile"
    return ""
