"""A close map of the spot of each fault for the report: the roads about it, the car's
track from a little before to a little after, the car and the other road users where they
were at the fault's worst moment (from the world log, when the lesson has one)."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np
from matplotlib.collections import PolyCollection
from matplotlib.figure import Figure

from citydrive.lesson.world_log import WORLD_LOG, read_world_log
from citydrive.report.plots import ROAD_GREY, SEVERITY_COLOURS, _png, road_polygons
from citydrive.report.trace import Trace
from citydrive.world.geometry import RoadGeometry

HALF_SPAN = 35.0
"""The spot map shows this far either side of the fault [m]."""
TRACK_BEFORE, TRACK_AFTER = 12.0, 6.0
"""The car's track from this long before the fault to this long after [s]."""

Other = tuple[float, float, float, float, float]
"""(x, y, heading, length, width) of another road user [m, m, rad, m, m]."""


def worst_moment(violation: Mapping[str, Any]) -> float:
    """The time of a fault's worst measure [s] (its start for a fault of one moment)."""
    return float((violation.get("context") or {}).get("t_worst", violation["t_start"]))


def others_at(directory: Path, moments: Sequence[float]) -> dict[float, list[Other]]:
    """The other road users at each of `moments` [s], from the lesson's world log (nearest
    tick); empty lists without one."""
    found: dict[float, list[Other]] = {m: [] for m in moments}
    if not moments or not (Path(directory) / WORLD_LOG).is_file():
        return found
    wanted = {round(m, 1): m for m in moments}
    for t, snapshot, _ in read_world_log(directory):
        moment = wanted.get(round(t, 1))
        if moment is not None:
            found[moment] = [(v.x, v.y, v.heading, v.length, v.width) for v in snapshot.nearby]
    return found


def spot_figure(
    trace: Trace,
    violation: Mapping[str, Any],
    geometry: RoadGeometry | None,
    others: Sequence[Other],
    car_size: tuple[float, float],
) -> bytes:
    """The close map of one fault as PNG bytes: `car_size` is (length, width) [m]."""
    moment = worst_moment(violation)
    i = min(int(np.searchsorted(trace.t, moment)), len(trace) - 1)
    cx, cy = float(trace.x[i]), float(trace.y[i])
    bounds = (cx - HALF_SPAN, cy - HALF_SPAN, cx + HALF_SPAN, cy + HALF_SPAN)
    figure = Figure(figsize=(3.0, 3.0), layout="constrained")
    ax = figure.add_subplot()
    if geometry is not None:
        ax.add_collection(
            PolyCollection(road_polygons(geometry, bounds), facecolors=ROAD_GREY, edgecolors="none")
        )
    near = (trace.t >= moment - TRACK_BEFORE) & (trace.t <= moment + TRACK_AFTER)
    ax.plot(trace.x[near], trace.y[near], color="#1f6fb4", linewidth=1.2)
    for x, y, heading, length, width in others:
        if abs(x - cx) < HALF_SPAN + 5 and abs(y - cy) < HALF_SPAN + 5:
            ax.add_patch(_body(x, y, heading, length, width, "#666666"))
    colour = SEVERITY_COLOURS.get(violation["severity"], "#000000")
    ax.add_patch(_body(cx, cy, float(trace.heading[i]), *car_size, colour))
    ax.set_xlim(bounds[0], bounds[2])
    ax.set_ylim(bounds[1], bounds[3])
    ax.set_aspect("equal")
    ax.set_xticks([])
    ax.set_yticks([])
    ax.set_title(f"{violation['number']}: the spot, {2 * HALF_SPAN:.0f} m across", fontsize=8)
    return _png(figure)


def _body(x: float, y: float, heading: float, length: float, width: float, colour: str):
    from matplotlib.patches import Polygon

    c, s = np.cos(heading), np.sin(heading)
    corners = [
        (x + dx * c - dy * s, y + dx * s + dy * c)
        for dx, dy in ((length / 2, width / 2), (length / 2, -width / 2),
                       (-length / 2, -width / 2), (-length / 2, width / 2))
    ]  # fmt: skip
    return Polygon(corners, closed=True, facecolor=colour, edgecolor="black", linewidth=0.4)
