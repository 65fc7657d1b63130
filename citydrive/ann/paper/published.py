"""The paper's published LM-7 net (Table 4 and eq. 9) and its evaluation on a data set.

Inputs, in Table 4's order C1..C10: T, M, R_w, C_d, G, x_g, x_d, AR, RR, TF, scaled by
eq. 10 with Table 5's ranges except R_w and C_d; C11 is the bias. Eq. 9's output is a logsig
in scaled units, unscaled with Table 5's v range to km/h. Two readings of F_i:
  * "linear": F_i is Table 4's sum as printed and goes into eq. 9 unsquashed;
  * "logsig": F_i = logsig(sum), the hidden neurons being logsig as the paper states.
Evaluated on the data set as built (AR, RR by eqs. 5-6) and on the same rows with AR and RR
from the constants Table 5 implies (`table5`), which the paper's program used.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Literal

import numpy as np

from citydrive.ann.nn.network import FeedForwardNetwork, logsig
from citydrive.ann.paper.dataset import PaperSplit, SpeedSamples
from citydrive.ann.paper.metrics import PredictionStats, prediction_stats
from citydrive.ann.paper.scaling import PaperScaling
from citydrive.ann.paper.table5 import table5_evidence
from citydrive.cars import CarSpec

HiddenReading = Literal["linear", "logsig"]
HIDDEN_READINGS: tuple[HiddenReading, ...] = ("linear", "logsig")

TABLE4_COEFFICIENTS = np.array([
    [-2.6294, -1.4131, 1.9751, 1.4476, 2.7580, 0.9896, -0.4088, -0.1203, 7.1407, -1.3984, 1.7046],
    [-2.1380, -6.0312, 0.7643, 0.7064, 1.0261, -4.3036, -2.3145, -0.5577, 1.1799, 0.6399, 1.1506],
    [2.5801, -2.3586, -1.7249, 2.3032, -3.3014, -3.2146, -0.3875, 1.4616, -1.2692, -4.4904, 7.7797],
    [-6.5763, -1.2094, -0.7444, 0.6374, 1.7297, -4.0540, 3.2068, -5.6949, 2.7562, -0.3215, 5.7050],
    [0.0115, 0.0155, 0.0241, -0.3266, 0.0271, 0.0593, 0.0075, -0.0739, -2.2789, -0.0143, 1.2095],
    [-0.0581, -0.0156, 0.1237, -4.1748, -0.0378, 0.1499, 0.0221, -4.2403, -0.8385, -0.2209, 7.7376],
    [2.4736, 0.3210, -1.5335, 0.0607, -0.3202, -1.0862, -0.0167, -2.4074, 9.2423, 1.1011, 1.6001],
])  # fmt: skip
"""Table 4: row i = hidden neuron F_i, columns C1..C10 (input weights) and C11 (bias)."""

EQ9_OUTPUT_WEIGHTS = np.array([1.8908, -0.0302, -0.0748, 0.0119, -5.9185, -6.7632, 6.7879])
"""Eq. 9: weights of F1..F7 in the output neuron."""
EQ9_OUTPUT_BIAS = 1.0795
"""Eq. 9: bias of the output neuron."""

PUBLISHED_NETWORK = FeedForwardNetwork((10, 7, 1), "logsig")
"""The architecture of the published net."""


def published_weights() -> np.ndarray:
    """Table 4 and eq. 9 as a flat weight vector of `PUBLISHED_NETWORK`."""
    weights = np.empty(PUBLISHED_NETWORK.parameter_count)
    hidden, output = PUBLISHED_NETWORK.layers(weights)
    hidden.weights[:] = TABLE4_COEFFICIENTS[:, :10]
    hidden.biases[:] = TABLE4_COEFFICIENTS[:, 10]
    output.weights[:] = EQ9_OUTPUT_WEIGHTS
    output.biases[:] = EQ9_OUTPUT_BIAS
    return weights


def published_speed_kmh(inputs: np.ndarray, reading: HiddenReading) -> np.ndarray:
    """Speed [km/h] the published net gives for (samples, 10) physical inputs."""
    scaling = PaperScaling()
    x = scaling.scale_inputs(inputs)
    sums = x @ TABLE4_COEFFICIENTS[:, :10].T + TABLE4_COEFFICIENTS[:, 10]
    if reading == "logsig":
        hidden = logsig(sums)
    elif reading == "linear":
        hidden = sums
    else:
        raise ValueError(f"reading: expected one of {HIDDEN_READINGS}, got {reading!r}")
    scaled = logsig(hidden @ EQ9_OUTPUT_WEIGHTS + EQ9_OUTPUT_BIAS)
    return scaling.unscale_speed(scaled)


@dataclass(frozen=True)
class PublishedEvaluation:
    """The published net's statistics under one reading of F_i."""

    reading: HiddenReading
    train: PredictionStats
    test: PredictionStats
    all_rows: PredictionStats
    output_range_kmh: tuple[float, float]
    """Smallest and largest speed the net gives over all rows [km/h]."""


def evaluate_published(
    train: SpeedSamples, test: SpeedSamples, all_rows: SpeedSamples
) -> list[PublishedEvaluation]:
    """RMS, both R^2 and MAPE of the published net on each set, under both readings."""
    results = []
    for reading in HIDDEN_READINGS:
        every = published_speed_kmh(all_rows.inputs, reading)
        results.append(
            PublishedEvaluation(
                reading=reading,
                train=prediction_stats(train.speed_kmh, published_speed_kmh(train.inputs, reading)),
                test=prediction_stats(test.speed_kmh, published_speed_kmh(test.inputs, reading)),
                all_rows=prediction_stats(all_rows.speed_kmh, every),
                output_range_kmh=(float(every.min()), float(every.max())),
            )
        )
    return results


ENGINE_RESISTANCES = "eqs. 5-6"
"""Data variant: AR and RR as `PaperEngine` computes them."""
TABLE5_RESISTANCES = "Table 5 constants"
"""Data variant: AR = c_a v^2, RR = c_r v with the constants Table 5 implies."""


def evaluate_published_variants(
    split: PaperSplit, cars: Sequence[CarSpec], whole_kmh: bool = False
) -> dict[str, list[PublishedEvaluation]]:
    """`evaluate_published` on the split as built and with Table 5's implied AR and RR.

    Args:
        split: the data set with exact speeds (AR and RR are recomputed from them).
        whole_kmh: score against speeds rounded to whole km/h.
    """
    evidence = table5_evidence(cars)
    constants = (evidence.drag_coefficient, evidence.rolling_coefficient)
    parts = (split.train, split.test, split.all_rows)
    variants = {
        ENGINE_RESISTANCES: parts,
        TABLE5_RESISTANCES: tuple(p.with_resistances(*constants) for p in parts),
    }
    if whole_kmh:
        variants = {k: tuple(p.with_whole_kmh() for p in v) for k, v in variants.items()}
    return {name: evaluate_published(*variant) for name, variant in variants.items()}
