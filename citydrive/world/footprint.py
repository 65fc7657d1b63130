"""Car footprints as oriented rectangles, and whether two of them overlap.

The backup to SUMO's own collision check, which reports a side-swipe about one step late.
"""

from __future__ import annotations

import math

Corners = tuple[tuple[float, float], tuple[float, float], tuple[float, float], tuple[float, float]]


def footprint(x: float, y: float, heading: float, length: float, width: float) -> Corners:
    """Corners of a car's rectangle, counter-clockwise from the front left, from its centre
    (x, y) [m], heading [rad, CCW from east], length and width [m].

    >>> [tuple(round(v, 6) for v in c) for c in footprint(0.0, 0.0, 0.0, 4.0, 2.0)]
    [(2.0, 1.0), (-2.0, 1.0), (-2.0, -1.0), (2.0, -1.0)]
    """
    c, s = math.cos(heading), math.sin(heading)
    fx, fy = 0.5 * length * c, 0.5 * length * s
    lx, ly = -0.5 * width * s, 0.5 * width * c
    return (
        (x + fx + lx, y + fy + ly),
        (x - fx + lx, y - fy + ly),
        (x - fx - lx, y - fy - ly),
        (x + fx - lx, y + fy - ly),
    )


def footprints_overlap(a: Corners, b: Corners) -> bool:
    """True if two rectangles (as from `footprint`) overlap or touch (separating axes).

    >>> footprints_overlap(footprint(0, 0, 0, 4, 2), footprint(3.9, 0, 0, 4, 2))
    True
    >>> footprints_overlap(footprint(0, 0, 0, 4, 2), footprint(4.1, 0, 0, 4, 2))
    False
    """
    for rectangle in (a, b):
        for i in (0, 1):
            (x0, y0), (x1, y1) = rectangle[i], rectangle[i + 1]
            ax, ay = y0 - y1, x1 - x0  # normal of one side
            a_min = a_max = ax * a[0][0] + ay * a[0][1]
            for px, py in a[1:]:
                p = ax * px + ay * py
                a_min, a_max = min(a_min, p), max(a_max, p)
            b_min = b_max = ax * b[0][0] + ay * b[0][1]
            for px, py in b[1:]:
                p = ax * px + ay * py
                b_min, b_max = min(b_min, p), max(b_max, p)
            if a_max < b_min or b_max < a_min:
                return False
    return True
