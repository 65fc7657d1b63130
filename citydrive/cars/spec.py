"""`CarSpec`: one car's data in SI units, as loaded from `cars/<name>.yaml`."""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Literal

RPM_TO_RAD_PER_S = 2.0 * math.pi / 60.0
"""Factor from revolutions per minute to [rad/s]."""

INCH = 0.0254
"""One inch [m]."""

NOT_PHYSICS = ("sources", "eye_height", "field_of_view")
"""`CarSpec` fields that do not change how the car moves (where its values come from, and
the driver's view)."""


@dataclass(frozen=True)
class CarSpec:
    """A car: the paper's Table 1 values plus what a faithful engine needs, all in SI units.

    Engine speeds are angular speeds [rad/s]; `rpm` only appears at the file and display edges.
    """

    name: str
    """File stem, e.g. ``civic``."""
    model: str
    """Make and model for people, e.g. ``Honda Civic 1.6 LS``."""
    gear_ratios: tuple[float, ...]
    """Forward gear ratios x_g, first gear first [-]."""
    differential_ratio: float
    """Final drive ratio x_d [-]."""
    transmission_efficiency: float
    """Transmission efficiency n of the paper's Table 1 [-]."""
    wheel_size_in: float
    """Rim size as printed in Table 1 [in]; the paper used it as the wheel radius."""
    mass: float
    """Mass with driver as the paper used it [kg]."""
    drag_coefficient: float
    """Aerodynamic drag coefficient C_d [-]."""
    peak_torque: float
    """Peak engine torque [N m]."""
    peak_torque_speed: float
    """Engine speed of peak torque [rad/s]."""
    peak_power: float
    """Peak engine power [W]."""
    peak_power_speed: float
    """Engine speed of peak power [rad/s]."""
    idle_speed: float
    """Idle engine speed [rad/s]."""
    redline_speed: float
    """Rev limit [rad/s]."""
    reverse_ratio: float
    """Reverse gear ratio, as a positive number [-]."""
    drive_axle: Literal["front", "rear"]
    """Which axle the engine drives."""
    tyre_size: str
    """ISO tyre size, e.g. ``185/65 R14``."""
    tyre_radius_unloaded: float
    """Unloaded tyre radius from the tyre size [m]."""
    tyre_grip: float
    """Peak tyre-road friction coefficient on a dry road [-]."""
    cornering_stiffness_front: float
    """Cornering stiffness of the front axle (both tyres) [N/rad]."""
    cornering_stiffness_rear: float
    """Cornering stiffness of the rear axle (both tyres) [N/rad]."""
    frontal_area: float
    """Frontal area [m^2]."""
    length: float
    """Overall length [m]."""
    width: float
    """Overall width without mirrors [m]."""
    wheelbase: float
    """Wheelbase L [m]."""
    cg_height: float
    """Height of the centre of gravity [m]."""
    front_axle_load_fraction: float
    """Share of the static weight on the front axle [-]."""
    steering_ratio: float
    """Steering-wheel angle per road-wheel angle [-]."""
    max_road_wheel_angle: float
    """Road-wheel angle at full lock [rad]."""
    max_brake_force: float
    """Brake force of the whole car at full pedal, before tyre grip limits it [N]."""
    top_speed_reference: float | None
    """Published top speed [m/s], or None where none was found."""
    reference_times: Mapping[int, float | None] | None
    """Published 0-to-N km/h times [s] keyed by N, or None where none were found."""
    sources: Mapping[str, str] = field(default_factory=dict)
    """Where each value beyond Table 1 comes from, keyed by its path in the car file."""
    eye_height: float = 1.2
    """The driver's eye above the road [m] (the first-person camera)."""
    field_of_view: float = math.radians(70.0)
    """The first-person camera's horizontal field of view [rad]."""

    @property
    def cg_to_front_axle(self) -> float:
        """Distance from the centre of gravity to the front axle l_f [m]."""
        return self.wheelbase * (1.0 - self.front_axle_load_fraction)

    @property
    def cg_to_rear_axle(self) -> float:
        """Distance from the centre of gravity to the rear axle l_r [m]."""
        return self.wheelbase * self.front_axle_load_fraction

    @property
    def paper_wheel_radius(self) -> float:
        """The wheel radius the paper used: Table 1's wheel size in inches taken as radius [m]."""
        return self.wheel_size_in * INCH

    @property
    def gear_count(self) -> int:
        """Number of forward gears."""
        return len(self.gear_ratios)

    @property
    def peak_torque_rpm(self) -> float:
        """Engine speed of peak torque [rpm], for display."""
        return self.peak_torque_speed / RPM_TO_RAD_PER_S

    @property
    def peak_power_rpm(self) -> float:
        """Engine speed of peak power [rpm], for display."""
        return self.peak_power_speed / RPM_TO_RAD_PER_S
