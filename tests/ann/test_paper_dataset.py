"""The paper data set from PaperEngine: sizes, test spread, ranges beside Table 5, physics."""

from __future__ import annotations

from collections import Counter

import numpy as np
import pytest

from citydrive.ann.paper.dataset import (
    TEST_SIZE,
    TRAIN_SIZE,
    acceleration_samples,
    allocate_test_points,
    paper_dataset,
    split_samples,
    split_with_whole_kmh,
)
from citydrive.ann.paper.scaling import PAPER_INPUT_NAMES
from citydrive.physics.paper import PAPER_AIR_DENSITY, PAPER_FRONTAL_AREA


@pytest.fixture(scope="module")
def chained():
    return acceleration_samples(start="chained")


@pytest.fixture(scope="module")
def from_rest():
    return acceleration_samples(start="rest")


def _keys(samples):
    columns = zip(samples.car, samples.gear, samples.column("T"), strict=True)
    return {(car, gear, round(time, 1)) for car, gear, time in columns}


@pytest.mark.parametrize("which", ["chained", "from_rest"])
def test_sizes_and_disjoint_sets(which, request):
    samples = request.getfixturevalue(which)
    split = split_samples(samples, np.random.default_rng(0))
    assert len(split.train) == TRAIN_SIZE == 1874 and len(split.test) == TEST_SIZE == 40
    assert not _keys(split.train) & _keys(split.test)
    assert len(_keys(samples)) == len(samples)  # every row is one (car, gear, time)


def test_chained_runs_spread_two_test_points_over_each_of_20_groups(chained):
    split = split_samples(chained, np.random.default_rng(0))
    groups = chained.groups()
    assert len(groups) == 20
    assert sorted(c for c, g in groups if g == 4) == ["accent", "marea"]
    assert Counter(zip(split.test.car, split.test.gear, strict=True)) == dict.fromkeys(groups, 2)
    assert split.test_counts == dict.fromkeys(groups, 2)


def test_runs_from_rest_give_24_groups_balanced_by_gear_and_car(from_rest):
    split = split_samples(from_rest, np.random.default_rng(3))
    counts = Counter(zip(split.test.car, split.test.gear, strict=True))
    assert len(from_rest.groups()) == 24 and set(counts) == set(from_rest.groups())
    assert sorted(Counter(counts.values()).items()) == [(1, 8), (2, 16)]
    assert set(Counter(split.test.gear).values()) == {10}
    assert set(Counter(split.test.car).values()) <= {6, 7}


def test_allocation_with_uneven_groups_still_gives_every_group_a_point():
    groups = [("a", 1), ("a", 2), ("b", 1), ("c", 1), ("c", 2), ("c", 3), ("d", 1)]
    counts = allocate_test_points(groups, 40, np.random.default_rng(0))
    assert sum(counts.values()) == 40 and min(counts.values()) >= 5 and max(counts.values()) <= 6


def test_split_is_deterministic_in_the_seed(chained):
    first = split_samples(chained, np.random.default_rng(5))
    again = split_samples(chained, np.random.default_rng(5))
    other = split_samples(chained, np.random.default_rng(6))
    np.testing.assert_array_equal(first.test.inputs, again.test.inputs)
    np.testing.assert_array_equal(first.train.speed_kmh, again.train.speed_kmh)
    assert not np.array_equal(first.test.inputs, other.test.inputs)


def test_chained_ranges_match_table5_except_the_resistances_and_speed(chained):
    rows = {r.name: r for r in chained.range_comparison()}
    assert {name for name, r in rows.items() if not r.inside} == {"AR", "RR", "v"}
    assert rows["TF"].data_min == pytest.approx(1213.53, abs=0.005)
    assert rows["TF"].data_max == pytest.approx(4862.84, abs=0.005)
    assert rows["x_g"].data_min == 0.97 and rows["T"].data_max == pytest.approx(40.9)
    # eqs. 5-6 resist more than the paper's program did (see table5): AR, RR above Table 5
    assert rows["RR"].data_max > 458.5 and rows["AR"].data_max > 635.33
    assert rows["v"].data_min >= 1.0


def test_runs_from_rest_fall_outside_table5_where_the_paper_had_no_rows(from_rest):
    outside = {r.name for r in from_rest.range_comparison() if not r.inside}
    assert outside == {"x_g", "AR", "RR", "TF", "v"}  # Civic 4th 0.91, Megane 4th 1157 N, ...


@pytest.mark.parametrize("which", ["chained", "from_rest"])
def test_rows_follow_the_papers_equations(which, request):
    samples = request.getfixturevalue(which)
    v = samples.speed_kmh / 3.6
    np.testing.assert_allclose(samples.column("RR"), 13.0 * v)
    drag = 0.5 * samples.column("C_d") * PAPER_FRONTAL_AREA * PAPER_AIR_DENSITY
    np.testing.assert_allclose(samples.column("AR"), drag * v**2)
    ratio = samples.column("x_g") * samples.column("x_d") * 0.8 / samples.column("R_w")
    accent = samples.car == "accent"  # Table 1: efficiency 0.75 for the Accent, 0.8 otherwise
    ratio[accent] *= 0.75 / 0.8
    torque = samples.column("TF") / ratio
    assert set(np.round(torque).astype(int)) == {136, 137, 145, 150, 152}
    times = np.round(samples.column("T") / 0.1, 6)
    np.testing.assert_array_equal(times, np.round(times))
    for car in set(samples.car):
        for gear in (1, 2, 3, 4):
            rows = (samples.car == car) & (samples.gear == gear)
            assert np.all(np.diff(samples.speed_kmh[rows]) > 0.0)


def test_input_columns_are_in_table4_order(chained):
    assert PAPER_INPUT_NAMES == ("T", "M", "R_w", "C_d", "G", "x_g", "x_d", "AR", "RR", "TF")
    civic_first = chained.subset(np.flatnonzero(chained.car == "civic")[:1])
    t, mass, radius, cd, gear, xg, xd, *_ = civic_first.inputs[0]
    assert (t, mass, radius, cd, gear, xg, xd) == pytest.approx(
        (0.1, 1096.0, 14 * 0.0254, 0.3, 1.0, 3.46, 4.11)
    )


def test_whole_kmh_rounds_every_target():
    split = split_with_whole_kmh(paper_dataset(np.random.default_rng(0)))
    for part in (split.train, split.test, split.all_rows):
        np.testing.assert_array_equal(part.speed_kmh, np.round(part.speed_kmh))
