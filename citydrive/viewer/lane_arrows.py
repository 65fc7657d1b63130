"""Lane arrows painted before the stop line of each lane of a road with more than one car
lane, one arrow for each way its connections lead (straight, left, right), as world-space
polygons for the road layer. No pygame."""

from __future__ import annotations

import math

import numpy as np

ARROW_BACK = 6.0
"""The arrow's head stands this far before the stop line [m]."""
ARROW_LENGTH = 5.0
"""[m]"""
MIN_LANE = 15.0
"""Lanes shorter than this get no arrow [m]."""
SHAFT = 0.13
"""Half the shaft's width [m]."""
HEAD = 0.45
"""Half the head's width [m]."""
ARROW_DIRECTIONS = {"s": "straight", "l": "left", "L": "left", "r": "right", "R": "right"}
"""SUMO link direction -> the arrow painted (turnarounds get none)."""


def arrow_outlines(kind: str) -> list[np.ndarray]:
    """The polygons of one arrow in the lane's frame: (along from the arrow's tail, across,
    + to the left) [m]; `kind` 'straight', 'left' or 'right'."""
    if kind == "straight":
        stem = ARROW_LENGTH - 1.6
        shaft = np.array([(0, -SHAFT), (stem, -SHAFT), (stem, SHAFT), (0, SHAFT)])
        head = np.array([(stem, -HEAD), (ARROW_LENGTH, 0.0), (stem, HEAD)])
        return [shaft, head]
    side = 1.0 if kind == "left" else -1.0
    bend = ARROW_LENGTH - 2.2
    shaft = np.array([(0, -SHAFT), (bend + SHAFT, -SHAFT), (bend + SHAFT, SHAFT), (0, SHAFT)])
    arm = np.array(
        [(bend - SHAFT, 0.0), (bend - SHAFT, 0.8), (bend + SHAFT, 0.8), (bend + SHAFT, 0.0)]
    )
    head = np.array([(bend - HEAD - 0.2, 0.8), (bend, 1.5), (bend + HEAD + 0.2, 0.8)])
    return [shaft, arm * (1, side), head * (1, side)]


def lane_arrows(geometry, lane) -> list[np.ndarray]:
    """World outlines [m] of the arrows of a sumolib car lane (none on a road with one car
    lane, a short lane or a lane without links)."""
    edge = lane.getEdge()
    if sum(1 for other in edge.getLanes() if other.allows("passenger")) < 2:
        return []
    length = float(lane.getLength())
    if length < MIN_LANE:
        return []
    kinds = sorted(
        {
            ARROW_DIRECTIONS[c.direction]
            for c in geometry.connections(lane.getID())
            if c.passenger and c.direction in ARROW_DIRECTIONS
        }
    )
    if not kinds:
        return []
    x, y, heading = geometry.lane_pose(lane.getID(), length - ARROW_BACK - ARROW_LENGTH)
    c, s = math.cos(heading), math.sin(heading)
    rotation = np.array([[c, s], [-s, c]])
    return [outline @ rotation + (x, y) for kind in kinds for outline in arrow_outlines(kind)]
