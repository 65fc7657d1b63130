"""Real batches of short lessons: the same rows (but for the measurements) with one worker,
two workers and a real local Ray; a lesson that fails is a row with its error; a rerun skips
what is done; Ctrl-C keeps the finished rows and a rerun completes the rest; re-scoring the
recorded lessons under their own profile finds what they recorded."""

from __future__ import annotations

import os
import signal
import sqlite3
import subprocess
import sys
import time
from pathlib import Path

import pytest
import ray
import yaml
from fake_tasks import FakeTask

from citydrive.batch.executor import ProcessPool
from citydrive.batch.ray_executor import RayExecutor
from citydrive.batch.rescore_work import rescore_tasks
from citydrive.batch.rows import MEASURED
from citydrive.batch.runner import run_batch
from citydrive.batch.spec import load_batch
from citydrive.batch.store import RESULTS_NAME, ResultStore
from citydrive.batch.tasks import expand
from citydrive.cli.main import main
from citydrive.lesson.catalogue import lesson_files

REPO = Path(__file__).resolve().parents[2]
DURATION = 12.0
"""Each lesson's length [s]: long enough for the speeding knob's fault."""


@pytest.fixture(scope="module")
def batch_file(tmp_path_factory) -> Path:
    """Two careful lessons, one speeding, and one whose route does not exist."""
    folder = tmp_path_factory.mktemp("batch")
    broken = yaml.safe_load(lesson_files()["first-drive"].read_text(encoding="utf-8"))
    broken["network"] = str(lesson_files()["first-drive"].parent / broken["network"])
    broken["route"] = {"edges": ["no_such_edge"]}
    (folder / "broken.yaml").write_text(yaml.safe_dump(broken), encoding="utf-8")
    document = {
        "name": "Test cohort",
        "duration_s": DURATION,
        "blocks": [
            {"lessons": ["first-drive"], "seeds": [1, 2]},
            {"lessons": ["first-drive"], "seeds": [1], "misbehave": ["speeding=20"]},
            {"lessons": ["broken.yaml"]},
        ],
    }
    path = folder / "batch.yaml"
    path.write_text(yaml.safe_dump(document), encoding="utf-8")
    return path


@pytest.fixture(scope="module")
def ray_cluster():
    # the workers (and their fork servers) import the fake tasks from here
    here = str(Path(__file__).parent)
    path = os.pathsep.join(p for p in (here, os.environ.get("PYTHONPATH")) if p)
    runtime_env = {"env_vars": {"PYTHONPATH": path}}
    ray.init(num_cpus=2, include_dashboard=False, logging_level="WARNING", runtime_env=runtime_env)
    yield
    ray.shutdown()


def results(out: Path) -> list[dict]:
    with ResultStore(out / RESULTS_NAME) as store:
        rows = store.rows()
    return [{k: v for k, v in row.items() if k not in MEASURED} for row in rows]


@pytest.fixture(scope="module")
def one_worker(batch_file, tmp_path_factory):
    out = tmp_path_factory.mktemp("one")
    batch = load_batch(batch_file)
    run = run_batch(expand(batch, out), out, ProcessPool(1), title=batch.name)
    return out, run


def test_every_lesson_is_a_row_and_a_failing_one_says_why(one_worker):
    out, run = one_worker
    assert (run.ran, run.failed, run.skipped, run.interrupted) == (4, 1, 0, False)
    rows = results(out)
    assert [(r["lesson"], r["seed"], r["misbehave"]) for r in rows] == [
        ("first-drive", 1, ""), ("first-drive", 2, ""), ("first-drive", 1, "speeding=20"),
        ("broken", 1, ""),
    ]  # fmt: skip
    careful, _, speeding, broken = rows
    assert careful["error"] is None and careful["distance_m"] > 20.0
    assert careful["verdict"] == "incomplete, not assessed" and careful["duration_s"] == DURATION
    assert (out / careful["folder"] / "lesson.jsonl").is_file()
    assert (out / careful["folder"] / "world.jsonl.gz").is_file()
    assert (out / careful["report"]).is_file()
    assert speeding["rules"] == {"speeding": 1} and speeding["violations"] == 1
    assert "no_such_edge" in broken["error"] and broken["verdict"] == ""
    with ResultStore(out / RESULTS_NAME) as store:
        faults = store.faults()
    assert [(f["rule"], f["network"]) for f in faults] == [("speeding", "artificial-city")]
    page = (out / "summary.html").read_text(encoding="utf-8")
    texts = ("Test cohort", "speeding", "artificial-city", "no_such_edge", "<img", "faults per km")
    for text in texts:
        assert text in page


def test_the_rows_are_the_same_with_two_workers(one_worker, batch_file, tmp_path):
    run = run_batch(expand(load_batch(batch_file), tmp_path), tmp_path, ProcessPool(2))
    assert run.ran == 4
    assert results(tmp_path) == results(one_worker[0])


