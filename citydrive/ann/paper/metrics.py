"""Error statistics of predictions o against targets t, as the paper's Table 3 reports them.

The paper's R^2 is the "absolute fraction of variance" of Sözen et al. (2005, the paper's
ref. 8): 1 - sum (t - o)^2 / sum o^2. It is not the coefficient of determination
1 - sum (t - o)^2 / sum (t - mean t)^2, which is also given, and is always closer to 1 for
targets far from zero.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np


def _pair(targets, outputs) -> tuple[np.ndarray, np.ndarray]:
    t = np.asarray(targets, dtype=float).ravel()
    o = np.asarray(outputs, dtype=float).ravel()
    if t.shape != o.shape or t.size == 0:
        raise ValueError(
            f"targets and outputs: expected equal, non-empty sizes, got {t.size}, {o.size}"
        )
    return t, o


def rms(targets, outputs) -> float:
    """Root mean square error sqrt(mean((t - o)^2)), in the targets' units."""
    t, o = _pair(targets, outputs)
    return float(np.sqrt(np.mean((t - o) ** 2)))


def r2_absolute_fraction(targets, outputs) -> float:
    """The paper's R^2, "absolute fraction of variance": 1 - sum (t - o)^2 / sum o^2."""
    t, o = _pair(targets, outputs)
    return float(1.0 - np.sum((t - o) ** 2) / np.sum(o**2))


def r2_determination(targets, outputs) -> float:
    """Coefficient of determination: 1 - sum (t - o)^2 / sum (t - mean t)^2."""
    t, o = _pair(targets, outputs)
    return float(1.0 - np.sum((t - o) ** 2) / np.sum((t - t.mean()) ** 2))


def mape(targets, outputs) -> float:
    """Mean absolute percentage error mean(|(t - o)/t|) x 100 [%]."""
    t, o = _pair(targets, outputs)
    return float(100.0 * np.mean(np.abs((t - o) / t)))


@dataclass(frozen=True)
class PredictionStats:
    """The four statistics of one set of predictions."""

    rms: float
    """RMS error, in the targets' units (here km/h)."""
    r2_paper: float
    """The paper's R^2 (absolute fraction of variance) [-]."""
    r2_determination: float
    """The coefficient of determination [-]."""
    mape: float
    """Mean absolute percentage error [%]."""

    def as_dict(self) -> dict[str, float]:
        """The statistics by name."""
        return asdict(self)


def prediction_stats(targets, outputs) -> PredictionStats:
    """RMS, both R^2 and MAPE of `outputs` against `targets`."""
    return PredictionStats(
        rms=rms(targets, outputs),
        r2_paper=r2_absolute_fraction(targets, outputs),
        r2_determination=r2_determination(targets, outputs),
        mape=mape(targets, outputs),
    )
