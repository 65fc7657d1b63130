"""`citydrive view --connect HOST:PORT`: the graphics client, the paper's split — the view
of a lesson that runs (and is served) in another process."""

from __future__ import annotations

import argparse
import sys
import time
from collections import deque
from pathlib import Path
from types import SimpleNamespace

from citydrive.cli.server_commands import add_connect_arguments, connect
from citydrive.viewer.cameras import CAMERA_KEY_NAME, CAMERA_NAMES
from citydrive.viewer.display import NoDisplayError, someone_watches

FRAME_TIME = 1 / 30
"""How often the client draws the newest tick [s]."""
HELLO_TIMEOUT = 30.0
"""How long to wait for the served lesson to start [s]."""


def register(commands) -> None:
    """Add the `view` subcommand."""
    parser = commands.add_parser("view", help="draw a served lesson (the graphics client)")
    add_connect_arguments(parser)
    parser.add_argument(
        "--camera",
        choices=CAMERA_NAMES,
        default="map",
        help=f"the camera to start with (default map; {CAMERA_KEY_NAME} switches)",
    )
    parser.add_argument("--out", type=Path, help="folder for pictures of violations")
    parser.add_argument("--frames", type=int, help="stop after this many frames")
    parser.add_argument("--screenshot", type=Path, help="save the last frame drawn as PNG")
    parser.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    """Connect, then draw each new tick, in-between frames while none comes, the start
    screen until the candidate starts and the pause screen while the lesson is held, until
    the lesson ends (then its end screen, until a key) or the window closes."""
    from citydrive.server.remote import lesson_info
    from citydrive.server.stream import RemoteFeed
    from citydrive.viewer.listener import ViewerListener
    from citydrive.viewer.window import Window

    try:
        window = Window(title=f"citydrive - {args.connect}")
    except NoDisplayError as error:
        print(f"citydrive: error: {error}", file=sys.stderr)
        return 2
    client = connect(args)
    feed = RemoteFeed(client)
    hello = feed.wait_for_lesson(HELLO_TIMEOUT)
    if hello is None:
        print("citydrive: error: the server sent no lesson", file=sys.stderr)
        feed.close()
        return 2
    viewer = ViewerListener(
        args.out,
        window=window,
        camera=args.camera,
        hold=args.frames is None and someone_watches(),
        watching=True,
    )
    info = lesson_info(hello, client)
    viewer.lesson_started(info)
    frames = 0
    pace = StreamPace()
    try:
        while not feed.ended and viewer.control is not None:
            ticks = feed.take()
            for tick in ticks:
                viewer.lesson_tick(tick)
                frames += 1
                if args.frames is not None and frames >= args.frames:
                    return _finish(viewer, args.screenshot, feed)
            if ticks:
                pace.tick(ticks[-1].t, time.perf_counter())
            elif feed.paused_by or viewer.frame is None:
                at = 0.0 if viewer.frame is None else viewer.frame.t
                viewer.lesson_paused(at, feed.paused_by)
            else:
                viewer.lesson_between(pace.since(time.perf_counter()))
            time.sleep(FRAME_TIME)
        end = feed.client.end
        if end is not None:
            viewer.lesson_ended(
                SimpleNamespace(
                    reason=end["reason"], verdict=end.get("verdict"), out_dir=end.get("lesson_dir")
                )
            )
    except KeyboardInterrupt:
        pass
    return _finish(viewer, args.screenshot, feed)


class StreamPace:
    """How fast a served lesson runs, from when its ticks arrive: the simulated time since
    the last tick, for in-between frames (a served lesson may run at any `--speed`)."""

    WINDOW = 10
    """Ticks the pace is measured over."""

    def __init__(self) -> None:
        self._arrivals: deque[tuple[float, float]] = deque(maxlen=self.WINDOW)
        self.speed = 1.0
        """Simulated seconds per wall second over the last ticks (1 until known)."""

    def tick(self, t: float, wall: float) -> None:
        """A tick of lesson time `t` [s] arrived at wall time `wall` [s]."""
        if self._arrivals and t < self._arrivals[-1][0]:
            self._arrivals.clear()  # a new lesson, or time went back
        self._arrivals.append((t, wall))
        (t0, wall0), (t1, wall1) = self._arrivals[0], self._arrivals[-1]
        if wall1 > wall0 and t1 > t0:
            self.speed = min(max((t1 - t0) / (wall1 - wall0), 0.1), 50.0)

    def since(self, wall: float) -> float:
        """Simulated time since the last tick at wall time `wall` [s]."""
        return 0.0 if not self._arrivals else (wall - self._arrivals[-1][1]) * self.speed


def _finish(viewer, screenshot: Path | None, feed) -> int:
    if screenshot is not None and viewer.frame is not None:
        viewer.save_screenshot(screenshot)
    feed.close()
    return 0
