"""Shift strategy: the engine speed at which a full-throttle upshift gives the most drive."""

from __future__ import annotations

import numpy as np

from citydrive.physics.mathops import ArrayMath
from citydrive.physics.params import CarParams
from citydrive.physics.powertrain import full_load_torque

SHIFT_MARGIN_BELOW_REDLINE = 0.98
"""Upshift no later than this fraction of the redline, clear of the fuel cut [-]."""


def optimal_upshift_speeds(p: CarParams) -> list[float]:
    """Engine speed [rad/s] for each gear index (R, N, 1, ..., n) at which to shift up.

    Shift from gear g when gear g + 1 gives at least as much wheel force at the same road
    speed, or just below the redline if it never does. R, N and top gear get the redline.
    """
    ratios = list(p.overall_ratios)
    latest = SHIFT_MARGIN_BELOW_REDLINE * p.redline_speed
    speeds = [p.redline_speed] * len(ratios)
    engine = np.linspace(p.idle_speed, latest, 400)
    for index in range(2, len(ratios) - 1):
        low, high = ratios[index], ratios[index + 1]
        force_now = full_load_torque(p, engine, ArrayMath) * low
        force_next = full_load_torque(p, engine * high / low, ArrayMath) * high
        better = np.nonzero((force_next >= force_now) & (engine * high / low >= p.idle_speed))[0]
        speeds[index] = float(engine[better[0]]) if better.size else float(latest)
    return speeds
