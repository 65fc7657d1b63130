"""`FlatRoads`: the static roads drawn straight onto the screen through a camera that turns
(the chase camera), where pre-rendered north-up tiles cannot be used: the shapes on screen
are found by their bounding boxes and moved to the screen in one numpy step."""

from __future__ import annotations

import pygame

from citydrive.viewer.palette import BACKGROUND
from citydrive.viewer.shape_set import ShapeSet

MARGIN = 2.0
"""Shapes this close outside the screen are drawn too [m]."""


class FlatRoads:
    """Draws a `ShapeSet` through any camera with `to_screen_array` and `world_rect`."""

    def __init__(self, shapes: ShapeSet):
        self.shapes = shapes
        self.drawn = 0
        """Shapes drawn in the last frame."""

    def draw(self, surface: pygame.Surface, camera) -> None:
        """Fill the background, then draw the shapes on screen in order."""
        surface.fill(BACKGROUND)
        shapes = self.shapes
        visible = shapes.inside(camera.world_rect(MARGIN))
        if not len(visible):
            self.drawn = 0
            return
        screen = camera.to_screen_array(shapes.points)
        starts, colours = shapes.starts, shapes.colours
        polygon = pygame.draw.polygon
        for k in visible.tolist():
            polygon(surface, colours[k], screen[starts[k] : starts[k + 1]].tolist())
        self.drawn = len(visible)
