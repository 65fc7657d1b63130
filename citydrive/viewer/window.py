"""The pygame window the view draws in."""

from __future__ import annotations

import os

os.environ.setdefault("PYGAME_HIDE_SUPPORT_PROMPT", "1")
# SDL shows the window's surface directly (MIT-SHM on X11), not through OpenGL, which it
# otherwise takes for any OpenGL driver: without a GPU (Mesa's llvmpipe) that costs 7-9 ms
# a flip at 1280 x 720 against 0.4 ms (BENCHMARKS.md, "The view")
os.environ.setdefault("SDL_FRAMEBUFFER_ACCELERATION", "0")
import pygame

from citydrive.viewer.display import NO_DISPLAY, NoDisplayError, display_available

DEFAULT_SIZE = (1280, 720)
"""[px]"""
TITLE = "citydrive"


class Window:
    """A resizable pygame window (only `pygame.display` is initialised)."""

    def __init__(self, size: tuple[int, int] = DEFAULT_SIZE, title: str = TITLE):
        if not display_available():
            raise NoDisplayError(NO_DISPLAY)
        try:
            pygame.display.init()
            self.surface = pygame.display.set_mode(size, pygame.RESIZABLE)
        except pygame.error as error:
            raise NoDisplayError(f"no display: {error}") from error
        pygame.display.set_caption(title)

    @property
    def size(self) -> tuple[int, int]:
        """[px]"""
        return self.surface.get_size()

    def resized(self) -> None:
        """Pick up the window's new surface after the user resized it."""
        self.surface = pygame.display.get_surface()

    def present(self) -> None:
        """Show what has been drawn."""
        pygame.display.flip()

    def close(self) -> None:
        """Close the window."""
        pygame.display.quit()


__all__ = ["DEFAULT_SIZE", "TITLE", "NoDisplayError", "Window", "display_available"]
