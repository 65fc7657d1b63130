"""Units at the edges: everything inside is SI (m, s, kg, N, rad); km/h, rpm and degrees
appear only where a person reads or writes a value, through these."""

from __future__ import annotations

import math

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


def wrap_angle(angle: float) -> float:
    """`angle` [rad] brought into [-pi, pi)."""
    return (angle + math.pi) % (2.0 * math.pi) - math.pi
