"""Tasks for the executor tests that need no SUMO: each says which process ran it, and one
kills its own process."""

from __future__ import annotations

import os
import signal
import time
from dataclasses import dataclass

from citydrive.batch.rows import empty_outcome


@dataclass(frozen=True)
class FakeTask:
    """A task that waits `seconds` [s], then gives its process id as its reason; with `die`
    it kills its own process instead, with `kill_worker` the worker that asked for it (its
    parent's parent: on Ray, the actor that holds the fork server)."""

    key: str
    seconds: float = 0.0
    die: bool = False
    kill_worker: bool = False

    def fields(self) -> dict:
        return {"key": self.key, "lesson": "fake", "network": "none", "seed": 0, "car": None}

    def execute(self) -> dict:
        time.sleep(self.seconds)
        if self.die:
            os.kill(os.getpid(), signal.SIGKILL)
        if self.kill_worker:
            with open(f"/proc/{os.getppid()}/stat", encoding="ascii") as stat:
                worker = int(stat.read().rsplit(")", 1)[1].split()[1])
            os.kill(worker, signal.SIGKILL)
            time.sleep(30.0)  # the worker's death ends this process too
        row = empty_outcome(None)
        row.update(reason=str(os.getpid()), wall_s=self.seconds)
        return row
