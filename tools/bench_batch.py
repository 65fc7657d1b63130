#!/usr/bin/env python3
"""Throughput, executor overhead and memory of `citydrive batch`.

    python tools/bench_batch.py [--lessons 8] [--duration 30] [--repeat 2] [--no-ray] [--json]

Runs the same batch (the first-drive lesson with seeds 1..N, each `--duration` simulated
seconds) with 1 local worker, 2 local workers and on a local Ray cluster of 2 CPUs, each
into a fresh folder, `--repeat` times, and reports per run:

- lessons per hour and the speed-up over 1 worker (the batch's wall time, without the
  executor's start — Ray's, and the fork servers' — which is given apart);
- the executor's own time per lesson, as each lesson's row measures it (`overhead_s`: from
  starting its process to having its row, less the lesson's own time) and as the whole
  batch shows it (wall time x workers / lessons - the mean lesson time: scheduling, the
  results file and the progress line too);
- the peak memory of a lesson's process and the memory of the fork server and of each Ray
  worker [MiB].

The machine may be shared with other work: its load average is reported beside each run.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import sys
import tempfile
import time
from pathlib import Path

from citydrive.batch.executor import ProcessPool
from citydrive.batch.isolation import warm_up
from citydrive.batch.runner import run_batch
from citydrive.batch.spec import parse_batch
from citydrive.batch.store import RESULTS_NAME, ResultStore
from citydrive.batch.tasks import expand


def rss_mib(pattern: str) -> list[float]:
    """Resident memory of this user's processes whose command line holds `pattern` [MiB]
    (Linux /proc)."""
    found = []
    for entry in Path("/proc").iterdir():
        if not entry.name.isdigit():
            continue
        try:
            command = (entry / "cmdline").read_bytes().replace(b"\0", b" ").decode()
            if pattern not in command:
                continue
            for line in (entry / "status").read_text().splitlines():
                if line.startswith("VmRSS:"):
                    found.append(int(line.split()[1]) / 1024.0)
        except OSError:
            continue
    return found


class Quiet:
    """A progress stand-in that shows nothing."""

    def start(self) -> None:
        pass

    def finished(self, row) -> None:
        pass

    def end(self) -> None:
        pass


def one_run(name: str, lessons: int, duration: float, make_executor) -> dict:
    """Run the batch once on the executor `make_executor()` gives; its figures."""
    out = Path(tempfile.mkdtemp(prefix=f"bench-batch-{name}-"))
    batch = parse_batch(
        {"lessons": ["first-drive"], "seeds": list(range(1, lessons + 1)), "duration_s": duration},
        Path("bench"),
    )
    tasks = expand(batch, out)
    load = os.getloadavg()[0]
    started = time.perf_counter()
    executor = make_executor()
    if isinstance(executor, ProcessPool):
        executor.start_s = warm_up()  # as Ray's workers are, before the first lesson
    ready = time.perf_counter()
    memory: dict[str, list[float]] = {}
    original_close = executor.close

    def close() -> None:
        memory["forkserver_mib"] = rss_mib("multiprocessing.forkserver")
        memory["ray_worker_mib"] = rss_mib("ray::")
        original_close()

    executor.close = close
    run = run_batch(tasks, out, executor, progress=Quiet())
    wall = time.perf_counter() - ready
    with ResultStore(out / RESULTS_NAME) as store:
        rows = store.rows()
    assert run.failed == 0 and len(rows) == lessons, [r["error"] for r in rows]
    lesson_s = statistics.fmean(r["wall_s"] for r in rows)
    overheads = sorted(r["overhead_s"] for r in rows)
    return {
        "executor": name,
        "workers": executor.workers,
        "lessons": lessons,
        "load_average_1min": round(load, 2),
        "start_s": round(ready - started, 2),
        "batch_wall_s": round(wall, 2),
        "lessons_per_hour": round(lessons / wall * 3600.0, 1),
        "mean_lesson_s": round(lesson_s, 3),
        "row_overhead_s": {
            "median": round(statistics.median(overheads), 3),
            "mean": round(statistics.fmean(overheads), 3),
            "max": round(overheads[-1], 3),
        },
        "batch_overhead_per_lesson_s": round(wall * executor.workers / lessons - lesson_s, 3),
        "lesson_peak_rss_mib": round(max(r["max_rss_mb"] for r in rows), 1),
        "forkserver_rss_mib": [round(m, 1) for m in memory["forkserver_mib"]],
        "ray_worker_rss_mib": [round(m, 1) for m in memory["ray_worker_mib"]],
    }


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--lessons", type=int, default=8)
    parser.add_argument("--duration", type=float, default=30.0, help="each lesson [s]")
    parser.add_argument("--repeat", type=int, default=2)
    parser.add_argument("--no-ray", action="store_true", help="the local pool only")
    parser.add_argument("--json", action="store_true", help="print the figures as JSON")
    args = parser.parse_args(argv)
    executors = [("pool-1", lambda: ProcessPool(1)), ("pool-2", lambda: ProcessPool(2))]
    if not args.no_ray:
        from citydrive.batch.ray_executor import RayExecutor

        executors.append(("ray-local-2", lambda: RayExecutor("local")))
    runs = []
    for repeat in range(args.repeat):
        for name, make in executors:
            figures = one_run(name, args.lessons, args.duration, make)
            figures["repeat"] = repeat + 1
            runs.append(figures)
            print(
                f"{name} #{repeat + 1}: {figures['lessons_per_hour']:.0f} lessons/h, "
                f"overhead {figures['row_overhead_s']['median']:.3f} s per lesson, "
                f"load {figures['load_average_1min']}",
                file=sys.stderr,
            )
    for repeat in range(1, args.repeat + 1):
        mine = {r["executor"]: r for r in runs if r["repeat"] == repeat}
        base = mine["pool-1"]["lessons_per_hour"]
        for figures in mine.values():
            figures["speedup_over_1_worker"] = round(figures["lessons_per_hour"] / base, 3)
        if "ray-local-2" in mine:
            ray_vs_pool = (
                mine["ray-local-2"]["lessons_per_hour"] / mine["pool-2"]["lessons_per_hour"]
            )
            mine["ray-local-2"]["throughput_vs_pool_2"] = round(ray_vs_pool, 3)
    report = {"cores": os.cpu_count(), "duration_s": args.duration, "runs": runs}
    if args.json:
        print(json.dumps(report, indent=2))
    else:
        for figures in runs:
            print(figures)
    return 0


if __name__ == "__main__":
    sys.exit(main())
