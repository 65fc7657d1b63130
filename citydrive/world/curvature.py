"""How tight the road ahead of the car bends: the curvature of its lanes over a short window.

A lane's shape is a polyline, so its curvature is measured as the sum of the turning angles at
its vertices within `WINDOW` of arc length, divided by the window: a circle of radius R
sampled finely gives 1/R, a single sharp corner gives its angle over the window. The
tightest such curvature along the lanes ahead sets the speed a car can drive comfortably.
"""

from __future__ import annotations

import bisect
import itertools
import math
from collections.abc import Sequence
from typing import TYPE_CHECKING

from citydrive.units import wrap_angle

if TYPE_CHECKING:
    from citydrive.world.geometry import RoadGeometry

WINDOW = 10.0
"""Arc length the turning angles are summed over [m]."""
LOOKAHEAD = 60.0
"""How far ahead of the front bumper the curvature is looked for [m]."""
BEHIND = 5.0
"""... and from how far behind it (the curve the car is in) [m]."""
SAME_POINT = 0.05
"""Consecutive points closer than this are one point [m]."""
WHEELBASE = 2.7
"""Wheelbase of a passenger car, for the room it sweeps in a bend [m]."""
BEND_WINDOW = 5.0
"""For the sweep, a bend is measured as the turning within this arc length [m]."""
MAX_SWEEP = 1.0
"""The sweep is at most this: about what a passenger car sweeps beyond its width at full
lock [m]."""

Point = tuple[float, float]


def polyline_curvature(
    points: Sequence[Point], window: float = WINDOW, reach: float = math.inf
) -> float:
    """The tightest curvature of a polyline [1/m]: the largest sum of turning angles at its
    vertices within any stretch of `window` [m], divided by `window`; vertices farther than
    `reach` [m] along it from its start are left out.

    >>> round(polyline_curvature([(0, 0), (10, 0), (10, 10)]), 4)  # one corner of 90 degrees
    0.1571
    """
    arcs: list[float] = []
    turns: list[float] = []
    s = 0.0
    heading = None
    for (x0, y0), (x1, y1) in itertools.pairwise(points):
        length = math.hypot(x1 - x0, y1 - y0)
        if length < SAME_POINT:
            continue
        h = math.atan2(y1 - y0, x1 - x0)
        if heading is not None and s <= reach:
            turn = h - heading
            arcs.append(s)
            turns.append(abs(wrap_angle(turn)))
        heading = h
        s += length
    best, total, first = 0.0, 0.0, 0
    for last, arc in enumerate(arcs):
        total += turns[last]
        while arc - arcs[first] > window:
            total -= turns[first]
            first += 1
        best = max(best, total)
    return best / window


class CurvatureAhead:
    """The tightest curvature of the lanes ahead of a car."""

    def __init__(self, geometry: RoadGeometry):
        self.geometry = geometry
        self._arcs: dict[str, list[float]] = {}

    def ahead(self, lane_id: str, lane_pos: float, following: Sequence[str]) -> float:
        """Curvature [1/m] of the path from `BEHIND` behind `lane_pos` [m] on `lane_id` to
        `LOOKAHEAD` ahead of it, over the lanes `following` it."""
        points = self._from(lane_id, lane_pos - BEHIND)
        reach = LOOKAHEAD + BEHIND
        length = _length(points)
        for lane in following:
            if length >= reach:
                break
            shape = self.geometry.lane(lane).shape
            length += _length(shape) + math.hypot(
                shape[0][0] - points[-1][0], shape[0][1] - points[-1][1]
            )
            points.extend(shape)
        return polyline_curvature(points, reach=reach)

    def _from(self, lane_id: str, start: float) -> list[Point]:
        """The lane's shape from `start` [m of shape length] on."""
        shape = self.geometry.lane(lane_id).shape
        arcs = self._arcs.get(lane_id)
        if arcs is None:
            arcs = [0.0]
            for (x0, y0), (x1, y1) in itertools.pairwise(shape):
                arcs.append(arcs[-1] + math.hypot(x1 - x0, y1 - y0))
            self._arcs[lane_id] = arcs
        if start <= 0.0 or len(shape) < 2:
            return list(shape)
        i = min(bisect.bisect_right(arcs, start) - 1, len(shape) - 2)
        (x0, y0), (x1, y1) = shape[i], shape[i + 1]
        segment = arcs[i + 1] - arcs[i]
        f = min((start - arcs[i]) / segment, 1.0) if segment > 0.0 else 0.0
        return [(x0 + f * (x1 - x0), y0 + f * (y1 - y0)), *shape[i + 1 :]]


def _length(points: Sequence[Point]) -> float:
    return sum(math.hypot(b[0] - a[0], b[1] - a[1]) for a, b in itertools.pairwise(points))


def sweep(curvature: float) -> float:
    """How much wider than itself a car sweeps in a bend of this `curvature` [1/m]: the
    rear axle's off-tracking R - sqrt(R^2 - wheelbase^2) [m], at most `MAX_SWEEP`.

    >>> round(sweep(0.0), 3), round(sweep(1 / 5), 2), sweep(1.0)
    (0.0, 0.79, 1.0)
    """
    if curvature <= 0.0:
        return 0.0
    radius = 1.0 / curvature
    if radius <= WHEELBASE:
        return MAX_SWEEP
    return min(radius - math.sqrt(radius * radius - WHEELBASE * WHEELBASE), MAX_SWEEP)


def bend_sweeps(shape: Sequence[Point], reach: float = 0.0) -> list[float]:
    """The sweep [m] at each vertex of a polyline: from its turning within `BEND_WINDOW`,
    and the largest of that within `reach` [m] along it (a car sweeps wide from before a bend
    to after it)."""
    n = len(shape)
    arcs, turns = [0.0] * n, [0.0] * n
    heading = None
    for i in range(n - 1):
        (x0, y0), (x1, y1) = shape[i], shape[i + 1]
        arcs[i + 1] = arcs[i] + math.hypot(x1 - x0, y1 - y0)
        if arcs[i + 1] - arcs[i] < SAME_POINT:
            continue
        h = math.atan2(y1 - y0, x1 - x0)
        if heading is not None:
            turn = h - heading
            turns[i] = abs(wrap_angle(turn))
        heading = h
    prefix = [0.0, *itertools.accumulate(turns)]
    half = 0.5 * BEND_WINDOW
    raw = []
    for arc in arcs:
        first = bisect.bisect_left(arcs, arc - half - 1e-9)
        last = bisect.bisect_right(arcs, arc + half + 1e-9)
        raw.append(sweep((prefix[last] - prefix[first]) / BEND_WINDOW))
    if reach <= 0.0 or not any(raw):
        return raw
    spread = []
    for arc in arcs:
        first = bisect.bisect_left(arcs, arc - reach - 1e-9)
        last = bisect.bisect_right(arcs, arc + reach + 1e-9)
        spread.append(max(raw[first:last]))
    return spread
