"""The paper's data set from `PaperEngine`: full-throttle runs of the six cars in gears 1-4.

How the runs are made (Table 5 shows the paper's higher gears did not start from rest, see
`table5`):
  * "chained" (default): one full-throttle run per car from rest; each gear runs until the
    engine would reach the acceleration test's upshift speed (6250 rpm, or 2 % under the
    redline where that is lower), then the next gear takes over at that speed. T is the time
    since the car left rest.
  * "rest": each gear's run starts from rest; T is the time since that start.
In both, a gear's run also ends when the speed stops rising (a 4th gear engaged above its top
speed adds no rows, as in the paper's set, which has no 4th-gear rows for three cars) and the
run ends at the time cap T = 40.9 s (Table 5's T max). Steps are dt = 0.1 s. AR and RR are
those of the speed reached at the end of the step (the row's v), as Table 5's minima show the
paper recorded them (nonzero at T = 0.1 s). With the six shipped cars, chained runs all reach
the cap: 6 x 409 = 2454 rows, within Table 5's ranges except AR, RR and v (eqs. 5-6 are not
the paper program's constants; see `table5`). Runs from rest give 5852 rows and also leave
Table 5 in x_g, TF and v (below 1 km/h in the first steps of gears 2-4).

Test points: 40, spread equally over the (car, gear) groups that have rows, at random times.
With n groups each gets 40 // n; the 40 % n left over go one each to groups chosen so that
each gear gets an equal share (as near as can be) and the cars take turns, in an order drawn
from the Generator. Chained runs give 20 groups (18 + the Accent's and Marea's 4th gears): 2
each. Runs from rest give 24: 16 groups get 2 and 8 get 1. The 1874 training samples are
drawn uniformly without replacement from the remaining rows.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field, replace
from typing import Literal

import numpy as np

from citydrive.ann.paper.scaling import PAPER_INPUT_NAMES
from citydrive.ann.paper.table5 import RangeRow, compare_ranges
from citydrive.cars import CarSpec, load_cars
from citydrive.physics.acceleration import upshift_engine_speeds
from citydrive.physics.paper import (
    PAPER_STEP,
    PaperEngine,
    paper_air_resistance,
    paper_rolling_resistance,
    paper_traction_force,
)
from citydrive.physics.types import Controls
from citydrive.units import KMH_PER_M_S

RunStart = Literal["chained", "rest"]
RUN_STARTS: tuple[RunStart, ...] = ("chained", "rest")

PAPER_GEARS = (1, 2, 3, 4)
"""Gears of the paper's runs."""
TIME_CAP = 40.9
"""Longest acceleration time recorded, Table 5's T max [s]."""
TRAIN_SIZE = 1874
"""Training samples in the paper [-]."""
TEST_SIZE = 40
"""Test samples in the paper [-]."""


@dataclass(frozen=True)
class SpeedSamples:
    """Rows of the data set: the ten inputs (physical units) and the speed reached."""

    inputs: np.ndarray
    """(samples, 10) in `PAPER_INPUT_NAMES` order: T [s], M [kg], R_w [m], C_d, G, x_g, x_d,
    AR [N], RR [N], TF [N]."""
    speed_kmh: np.ndarray
    """Speed at the end of the step, the net's target v [km/h]."""
    car: np.ndarray
    """Car name of each row."""
    gear: np.ndarray
    """Gear of each row."""

    def __len__(self) -> int:
        return len(self.speed_kmh)

    def subset(self, index: np.ndarray) -> SpeedSamples:
        """The rows at `index` (integer positions or a boolean mask)."""
        return SpeedSamples(
            self.inputs[index], self.speed_kmh[index], self.car[index], self.gear[index]
        )

    def column(self, name: str) -> np.ndarray:
        """One input by its name in `PAPER_INPUT_NAMES`, or "v" for the speed [km/h]."""
        if name == "v":
            return self.speed_kmh
        return self.inputs[:, PAPER_INPUT_NAMES.index(name)]

    def groups(self) -> list[tuple[str, int]]:
        """The (car, gear) pairs that have rows, sorted."""
        return sorted({(str(c), int(g)) for c, g in zip(self.car, self.gear, strict=True)})

    def with_resistances(self, drag_per_v2: float, rolling_per_v: float) -> SpeedSamples:
        """The same rows with AR = drag_per_v2 v^2 [N] and RR = rolling_per_v v [N] instead of
        eqs. 5-6, v being each row's speed [m/s]."""
        inputs = self.inputs.copy()
        speed = self.speed_kmh / KMH_PER_M_S
        inputs[:, PAPER_INPUT_NAMES.index("AR")] = drag_per_v2 * speed**2
        inputs[:, PAPER_INPUT_NAMES.index("RR")] = rolling_per_v * speed
        return replace(self, inputs=inputs)

    def with_whole_kmh(self) -> SpeedSamples:
        """The same rows with the speed rounded to whole km/h, as the paper's program shows it."""
        return replace(self, speed_kmh=np.round(self.speed_kmh))

    def range_comparison(self) -> list[RangeRow]:
        """Min/max of each Table 5 quantity here beside Table 5's."""
        names = ("T", "M", "G", "x_g", "x_d", "AR", "RR", "TF", "v")
        return compare_ranges({name: self.column(name) for name in names})


def _row(car: CarSpec, gear: int, time: float, speed: float) -> list[float]:
    return [
        time,
        car.mass,
        car.paper_wheel_radius,
        car.drag_coefficient,
        float(gear),
        car.gear_ratios[gear - 1],
        car.differential_ratio,
        paper_air_resistance(car, speed),
        paper_rolling_resistance(speed),
        paper_traction_force(car, gear),
    ]


