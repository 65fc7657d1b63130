"""Each batch task in a fresh process of its own (libsumo holds one simulation per process).

Processes are forked from a fork server that has imported the lesson code once
(`PRELOAD`), so a lesson starts in milliseconds instead of paying the imports each time;
where there is no fork server, each is spawned. A task's process ignores Ctrl-C (the batch
stops it) and dies with the fork server, which dies with the process that started it.

A task is any picklable object with `fields()` (its row's fixed fields) and `execute()`
(run it here: the outcome fields, `wall_s` the task's own time [s]).
"""

from __future__ import annotations

import contextlib
import ctypes
import multiprocessing
import os
import resource
import signal
import sys
import time
import types
from collections.abc import Iterator
from multiprocessing.connection import Connection, wait
from typing import Any, Protocol

from citydrive.batch.rows import empty_outcome

PRELOAD = ["citydrive.batch.lesson_work", "citydrive.batch.rescore_work"]
"""Modules the fork server imports once for all the tasks it forks."""
POLL = 0.5
"""How often a blocking wait looks up, so Ctrl-C or a cancel gets through [s]."""
PR_SET_PDEATHSIG = 1
"""Linux prctl option: a signal for this process when its parent dies."""


class Task(Protocol):
    """What an executor runs: a batch lesson or a re-scoring."""

    key: str

    def fields(self) -> dict[str, Any]:
        """The row's fields fixed before it runs."""

    def execute(self) -> dict[str, Any]:
        """Run it in this process: the row's outcome fields."""


def _context():
    if "forkserver" in multiprocessing.get_all_start_methods():
        context = multiprocessing.get_context("forkserver")
        context.set_forkserver_preload(PRELOAD)
        return context
    return multiprocessing.get_context("spawn")


CONTEXT = _context()


@contextlib.contextmanager
def _without_main() -> Iterator[None]:
    """Start processes that do not set up the main module again: multiprocessing runs it
    anew in each new process (the `citydrive` script, a Ray worker's own), paying its
    imports for every lesson, and a task needs nothing of it (tasks live in modules)."""
    main = sys.modules["__main__"]
    sys.modules["__main__"] = types.ModuleType("__main__")
    try:
        yield
    finally:
        sys.modules["__main__"] = main


def _die_with_parent() -> None:
    """Ask Linux to kill this process when its parent goes (elsewhere: nothing)."""
    if sys.platform.startswith("linux"):
        with contextlib.suppress(OSError, AttributeError):
            ctypes.CDLL(None, use_errno=True).prctl(PR_SET_PDEATHSIG, signal.SIGKILL)


def _child(connection: Connection, task: Task) -> None:
    """The task's process: run it, send back its outcome, peak memory and CPU time, and
    leave at once (its files are closed; tearing the interpreter down would only cost
    time)."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    _die_with_parent()
    row = task.execute()
    usage = resource.getrusage(resource.RUSAGE_SELF)
    row["max_rss_mb"] = usage.ru_maxrss / 1024.0
    row["cpu_s"] = usage.ru_utime + usage.ru_stime
    connection.send(row)
    connection.close()
    sys.stdout.flush()
    sys.stderr.flush()
    os._exit(0)


class Running:
    """A task running in its own process: `start` it, wait on `waitables`, then `collect`."""

    def __init__(self, task: Task):
        self.task = task
        self.started = time.perf_counter()
        self._receive, send = CONTEXT.Pipe(duplex=False)
        self.process = CONTEXT.Process(target=_child, args=(send, task), daemon=True)
        with _without_main():
            self.process.start()
        send.close()

    @property
    def waitables(self) -> tuple[Any, Any]:
        """What `multiprocessing.connection.wait` watches: the result pipe and the process."""
        return self._receive, self.process.sentinel

    def collect(self) -> dict[str, Any]:
        """The task's row, once its pipe or process is ready: its outcome, or the error of a
        process that died without one; `overhead_s` the time around the task's own [s]."""
        row = None
        with contextlib.suppress(EOFError, OSError):
            if self._receive.poll():
                row = self._receive.recv()
        self.process.join()
        elapsed = time.perf_counter() - self.started
        if row is None:
            code = self.process.exitcode
            row = empty_outcome(f"the task's process died (exit code {code})")
            row.update(wall_s=elapsed, max_rss_mb=None, cpu_s=None)
        self._receive.close()
        row["overhead_s"] = max(0.0, elapsed - row["wall_s"])
        return {**self.task.fields(), **row}

    def kill(self) -> None:
        """Stop the task at once."""
        if self.process.is_alive():
            self.process.kill()
        self.process.join()
        self._receive.close()


def _nothing() -> None:
    """A process that does nothing (`warm_up`)."""


def warm_up() -> float:
    """Start the fork server (it imports `PRELOAD`) by running one empty process, so the
    tasks' own start is measured without it; the time it took [s] (near 0 once started)."""
    started = time.perf_counter()
    process = CONTEXT.Process(target=_nothing, daemon=True)
    with _without_main():
        process.start()
    process.join()
    return time.perf_counter() - started


def run_isolated(task: Task) -> dict[str, Any]:
    """Run `task` in a fresh process and wait for its row (what a remote worker calls);
    an interrupt or cancel while waiting kills the task's process."""
    running = Running(task)
    try:
        while not wait(list(running.waitables), timeout=POLL):
            pass
        return running.collect()
    except BaseException:
        running.kill()
        raise
