"""Units at the edges: everything inside is SI (m, s, kg, N, rad); km/h, rpm and degrees
appear only where a person reads or writes a value, through these."""

from __future__ import annotations

import math
from fractions import Fraction

KMH_PER_M_S = 3.6
"""km/h in one m/s."""
KMH = 1.0 / KMH_PER_M_S
"""One km/h [m/s]."""
RPM = 2.0 * math.pi / 60.0
"""One revolution a minute [rad/s]."""


def to_kmh(speed: float) -> float:
    """A speed [m/s] in km/h."""
    return speed * KMH_PER_M_S


def from_kmh(speed_kmh: float) -> float:
    """A speed in km/h as m/s."""
    return speed_kmh / KMH_PER_M_S


def from_kmh_exact(speed_kmh: float) -> float:
    """A speed in km/h as m/s, rounded once: the float nearest to the decimal `speed_kmh`
    reads as, divided by 3.6. A speed in m/s written in km/h gives it back exactly (0.36 km/h
    is 0.1 m/s, where `from_kmh` gives 0.09999999999999999)."""
    return float(_decimal(speed_kmh) / _decimal(KMH_PER_M_S))


def to_percent(share: float) -> float:
    """A share [-] in percent."""
    return share * 100.0


def from_percent(share_pct: float) -> float:
    """A share in percent as a share [-], rounded once as in `from_kmh_exact`."""
    return float(_decimal(share_pct) / 100)


def _decimal(value: float) -> Fraction:
    """The decimal `value` reads as (its shortest repr), exactly."""
    return Fraction(repr(float(value)))


def wrap_angle(angle: float) -> float:
    """`angle` [rad] brought into [-pi, pi)."""
    return (angle + math.pi) % (2.0 * math.pi) - math.pi
