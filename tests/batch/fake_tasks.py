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
    it kills its own process instead."""

    key: str
    seconds: float = 0.0
    die: bool = False

    def fields(self) -> dict:
        return {"key": self.key, "lesson": "fake", "network": "none", "seed": 0, "car": None}

    def execute(self) -> dict:
        time.sleep(self.seconds)
        if self.die:
            os.kill(os.getpid(), signal.SIGKILL)
        row = empty_outcome(None)
        row.update(reason=str(os.getpid()), wall_s=self.seconds)
        return row
