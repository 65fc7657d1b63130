"""The published LM-7 weights under both readings, and what Table 5 implies."""

from __future__ import annotations

import math

import numpy as np
import pytest

from citydrive.ann.paper.dataset import paper_dataset
from citydrive.ann.paper.published import (
    ENGINE_RESISTANCES,
    EQ9_OUTPUT_BIAS,
    EQ9_OUTPUT_WEIGHTS,
    PUBLISHED_NETWORK,
    TABLE4_COEFFICIENTS,
    TABLE5_RESISTANCES,
    evaluate_published_variants,
    published_speed_kmh,
    published_weights,
)
from citydrive.ann.paper.scaling import PaperScaling
from citydrive.ann.paper.table5 import ROUNDING_RMS_KMH, table5_evidence
from citydrive.cars import load_cars


@pytest.fixture(scope="module")
def split():
    return paper_dataset(np.random.default_rng(0))


@pytest.fixture(scope="module")
def evaluations(split):
    return evaluate_published_variants(split, load_cars())


def test_published_coefficients_as_printed():
    assert TABLE4_COEFFICIENTS.shape == (7, 11)
    assert TABLE4_COEFFICIENTS[0, 0] == -2.6294 and TABLE4_COEFFICIENTS[6, 10] == 1.6001
    assert TABLE4_COEFFICIENTS[4, 8] == -2.2789 and TABLE4_COEFFICIENTS[3, 7] == -5.6949
    # row sums and the sum of magnitudes of Table 4 as printed, a check on every digit's place
    row_sums = [10.0456, -9.8778, -2.622, -4.5654, -1.3392, -1.5527, 9.4348]
    np.testing.assert_allclose(TABLE4_COEFFICIENTS.sum(axis=1), row_sums, atol=1e-9)
    assert np.abs(TABLE4_COEFFICIENTS).sum() == pytest.approx(148.1349, abs=1e-9)
    assert EQ9_OUTPUT_WEIGHTS.tolist() == [
        1.8908,
        -0.0302,
        -0.0748,
        0.0119,
        -5.9185,
        -6.7632,
        6.7879,
    ]
    assert EQ9_OUTPUT_BIAS == 1.0795


def test_logsig_reading_is_the_network_with_table4_and_eq9_weights(split):
    inputs = split.all_rows.inputs
    scaled = PaperScaling().scale_inputs(inputs)
    network_output = PUBLISHED_NETWORK.outputs(published_weights(), scaled).ravel()
    np.testing.assert_allclose(
        PaperScaling().unscale_speed(network_output), published_speed_kmh(inputs, "logsig")
    )


def test_both_readings_give_finite_statistics(evaluations):
    for variant in (ENGINE_RESISTANCES, TABLE5_RESISTANCES):
        assert [e.reading for e in evaluations[variant]] == ["linear", "logsig"]
        for e in evaluations[variant]:
            for stats in (e.train, e.test, e.all_rows):
                assert all(math.isfinite(v) for v in stats.as_dict().values())


def test_logsig_reading_fits_and_fits_best_with_table5s_resistances(evaluations):
    engine = {e.reading: e for e in evaluations[ENGINE_RESISTANCES]}
    table5 = {e.reading: e for e in evaluations[TABLE5_RESISTANCES]}
    assert engine["logsig"].all_rows.rms < 0.5 * engine["linear"].all_rows.rms
    assert table5["logsig"].all_rows.rms < 0.5 * table5["linear"].all_rows.rms
    # AR, RR with the constants Table 5 implies: within ~1 km/h, as the paper's ~0.3 km/h
    assert table5["logsig"].test.rms < 1.0 and table5["logsig"].test.mape < 1.0
    assert table5["logsig"].all_rows.rms < 0.1 * engine["logsig"].all_rows.rms


def test_table5_evidence():
    evidence = table5_evidence(load_cars())
    assert evidence.traction_max[:2] == ("civic", 1)
    assert evidence.traction_max[2] == pytest.approx(4862.84, abs=0.005)
    assert evidence.traction_min_in_range[:2] == ("accent", 4)
    assert evidence.traction_min_in_range[2] == pytest.approx(1213.53, abs=0.005)
    assert set(evidence.fourth_gears_outside) == {"civic", "focus", "megane"}
    assert evidence.weakest_first_step[0] == "focus"
    assert evidence.speed_at_ar_max_kmh == pytest.approx(139.1, abs=0.1)
    assert evidence.speed_at_rr_max_kmh == pytest.approx(127.0, abs=0.1)
    assert evidence.rolling_coefficient == pytest.approx(11.04, abs=0.01)
    assert evidence.coefficient_ratio == pytest.approx(30.0, abs=0.1)
    assert evidence.implied_speed_max_kmh == pytest.approx(149.5, abs=0.1)
    assert abs(ROUNDING_RMS_KMH - 0.2887) < 1e-4
