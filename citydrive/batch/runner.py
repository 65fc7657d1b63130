"""Running a batch into its folder: skip the lessons already done, run the rest on an
executor, keep each row as it finishes, and write the summary page at the end — also after
Ctrl-C, with the rows finished by then."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from citydrive.batch.executor import Executor
from citydrive.batch.isolation import Task
from citydrive.batch.progress import Progress
from citydrive.batch.store import RESULTS_NAME, ResultStore
from citydrive.batch.summary import SUMMARY_NAME, write_summary


@dataclass(frozen=True)
class BatchRun:
    """How a batch run went."""

    ran: int
    """Lessons run this time."""
    failed: int
    """Of those, lessons whose row has an error."""
    skipped: int
    """Lessons already done in the folder before."""
    interrupted: bool
    """True when Ctrl-C stopped it."""
    results: Path
    summary: Path


def run_batch(
    tasks: Sequence[Task],
    out: Path,
    executor: Executor,
    progress: Progress | None = None,
    title: str = "Batch",
) -> BatchRun:
    """Run the `tasks` not yet done in `out` on `executor` (closed at the end), keeping every
    row in ``out/results.sqlite`` as it finishes; write ``out/summary.html`` (headed
    `title`). Ctrl-C stops
    the tasks still running, keeps the finished rows and returns with `interrupted`."""
    out.mkdir(parents=True, exist_ok=True)
    ran = failed = 0
    interrupted = False
    with ResultStore(out / RESULTS_NAME) as store:
        done = store.done_keys()
        todo = [task for task in tasks if task.key not in done]
        progress = progress or Progress(len(todo), len(tasks) - len(todo))
        progress.start()
        try:
            for row in executor.run(todo):
                store.put(row)
                ran += 1
                failed += row.get("error") is not None
                progress.finished(row)
        except KeyboardInterrupt:
            interrupted = True
        finally:
            executor.close()
            progress.end()
        rows: list[dict[str, Any]] = store.rows()
        faults = store.faults()
    summary = write_summary(out / SUMMARY_NAME, rows, faults, title)
    return BatchRun(ran, failed, len(tasks) - len(todo), interrupted, out / RESULTS_NAME, summary)
