"""Whether there is a display to open a window on (no pygame needed to ask)."""

from __future__ import annotations

import os
import sys
from collections.abc import Mapping


class NoDisplayError(RuntimeError):
    """There is no display to open the window on."""


NO_DISPLAY = (
    "no display: neither DISPLAY nor WAYLAND_DISPLAY is set (and SDL_VIDEODRIVER is not 'dummy')"
)
"""The message of `NoDisplayError` when no display is set."""


def display_available(environ: Mapping[str, str] | None = None) -> bool:
    """True if a window can be opened: an X11 or Wayland display is set, SDL is told to use
    its dummy (offscreen) driver, or the platform always has one (Windows, macOS)."""
    environ = os.environ if environ is None else environ
    if environ.get("SDL_VIDEODRIVER") == "dummy":
        return True
    if sys.platform in ("win32", "darwin"):
        return True
    return bool(environ.get("DISPLAY") or environ.get("WAYLAND_DISPLAY"))


def someone_watches(environ: Mapping[str, str] | None = None) -> bool:
    """True if a person can see the window: any display but SDL's dummy (offscreen) driver,
    which tests, benchmarks and CI use. A screen that waits for a key (the start and end
    screens) waits only where someone can press it."""
    environ = os.environ if environ is None else environ
    return environ.get("SDL_VIDEODRIVER") != "dummy"
