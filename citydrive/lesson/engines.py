"""Engines by name, as the command line and lesson files name them: the reference and the
paper's (`physics`, `paper`) and the ANN engine (`ann`), whose networks compute every step."""

from __future__ import annotations

from citydrive.ann import NetworkEngine
from citydrive.cars.spec import CarSpec
from citydrive.physics.paper import PaperEngine
from citydrive.physics.reference import Gearbox, PhysicsEngine
from citydrive.physics.types import Engine

ENGINE_NAMES = ("physics", "paper", "ann")
"""Engines a lesson or the acceleration test can use."""


def make_engine(name: str, car: CarSpec, gearbox: Gearbox = "manual") -> Engine:
    """The engine called `name` for `car`.

    Raises:
        ValueError: `name` is not one of `ENGINE_NAMES`.
    """
    if name == "physics":
        return PhysicsEngine(car, gearbox=gearbox)
    if name == "paper":
        return PaperEngine(car)
    if name == "ann":
        return NetworkEngine(car, gearbox=gearbox)
    raise ValueError(f"engine: expected one of {', '.join(ENGINE_NAMES)}, got {name!r}")
