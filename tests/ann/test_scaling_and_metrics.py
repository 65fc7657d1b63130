"""Eq. 10 scaling with Table 5's ranges, the fitted min-max scaler, and the statistics."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from citydrive.ann.paper.metrics import (
    mape,
    prediction_stats,
    r2_absolute_fraction,
    r2_determination,
    rms,
)
from citydrive.ann.paper.scaling import PAPER_INPUT_NAMES, MinMaxScaler, PaperScaling, eq10_scale
from citydrive.ann.paper.table5 import TABLE5_RANGES


def test_table5_minima_and_maxima_go_to_0_1_and_0_9_and_r_w_c_d_pass_through():
    passed = {"R_w": (0.3302, 0.381), "C_d": (0.3, 0.3)}
    ranges = [passed.get(name) or TABLE5_RANGES[name] for name in PAPER_INPUT_NAMES]
    physical = np.array(ranges).T  # row 0: minima, row 1: maxima
    scaled = PaperScaling().scale_inputs(physical)
    for column, name in enumerate(PAPER_INPUT_NAMES):
        if name in passed:
            np.testing.assert_array_equal(scaled[:, column], physical[:, column])
        else:
            np.testing.assert_allclose(scaled[:, column], [0.1, 0.9])


def test_speed_scaling_by_hand_and_no_clipping():
    scaling = PaperScaling()
    assert scaling.scale_speed(75.0) == pytest.approx(0.8 * 74.0 / 148.0 + 0.1)
    assert scaling.scale_speed(163.7) > 0.9  # outside Table 5's range: not clipped
    assert eq10_scale(-1.0, 0.0, 1.0) == pytest.approx(-0.7)


@given(st.floats(min_value=-50.0, max_value=300.0, allow_nan=False))
def test_speed_round_trip(speed):
    scaling = PaperScaling()
    assert scaling.unscale_speed(scaling.scale_speed(speed)) == pytest.approx(speed, abs=1e-9)


def test_min_max_scaler_round_trip_and_constant_columns():
    data = np.array([[1.0, 5.0, 2.0], [3.0, 5.0, 4.0], [2.0, 5.0, 0.0]])
    scaler = MinMaxScaler.fit(data)
    scaled = scaler.transform(data)
    np.testing.assert_allclose(scaled.min(axis=0), [0.1, 0.5, 0.1])
    np.testing.assert_allclose(scaled.max(axis=0), [0.9, 0.5, 0.9])
    np.testing.assert_allclose(scaler.inverse_transform(scaled), data)


def test_statistics_by_hand():
    targets = np.array([10.0, 20.0, 40.0])
    outputs = np.array([11.0, 18.0, 40.0])
    assert rms(targets, outputs) == pytest.approx(np.sqrt(5.0 / 3.0))
    assert r2_absolute_fraction(targets, outputs) == pytest.approx(1.0 - 5.0 / (121 + 324 + 1600))
    mean = targets.mean()
    assert r2_determination(targets, outputs) == pytest.approx(
        1.0 - 5.0 / np.sum((targets - mean) ** 2)
    )
    assert mape(targets, outputs) == pytest.approx(100.0 * (0.1 + 0.1 + 0.0) / 3.0)
    stats = prediction_stats(targets, outputs)
    assert stats.as_dict()["mape"] == pytest.approx(20.0 / 3.0)


def test_the_papers_r2_is_not_the_coefficient_of_determination():
    targets = np.linspace(100.0, 101.0, 20)
    outputs = np.full(20, targets.mean())  # no better than the mean
    assert r2_determination(targets, outputs) == pytest.approx(0.0, abs=1e-12)
    assert r2_absolute_fraction(targets, outputs) > 0.9999


def test_statistics_reject_mismatched_sizes():
    with pytest.raises(ValueError, match="sizes"):
        rms([1.0, 2.0], [1.0])
