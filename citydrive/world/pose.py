"""`Pose`: where a car is and which way it faces, in citydrive's conventions."""

from __future__ import annotations

from typing import NamedTuple


class Pose(NamedTuple):
    """A car's place: centre (x, y) [m] in SUMO coordinates (x east, y north) and heading
    [rad, counter-clockwise from east]. Unpacks into `VehicleState(*pose)`."""

    x: float
    y: float
    heading: float
