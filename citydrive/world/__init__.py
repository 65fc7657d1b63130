"""The world model, with no SUMO in it: what a tick of the lesson looks like
(`WorldSnapshot` and its parts), where things are (pose, footprint), the road network as
geometry and topology (`RoadGeometry`, from the net file through sumolib), which links a
car may drive (`drive_graph`), routes and the one path a route is driven on (`route_path`),
turnarounds, the drivable area, curvature, junction events and links, and set-piece specs.

Rules, drivers, the viewer, the server and reports read these; the libsumo adapter in
`citydrive.city` fills them in.
"""

from __future__ import annotations

from citydrive.world.errors import CityError
from citydrive.world.geometry import Connection, LaneInfo, RoadGeometry
from citydrive.world.pose import Pose
from citydrive.world.snapshot import (
    JunctionEntry,
    JunctionExit,
    Leader,
    NearbyVehicle,
    NextSignal,
    NextStop,
    WorldSnapshot,
)

__all__ = [
    "CityError",
    "Connection",
    "JunctionEntry",
    "JunctionExit",
    "LaneInfo",
    "Leader",
    "NearbyVehicle",
    "NextSignal",
    "NextStop",
    "Pose",
    "RoadGeometry",
    "WorldSnapshot",
]
