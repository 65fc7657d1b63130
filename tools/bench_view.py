"""Frame time of the pygame view with 300 vehicles in the window (goal: 60 FPS = 16.7 ms).

A real lesson is driven for a minute with the autopilot; each recorded tick is then drawn
with 300 SUMO-sized cars placed on the lanes inside the window. Timed: the drawing core onto
an offscreen Surface, and the whole `ViewerListener` tick (events, HUD memory, drawing, flip)
in a window on SDL's dummy video driver (no GPU: a flip is a memory copy). Road tiles are
rendered when the camera first reaches them, so cold frames count in the p95. The recorded
ticks are frozen out of the garbage collector's way (`gc.freeze`), as the view does with a
lesson's start-up objects.

    .venv/bin/python tools/bench_view.py [--vehicles 300] [--seconds 60] [--json]
"""

from __future__ import annotations

import argparse
import gc
import json
import os
import platform
import statistics
import time
from dataclasses import replace
from pathlib import Path
from tempfile import TemporaryDirectory

os.environ.setdefault("SDL_VIDEODRIVER", "dummy")
os.environ.setdefault("SDL_AUDIODRIVER", "dummy")
os.environ.setdefault("PYGAME_HIDE_SUPPORT_PROMPT", "1")

import numpy as np
import pygame

from citydrive.lesson.catalogue import find_lesson
from citydrive.lesson.loop import run_lesson
from citydrive.viewer.camera import DEFAULT_ZOOM
from citydrive.viewer.frame import ViewFrame
from citydrive.viewer.listener import ViewerListener
from citydrive.viewer.road_layer import TILE_SIZE
from citydrive.viewer.scene import SceneRenderer
from citydrive.viewer.window import DEFAULT_SIZE, Window
from citydrive.world.snapshot import NearbyVehicle

GOAL_MS = 1000.0 / 60.0
"""[ms]"""


class _Recorder:
    def __init__(self):
        self.info, self.ticks = None, []

    def lesson_started(self, info):
        self.info = info

    def lesson_tick(self, tick):
        self.ticks.append(tick)

    def lesson_paused(self, t, paused_by):
        pass

    def lesson_ended(self, outcome):
        pass


def crowded(tick, geometry, lanes, count: int, rng: np.random.Generator):
    """The tick with `count` cars on lanes inside the window around the ego."""
    half_w = DEFAULT_SIZE[0] / 2 / DEFAULT_ZOOM
    half_h = DEFAULT_SIZE[1] / 2 / DEFAULT_ZOOM
    ego = tick.state
    near = [
        lane
        for lane, (x0, y0, x1, y1) in lanes
        if x1 > ego.x - half_w
        and x0 < ego.x + half_w
        and y1 > ego.y - half_h
        and y0 < ego.y + half_h
    ]
    cars = []
    while len(cars) < count and near:
        lane = near[rng.integers(len(near))]
        x, y, heading = geometry.lane_pose(lane, rng.uniform(0, geometry.lane(lane).length))
        if abs(x - ego.x) < half_w and abs(y - ego.y) < half_h:
            cars.append(
                NearbyVehicle(
                    f"bg{len(cars)}", x, y, heading, 10.0, 4.5, 1.8, 8 * (len(cars) % 5 == 0)
                )
            )
    return replace(tick, snapshot=replace(tick.snapshot, nearby=tuple(cars)))


def lane_boxes(geometry) -> list[tuple[str, tuple[float, float, float, float]]]:
    boxes = []
    for edge in geometry.net.getEdges():
        for lane in edge.getLanes():
            if lane.allows("passenger"):
                shape = np.array(lane.getShape())
                boxes.append((lane.getID(), (*shape.min(axis=0), *shape.max(axis=0))))
    return boxes


def summary(name: str, times: list[float]) -> dict:
    ms = np.array(times) * 1000.0
    return {
        "path": name,
        "frames": len(ms),
        "mean_ms": float(ms.mean()),
        "p95_ms": float(np.percentile(ms, 95)),
        "max_ms": float(ms.max()),
        "slowest_frame": int(ms.argmax()),
        "fps": 1000.0 / float(ms.mean()),
    }


def main() -> int:
    """Print the frame times as Markdown (or JSON)."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--vehicles", type=int, default=300)
    parser.add_argument("--seconds", type=float, default=60.0, help="lesson time drawn [s]")
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()

    recorder = _Recorder()
    spec = find_lesson("long-mixed").with_overrides(duration=args.seconds)
    with TemporaryDirectory() as scratch:
        run_lesson(spec, Path(scratch), listeners=[recorder])
    info = recorder.info
    rng = np.random.default_rng(7)
    boxes = lane_boxes(info.geometry)
    ticks = [crowded(t, info.geometry, boxes, args.vehicles, rng) for t in recorder.ticks]
    shown = statistics.mean(len(t.snapshot.nearby) for t in ticks)
    # 600 recorded ticks of 300 cars are 180 000 objects a real lesson never holds; frozen,
    # the garbage collector leaves them alone (as the view freezes the lesson's start-up)
    gc.collect()
    gc.freeze()

    began = time.perf_counter()
    renderer = SceneRenderer.for_lesson(info)
    setup_ms = (time.perf_counter() - began) * 1000.0
    pygame.display.init()
    offscreen = pygame.Surface(DEFAULT_SIZE)
    camera = renderer.camera(DEFAULT_SIZE)
    core = []
    for tick in ticks:
        frame = ViewFrame(tick.t, tick.state, tick.snapshot, tick.controls, title=spec.name)
        start = time.perf_counter()
        renderer.draw(offscreen, frame, camera)
        core.append(time.perf_counter() - start)
    tiles = renderer.roads.tiles_rendered

    window = Window(DEFAULT_SIZE)
    viewer = ViewerListener(None, window=window)
    viewer.lesson_started(info)
    full = []
    for tick in ticks:
        start = time.perf_counter()
        viewer.lesson_tick(tick)
        full.append(time.perf_counter() - start)
    window.close()

    rows = [
        summary("drawing core, offscreen Surface", core),
        summary("ViewerListener tick, dummy window + flip", full),
    ]
    if args.json:
        print(json.dumps({"rows": rows, "vehicles": shown, "tiles": tiles}, indent=2))
        return 0
    print(
        f"## View frame time, {shown:.0f} vehicles in a {DEFAULT_SIZE[0]}x{DEFAULT_SIZE[1]} window"
    )
    print()
    print(
        f"{platform.processor() or platform.machine()}, {os.cpu_count()} CPUs, Python "
        f"{platform.python_version()}, pygame {pygame.version.ver} (SDL "
        f"{'.'.join(map(str, pygame.get_sdl_version()))}), video driver "
        f"{os.environ['SDL_VIDEODRIVER']}; {len(ticks)} ticks of '{spec.name}' at "
        f"{DEFAULT_ZOOM:g} px/m; renderer set-up {setup_ms:.0f} ms; {tiles} road tiles of "
        f"{TILE_SIZE} px rendered on the way."
    )
    print()
    print("| path | frames | mean [ms] | p95 [ms] | max [ms] (frame) | FPS (1/mean) | 60 FPS |")
    print("|---|---:|---:|---:|---:|---:|---|")
    for row in rows:
        ok = "yes" if row["p95_ms"] <= GOAL_MS else "no"
        print(
            f"| {row['path']} | {row['frames']} | {row['mean_ms']:.2f} | {row['p95_ms']:.2f} | "
            f"{row['max_ms']:.1f} ({row['slowest_frame']}) | {row['fps']:.0f} | {ok} |"
        )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
