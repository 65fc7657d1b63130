"""The window: SDL shows its surface directly, not through OpenGL (which without a GPU costs
several milliseconds a flip), unless the user's environment says otherwise."""

from __future__ import annotations

import os
import subprocess
import sys

HINT = "SDL_FRAMEBUFFER_ACCELERATION"


def _hint_after_import(environ: dict[str, str]) -> str:
    """SDL's framebuffer hint in a fresh process once the window module is imported."""
    code = f"import os, citydrive.viewer.window; print(os.environ.get({HINT!r}))"
    run = subprocess.run(
        [sys.executable, "-c", code], env=environ, capture_output=True, text=True, check=True
    )
    return run.stdout.strip()


def test_the_window_is_flipped_without_opengl_unless_told_otherwise():
    environ = {key: value for key, value in os.environ.items() if key != HINT}
    assert _hint_after_import(environ) == "0"
    assert _hint_after_import({**environ, HINT: "1"}) == "1"