def test_the_rows_are_the_same_on_ray(one_worker, batch_file, tmp_path, ray_cluster):
    executor = RayExecutor(None)
    assert executor.workers == 2
    run = run_batch(expand(load_batch(batch_file), tmp_path), tmp_path, executor)
    assert run.ran == 4 and ray.is_initialized()
    assert results(tmp_path) == results(one_worker[0])


def test_a_ray_worker_that_dies_is_a_row_with_its_error_and_is_replaced(ray_cluster):
    executor = RayExecutor(None)
    tasks = [FakeTask("dies", kill_worker=True)] + [FakeTask(f"t{i}", 0.2) for i in range(4)]
    rows = {row["key"]: row for row in executor.run(tasks)}
    actors = len(executor._actors)
    executor.close()
    assert set(rows) == {"dies", "t0", "t1", "t2", "t3"}
    assert "the Ray task failed" in rows["dies"]["error"]
    assert all(rows[f"t{i}"]["error"] is None for i in range(4))
    assert actors == 2


def test_a_rerun_skips_the_lessons_done_and_runs_the_failed_one_again(one_worker, batch_file):
    out, _ = one_worker
    before = results(out)
    run = run_batch(expand(load_batch(batch_file), out), out, ProcessPool(1))
    assert (run.ran, run.failed, run.skipped) == (1, 1, 3)
    assert results(out) == before


def test_rescoring_under_the_lessons_own_profile_finds_what_they_recorded(one_worker, tmp_path):
    out, _ = one_worker
    tasks = rescore_tasks([out / "lessons"], None, tmp_path)
    assert len(tasks) == 3  # the broken lesson left no log
    run = run_batch(tasks, tmp_path, ProcessPool(2))
    assert (run.ran, run.failed) == (3, 0)
    recorded = {str((out / r["folder"]).resolve()): r for r in results(out) if not r["error"]}
    for row in results(tmp_path):
        lesson = recorded[row["source"]]
        assert row["kind"] == "rescore" and row["profile"] == "uk"
        assert (row["rules"], row["verdict"]) == (lesson["rules"], lesson["verdict"])
    with ResultStore(out / RESULTS_NAME) as a, ResultStore(tmp_path / RESULTS_NAME) as b:

        def same(faults):
            return sorted((f["rule"], f["severity"], f["t_start"], f["t_end"]) for f in faults)

        assert same(b.faults()) == same(a.faults()) != []


def test_the_command_line_runs_a_batch_from_flags_and_refuses_a_bad_file(tmp_path, capsys):
    assert main(["batch", "--out", str(tmp_path / "bad"), str(tmp_path / "none.yaml")]) == 2
    assert "expected an existing batch file" in capsys.readouterr().err
    assert main(["batch", "--out", str(tmp_path / "bad"), "--lessons", "first-drive",
                 "--misbehave", "fly"]) == 2  # fmt: skip
    assert "error: --misbehave: expected one of speeding" in capsys.readouterr().err
    code = main(["batch", "--out", str(tmp_path / "ok"), "--lessons", "first-drive",
                 "--seeds", "3", "--duration", "5", "--workers", "1"])  # fmt: skip
    assert code == 0
    assert "1 run (0 failed), 0 already done" in capsys.readouterr().out
    rows = results(tmp_path / "ok")
    assert [(r["seed"], r["duration_s"], r["error"]) for r in rows] == [(3, 5.0, None)]


def count_rows(path: Path) -> int:
    if not path.is_file():
        return 0
    try:
        with sqlite3.connect(path) as db:
            return db.execute("SELECT count(*) FROM lessons WHERE error IS NULL").fetchone()[0]
    except sqlite3.OperationalError:
        return 0


def test_ctrl_c_keeps_the_finished_rows_and_a_rerun_completes_the_rest(tmp_path):
    out = tmp_path / "out"
    command = [sys.executable, "-m", "citydrive.cli.main", "batch", "--out", str(out),
               "--lessons", "first-drive", "--seeds", "1,2,3,4", "--duration", "8",
               "--workers", "1"]  # fmt: skip
    env = {**os.environ, "PYTHONPATH": os.pathsep.join(sys.path)}
    batch = subprocess.Popen(command, cwd=REPO, env=env, stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 240.0
    while count_rows(out / RESULTS_NAME) < 1 and batch.poll() is None:
        assert time.monotonic() < deadline, "no lesson finished"
        time.sleep(0.2)
    batch.send_signal(signal.SIGINT)
    _, err = batch.communicate(timeout=120)
    assert batch.returncode == 130, err
    assert "stopped by Ctrl-C" in err
    kept = results(out)
    assert 1 <= len(kept) < 4 and all(r["error"] is None for r in kept)
    assert (out / "summary.html").is_file()
    again = subprocess.run(command, cwd=REPO, env=env, capture_output=True, text=True, timeout=240)
    assert again.returncode == 0, again.stderr
    assert f"{4 - len(kept)} run (0 failed), {len(kept)} already done" in again.stdout
    assert [r["seed"] for r in results(out)] == [1, 2, 3, 4]
