"""Input and output scaling: the paper's eq. 10 with Table 5's ranges, and a fitted min-max.

Eq. 10: x' = 0.8 (x - x_min)/(x_max - x_min) + 0.1, which maps [x_min, x_max] onto
[0.1, 0.9]. Values outside the range map outside [0.1, 0.9]; nothing is clipped.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from citydrive.ann.paper.table5 import TABLE5_RANGES

PAPER_INPUT_NAMES: tuple[str, ...] = ("T", "M", "R_w", "C_d", "G", "x_g", "x_d", "AR", "RR", "TF")
"""The paper's ten inputs in Table 4's order (C1..C10): T [s], M [kg], R_w [m], C_d [-], G,
x_g [-], x_d [-], AR [N], RR [N], TF [N]."""

UNSCALED_INPUTS = frozenset({"R_w", "C_d"})
"""Inputs the paper feeds as they are, being already between 0 and 1."""

SCALED_LOW, SCALED_HIGH = 0.1, 0.9
"""Where eq. 10 puts a range's minimum and maximum [-]."""


def eq10_scale(values, low: float, high: float):
    """Eq. 10: map [low, high] onto [0.1, 0.9], linearly, without clipping."""
    return (SCALED_HIGH - SCALED_LOW) * (np.asarray(values, dtype=float) - low) / (
        high - low
    ) + SCALED_LOW


def eq10_unscale(scaled, low: float, high: float):
    """The inverse of `eq10_scale`."""
    fraction = (np.asarray(scaled, dtype=float) - SCALED_LOW) / (SCALED_HIGH - SCALED_LOW)
    return low + fraction * (high - low)


@dataclass(frozen=True)
class PaperScaling:
    """The paper's scaling: eq. 10 with Table 5's min/max; R_w and C_d pass through."""

    input_names: tuple[str, ...] = PAPER_INPUT_NAMES

    def scale_inputs(self, inputs: np.ndarray) -> np.ndarray:
        """(samples, 10) physical inputs in `input_names` order -> the net's inputs."""
        x = np.array(inputs, dtype=float, ndmin=2)
        for column, name in enumerate(self.input_names):
            if name not in UNSCALED_INPUTS:
                x[:, column] = eq10_scale(x[:, column], *TABLE5_RANGES[name])
        return x

    def scale_speed(self, speed_kmh):
        """Speed [km/h] -> the net's target."""
        return eq10_scale(speed_kmh, *TABLE5_RANGES["v"])

    def unscale_speed(self, scaled):
        """The net's output -> speed [km/h]."""
        return eq10_unscale(scaled, *TABLE5_RANGES["v"])


@dataclass(frozen=True)
class MinMaxScaler:
    """Eq. 10 per column with the min/max of the data it was fitted to.

    A column that never varies maps to the middle of [low, high].
    """

    minimum: np.ndarray
    maximum: np.ndarray
    low: float = SCALED_LOW
    high: float = SCALED_HIGH

    @classmethod
    def fit(cls, data: np.ndarray, low: float = SCALED_LOW, high: float = SCALED_HIGH):
        """Fit to (samples, columns) data."""
        x = np.array(data, dtype=float, ndmin=2)
        return cls(x.min(axis=0), x.max(axis=0), low, high)

    def _span(self) -> np.ndarray:
        span = self.maximum - self.minimum
        return np.where(span > 0.0, span, np.inf)

    def transform(self, data: np.ndarray) -> np.ndarray:
        """Scale (samples, columns) data; constant columns go to the middle."""
        x = np.array(data, dtype=float, ndmin=2)
        fraction = np.where(np.isinf(self._span()), 0.5, (x - self.minimum) / self._span())
        return self.low + (self.high - self.low) * fraction

    def inverse_transform(self, scaled: np.ndarray) -> np.ndarray:
        """Undo `transform` (constant columns come back as their value)."""
        fraction = (np.array(scaled, dtype=float, ndmin=2) - self.low) / (self.high - self.low)
        span = np.where(np.isinf(self._span()), 0.0, self._span())
        return self.minimum + fraction * span


def column_ranges(data: np.ndarray) -> np.ndarray:
    """(columns, 2) min and max of each column of (samples, columns) data."""
    x = np.array(data, dtype=float, ndmin=2)
    return np.stack([x.min(axis=0), x.max(axis=0)], axis=1)
