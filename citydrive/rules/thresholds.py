"""Tunable thresholds: how a profile names a rule's threshold constant, by a key with its
unit (`margin_m`, `tolerance_kmh`, `heading_against_deg`), and turns the value written there
into the SI value of the constant."""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

from citydrive.units import from_kmh_exact, from_percent, to_kmh, to_percent


@dataclass(frozen=True)
class Unit:
    """A unit a profile writes thresholds in."""

    suffix: str
    """How a key in this unit ends (`kmh` in `tolerance_kmh`)."""
    label: str
    """How it is printed (km/h)."""
    to_si: Callable[[float], float]
    """A value in this unit as SI."""
    from_si: Callable[[float], float]
    """An SI value in this unit, near enough for `Threshold.shown` to start from."""
    most: float = math.inf
    """The largest value that makes sense, in this unit."""


METRES = Unit("m", "m", float, float)
SECONDS = Unit("s", "s", float, float)
KM_PER_HOUR = Unit("kmh", "km/h", from_kmh_exact, to_kmh)
METRES_PER_S2 = Unit("m_s2", "m/s²", float, float)
DEGREES = Unit("deg", "°", math.radians, math.degrees, most=180.0)
PERCENT = Unit("pct", "%", from_percent, to_percent)
TIMES = Unit("times", "×", float, float)


@dataclass(frozen=True)
class Threshold:
    """One tunable threshold of a rule: the profile key `<stem>_<unit suffix>` sets the
    rule's class constant `constant` (SI)."""

    stem: str
    """The key without its unit (`margin`)."""
    unit: Unit
    constant: str
    """The name of the class constant it sets (`MARGIN`)."""
    description: str
    """What it sets, in a few words for a person editing a profile."""
    positive: bool = False
    """True where zero makes no sense either (a divisor)."""

    @property
    def key(self) -> str:
        """The key in a profile's `thresholds:` (`margin_m`)."""
        return f"{self.stem}_{self.unit.suffix}"

    @property
    def expected(self) -> str:
        """What a value of this key must be, for an error message."""
        low = "> 0" if self.positive else ">= 0"
        bound = low if math.isinf(self.unit.most) else f"{low} and <= {self.unit.most:g}"
        return f"a number {bound} [{self.unit.label}]"

    def accepts(self, value: object) -> bool:
        """True if `value` (as read from a profile) is a number this key can take."""
        if isinstance(value, bool) or not isinstance(value, int | float):
            return False
        if not math.isfinite(value):
            return False
        low_ok = value > 0 if self.positive else value >= 0
        return low_ok and value <= self.unit.most

    def to_si(self, value: float) -> float:
        """A value of this key as the constant's SI value."""
        return self.unit.to_si(value)

    def shown(self, value: float) -> float:
        """The constant's SI `value` in this key's unit: the shortest decimal that converts
        back to exactly `value`."""
        near = self.unit.from_si(value)
        for digits in range(1, 18):
            candidate = float(f"{near:.{digits}g}")
            if self.to_si(candidate) == value:
                return candidate
        raise ValueError(f"{self.key}: {value!r} has no exact value in {self.unit.label}")


def shown_text(value: float) -> str:
    """A value as a profile shows it: `3`, `0.36`."""
    text = repr(value)
    return text.removesuffix(".0")
