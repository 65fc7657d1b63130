"""The remote view (the paper's graphics client) renders frames from a live stream: a lesson
served by another process over a real loopback socket, drawn with SDL's dummy driver."""

from __future__ import annotations

import re
import subprocess
import sys
import time

import numpy as np
import pygame

from citydrive.cli.main import main
from citydrive.viewer.screens import VERDICT_COLOURS


def _serve(tmp_path, duration: float) -> tuple[subprocess.Popen, int]:
    """A lesson served by another process, and its port."""
    served = subprocess.Popen(
        [
            sys.executable,
            "-m",
            "citydrive.cli.main",
            "lesson",
            "run",
            "first-drive",
            "--headless",
            "--duration",
            str(duration),
            "--serve",
            "0",
            "--no-history",
            "--out",
            str(tmp_path / "lesson"),
        ],
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        text=True,
    )
    port = None
    deadline = time.monotonic() + 60
    while port is None and time.monotonic() < deadline:
        line = served.stdout.readline()
        match = re.search(r"serving the lesson on 127\.0\.0\.1:(\d+)", line)
        port = match and int(match.group(1))
    if not port:
        served.kill()
    assert port, "the lesson did not start serving"
    return served, port


def test_view_connects_and_draws_a_live_lesson(tmp_path):
    served, port = _serve(tmp_path, 40)
    try:
        shot = tmp_path / "frame.png"
        command = [
            "view",
            "--connect",
            f"127.0.0.1:{port}",
            "--frames",
            "15",
            "--screenshot",
            str(shot),
        ]
        assert main(command) == 0
        frame = pygame.image.load(str(shot))
        assert frame.get_size() == (1280, 720)
        colours = {frame.get_at((x, y))[:3] for x in range(0, 1280, 40) for y in range(0, 720, 40)}
        assert len(colours) > 5, "the frame is blank"
    finally:
        served.kill()
        served.wait()


def test_the_remote_view_ends_on_the_end_screen_with_the_verdict(tmp_path):
    served, port = _serve(tmp_path, 3)
    try:
        shot = tmp_path / "end.png"
        command = ["view", "--connect", f"127.0.0.1:{port}", "--frames", "1000"]
        assert main([*command, "--screenshot", str(shot)]) == 0
        frame = pygame.surfarray.array3d(pygame.image.load(str(shot)))
        incomplete = (frame == np.array(VERDICT_COLOURS[None])).all(axis=2)
        assert incomplete.any(), "the end screen shows the verdict"
    finally:
        served.kill()
        served.wait()
