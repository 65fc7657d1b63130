"""Where a lesson starts: the origin of the paper line's "distance advanced along y and x"."""

from __future__ import annotations

from typing import Any

from citydrive.world import routes

START_OFFSET = routes.START_OFFSET
"""Distance from the start of the route's first lane to the ego's rear bumper at the start
[m]."""


def start_pose(info: Any) -> tuple[float, float, float]:
    """The ego's pose before the first tick: (x [m], y [m], heading [rad]) in SUMO
    coordinates.

    Taken from `info.start_pose` when the lesson hands one over; otherwise worked out from
    the route and the road geometry the way the city places the car
    (`citydrive.world.routes.start_pose`).
    """
    given = getattr(info, "start_pose", None)
    if given is not None:
        x, y, heading = given[0], given[1], given[2]
        return float(x), float(y), float(heading)
    x, y, heading = routes.start_pose(info.geometry, info.route, info.car.length)
    return float(x), float(y), float(heading)
