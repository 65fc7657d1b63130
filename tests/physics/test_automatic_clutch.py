"""The automatic's clutch law: where it starts to close, over what band, and the same figures
from floats and arrays."""

from __future__ import annotations

import numpy as np
import pytest

from citydrive.cars import load_car
from citydrive.physics.automatic_clutch import (
    CLOSING_BAND,
    DRIVELINE_CLOSING_START,
    ENGINE_CLOSING_START,
    automatic_engagement,
)
from citydrive.physics.derive import car_params
from citydrive.physics.mathops import ArrayMath, ScalarMath


@pytest.fixture(scope="module")
def p():
    return car_params(load_car("civic"))


def test_the_clutch_closes_over_its_band_above_the_engine_start(p):
    start = ENGINE_CLOSING_START * p.idle_speed
    assert automatic_engagement(p, start, 0.0, ScalarMath) == 0.0
    half_way = automatic_engagement(p, start + 0.5 * CLOSING_BAND, 0.0, ScalarMath)
    assert half_way == pytest.approx(0.5)
    assert automatic_engagement(p, start + 2.0 * CLOSING_BAND, 0.0, ScalarMath) == 1.0


def test_the_driveline_closes_it_whatever_its_sign_and_the_engine(p):
    start = DRIVELINE_CLOSING_START * p.idle_speed
    for driveline in (start + CLOSING_BAND, -(start + CLOSING_BAND)):
        assert automatic_engagement(p, 0.0, driveline, ScalarMath) == 1.0
    assert automatic_engagement(p, 0.0, start, ScalarMath) == 0.0


def test_floats_and_arrays_give_the_same_figures(p):
    rng = np.random.default_rng(1)
    engine, driveline = rng.uniform(0.0, 300.0, 50), rng.uniform(-300.0, 300.0, 50)
    batch = automatic_engagement(p, engine, driveline, ArrayMath)
    pairs = zip(engine.tolist(), driveline.tolist(), strict=True)
    one = [automatic_engagement(p, w, d, ScalarMath) for w, d in pairs]
    assert batch.tolist() == one
