"""Would OpenGL draw the first-person view faster than pygame here? The same flat-shaded
triangles (sizes like the view's: many small, a few covering a third of the screen) filled
at 1280 x 720 by pygame's rasteriser, and by OpenGL through moderngl on whatever context the
machine gives (without a GPU: Mesa's llvmpipe, a software rasteriser), the frame read back
as the view would need it for its pygame HUD. moderngl is not a dependency: install it
into a scratch environment to run the OpenGL half.

    python tools/probe_gl.py [--triangles 3000] [--frames 40]
"""

from __future__ import annotations

import argparse
import os
import time

os.environ.setdefault("SDL_VIDEODRIVER", "dummy")
os.environ.setdefault("PYGAME_HIDE_SUPPORT_PROMPT", "1")

import numpy as np

SIZE = (1280, 720)
"""[px]"""


def triangles(count: int, rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
    """(n, 3, 2) corners in [-1, 1] and (n, 3) colours in [0, 1]."""
    centres = rng.uniform(-1, 1, (count, 1, 2))
    sizes = rng.uniform(0.005, 0.2, (count, 1, 1))
    small = centres + sizes * rng.uniform(-1, 1, (count, 3, 2))
    road = np.array([[[-1.0, -0.2], [1.0, -0.2], [0.0, -1.0]]] * 40)
    return np.concatenate([small, road]), rng.uniform(0, 1, (count + 40, 3))


def with_pygame(corners, colours, frames: int) -> list[float]:
    """Frame times of pygame.draw.polygon filling every triangle [s]."""
    import pygame

    surface = pygame.Surface(SIZE)
    pixels = ((corners + 1) / 2 * SIZE).tolist()
    inks = [tuple(int(255 * c) for c in colour) for colour in colours]
    times = []
    for _ in range(frames):
        start = time.perf_counter()
        surface.fill((70, 120, 70))
        for outline, ink in zip(pixels, inks, strict=True):
            pygame.draw.polygon(surface, ink, outline)
        times.append(time.perf_counter() - start)
    return times


def with_opengl(corners, colours, frames: int) -> tuple[str, list[float]]:
    """The renderer's name and frame times of upload, draw and read-back [s]."""
    import moderngl

    context = moderngl.create_standalone_context(backend="egl")
    target = context.simple_framebuffer(SIZE)
    target.use()
    program = context.program(
        vertex_shader="#version 330\nin vec2 p; in vec3 c; flat out vec3 k;\n"
        "void main() { gl_Position = vec4(p, 0, 1); k = c; }",
        fragment_shader="#version 330\nflat in vec3 k; out vec4 f;\n"
        "void main() { f = vec4(k, 1); }",
    )
    flat = np.repeat(colours[:, None, :], 3, axis=1)
    data = np.concatenate([corners, flat], axis=2).astype("f4").reshape(-1, 5)
    buffer = context.buffer(reserve=data.nbytes)
    array = context.vertex_array(program, [(buffer, "2f 3f", "p", "c")])
    times = []
    for _ in range(frames):
        start = time.perf_counter()
        buffer.write(data.tobytes())
        target.clear(0.27, 0.47, 0.27)
        array.render(moderngl.TRIANGLES)
        target.read(components=3)
        times.append(time.perf_counter() - start)
    return context.info["GL_RENDERER"], times


def _line(name: str, times: list[float]) -> str:
    ms = np.array(times[3:]) * 1000.0
    return f"{name}: mean {ms.mean():.1f} ms, p95 {np.percentile(ms, 95):.1f} ms"


def main() -> int:
    """Print both frame times."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--triangles", type=int, default=3000)
    parser.add_argument("--frames", type=int, default=40)
    args = parser.parse_args()
    corners, colours = triangles(args.triangles, np.random.default_rng(1))
    print(_line("pygame", with_pygame(corners, colours, args.frames)))
    try:
        renderer, times = with_opengl(corners, colours, args.frames)
    except ImportError:
        print("OpenGL: moderngl is not installed here")
        return 0
    print(_line(f"OpenGL ({renderer})", times))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
