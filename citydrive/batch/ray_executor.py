"""The Ray executor: the same tasks on a Ray cluster, one core each, every task still in a
fresh process of its own (forked on the Ray worker, `isolation.run_isolated`). The workers
are Ray actors, one per CPU of the cluster, each holding its core and a fork server started
once before the first lesson; each is handed its next task as soon as it hands back a row.
(Plain Ray tasks may land on worker processes Ray starts afresh, whose fork server would
then import the lesson code in the lesson's time.)

``address`` is a running cluster's address (``ray://HOST:10001`` or ``HOST:6379``), or
``local`` to start one on this machine with a core per worker; when Ray is already started
in this process (`ray.init`), that one is used and left running. On a cluster of several
machines citydrive must be installed on each, and the batch's folder, its lesson files and
networks must be on a file system they share (the tasks name them by path).
"""

from __future__ import annotations

import logging
import time
from collections.abc import Iterator, Sequence
from typing import Any

from citydrive.batch.executor import default_workers
from citydrive.batch.isolation import Task, run_isolated, warm_up
from citydrive.batch.rows import empty_outcome

LOCAL = "local"
"""The address that starts a Ray cluster on this machine."""
LOCAL_OBJECT_STORE = 256 * 1024 * 1024
"""Object store of a local cluster [bytes]: rows are small."""


class LessonWorker:
    """What runs on a Ray actor: a fork server started at once, then one task at a time."""

    def __init__(self):
        self.start_s = warm_up()

    def started(self) -> float:
        """How long the fork server took to start [s]."""
        return self.start_s

    def run(self, task: Task) -> dict[str, Any]:
        """The task's row (`isolation.run_isolated`)."""
        return run_isolated(task)


class RayExecutor:
    """Tasks on a Ray cluster, as many at once as it has CPUs."""

    def __init__(self, address: str | None = LOCAL):
        try:
            import ray
        except ImportError:
            raise ValueError(
                "--ray needs Ray: pip install 'citydrive[ray]' (or pip install ray)"
            ) from None
        self._ray = ray
        self._owned = not ray.is_initialized()
        if self._owned:
            options = {"include_dashboard": False, "logging_level": logging.WARNING}
            if address in (None, LOCAL):
                ray.init(
                    num_cpus=default_workers(), object_store_memory=LOCAL_OBJECT_STORE, **options
                )
            else:
                ray.init(address=address, **options)
        self.workers = max(1, int(ray.cluster_resources().get("CPU", 1)))
        self._worker = ray.remote(num_cpus=1, max_restarts=0, max_task_retries=0)(LessonWorker)
        self._pending: dict[Any, tuple[Task, Any]] = {}
        started = time.perf_counter()
        self._actors = [self._worker.remote() for _ in range(self.workers)]
        ray.get([actor.started.remote() for actor in self._actors])
        self.start_s = time.perf_counter() - started
        """How long the workers and their fork servers took to start, before the first
        task [s]."""

    def run(self, tasks: Sequence[Task]) -> Iterator[dict[str, Any]]:
        """Each task's row as it finishes; a task Ray lost gives a row with Ray's error (a
        worker that died is replaced)."""
        ray = self._ray
        waiting = list(reversed(tasks))
        idle = list(self._actors)
        while waiting or self._pending:
            while waiting and idle:
                actor = idle.pop()
                task = waiting.pop()
                self._pending[actor.run.remote(task)] = (task, actor)
            refs = list(self._pending)
            ray.wait(refs, num_returns=1)
            done, _ = ray.wait(refs, num_returns=len(refs), timeout=0)  # all that are done
            for ref in done:
                task, actor = self._pending.pop(ref)
                try:
                    row = ray.get(ref)
                except ray.exceptions.RayError as error:
                    if isinstance(error, ray.exceptions.RayActorError):
                        self._actors.remove(actor)
                        actor = self._worker.remote()
                        self._actors.append(actor)
                    why = f"the Ray task failed: {' '.join(str(error).split())}"
                    outcome = {**empty_outcome(why), "overhead_s": 0.0, "max_rss_mb": None}
                    row = {**task.fields(), **outcome, "cpu_s": None}
                idle.append(actor)
                yield row

    def close(self) -> None:
        """Stop the tasks still running and let go of the workers; shut Ray down if this
        executor started it."""
        for ref in self._pending:
            self._ray.cancel(ref)
        self._pending = {}
        for actor in self._actors:
            self._ray.kill(actor)
        self._actors = []
        if self._owned:
            self._ray.shutdown()
