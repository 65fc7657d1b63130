"""The local process pool runs each task in a fresh process, gives every task's row whatever
happens to it, and kills what still runs when closed."""

from __future__ import annotations

import os
import time

from fake_tasks import FakeTask

from citydrive.batch.executor import ProcessPool
from citydrive.batch.isolation import run_isolated


def test_each_task_runs_in_a_fresh_process_of_its_own():
    pool = ProcessPool(2)
    rows = list(pool.run([FakeTask(f"t{i}") for i in range(5)]))
    pool.close()
    assert sorted(row["key"] for row in rows) == [f"t{i}" for i in range(5)]
    pids = {row["reason"] for row in rows}
    assert len(pids) == 5
    assert str(os.getpid()) not in pids
    assert all(row["error"] is None and row["overhead_s"] >= 0 for row in rows)


def test_a_task_whose_process_dies_is_a_row_with_its_error_and_the_rest_run():
    pool = ProcessPool(2)
    tasks = [FakeTask("a"), FakeTask("dies", die=True), FakeTask("b"), FakeTask("c")]
    rows = {row["key"]: row for row in pool.run(tasks)}
    pool.close()
    assert set(rows) == {"a", "dies", "b", "c"}
    assert "died" in rows["dies"]["error"] and "-9" in rows["dies"]["error"]
    assert all(rows[k]["error"] is None for k in "abc")


def test_closing_the_pool_kills_the_tasks_still_running():
    pool = ProcessPool(2)
    rows = pool.run([FakeTask("quick"), FakeTask("slow", seconds=60.0)])
    first = next(rows)
    assert first["key"] == "quick"
    running = list(pool._running)
    assert [r.task.key for r in running] == ["slow"]
    started = time.perf_counter()
    pool.close()
    assert not running[0].process.is_alive()
    assert time.perf_counter() - started < 30.0


def test_run_isolated_gives_the_row_of_a_task_run_elsewhere():
    row = run_isolated(FakeTask("alone"))
    assert row["key"] == "alone" and row["reason"] != str(os.getpid())
