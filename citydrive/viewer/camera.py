"""`Camera`: the map camera: which part of the city the view shows, north up, and how large
(for the instructor and the remote view)."""

from __future__ import annotations

import numpy as np

ZOOM_LEVELS = (0.5, 1.0, 1.5, 2.0, 3.0, 4.0, 6.0, 8.0, 12.0, 16.0)
"""Zoom levels [px/m]."""
DEFAULT_ZOOM = 6.0
"""[px/m]: a 1280 px wide window shows about 210 m."""


class Camera:
    """Screen pixels of world points. x grows east, y north; the screen's y grows down.

    The pixel origin is rounded to whole pixels so the road tiles and the moving things
    drawn over them line up exactly.

    Args:
        size: screen size (width, height) [px].
        zoom: a value of `ZOOM_LEVELS` [px/m].
    """

    kind = "map"
    """The camera's name (`cameras.CAMERA_NAMES`)."""
    rotated = False
    """North stays up: the road tiles can be blitted."""

    def __init__(self, size: tuple[int, int], zoom: float = DEFAULT_ZOOM):
        self.size = size
        self.zoom_index = ZOOM_LEVELS.index(zoom)
        self.centre = (0.0, 0.0)
        """World point at the screen's centre [m]."""

    @property
    def zoom(self) -> float:
        """[px/m]"""
        return ZOOM_LEVELS[self.zoom_index]

    def zoom_in(self) -> None:
        """One level closer."""
        self.zoom_index = min(self.zoom_index + 1, len(ZOOM_LEVELS) - 1)

    def zoom_out(self) -> None:
        """One level farther."""
        self.zoom_index = max(self.zoom_index - 1, 0)

    def follow(self, x: float, y: float) -> None:
        """Centre on (x, y) [m]."""
        self.centre = (x, y)

    def follow_frame(self, frame) -> None:
        """Centre on the learner's car of a `ViewFrame`."""
        self.follow(frame.ego.x, frame.ego.y)

    @property
    def origin(self) -> tuple[int, int]:
        """World-pixel coordinates of the screen's top-left corner [px]."""
        z = self.zoom
        return (
            round(self.centre[0] * z - self.size[0] / 2),
            round(-self.centre[1] * z - self.size[1] / 2),
        )

    def to_screen(self, x: float, y: float) -> tuple[float, float]:
        """Screen position of (x, y) [m] [px]."""
        ox, oy = self.origin
        return x * self.zoom - ox, -y * self.zoom - oy

    def to_screen_array(self, points: np.ndarray) -> np.ndarray:
        """Screen positions of an (..., 2) array of world points [px]."""
        ox, oy = self.origin
        return points * np.array([self.zoom, -self.zoom]) - np.array([ox, oy])

    def world_rect(self, margin: float = 0.0) -> tuple[float, float, float, float]:
        """(x min, y min, x max, y max) on screen, widened by `margin` [m]."""
        ox, oy = self.origin
        z = self.zoom
        return (
            ox / z - margin,
            -(oy + self.size[1]) / z - margin,
            (ox + self.size[0]) / z + margin,
            -oy / z + margin,
        )
