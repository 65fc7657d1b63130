"""The city room: SUMO through libsumo (the only package that imports it) — the simulation
process, background traffic, the learner's car as a real SUMO vehicle, the per-tick
`WorldSnapshot` read from it, set pieces placed in it, and the network zoo built with the
wheel's netgenerate and netconvert.

The plain world model (snapshots, road geometry, routes, the route path) is
`citydrive.world`, which needs no SUMO. Nothing here is imported eagerly: each name loads
its module, and with it libsumo, on first use.
"""

from __future__ import annotations

from importlib import import_module
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from citydrive.city.city import BareRunResult, City, TickCosts, bare_run
    from citydrive.city.ego import EgoBridge
    from citydrive.city.sumo_process import SumoProcess
    from citydrive.city.traffic import TrafficSpec, traffic_file

_MODULES = {
    "BareRunResult": "citydrive.city.city",
    "City": "citydrive.city.city",
    "TickCosts": "citydrive.city.city",
    "bare_run": "citydrive.city.city",
    "EgoBridge": "citydrive.city.ego",
    "SumoProcess": "citydrive.city.sumo_process",
    "TrafficSpec": "citydrive.city.traffic",
    "traffic_file": "citydrive.city.traffic",
}


def __getattr__(name: str) -> Any:
    module = _MODULES.get(name)
    if module is None:
        raise AttributeError(f"module 'citydrive.city' has no attribute '{name}'")
    return getattr(import_module(module), name)


__all__ = [
    "BareRunResult",
    "City",
    "EgoBridge",
    "SumoProcess",
    "TickCosts",
    "TrafficSpec",
    "bare_run",
    "traffic_file",
]
