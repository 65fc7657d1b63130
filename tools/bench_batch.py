#!/usr/bin/env python3
"""Throughput, executor overhead and memory of `citydrive batch`.

    python tools/bench_batch.py [--lessons 8] [--lesson first-drive] [--duration 120]
        [--repeat 2] [--no-ray] [--json]

Runs the same batch (a lesson with seeds 1..N, each `--duration` simulated seconds or, with
0, to the end of its route) with 1 local worker, 2 local workers and on a local Ray cluster
of 2 CPUs, each into a fresh folder, `--repeat` times (each time beginning with the next
executor), and reports per run:

- lessons per hour and the speed-up over 1 worker (the batch's wall time, without the
  executor's start — Ray's, and the fork servers' — which is given apart);
- the executor's own time per lesson, as each lesson's row measures it (`overhead_s`: from
  starting its process to having its row, less the lesson's own time) and as the whole
  batch shows it (wall time x workers / lessons - the mean lesson time: scheduling, the
  results file and the progress line too);
- CPU time: a lesson's process, the batch's own process per lesson (scheduling, the
  results file, the progress; the summary page, written once at the end, apart), and Ray's
  own processes during the batch [s];
- the peak memory of a lesson's process and the memory of the fork server and of each Ray
  worker [MiB].

Once: how long a fresh interpreter takes to import the lesson code (what a pool that
spawned each lesson afresh would pay per lesson, instead of the fork server's fork), and how
many rows a second the results file takes (each its own transaction, as a batch writes
them).

The machine may be shared with other work: its load average is reported beside each run,
the median of each repeat's ratios (its runs came minutes apart, under much the same load)
and the best run of each executor (the one other work disturbed least) are compared.
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import shutil
import statistics
import subprocess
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

RAY_PROCESSES = ("/ray/", "ray::")
"""Command-line marks of Ray's own processes: its daemons and its workers (the lessons run
in processes forked from the workers' fork servers, which carry neither)."""


def processes(patterns: tuple[str, ...]) -> list[Path]:
    """The /proc folders of the processes whose command line holds one of `patterns`."""
    found = []
    for entry in Path("/proc").iterdir():
        if not entry.name.isdigit():
            continue
        try:
            command = (entry / "cmdline").read_bytes().replace(b"\0", b" ").decode()
        except OSError:
            continue
        if any(pattern in command for pattern in patterns):
            found.append(entry)
    return found


def rss_mib(pattern: str) -> list[float]:
    """Resident memory of the processes whose command line holds `pattern` [MiB] (Linux)."""
    found = []
    for entry in processes((pattern,)):
        try:
            for line in (entry / "status").read_text().splitlines():
                if line.startswith("VmRSS:"):
                    found.append(int(line.split()[1]) / 1024.0)
        except OSError:
            continue
    return found


def cpu_seconds(patterns: tuple[str, ...]) -> float:
    """CPU time the processes matching `patterns` have used so far [s] (Linux)."""
    ticks = os.sysconf("SC_CLK_TCK")
    total = 0.0
    for entry in processes(patterns):
        try:
            fields = (entry / "stat").read_text().rsplit(")", 1)[1].split()
        except OSError:
            continue
        total += (int(fields[11]) + int(fields[12])) / ticks
    return total


class Quiet:
    """A progress stand-in that shows nothing."""

    def start(self) -> None:
        pass

    def finished(self, row) -> None:
        pass

    def end(self) -> None:
        pass


