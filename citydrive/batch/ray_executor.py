"""The Ray executor: the same tasks on a Ray cluster, one core each, every task still in a
fresh process of its own (forked on the Ray worker, `isolation.run_isolated`). The workers'
fork servers are started first, one per CPU, so the lessons do not wait for them.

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
IN_FLIGHT = 2
"""Tasks handed to Ray at once, per CPU of the cluster."""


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
        self._remote = ray.remote(num_cpus=1, max_retries=0)(run_isolated)
        self._pending: dict[Any, Task] = {}
        started = time.perf_counter()
        warm = ray.remote(num_cpus=1, max_retries=0)(warm_up)
        ray.get([warm.remote() for _ in range(self.workers)])
        self.start_s = time.perf_counter() - started
        """How long the workers' fork servers took to start, before the first task [s]."""

    def run(self, tasks: Sequence[Task]) -> Iterator[dict[str, Any]]:
        """Each task's row as it finishes; a task Ray lost gives a row with Ray's error.
        At most `IN_FLIGHT` tasks per CPU are handed to Ray at a time, so a batch of any
        size costs Ray and the wait the same; every task done by then is taken at once."""
        ray = self._ray
        waiting = list(reversed(tasks))
        while waiting or self._pending:
            while waiting and len(self._pending) < IN_FLIGHT * self.workers:
                task = waiting.pop()
                self._pending[self._remote.remote(task)] = task
            refs = list(self._pending)
            ray.wait(refs, num_returns=1)
            done, _ = ray.wait(refs, num_returns=len(refs), timeout=0)  # all that are done
            for ref in done:
                task = self._pending.pop(ref)
                try:
                    yield ray.get(ref)
                except ray.exceptions.RayError as error:
                    why = f"the Ray task failed: {' '.join(str(error).split())}"
                    row = {**empty_outcome(why), "overhead_s": 0.0, "max_rss_mb": None}
                    yield {**task.fields(), **row, "cpu_s": None}

    def close(self) -> None:
        """Cancel the tasks still running; shut Ray down if this executor started it."""
        for ref in self._pending:
            self._ray.cancel(ref, force=True)
        self._pending = {}
        if self._owned:
            self._ray.shutdown()
