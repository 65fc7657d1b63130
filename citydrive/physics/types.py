"""The engine's value types: `Controls`, `VehicleState`, their batch forms, and `Engine`."""

from __future__ import annotations

import math
from dataclasses import dataclass, fields
from typing import Literal, Protocol

import numpy as np

from citydrive.cars.spec import RPM_TO_RAD_PER_S
from citydrive.units import to_kmh

Indicator = Literal["off", "left", "right", "hazard"]
INDICATORS: tuple[Indicator, ...] = ("off", "left", "right", "hazard")
TURN_SIDES: dict[str, Indicator] = {
    "l": "left",
    "L": "left",
    "t": "left",
    "r": "right",
    "R": "right",
    "T": "right",
}
"""SUMO link direction -> the indicator it needs (a turnaround `t` goes left in right-hand
traffic, `T` right in left-hand traffic)."""

KEEP_GEAR = -99
"""`ControlsBatch.gear_request` value meaning "keep the current gear"."""

REVERSE, NEUTRAL = -1, 0
"""Gear numbers of reverse and neutral; forward gears are 1, 2, ..."""


@dataclass(frozen=True)
class Controls:
    """What a driver does in one tick, normalised.

    steer: [-1, 1], +1 = full left lock (the paper's wheel at +110 deg).
    throttle, brake: pedal travel [0, 1].
    clutch: pedal travel [0, 1], 1 = pressed (disengaged).
    gear_request: -1 (R), 0 (N), 1..n; None keeps the gear. With an automatic box any
        forward number selects drive.
    indicator: "off", "left", "right" or "hazard".
    """

    steer: float = 0.0
    throttle: float = 0.0
    brake: float = 0.0
    clutch: float = 0.0
    gear_request: int | None = None
    indicator: Indicator = "off"

    def __post_init__(self) -> None:
        for name, low in (("steer", -1.0), ("throttle", 0.0), ("brake", 0.0), ("clutch", 0.0)):
            value = getattr(self, name)
            if not (isinstance(value, int | float) and math.isfinite(value)):
                raise ValueError(f"Controls.{name}: expected a finite number, got {value!r}")
            if not low <= value <= 1.0:
                raise ValueError(f"Controls.{name}: expected {low:g}..1, got {value!r}")
        if self.gear_request is not None and not (
            isinstance(self.gear_request, int) and self.gear_request >= REVERSE
        ):
            raise ValueError(
                f"Controls.gear_request: expected None or >= -1, got {self.gear_request!r}"
            )
        if self.indicator not in INDICATORS:
            raise ValueError(
                f"Controls.indicator: expected one of {INDICATORS}, got {self.indicator!r}"
            )


@dataclass(frozen=True)
class VehicleState:
    """The car at one instant. Position is the car's centre; heading is counter-clockwise
    from east [rad]; velocities are in the car's frame (x forward, y left)."""

    x: float = 0.0
    """East position of the car's centre [m]."""
    y: float = 0.0
    """North position of the car's centre [m]."""
    heading: float = 0.0
    """Heading, counter-clockwise from east [rad]."""
    speed: float = 0.0
    """Longitudinal speed, negative when reversing [m/s]."""
    lateral_speed: float = 0.0
    """Sideways speed of the centre of gravity, + to the left [m/s]."""
    yaw_rate: float = 0.0
    """Yaw rate, + counter-clockwise [rad/s]."""
    acceleration: float = 0.0
    """Longitudinal acceleration over the last step [m/s^2]."""
    engine_speed: float = 0.0
    """Crankshaft speed [rad/s]; 0 when the engine is off."""
    gear: int = 0
    """Engaged (or being engaged) gear: -1 R, 0 N, 1..n."""
    shift_remaining: float = 0.0
    """Time left in the current gear change, with no drive meanwhile [s]."""
    engine_running: bool = True
    """False once the engine has stalled."""
    road_wheel_angle: float = 0.0
    """Front road-wheel angle, + to the left [rad]."""
    odometer: float = 0.0
    """Distance travelled, forwards or backwards [m]."""

    @property
    def rpm(self) -> float:
        """Engine speed [rpm], for display."""
        return self.engine_speed / RPM_TO_RAD_PER_S

    @property
    def speed_kmh(self) -> float:
        """Longitudinal speed [km/h], for display."""
        return to_kmh(self.speed)


STATE_FIELDS: tuple[str, ...] = tuple(f.name for f in fields(VehicleState))


@dataclass
class VehicleBatch:
    """Many `VehicleState`s as one array per field (struct of arrays)."""

    x: np.ndarray
    y: np.ndarray
    heading: np.ndarray
    speed: np.ndarray
    lateral_speed: np.ndarray
    yaw_rate: np.ndarray
    acceleration: np.ndarray
    engine_speed: np.ndarray
    gear: np.ndarray
    shift_remaining: np.ndarray
    engine_running: np.ndarray
    road_wheel_angle: np.ndarray
    odometer: np.ndarray

    @classmethod
    def from_states(cls, states: list[VehicleState]) -> VehicleBatch:
        """Stack single states into a batch."""
        columns = {name: np.array([getattr(s, name) for s in states]) for name in STATE_FIELDS}
        columns["gear"] = columns["gear"].astype(np.int64)
        columns["engine_running"] = columns["engine_running"].astype(bool)
        return cls(
            **{
                k: v if k in ("gear", "engine_running") else v.astype(float)
                for k, v in columns.items()
            }
        )

    def __len__(self) -> int:
        return len(self.x)

    def state(self, index: int) -> VehicleState:
        """The `index`-th car as a `VehicleState`."""
        values = {name: getattr(self, name)[index].item() for name in STATE_FIELDS}
        return VehicleState(**values)


@dataclass
class ControlsBatch:
    """Many `Controls` as arrays; `gear_request` holds `KEEP_GEAR` for "keep"."""

    steer: np.ndarray
    throttle: np.ndarray
    brake: np.ndarray
    clutch: np.ndarray
    gear_request: np.ndarray

    @classmethod
    def from_controls(cls, controls: list[Controls]) -> ControlsBatch:
        """Stack single controls into a batch (the indicator plays no part in the physics)."""
        return cls(
            steer=np.array([c.steer for c in controls], dtype=float),
            throttle=np.array([c.throttle for c in controls], dtype=float),
            brake=np.array([c.brake for c in controls], dtype=float),
            clutch=np.array([c.clutch for c in controls], dtype=float),
            gear_request=np.array(
                [KEEP_GEAR if c.gear_request is None else c.gear_request for c in controls],
                dtype=np.int64,
            ),
        )


class Engine(Protocol):
    """A vehicle model: advances a car by `dt` under the driver's controls."""

    def step(self, state: VehicleState, controls: Controls, dt: float) -> VehicleState:
        """The state `dt` [s] later."""
        ...

    def step_batch(self, states: VehicleBatch, controls: ControlsBatch, dt: float) -> VehicleBatch:
        """The same for many cars at once."""
        ...

    def initial_state(self, x: float, y: float, heading: float) -> VehicleState:
        """A car standing at (x, y) [m] facing `heading` [rad], engine idling in neutral."""
        ...