def car_runs(
    car: CarSpec, start: RunStart = "chained", time_cap: float = TIME_CAP
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The rows of one car's full-throttle runs: (inputs, speeds [km/h], gears)."""
    if start not in RUN_STARTS:
        raise ValueError(f"start: expected one of {RUN_STARTS}, got {start!r}")
    engine = PaperEngine(car)
    shift_at = upshift_engine_speeds(engine)
    last_step = round(time_cap / PAPER_STEP)
    rows, speeds, gears = [], [], []
    state, step = engine.initial_state(), 0
    for gear in PAPER_GEARS:
        if start == "rest":
            state, step = engine.initial_state(), 0
        controls = Controls(throttle=1.0, gear_request=gear)
        while step < last_step:
            following = engine.step(state, controls, PAPER_STEP)
            if following.engine_speed >= shift_at[gear + 1] or following.speed <= state.speed:
                break
            state, step = following, step + 1
            rows.append(_row(car, gear, round(step * PAPER_STEP, 10), state.speed))
            speeds.append(KMH_PER_M_S * state.speed)
            gears.append(gear)
    return np.array(rows).reshape(-1, len(PAPER_INPUT_NAMES)), np.array(speeds), np.array(gears)


def acceleration_samples(
    cars: Sequence[CarSpec] | None = None,
    start: RunStart = "chained",
    time_cap: float = TIME_CAP,
) -> SpeedSamples:
    """Every row of every car's runs (default: the six shipped cars)."""
    parts = [(car.name, *car_runs(car, start, time_cap)) for car in (cars or load_cars())]
    return SpeedSamples(
        inputs=np.concatenate([p[1] for p in parts]),
        speed_kmh=np.concatenate([p[2] for p in parts]),
        car=np.concatenate([np.full(len(p[2]), p[0]) for p in parts]),
        gear=np.concatenate([p[3] for p in parts]).astype(int),
    )


def allocate_test_points(
    groups: Sequence[tuple[str, int]], test_size: int, rng: np.random.Generator
) -> dict[tuple[str, int], int]:
    """How many test points each (car, gear) group gets (see the module's docstring)."""
    if not groups:
        raise ValueError("groups: expected at least one (car, gear) group")
    base, extra = divmod(test_size, len(groups))
    counts = dict.fromkeys(groups, base)
    gears = [int(g) for g in rng.permutation(sorted({g for _, g in groups}))]
    car_order = [str(c) for c in rng.permutation(sorted({c for c, _ in groups}))]
    per_gear, spare = divmod(extra, len(gears))
    turn, left_over = 0, 0
    for position, gear in enumerate(gears):
        quota = per_gear + (1 if position < spare else 0)
        rotated = car_order[turn % len(car_order) :] + car_order[: turn % len(car_order)]
        chosen = [car for car in rotated if (car, gear) in counts][:quota]
        for car in chosen:
            counts[(car, gear)] += 1
        turn += len(chosen)
        left_over += quota - len(chosen)
    if left_over:
        untouched = [g for g in groups if counts[g] == base]
        for index in rng.choice(len(untouched), size=left_over, replace=False):
            counts[untouched[index]] += 1
    return counts


@dataclass(frozen=True)
class PaperSplit:
    """The paper's training and test sets, and every row they were drawn from."""

    train: SpeedSamples
    test: SpeedSamples
    all_rows: SpeedSamples
    test_counts: dict[tuple[str, int], int] = field(default_factory=dict)
    """Test points per (car, gear) group."""


def split_with_whole_kmh(split: PaperSplit) -> PaperSplit:
    """`split` with every speed rounded to whole km/h (training and test targets alike)."""
    return PaperSplit(
        train=split.train.with_whole_kmh(),
        test=split.test.with_whole_kmh(),
        all_rows=split.all_rows.with_whole_kmh(),
        test_counts=split.test_counts,
    )


def split_samples(
    samples: SpeedSamples,
    rng: np.random.Generator,
    train_size: int = TRAIN_SIZE,
    test_size: int = TEST_SIZE,
) -> PaperSplit:
    """Test points spread over the (car, gear) groups; training samples from the rest."""
    counts = allocate_test_points(samples.groups(), test_size, rng)
    test_index = []
    for (car, gear), count in counts.items():
        members = np.flatnonzero((samples.car == car) & (samples.gear == gear))
        if count > len(members):
            raise ValueError(f"{car} gear {gear}: {len(members)} rows, {count} test points asked")
        test_index.extend(rng.choice(members, size=count, replace=False))
    test_index = np.sort(np.array(test_index, dtype=int))
    rest = np.setdiff1d(np.arange(len(samples)), test_index)
    if len(rest) < train_size:
        raise ValueError(f"{len(rest)} rows left after the test points, {train_size} asked")
    train_index = np.sort(rng.choice(rest, size=train_size, replace=False))
    return PaperSplit(
        train=samples.subset(train_index),
        test=samples.subset(test_index),
        all_rows=samples,
        test_counts=counts,
    )


def paper_dataset(
    rng: np.random.Generator,
    cars: Sequence[CarSpec] | None = None,
    start: RunStart = "chained",
) -> PaperSplit:
    """The paper's 1874 training and 40 test samples from `PaperEngine` runs."""
    return split_samples(acceleration_samples(cars, start), rng)
