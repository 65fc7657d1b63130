"""`ShapeSet`: static shapes as flat arrays (every outline's points in one array, the bounding
boxes in another), for cameras that draw them afresh each frame and so must find, move and
cull them all at once."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from citydrive.viewer.road_shapes import StaticShape


class ShapeSet:
    """The outlines of `shapes` in drawing order, each with its colour.

    Args:
        shapes: the shapes, in the order they are drawn.
        colours: each shape's colour, by its kind.
    """

    def __init__(self, shapes: Sequence[StaticShape], colours: dict[str, tuple[int, int, int]]):
        self.kinds = [shape.kind for shape in shapes]
        self.colours = [colours[kind] for kind in self.kinds]
        counts = [len(shape.points) for shape in shapes]
        self.starts = np.concatenate([[0], np.cumsum(counts)]).astype(int)
        """Shape k's points are `points[starts[k]:starts[k + 1]]`."""
        self.points = np.vstack([shape.points for shape in shapes]) if shapes else np.zeros((0, 2))
        """(n, 2) [m]"""
        self.bbox = np.array([shape.bbox for shape in shapes], dtype=float).reshape(-1, 4)
        """(x min, y min, x max, y max) of each shape [m]."""

    def __len__(self) -> int:
        return len(self.kinds)

    def inside(self, rect: tuple[float, float, float, float]) -> np.ndarray:
        """Indices of the shapes whose bounding box meets `rect` (x min, y min, x max,
        y max) [m], in drawing order."""
        x0, y0, x1, y1 = rect
        box = self.bbox
        return np.flatnonzero(
            (box[:, 0] <= x1) & (box[:, 2] >= x0) & (box[:, 1] <= y1) & (box[:, 3] >= y0)
        )