def one_run(name: str, lessons: int, duration: float | None, make_executor, lesson: str) -> dict:
    """Run the batch once on the executor `make_executor()` gives; its figures."""
    out = Path(tempfile.mkdtemp(prefix=f"bench-batch-{name}-"))
    batch = parse_batch(
        {"lessons": [lesson], "seeds": list(range(1, lessons + 1)), "duration_s": duration},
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
    ray_cpu = cpu_seconds(RAY_PROCESSES)
    driver = resource.getrusage(resource.RUSAGE_SELF)
    original_close = executor.close

    def close() -> None:
        memory["forkserver_mib"] = rss_mib("multiprocessing.forkserver")
        memory["ray_worker_mib"] = rss_mib("ray::")
        memory["ray_cpu_s"] = [cpu_seconds(RAY_PROCESSES) - ray_cpu]
        closing = resource.getrusage(resource.RUSAGE_SELF)
        memory["driver_cpu_s"] = [closing.ru_utime + closing.ru_stime]
        original_close()

    executor.close = close
    run = run_batch(tasks, out, executor, progress=Quiet())
    wall = time.perf_counter() - ready
    after = resource.getrusage(resource.RUSAGE_SELF)
    driver_cpu = memory["driver_cpu_s"][0] - driver.ru_utime - driver.ru_stime
    summary_cpu = after.ru_utime + after.ru_stime - memory["driver_cpu_s"][0]
    with ResultStore(out / RESULTS_NAME) as store:
        rows = store.rows()
    shutil.rmtree(out)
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
        "mean_lesson_cpu_s": round(statistics.fmean(r["cpu_s"] for r in rows), 3),
        "driver_cpu_per_lesson_s": round(driver_cpu / lessons, 4),
        "summary_page_cpu_s": round(summary_cpu, 3),
        "lesson_peak_rss_mib": round(max(r["max_rss_mb"] for r in rows), 1),
        "forkserver_rss_mib": [round(m, 1) for m in memory["forkserver_mib"]],
        "ray_worker_rss_mib": [round(m, 1) for m in memory["ray_worker_mib"]],
        "ray_cpu_s_during_batch": round(memory["ray_cpu_s"][0], 2),
    }


def import_seconds() -> float:
    """Wall time of a fresh interpreter importing the lesson code [s]."""
    code = "import citydrive.batch.lesson_work, citydrive.batch.rescore_work"
    started = time.perf_counter()
    subprocess.run([sys.executable, "-c", code], check=True)
    return time.perf_counter() - started


def store_rows_per_second(rows: int = 500) -> float:
    """Rows a second the results file keeps, one transaction each [1/s]."""
    fault = {"rule": "speeding", "severity": "minor", "t_start": 1.0, "t_end": 2.0, "x": 0.0,
             "y": 0.0, "edge": "e"}  # fmt: skip
    with tempfile.TemporaryDirectory() as folder, ResultStore(Path(folder) / "r.sqlite") as store:
        started = time.perf_counter()
        for i in range(rows):
            row = {"key": f"k{i}", "position": i, "kind": "lesson", "lesson": "l", "title": "t",
                   "network": "n", "network_file": "n.net.xml", "misbehave": "", "folder": "f",
                   "distance_m": 1.0, "simulated_s": 1.0, "reason": "", "violations": 2,
                   "rules": {"speeding": 2}, "faults": [fault, fault], "verdict": "passed",
                   "wall_s": 1.0, "overhead_s": 0.1}  # fmt: skip
            store.put(row)
        return rows / (time.perf_counter() - started)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--lessons", type=int, default=8)
    parser.add_argument("--lesson", default="first-drive", help="the lesson of the batch")
    parser.add_argument(
        "--duration", type=float, default=120.0, help="each lesson [s]; 0: to its route's end"
    )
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
        # Each repeat starts with another executor: the machine's load drifts.
        first = repeat % len(executors)
        for name, make in executors[first:] + executors[:first]:
            figures = one_run(name, args.lessons, args.duration or None, make, args.lesson)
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
    best = {
        name: max(r["lessons_per_hour"] for r in runs if r["executor"] == name)
        for name, _ in executors
    }
    paired_speedups = [r["speedup_over_1_worker"] for r in runs if r["executor"] == "pool-2"]
    paired_ray = [r["throughput_vs_pool_2"] for r in runs if "throughput_vs_pool_2" in r]
    report = {
        "best_lessons_per_hour": best,
        # the same repeat's runs came minutes apart: their ratios see the same load
        "median_speedup_2_over_1": round(statistics.median(paired_speedups), 3),
        "median_ray_over_pool_2": round(statistics.median(paired_ray), 3) if paired_ray else None,
        "best_speedup_2_over_1": round(best["pool-2"] / best["pool-1"], 3),
        "best_ray_over_pool_2": round(best["ray-local-2"] / best["pool-2"], 3)
        if "ray-local-2" in best
        else None,
        "cores": os.cpu_count(),
        "lesson": args.lesson,
        "duration_s": args.duration or None,
        "fresh_import_s": round(import_seconds(), 2),
        "results_rows_per_s": round(store_rows_per_second()),
        "runs": runs,
    }
    if args.json:
        print(json.dumps(report, indent=2))
    else:
        for figures in runs:
            print(figures)
    return 0


if __name__ == "__main__":
    sys.exit(main())
