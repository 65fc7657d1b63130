"""`PhysicsEngine`: the reference vehicle model, integrated in substeps inside each call."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Literal

from citydrive.cars.spec import CarSpec
from citydrive.physics.automatic_clutch import automatic_engagement
from citydrive.physics.derive import car_params, stacked_params
from citydrive.physics.gearbox import automatic_gear_change, manual_gear_change
from citydrive.physics.lateral import Planar, lateral_substep
from citydrive.physics.longitudinal import Longitudinal, longitudinal_substep
from citydrive.physics.mathops import ArrayMath, ScalarMath
from citydrive.physics.params import SUBSTEPS_PER_STEP
from citydrive.physics.types import (
    KEEP_GEAR,
    NEUTRAL,
    Controls,
    ControlsBatch,
    VehicleBatch,
    VehicleState,
)

Gearbox = Literal["manual", "automatic"]

RESTART_CLUTCH = 0.9
"""A stalled engine restarts once the clutch is pressed at least this far (or in neutral)."""


class PhysicsEngine:
    """The reference engine: torque curve, clutch, gearbox, engine braking, traction limit,
    brakes and a blended single-track lateral model.

    Args:
        car: one car, or several for `step_batch` over a mixed fleet (one car per entry).
        gearbox: "manual" (the driver works clutch and gears) or "automatic".
        substeps: internal integration steps per call.
    """

    name = "physics"

    def __init__(
        self,
        car: CarSpec | Sequence[CarSpec],
        gearbox: Gearbox = "manual",
        substeps: int = SUBSTEPS_PER_STEP,
    ):
        if gearbox not in ("manual", "automatic"):
            raise ValueError(f"gearbox: expected 'manual' or 'automatic', got {gearbox!r}")
        if isinstance(car, CarSpec):
            self.cars: tuple[CarSpec, ...] = (car,)
            self.params = car_params(car)
        else:
            self.cars = tuple(car)
            self.params = stacked_params(self.cars)
        self.car = self.cars[0]
        self.gearbox = gearbox
        self.substeps = substeps

    def initial_state(self, x: float = 0.0, y: float = 0.0, heading: float = 0.0) -> VehicleState:
        """A car standing at (x, y) [m] facing `heading` [rad], idling in neutral."""
        return VehicleState(
            x=x, y=y, heading=heading, engine_speed=float(self.cars[0].idle_speed), gear=NEUTRAL
        )

    def step(self, state: VehicleState, controls: Controls, dt: float) -> VehicleState:
        """The state `dt` [s] later."""
        if len(self.cars) != 1:
            raise ValueError("a PhysicsEngine built for several cars only steps batches")
        request = KEEP_GEAR if controls.gear_request is None else controls.gear_request
        return VehicleState(**_advance(self, state, controls, request, dt, ScalarMath))

    def step_batch(self, states: VehicleBatch, controls: ControlsBatch, dt: float) -> VehicleBatch:
        """The states of many cars `dt` [s] later."""
        return VehicleBatch(
            **_advance(self, states, controls, controls.gear_request, dt, ArrayMath)
        )


def _advance(engine: PhysicsEngine, s, u, request, dt: float, xp) -> dict:
    """The model for one step, on floats or arrays; returns the new state's fields."""
    p = engine.params
    automatic = engine.gearbox == "automatic"
    running = s.engine_running
    engine_speed = s.engine_speed
    if automatic:
        gear, shift_remaining = automatic_gear_change(
            p, s.gear, s.shift_remaining, s.speed, request, u.throttle, xp
        )
        restart = xp.logical_not(running) & (gear == NEUTRAL)
    else:
        gear, shift_remaining = manual_gear_change(
            p, s.gear, s.shift_remaining, s.speed, request, xp
        )
        restart = xp.logical_not(running) & ((u.clutch >= RESTART_CLUTCH) | (gear == NEUTRAL))
    running = running | restart
    engine_speed = xp.where(restart, xp.maximum(engine_speed, p.idle_speed), engine_speed)

    ratio = xp.lookup(p.overall_ratios, gear + 1)
    steer_angle = u.steer * p.max_steer_angle
    h = dt / engine.substeps
    long = Longitudinal(s.speed, engine_speed, running, s.acceleration)
    planar = Planar(s.x, s.y, s.heading, s.speed, s.lateral_speed, s.yaw_rate)
    odometer = s.odometer
    for _ in range(engine.substeps):
        drive_possible = (gear != NEUTRAL) & (shift_remaining <= 0.0)
        if automatic:
            driveline = long.speed * ratio / p.wheel_radius
            engagement = automatic_engagement(p, long.engine_speed, driveline, xp)
        else:
            engagement = 1.0 - u.clutch
        engagement = xp.where(drive_possible, engagement, 0.0)
        long = longitudinal_substep(p, long, ratio, engagement, u.throttle, u.brake, h, xp)
        planar.speed = long.speed
        planar = lateral_substep(p, planar, steer_angle, long.acceleration, h, xp)
        long.speed = planar.speed
        odometer = odometer + h * xp.absolute(long.speed)
        shift_remaining = xp.maximum(shift_remaining - h, 0.0)

    return {
        "x": planar.x,
        "y": planar.y,
        "heading": planar.heading,
        "speed": planar.speed,
        "lateral_speed": planar.lateral_speed,
        "yaw_rate": planar.yaw_rate,
        "acceleration": (planar.speed - s.speed) / dt,
        "engine_speed": long.engine_speed,
        "gear": gear,
        "shift_remaining": shift_remaining,
        "engine_running": long.running,
        "road_wheel_angle": steer_angle,
        "odometer": odometer,
    }
