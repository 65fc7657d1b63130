"""Frame time of the pygame view with 300 vehicles around the learner's car, per camera (goal:
60 FPS = 16.7 ms).

A real lesson is driven for a minute with the autopilot; each recorded tick is then drawn
with 300 SUMO-sized cars on the roads' lanes: as many where the camera sees them as the
lanes in view hold (on screen for the map and chase cameras; in front of the driver, on
screen and within 200 m for the first-person camera), the rest out of view within 400 m of
the car (the view culls them); spread along the lanes by their length, never on the
learner's car nor two on one spot. Timed: the drawing core onto an offscreen Surface, and the whole
`ViewerListener` tick (events, HUD memory, drawing, flip) in a window on SDL's dummy video
driver (no GPU: a flip is a memory copy), or on the one `SDL_VIDEODRIVER` names (x11 under
Xvfb: the flip goes through an X server). Road tiles (map camera) are rendered when the
camera first reaches them, so cold frames count in the p95. The recorded ticks are frozen
out of the garbage collector's way (`gc.freeze`), as the view does with a lesson's start-up
objects. With --json it prints the camera's `mean_ms`, `p95_ms` and `max_ms` of the whole
tick (wall time), `cpu_p95_ms` (the CPU time this process spent on a frame: what a frame
costs without the waits of a machine shared with other work), the load average, the mean
`vehicles` per tick and `in_view` of them, the `video_driver`, and every path's figures
under `rows`.

With --realtime S it also drives a real-time lesson of S seconds (long mixed, its own
traffic) in the window with the camera and reports whether its 10 Hz tick kept time
while the view drew it and its in-between frames: each tick's delay behind its schedule
(counted from the first tick), and the ticks more than `LATE_MS` late; then the same lesson
without a window, for the pace the machine itself keeps.

    .venv/bin/python tools/bench_view.py [--camera chase|first-person|map] [--vehicles 300]
        [--seconds 60] [--realtime 30] [--json]
"""

from __future__ import annotations

import argparse
import gc
import json
import math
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
from view_screenshots import TickRecorder

from citydrive.lesson.catalogue import find_lesson
from citydrive.lesson.loop import run_lesson
from citydrive.viewer.camera import DEFAULT_ZOOM
from citydrive.viewer.cameras import CAMERA_NAMES
from citydrive.viewer.first_person_camera import NEAR
from citydrive.viewer.frame import ViewFrame
from citydrive.viewer.listener import ViewerListener
from citydrive.viewer.road_layer import TILE_SIZE
from citydrive.viewer.scene import SceneRenderer
from citydrive.viewer.window import DEFAULT_SIZE, Window
from citydrive.world.snapshot import NearbyVehicle

GOAL_MS = 1000.0 / 60.0
"""[ms]"""
DRIVER = os.environ["SDL_VIDEODRIVER"]
"""SDL's video driver of the window."""
LATE_MS = 10.0
"""A real-time tick this far behind its schedule counts as late [ms]."""


FIRST_PERSON_RANGE = 200.0
"""First-person: cars are placed at most this far ahead [m]."""
CLEAR_OF_EGO = 8.0
"""Cars are placed at least this far from the learner's car (never on or in it) [m]..."""
CAR_GAP = 5.0
"""... and one to a square of this side (no two on top of each other) [m]."""
PLACING_ROUNDS = 20
"""Rounds of drawing places for the cars in view (and then for the rest) before giving up
on a full count."""
AROUND = 400.0
"""The cars that the roads in view cannot hold stand out of view at most this far from the
learner's car [m]."""


