"""Vehicle physics: value types, the paper's engine and the reference engine."""

from citydrive.physics.paper import PaperEngine
from citydrive.physics.reference import PhysicsEngine
from citydrive.physics.types import (
    Controls,
    ControlsBatch,
    Engine,
    VehicleBatch,
    VehicleState,
)

__all__ = [
    "Controls",
    "ControlsBatch",
    "Engine",
    "PaperEngine",
    "PhysicsEngine",
    "VehicleBatch",
    "VehicleState",
]
