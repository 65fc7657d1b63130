"""Per-car and per-gear constants of the network engine's step, looked up once per car rather
than computed every step: for one car (floats by gear) and for a batch (arrays, one row per
car)."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from citydrive.ann.surrogate.step import GearValues, constant_inputs, gear_values
from citydrive.cars.spec import CarSpec
from citydrive.physics.derive import car_params, stacked_params
from citydrive.physics.params import CarParams


class OneCarTables:
    """One car's `GearValues` and constant inputs by gear (floats).

    Args:
        car: the car.
        automatic: True for an automatic gearbox.
    """

    def __init__(self, car: CarSpec, automatic: bool):
        self.params: CarParams = car_params(car)
        count = len(self.params.overall_ratios)
        self.gears = {i - 1: gear_values(self.params, i) for i in range(count)}
        self.constants = {
            i - 1: constant_inputs(car, self.params, automatic, i) for i in range(count)
        }

    def __call__(self, gear: int) -> GearValues:
        """The engaged gear's values."""
        return self.gears[gear]


class FleetTables:
    """`GearValues` and constant inputs of a batch of cars, one row per car; gear tables of
    cars with fewer gears are padded with their top gear (as `stacked_params`).

    Args:
        cars: one car per batch entry.
        automatic: True for automatic gearboxes.
    """

    def __init__(self, cars: Sequence[CarSpec], automatic: bool):
        singles = [car_params(c) for c in cars]
        self.params: CarParams = stacked_params(cars)
        width = max(len(p.overall_ratios) for p in singles)
        values, constants = [], []
        for car, p in zip(cars, singles, strict=True):
            top = len(p.overall_ratios) - 1
            gears = [gear_values(p, min(i, top)) for i in range(width)]
            values.append(
                [(g.ratio, g.rho, g.grip_factor, g.locked_per_g, g.braking_per_g) for g in gears]
            )
            constants.append(
                [constant_inputs(car, p, automatic, min(i, top)) for i in range(width)]
            )
        self.values = np.array(values, dtype=float)
        """(cars, gear index, 5): ratio, rho, grip factor, locked accelerations per force."""
        self.constants = np.array(constants, dtype=float)
        """(cars, gear index, constant inputs)."""
        self.rows = np.arange(len(cars))

    def __call__(self, gear: np.ndarray) -> GearValues:
        """Each car's engaged gear's values."""
        picked = self.values[self.rows, gear + 1]
        return GearValues(*(picked[:, i] for i in range(picked.shape[1])))

    def constant_inputs(self, gear: np.ndarray) -> np.ndarray:
        """(cars, constant inputs) in each car's engaged gear."""
        return self.constants[self.rows, gear + 1]