def crowded(tick, geometry, lanes, count: int, rng: np.random.Generator, camera):
    """The tick with `count` cars around the learner's car: as many on the normal lanes the
    camera (placed for the tick) sees as they hold, spread evenly along them (a lane drawn
    by its length), the rest on the lanes within `AROUND` of the car out of view; none on
    the learner's car or on another car. Also: how many of them are in view."""
    width, height = DEFAULT_SIZE
    ego = tick.state
    cars: list[NearbyVehicle] = []
    taken: set[tuple[int, int]] = set()
    in_view = 0
    around = (ego.x - AROUND, ego.y - AROUND, ego.x + AROUND, ego.y + AROUND)
    for rect, seen in ((camera.world_rect(0.0), True), (around, False)):
        x0, y0, x1, y1 = rect
        near = [lane for lane, (a, b, c, d) in lanes if c > x0 and a < x1 and d > y0 and b < y1]
        if not near:
            continue
        lengths = np.array([geometry.lane(lane).length for lane in near])
        for _ in range(PLACING_ROUNDS):
            if len(cars) == count:
                break
            picks = rng.choice(len(near), size=4 * count, p=lengths / lengths.sum())
            along = rng.uniform(0.0, 1.0, 4 * count) * lengths[picks]
            poses = np.array(
                [
                    geometry.lane_pose(near[k], a)
                    for k, a in zip(picks.tolist(), along.tolist(), strict=True)
                ]
            )
            shown, clear = _seen(camera, poses, ego, width, height)
            wanted = shown if seen else clear & ~shown
            wanted &= np.hypot(poses[:, 0] - ego.x, poses[:, 1] - ego.y) <= AROUND
            for x, y, heading in poses[wanted].tolist():
                cell = (math.floor(x / CAR_GAP), math.floor(y / CAR_GAP))
                if cell in taken:
                    continue
                taken.add(cell)
                signals = 8 * (len(cars) % 5 == 0)
                cars.append(NearbyVehicle(f"bg{len(cars)}", x, y, heading, 10.0, 4.5, 1.8, signals))
                in_view += seen
                if len(cars) == count:
                    break
    return replace(tick, snapshot=replace(tick.snapshot, nearby=tuple(cars))), in_view


def _seen(camera, poses: np.ndarray, ego, width: int, height: int):
    """Which of the poses (n, 3) the camera shows on screen, and which are clear of the
    learner's car; the shown ones are all clear."""
    points = poses[:, :2]
    clear = np.hypot(points[:, 0] - ego.x, points[:, 1] - ego.y) >= CLEAR_OF_EGO
    if camera.kind == "first-person":
        right, up, forward = camera.camera_frame(points, np.full(len(points), 0.7))
        ahead = (forward > NEAR) & (forward < FIRST_PERSON_RANGE)
        u, v = camera.project(right, up, np.maximum(forward, NEAR))
        return clear & ahead & (u >= 0) & (u < width) & (v >= 0) & (v < height), clear
    screen = camera.to_screen_array(points)
    inside = (screen[:, 0] >= 0) & (screen[:, 0] < width)
    return clear & inside & (screen[:, 1] >= 0) & (screen[:, 1] < height), clear


class _TickClock:
    """Notes when each tick reaches the listeners (wall time)."""

    def __init__(self):
        self.arrivals: list[tuple[float, float]] = []

    def lesson_started(self, info):
        pass

    def lesson_tick(self, tick):
        self.arrivals.append((tick.t, time.perf_counter()))

    def lesson_paused(self, t, paused_by):
        pass

    def lesson_ended(self, outcome):
        pass


def realtime(camera: str | None, seconds: float) -> dict:
    """A real-time lesson drawn in the window through `camera` (None: no window, the
    machine's own pace): ticks, in-between frames, frames a second, each tick's delay
    behind schedule [ms]."""
    clock = _TickClock()
    spec = find_lesson("long-mixed").with_overrides(duration=seconds)
    window = Window(DEFAULT_SIZE) if camera is not None else None
    viewer = ViewerListener(None, window=window, camera=camera or "map")
    with TemporaryDirectory() as scratch:
        run_lesson(spec, Path(scratch), listeners=[clock, viewer], speed=1.0)
    if window is not None:
        window.close()
    (t0, w0), w1 = clock.arrivals[0], clock.arrivals[-1][1]
    delays = [(w - w0 - (t - t0)) * 1000.0 for t, w in clock.arrivals]
    return {
        "ticks": len(clock.arrivals),
        "frames_between": viewer.frames_between,
        "fps": (len(clock.arrivals) + viewer.frames_between) / (w1 - w0),
        "max_delay_ms": max(delays),
        "late_ticks": sum(d > LATE_MS for d in delays),
        "late_at": [t for (t, _), d in zip(clock.arrivals, delays, strict=True) if d > LATE_MS],
        "late_ms": LATE_MS,
    }


