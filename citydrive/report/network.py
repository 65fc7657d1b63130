"""Finding a lesson's road network again, for the map and the route's length.

The log names the network by the absolute path it had when the lesson ran; a log copied to
another machine finds the shipped network of the same file name instead. Without either the
report is still made, with no roads on the map and no route completion.
"""

from __future__ import annotations

from pathlib import Path

from citydrive.resources import data_folder
from citydrive.world.errors import CityError
from citydrive.world.geometry import RoadGeometry


def network_path(recorded: str | None) -> Path | None:
    """The network file for the path a lesson recorded, or None if it cannot be found."""
    if not recorded:
        return None
    path = Path(recorded)
    if path.is_file():
        return path
    shipped = sorted(data_folder("networks").glob(f"*/{path.name}"))
    return shipped[0] if shipped else None


def load_geometry(recorded: str | None) -> RoadGeometry | None:
    """The network's geometry (sumolib), or None if the file is missing or unreadable."""
    path = network_path(recorded)
    if path is None:
        return None
    try:
        return RoadGeometry.load(path)
    except CityError:
        return None


def route_edge_lengths(geometry: RoadGeometry | None, route: list[str]) -> dict[str, float]:
    """Length of each route edge the network has [m]."""
    if geometry is None:
        return {}
    return {edge: geometry.edge_length(edge) for edge in route if geometry.has_edge(edge)}
