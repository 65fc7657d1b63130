"""The executor interface: what runs a batch's tasks, each in a fresh process, and hands back
their rows as they finish. The local process pool is here; Ray's is in `ray_executor`, and
another engine (Dask) needs only these three members: `workers`, `run` and `close`."""

from __future__ import annotations

import os
from collections.abc import Iterator, Sequence
from multiprocessing.connection import wait
from typing import Any, Protocol

from citydrive.batch.isolation import Running, Task, warm_up


class Executor(Protocol):
    """Runs tasks, each in a fresh process of its own."""

    workers: int
    """How many tasks run at once."""

    def run(self, tasks: Sequence[Task]) -> Iterator[dict[str, Any]]:
        """Each task's row (`Running.collect`), in the order they finish; a task that
        fails gives a row with its error, never an exception."""

    def close(self) -> None:
        """Stop every task still running (after Ctrl-C) and let go of the workers."""


def default_workers() -> int:
    """The number of cores this process may use."""
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:
        return os.cpu_count() or 1


class ProcessPool:
    """`workers` tasks at a time on this machine, each in a process of its own (forked from
    a fork server that imported the lesson code once, `isolation`)."""

    def __init__(self, workers: int | None = None):
        self.workers = max(1, workers or default_workers())
        self._running: list[Running] = []
        self.start_s: float | None = None
        """How long the fork server took to start, before the first task [s]."""

    def run(self, tasks: Sequence[Task]) -> Iterator[dict[str, Any]]:
        """Each task's row as it finishes."""
        if tasks and self.start_s is None:
            self.start_s = warm_up()
        waiting = list(reversed(tasks))
        while waiting or self._running:
            while waiting and len(self._running) < self.workers:
                self._running.append(Running(waiting.pop()))
            ready = set(wait([w for r in self._running for w in r.waitables]))
            for running in [r for r in self._running if ready & set(r.waitables)]:
                self._running.remove(running)
                yield running.collect()

    def close(self) -> None:
        """Kill the tasks still running."""
        for running in self._running:
            running.kill()
        self._running.clear()
