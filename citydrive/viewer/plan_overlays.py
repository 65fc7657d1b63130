"""What the map and chase cameras draw over the roads: the lesson route ahead of the car,
the junction signs beside the road and the street names on the verges."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import pygame

from citydrive.viewer.junction_signs import Sign
from citydrive.viewer.palette import ROUTE_LINE, STREET_LABEL, STREET_LABEL_PLATE
from citydrive.viewer.sign_icons import SignIcons
from citydrive.viewer.street_labels import StreetLabel
from citydrive.viewer.text import TextCache

ROUTE_BEHIND = 5.0
"""The route line starts this far behind the car's front [m]..."""
ROUTE_AHEAD = 600.0
"""... and reaches this far ahead [m]."""
ROUTE_WIDTH = 0.5
"""[m]"""
SIGN_SIZE = 2.4
"""A sign is drawn this big [m] ..."""
MIN_SIGN_PX = 16
"""... and never smaller than this [px]."""
LABEL_SIZE = 18
"""[px]"""
MAX_LABELS = 12


def draw_route(surface: pygame.Surface, camera, path, along: float | None) -> None:
    """The route's path from just behind the car to `ROUTE_AHEAD` ahead of it."""
    if path is None or along is None:
        return
    first = int(np.searchsorted(path.distance, along - ROUTE_BEHIND))
    last = int(np.searchsorted(path.distance, along + ROUTE_AHEAD))
    points = path.points[max(first - 1, 0) : last + 1]
    if len(points) < 2:
        return
    width = max(3, round(ROUTE_WIDTH * camera.zoom))
    pygame.draw.lines(surface, ROUTE_LINE, False, camera.to_screen_array(points).tolist(), width)


class PlanOverlays:
    """The signs and street labels of one network, for the map and chase cameras."""

    def __init__(self, signs: Sequence[Sign], labels: Sequence[StreetLabel], text: TextCache):
        self.signs = list(signs)
        self.labels = list(labels)
        self.icons = SignIcons(text)
        self.text = text
        self._sign_points = np.array([(s.x, s.y) for s in self.signs], dtype=float).reshape(-1, 2)
        self._label_points = np.array([(s.x, s.y) for s in self.labels], dtype=float).reshape(-1, 2)

    def draw_signs(self, surface: pygame.Surface, camera) -> None:
        """Each sign on screen, upright, at its place beside the road."""
        size = max(MIN_SIGN_PX, round(SIGN_SIZE * camera.zoom))
        for index, (x, y) in _on_screen(camera, self._sign_points, size):
            icon = self.icons.icon(self.signs[index].kind, size)
            surface.blit(icon, icon.get_rect(center=(round(x), round(y))))

    def draw_labels(self, surface: pygame.Surface, camera, keep_clear: Sequence[pygame.Rect]):
        """The street names on screen, each name once, none over the HUD's boxes."""
        shown: set[str] = set()
        for index, (x, y) in _on_screen(camera, self._label_points, 60):
            name = self.labels[index].name
            if name in shown or len(shown) >= MAX_LABELS:
                continue
            line = self.text.render(name, LABEL_SIZE, STREET_LABEL)
            plate = line.get_rect(center=(round(x), round(y))).inflate(10, 4)
            if plate.collidelist(keep_clear) >= 0:
                continue
            shown.add(name)
            pygame.draw.rect(surface, STREET_LABEL_PLATE, plate, border_radius=4)
            surface.blit(line, line.get_rect(center=plate.center))


def _on_screen(camera, points: np.ndarray, margin: float):
    """(index, screen point) of the world `points` within `margin` [px] of the screen."""
    if not len(points):
        return []
    screen = camera.to_screen_array(points)
    width, height = camera.size
    inside = np.flatnonzero(
        (screen[:, 0] > -margin) & (screen[:, 0] < width + margin)
        & (screen[:, 1] > -margin) & (screen[:, 1] < height + margin)
    )  # fmt: skip
    return [(int(i), screen[i]) for i in inside]
