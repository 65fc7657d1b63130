"""Street names where the network has them (sumolib's `edge.getName()`): one label for each
named road between two junctions, placed on the verge at the right of its middle, so that it
never covers the road. No pygame."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from citydrive.viewer.road_shapes import offset_polyline

VERGE = 4.0
"""A label stands this far right of the road's edge [m]."""


@dataclass(frozen=True)
class StreetLabel:
    """One street name at a point beside its road."""

    name: str
    x: float
    """[m]"""
    y: float
    """[m]"""


def street_labels(geometry) -> list[StreetLabel]:
    """A label for each named car road (one for both directions of a street)."""
    labels, seen = [], set()
    for edge in geometry.net.getEdges():
        name = edge.getName()
        if edge.getFunction() != "" or not name or not edge.allows("passenger"):
            continue
        ends = frozenset((edge.getFromNode().getID(), edge.getToNode().getID()))
        if (name, ends) in seen:
            continue
        seen.add((name, ends))
        lane = edge.getLanes()[0]
        shape = np.array(lane.getShape(), dtype=float)
        verge = offset_polyline(shape, -(lane.getWidth() / 2 + VERGE))
        steps = np.hypot(*np.diff(verge, axis=0).T)
        along = np.concatenate([[0.0], np.cumsum(steps)])
        middle = along[-1] / 2
        x = float(np.interp(middle, along, verge[:, 0]))
        y = float(np.interp(middle, along, verge[:, 1]))
        labels.append(StreetLabel(name, x, y))
    return labels
