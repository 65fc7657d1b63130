"""`ChaseCamera`: heading up, the learner's car in the lower third, looking further ahead the
faster it goes. Its heading and its scale follow the car through a short lag, so the 10 Hz
ticks and the in-between frames flow into one smooth motion."""

from __future__ import annotations

import math

import numpy as np

from citydrive.viewer.hud_layout import car_anchor

LOOK_AHEAD_TIME = 5.0
"""The screen shows the road this long ahead at the car's speed [s]."""
MIN_LOOK_AHEAD = 80.0
"""... and never less than this (a junction's approach) [m]."""
ZOOM_RANGE = (2.0, 12.0)
"""[px/m]"""
HEADING_LAG = 0.25
"""Time constant of the camera's turning after the car [s]."""
SPEED_LAG = 1.0
"""Time constant of the look-ahead following the speed [s]."""
MAX_GAP = 1.0
"""A frame this long [s] after the last one (or before it) starts the camera afresh."""
ZOOM_STEP = 1.25
"""+ and - change the look-ahead by this factor [-]."""
SCALE_RANGE = (0.5, 2.0)
"""... within these factors of the default [-]."""


def look_ahead(speed: float, scale: float = 1.0) -> float:
    """The distance shown ahead of the car at `speed` [m/s] [m]."""
    return scale * max(MIN_LOOK_AHEAD, LOOK_AHEAD_TIME * abs(speed))


class ChaseCamera:
    """Screen pixels of world points, the car's heading pointing up the screen.

    Args:
        size: screen size (width, height) [px].
    """

    kind = "chase"
    """The camera's name (`cameras.CAMERA_NAMES`)."""
    rotated = True
    """The map turns with the car: roads are drawn afresh each frame."""

    def __init__(self, size: tuple[int, int]):
        self.size = size
        self.centre = (0.0, 0.0)
        """The car's position, drawn at `anchor` [m]."""
        self.heading = math.pi / 2
        """The direction that points up the screen, CCW from east [rad]."""
        self.speed = 0.0
        """The speed the look-ahead follows [m/s]."""
        self.scale = 1.0
        """The look-ahead's factor, changed with + and - [-]."""
        self._t: float | None = None

    @property
    def anchor(self) -> tuple[int, int]:
        """Where the car is drawn [px]."""
        return car_anchor(self.size)

    @property
    def zoom(self) -> float:
        """[px/m]"""
        ahead = look_ahead(self.speed, self.scale)
        return min(max(self.anchor[1] / ahead, ZOOM_RANGE[0]), ZOOM_RANGE[1])

    def zoom_in(self) -> None:
        """Look less far ahead."""
        self.scale = max(self.scale / ZOOM_STEP, SCALE_RANGE[0])

    def zoom_out(self) -> None:
        """Look further ahead."""
        self.scale = min(self.scale * ZOOM_STEP, SCALE_RANGE[1])

    def follow_frame(self, frame) -> None:
        """Follow the learner's car of a `ViewFrame`: its position at once, its heading and
        speed through `HEADING_LAG` and `SPEED_LAG`."""
        ego = frame.ego
        self.centre = (ego.x, ego.y)
        dt = None if self._t is None else frame.t - self._t
        self._t = frame.t
        if dt is None or not 0.0 <= dt <= MAX_GAP:
            self.heading, self.speed = ego.heading, abs(ego.speed)
            return
        turn = (ego.heading - self.heading + math.pi) % (2 * math.pi) - math.pi
        self.heading += turn * (1.0 - math.exp(-dt / HEADING_LAG))
        self.speed += (abs(ego.speed) - self.speed) * (1.0 - math.exp(-dt / SPEED_LAG))

    def _axes(self) -> tuple[float, float, float]:
        return self.zoom, math.cos(self.heading), math.sin(self.heading)

    def to_screen(self, x: float, y: float) -> tuple[float, float]:
        """Screen position of (x, y) [m] [px]."""
        zoom, c, s = self._axes()
        dx, dy = x - self.centre[0], y - self.centre[1]
        ax, ay = self.anchor
        return ax + zoom * (dx * s - dy * c), ay - zoom * (dx * c + dy * s)

    def to_screen_array(self, points: np.ndarray) -> np.ndarray:
        """Screen positions of an (..., 2) array of world points [px]."""
        zoom, c, s = self._axes()
        ax, ay = self.anchor
        matrix = np.array([[zoom * s, -zoom * c], [-zoom * c, -zoom * s]])
        shifted = np.asarray(points, dtype=float) - np.array(self.centre)
        return shifted @ matrix + np.array([ax, ay], dtype=float)

    def to_world(self, sx: float, sy: float) -> tuple[float, float]:
        """The world point [m] at screen position (sx, sy) [px]."""
        zoom, c, s = self._axes()
        ax, ay = self.anchor
        right, ahead = (sx - ax) / zoom, (ay - sy) / zoom
        return self.centre[0] + right * s + ahead * c, self.centre[1] - right * c + ahead * s

    def world_rect(self, margin: float = 0.0) -> tuple[float, float, float, float]:
        """(x min, y min, x max, y max) of the world on screen, widened by `margin` [m]."""
        width, height = self.size
        corners = [
            self.to_world(x, y) for x, y in ((0, 0), (width, 0), (0, height), (width, height))
        ]
        xs, ys = [p[0] for p in corners], [p[1] for p in corners]
        return min(xs) - margin, min(ys) - margin, max(xs) + margin, max(ys) + margin