def lane_boxes(geometry) -> list[tuple[str, tuple[float, float, float, float]]]:
    boxes = []
    for edge in geometry.net.getEdges(withInternal=False):
        for lane in edge.getLanes():
            if lane.allows("passenger"):
                shape = np.array(lane.getShape())
                boxes.append((lane.getID(), (*shape.min(axis=0), *shape.max(axis=0))))
    return boxes


def summary(name: str, times: list[float], cpu: list[float]) -> dict:
    """Wall times of the frames, and the CPU time this process spent on them (what the
    frame costs without the waits of a machine shared with other work)."""
    ms = np.array(times) * 1000.0
    cpu_ms = np.array(cpu) * 1000.0
    return {
        "path": name,
        "frames": len(ms),
        "mean_ms": float(ms.mean()),
        "p95_ms": float(np.percentile(ms, 95)),
        "max_ms": float(ms.max()),
        "slowest_frame": int(ms.argmax()),
        "fps": 1000.0 / float(ms.mean()),
        "cpu_mean_ms": float(cpu_ms.mean()),
        "cpu_p95_ms": float(np.percentile(cpu_ms, 95)),
    }


def main() -> int:
    """Print the frame times as Markdown (or JSON)."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--camera", choices=CAMERA_NAMES, default="map")
    parser.add_argument("--vehicles", type=int, default=300)
    parser.add_argument("--seconds", type=float, default=60.0, help="lesson time drawn [s]")
    parser.add_argument(
        "--realtime", type=float, help="also drive a real-time lesson this long [s]"
    )
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()

    recorder = TickRecorder()
    spec = find_lesson("long-mixed").with_overrides(duration=args.seconds)
    with TemporaryDirectory() as scratch:
        run_lesson(spec, Path(scratch), listeners=[recorder])
    info = recorder.info

    began = time.perf_counter()
    renderer = SceneRenderer.for_lesson(info)
    setup_ms = (time.perf_counter() - began) * 1000.0
    pygame.display.init()
    rng = np.random.default_rng(7)
    boxes = lane_boxes(info.geometry)
    placing = renderer.camera(DEFAULT_SIZE, kind=args.camera)
    ticks, seen = [], []
    for tick in recorder.ticks:
        placing.follow_frame(ViewFrame(tick.t, tick.state, tick.snapshot))
        tick, in_view = crowded(tick, info.geometry, boxes, args.vehicles, rng, placing)
        ticks.append(tick)
        seen.append(in_view)
    around = statistics.mean(len(t.snapshot.nearby) for t in ticks)
    shown = statistics.mean(seen)
    # 600 recorded ticks of 300 cars are 180 000 objects a real lesson never holds; frozen,
    # the garbage collector leaves them alone (as the view freezes the lesson's start-up)
    gc.collect()
    gc.freeze()

    offscreen = pygame.Surface(DEFAULT_SIZE)
    camera = renderer.camera(DEFAULT_SIZE, kind=args.camera)
    core, core_cpu = [], []
    for tick in ticks:
        frame = ViewFrame(tick.t, tick.state, tick.snapshot, tick.controls, title=spec.name)
        start, start_cpu = time.perf_counter(), time.process_time()
        renderer.draw(offscreen, frame, camera)
        core.append(time.perf_counter() - start)
        core_cpu.append(time.process_time() - start_cpu)
    tiles = renderer.roads.tiles_rendered

    window = Window(DEFAULT_SIZE)
    viewer = ViewerListener(None, window=window, camera=args.camera)
    viewer.lesson_started(info)
    full, full_cpu = [], []
    for tick in ticks:
        start, start_cpu = time.perf_counter(), time.process_time()
        viewer.lesson_tick(tick)
        full.append(time.perf_counter() - start)
        full_cpu.append(time.process_time() - start_cpu)
    window.close()

    rows = [
        summary("drawing core, offscreen Surface", core, core_cpu),
        summary(f"ViewerListener tick, {DRIVER} window + flip", full, full_cpu),
    ]
    gc.unfreeze()
    # the real-time lesson runs as the command line runs one: without the 600 crowded ticks
    # above, which its view's first full collection would otherwise have to go through
    frames = len(ticks)
    del ticks, recorder.ticks[:]
    gc.collect()
    paced = None if args.realtime is None else realtime(args.camera, args.realtime)
    bare = None if args.realtime is None else realtime(None, args.realtime)
    if args.json:
        whole = rows[1]
        print(
            json.dumps(
                {
                    "camera": args.camera,
                    "mean_ms": whole["mean_ms"],
                    "p95_ms": whole["p95_ms"],
                    "max_ms": whole["max_ms"],
                    "cpu_p95_ms": whole["cpu_p95_ms"],
                    "load_average": list(os.getloadavg()),
                    "goal_ms": GOAL_MS,
                    "rows": rows,
                    "vehicles": around,
                    "in_view": shown,
                    "tiles": tiles,
                    "size": list(DEFAULT_SIZE),
                    "video_driver": DRIVER,
                    "realtime": paced,
                    "realtime_without_window": bare,
                },
                indent=2,
            )
        )
        return 0
    print(
        f"## View frame time, {args.camera} camera, {around:.0f} vehicles, {shown:.0f} of "
        f"them in view, "
        f"{DEFAULT_SIZE[0]}x{DEFAULT_SIZE[1]}"
    )
    print()
    print(
        f"{platform.processor() or platform.machine()}, {os.cpu_count()} CPUs, Python "
        f"{platform.python_version()}, pygame {pygame.version.ver} (SDL "
        f"{'.'.join(map(str, pygame.get_sdl_version()))}), video driver "
        f"{DRIVER}; {frames} ticks of '{spec.name}'; renderer "
        f"set-up {setup_ms:.0f} ms; {tiles} road tiles of {TILE_SIZE} px rendered on the way "
        f"(map camera at {DEFAULT_ZOOM:g} px/m)."
    )
    print()
    print(
        "| path | frames | mean [ms] | p95 [ms] | max [ms] (frame) | CPU mean / p95 [ms] | "
        "FPS (1/mean) | 60 FPS |"
    )
    print("|---|---:|---:|---:|---:|---:|---:|---|")
    for row in rows:
        ok = "yes" if row["p95_ms"] <= GOAL_MS else "no"
        print(
            f"| {row['path']} | {row['frames']} | {row['mean_ms']:.2f} | {row['p95_ms']:.2f} | "
            f"{row['max_ms']:.1f} ({row['slowest_frame']}) | {row['cpu_mean_ms']:.2f} / "
            f"{row['cpu_p95_ms']:.2f} | {row['fps']:.0f} | {ok} |"
        )
    print()
    print(
        "Load average (1, 5, 15 min) at the end: " + ", ".join(f"{v:.2f}" for v in os.getloadavg())
    )
    if paced is not None:
        print()
        print(
            f"Real-time lesson, {args.realtime:g} s: {paced['ticks']} ticks and "
            f"{paced['frames_between']} in-between frames, {paced['fps']:.1f} frames a second; "
            f"largest delay of a tick behind schedule {paced['max_delay_ms']:.1f} ms, "
            f"{paced['late_ticks']} ticks more than {LATE_MS:g} ms late (the same lesson "
            f"without a window: largest delay {bare['max_delay_ms']:.1f} ms, "
            f"{bare['late_ticks']} late)."
        )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
