"""Screens over the view: the pause screen, and the end screen with why the lesson ended."""

from __future__ import annotations

import pygame

from citydrive.viewer import palette
from citydrive.viewer.frame import ViewFrame
from citydrive.viewer.text import TextCache

PAUSE_TEXT = {
    "user": "Paused - press P (or the pause button) to go on",
    "wheel": "The wheel is unplugged - plug it back in to go on",
}
"""What the pause screen says for each party holding the lesson."""


class Screens:
    """Draws the screen a `ViewFrame` asks for (paused or ended), if any."""

    def __init__(self, text: TextCache):
        self.text = text
        self._shade: pygame.Surface | None = None

    def draw(self, surface: pygame.Surface, frame: ViewFrame) -> None:
        """Shade the view and say why it stands still."""
        if not (frame.paused_by or frame.ended):
            return
        self.shade(surface)
        if frame.ended:
            first, *more = frame.ended.split("\n")
            lines = [f"Lesson over: {first}", *more]
        else:
            lines = [PAUSE_TEXT.get(who, f"Paused by {who}") for who in frame.paused_by]
        y = surface.get_height() // 2 - 24 * len(lines)
        for text in lines:
            line = self.text.render(text, 34, palette.HUD_TEXT, True)
            surface.blit(line, line.get_rect(midtop=(surface.get_width() // 2, y)))
            y += 48

    def shade(self, surface: pygame.Surface) -> None:
        """Darken the whole view."""
        if self._shade is None or self._shade.get_size() != surface.get_size():
            self._shade = pygame.Surface(surface.get_size(), pygame.SRCALPHA)
            self._shade.fill(palette.PAUSE_SHADE)
        surface.blit(self._shade, (0, 0))
