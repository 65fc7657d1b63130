"""`ControlSource`: what every driver offers the lesson loop."""

from __future__ import annotations

from typing import Protocol

from citydrive.physics.types import Controls, VehicleState
from citydrive.world.snapshot import WorldSnapshot


class ControlSource(Protocol):
    """A driver: a person's device, a script, or the autopilot. All return `Controls`."""

    name: str

    def next_controls(
        self, t: float, state: VehicleState, snapshot: WorldSnapshot | None
    ) -> Controls:
        """The controls for the tick starting at `t` [s], seeing the car's `state` and the
        world's last `WorldSnapshot` (None before the first tick)."""
        ...
