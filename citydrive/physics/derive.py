"""Each car's `CarParams` from its `CarSpec`: for one car, or stacked for a mixed batch."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import fields, replace

import numpy as np

from citydrive.cars.spec import CarSpec
from citydrive.physics.params import (
    AIR_DENSITY,
    GRAVITY,
    ROLLING_RADIUS_UNDER_LOAD,
    ROLLING_RESISTANCE_COEFFICIENT,
    WHEEL_INERTIA,
    YAW_INERTIA_FACTOR,
    CarParams,
)
from citydrive.physics.shifting import optimal_upshift_speeds


def car_params(car: CarSpec) -> CarParams:
    """Parameters for one car (floats), with its full-throttle upshift speeds."""
    radius = car.tyre_radius_unloaded * ROLLING_RADIUS_UNDER_LOAD
    ratios = [-car.reverse_ratio * car.differential_ratio, 0.0]
    ratios += [g * car.differential_ratio for g in car.gear_ratios]
    peak_power_torque = car.peak_power / car.peak_power_speed
    curvature = (car.peak_torque - peak_power_torque) / (
        car.peak_power_speed - car.peak_torque_speed
    ) ** 2
    l_f, l_r = car.cg_to_front_axle, car.cg_to_rear_axle
    params = CarParams(
        mass=car.mass,
        effective_mass=car.mass + WHEEL_INERTIA / radius**2,
        wheel_radius=radius,
        driveline_efficiency=car.transmission_efficiency,
        overall_ratios=tuple(ratios),
        gear_count=car.gear_count,
        peak_torque=car.peak_torque,
        peak_torque_speed=car.peak_torque_speed,
        torque_curvature=curvature,
        idle_speed=car.idle_speed,
        redline_speed=car.redline_speed,
        drag_factor=0.5 * AIR_DENSITY * car.drag_coefficient * car.frontal_area,
        rolling_force=ROLLING_RESISTANCE_COEFFICIENT * car.mass * GRAVITY,
        max_brake_force=car.max_brake_force,
        grip=car.tyre_grip,
        front_drive=car.drive_axle == "front",
        front_load_fraction=car.front_axle_load_fraction,
        cg_height=car.cg_height,
        wheelbase=car.wheelbase,
        cg_to_front=l_f,
        cg_to_rear=l_r,
        yaw_inertia=YAW_INERTIA_FACTOR * car.mass * l_f * l_r,
        cornering_stiffness_front=car.cornering_stiffness_front,
        cornering_stiffness_rear=car.cornering_stiffness_rear,
        max_steer_angle=car.max_road_wheel_angle,
        upshift_speeds=(),
    )
    return replace(params, upshift_speeds=tuple(optimal_upshift_speeds(params)))


def stacked_params(cars: Sequence[CarSpec]) -> CarParams:
    """Parameters for a batch of (possibly different) cars, one array entry per car; the
    gear tables of cars with fewer gears are padded with their top gear."""
    singles = [car_params(car) for car in cars]
    width = max(len(p.overall_ratios) for p in singles)
    columns = {}
    for f in fields(CarParams):
        values = [getattr(p, f.name) for p in singles]
        if f.name in ("overall_ratios", "upshift_speeds"):
            values = [tuple(v) + (v[-1],) * (width - len(v)) for v in values]
        columns[f.name] = np.array(values)
    return CarParams(**columns)
