"""The paper's Table 5 (min/max used for scaling) and what it tells about the paper's data set.

Table 5 is all that is left of the paper's data. Set beside Table 1 and eqs. 5-7 it shows:
  * TF's extremes are eq. 7 exactly: the Civic in 1st (4862.84 N) and the Accent in 4th
    (1213.53 N), with Table 1's wheel size in inches read as the radius.
  * No 4th-gear rows for the Civic (x_g 0.91 < 0.97), the Focus (0.95 < 0.97) or the Megane
    (TF 1157.00 N < 1213.53 N).
  * AR, RR and v do not fit eqs. 5-6 (A 2.2 m^2, rho 1.29 kg/m^3, C_rr 13) at one speed.
    They fit AR = c_a v^2, RR = c_r v with c_r/c_a = 30 (a common rule of thumb,
    C_rr ~ 30 C_drag; eq. 5's 13 is 30 x eq. 6's 0.4257 too) and smaller constants:
    the minimum row is then the Focus's first 0.1 s in 1st gear from rest.
  * v min = 1 km/h: gears 2-4 did not start from rest (their first 0.1 s gives 0.4-1.0 km/h).
  * The best RMS errors of Table 3 (0.287-0.289 km/h) are the RMS of rounding to whole km/h,
    1/sqrt(12) = 0.2887 km/h: the targets were probably whole km/h, as the program shows them.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from citydrive.cars.spec import CarSpec
from citydrive.physics.paper import (
    PAPER_ROLLING_COEFFICIENT,
    PAPER_STEP,
    paper_air_resistance,
    paper_traction_force,
)
from citydrive.units import to_kmh

TABLE5_RANGES: dict[str, tuple[float, float]] = {
    "T": (0.1, 40.9),
    "M": (946.0, 1140.0),
    "G": (1.0, 4.0),
    "x_g": (0.97, 3.91),
    "x_d": (3.74, 4.11),
    "AR": (0.06, 635.33),
    "RR": (4.32, 458.5),
    "TF": (1213.53, 4862.84),
    "v": (1.0, 149.0),
}
"""Table 5: (min, max) of each scaled quantity; T [s], M [kg], AR, RR, TF [N], v [km/h]."""

ROUNDING_RMS_KMH = 1.0 / math.sqrt(12.0)
"""RMS error of rounding a speed to whole km/h [km/h]."""


@dataclass(frozen=True)
class RangeRow:
    """One quantity's range in a data set beside Table 5's."""

    name: str
    data_min: float
    data_max: float
    table5_min: float
    table5_max: float

    @property
    def inside(self) -> bool:
        """True when the data's range lies within Table 5's, printed to 0.01."""
        tolerance = 0.005
        return (
            self.data_min >= self.table5_min - tolerance
            and self.data_max <= self.table5_max + tolerance
        )


def compare_ranges(columns: dict[str, np.ndarray]) -> list[RangeRow]:
    """Min/max of each Table 5 quantity in `columns` (name -> values) beside Table 5's."""
    return [
        RangeRow(name, float(np.min(columns[name])), float(np.max(columns[name])), low, high)
        for name, (low, high) in TABLE5_RANGES.items()
    ]


@dataclass(frozen=True)
class Table5Evidence:
    """What Table 5 implies about the paper's data set, computed from the car data."""

    traction_max: tuple[str, int, float]
    """(car, gear, TF [N]) of the largest eq. 7 force."""
    traction_min_in_range: tuple[str, int, float]
    """(car, gear, TF [N]) of the smallest eq. 7 force of gears 1-4 not below Table 5's."""
    fourth_gears_outside: dict[str, str]
    """Car -> why its 4th gear cannot be in the set."""
    speed_at_ar_max_kmh: float
    """Highest speed at which eq. 6 gives Table 5's AR max for any of the cars [km/h]."""
    speed_at_rr_max_kmh: float
    """Speed at which eq. 5 gives Table 5's RR max [km/h]."""
    weakest_first_step: tuple[str, float]
    """(car, speed [m/s]) after 0.1 s at full throttle in 1st gear, the slowest of the cars."""
    rolling_coefficient: float
    """c_r = RR min / that speed [N s/m] (eq. 5 has 13)."""
    drag_coefficient: float
    """c_a = AR max / (RR max / c_r)^2 [N s^2/m^2] (eq. 6 has 0.4257)."""
    implied_speed_max_kmh: float
    """RR max / c_r [km/h], beside Table 5's v max."""

    @property
    def coefficient_ratio(self) -> float:
        """c_r / c_a [m/s]; 30 by the rule of thumb C_rr ~ 30 C_drag."""
        return self.rolling_coefficient / self.drag_coefficient


def table5_evidence(cars: Sequence[CarSpec], gears: int = 4) -> Table5Evidence:
    """Set Table 5 beside the cars' Table 1 data and eqs. 5-7."""
    forces = {(c.name, g): paper_traction_force(c, g) for c in cars for g in range(1, gears + 1)}
    tf_low = TABLE5_RANGES["TF"][0]
    xg_low = TABLE5_RANGES["x_g"][0]
    top = max(forces, key=forces.get)
    in_range = {k: f for k, f in forces.items() if f >= tf_low - 0.005}
    bottom = min(in_range, key=in_range.get)
    outside: dict[str, str] = {}
    for car in cars:
        ratio, force = car.gear_ratios[gears - 1], forces[(car.name, gears)]
        reasons = []
        if ratio < xg_low - 1e-9:
            reasons.append(f"x_g {ratio:g} < {xg_low:g}")
        if force < tf_low - 0.005:
            reasons.append(f"TF {force:.2f} N < {tf_low:.2f} N")
        if reasons:
            outside[car.name] = ", ".join(reasons)
    drag_per_v2 = min(paper_air_resistance(c, 1.0) for c in cars)  # all six: C_d 0.3
    ar_max, rr_max, rr_min = TABLE5_RANGES["AR"][1], TABLE5_RANGES["RR"][1], TABLE5_RANGES["RR"][0]
    first_steps = {c.name: PAPER_STEP * paper_traction_force(c, 1) / c.mass for c in cars}
    weakest = min(first_steps, key=first_steps.get)
    c_r = rr_min / first_steps[weakest]
    v_max = rr_max / c_r
    return Table5Evidence(
        traction_max=(top[0], top[1], forces[top]),
        traction_min_in_range=(bottom[0], bottom[1], in_range[bottom]),
        fourth_gears_outside=outside,
        speed_at_ar_max_kmh=to_kmh(math.sqrt(ar_max / drag_per_v2)),
        speed_at_rr_max_kmh=to_kmh(rr_max / PAPER_ROLLING_COEFFICIENT),
        weakest_first_step=(weakest, first_steps[weakest]),
        rolling_coefficient=c_r,
        drag_coefficient=ar_max / v_max**2,
        implied_speed_max_kmh=to_kmh(v_max),
    )
