"""Headless lessons on real SUMO: the autopilot drives the shipped lessons to their end, the
same seed gives the same log, any network works, and a killed lesson leaves a readable log."""

from __future__ import annotations

import json
import math
import signal
import subprocess
import sys
import time

import pytest

from citydrive.city.sumo_process import sumo_binary
from citydrive.cli.main import main
from citydrive.lesson.catalogue import find_lesson, lesson_files
from citydrive.lesson.log import read_log
from citydrive.lesson.loop import run_lesson


@pytest.mark.parametrize("name", sorted(lesson_files()))
def test_autopilot_finishes_each_shipped_lesson(name, tmp_path):
    outcome = run_lesson(find_lesson(name), tmp_path)
    assert outcome.completed, outcome.reason
    record = read_log(tmp_path)
    assert record.end["completed"] is True
    # SUMO may map a car leaving a junction onto no lane for a tick; more is off the road
    assert sum(tick["lane"] is None for tick in record.ticks) <= 2, "went off the road"
    for before, after in zip(record.ticks, record.ticks[1:], strict=False):
        jump = math.hypot(after["x"] - before["x"], after["y"] - before["y"])
        assert jump < 0.1 * 30.0, f"position jumped {jump:.1f} m at t={after['t']}"
    assert all(tick["engine_running"] for tick in record.ticks)
    summary = json.loads((tmp_path / "summary.json").read_text())
    assert summary["completed"] is True and summary["distance_m"] > 1500.0
    report = json.loads((tmp_path / "violations.json").read_text())
    assert report["violations"] == [], "the careful autopilot committed a fault"
    assert report["verdict"]["passed"] is True


def test_same_lesson_and_seed_give_an_identical_log(tmp_path):
    spec = find_lesson("signals-and-stops").with_overrides(
        duration=60.0, misbehave=("speeding=15",)
    )
    run_lesson(spec, tmp_path / "a")
    run_lesson(spec, tmp_path / "b")
    for name in ("lesson.jsonl", "violations.json"):
        assert (tmp_path / "a" / name).read_bytes() == (tmp_path / "b" / name).read_bytes(), name
    assert len(read_log(tmp_path / "a").ticks) == 600


def test_a_lesson_on_a_netgenerate_grid(tmp_path):
    net = tmp_path / "grid.net.xml"
    subprocess.run(
        [
            str(sumo_binary("netgenerate")),
            "--grid",
            "--grid.number",
            "5",
            "--grid.length",
            "200",
            "--seed",
            "1",
            "--no-turnarounds",
            "false",
            "-o",
            str(net),
        ],
        check=True,
        capture_output=True,
    )
    out = tmp_path / "out"
    status = main(
        [
            "lesson",
            "run",
            "--network",
            str(net),
            "--route-km",
            "1",
            "--headless",
            "--out",
            str(out),
            "--no-history",
        ]
    )
    summary = json.loads((out / "summary.json").read_text())
    assert status == 0, summary["reason"]
    assert summary["completed"] and summary["distance_m"] >= 900.0


def test_lesson_cli_lists_and_runs_with_a_duration(tmp_path, capsys):
    assert main(["lesson", "list", "--json"]) == 0
    names = [row["name"] for row in json.loads(capsys.readouterr().out)]
    assert names == list(lesson_files()) and "first-drive" in names
    out = tmp_path / "run"
    history_db = str(tmp_path / "history.sqlite3")
    command = ["lesson", "run", "first-drive", "--duration", "20", "--seed", "4", "--out", str(out)]
    assert main([*command, "--candidate", "Ayse", "--db", history_db]) == 0
    printed = capsys.readouterr().out
    assert str(out) in printed
    summary = json.loads((out / "summary.json").read_text())
    assert summary["seed"] == 4 and summary["simulated_seconds"] == pytest.approx(20.0)
    assert json.loads((out / "lesson.json").read_text())["candidate"] == "Ayse"
    report = json.loads((out / "report.json").read_text())
    assert report["candidate"] == "Ayse" and (out / "report.html").is_file()
    assert main(["history", "Ayse", "--db", history_db, "--json"]) == 0
    history = json.loads(capsys.readouterr().out)
    assert len(history["lessons"]) == 1


def test_a_killed_lesson_leaves_a_readable_log(tmp_path):
    out = tmp_path / "killed"
    process = subprocess.Popen(
        [
            sys.executable,
            "-m",
            "citydrive.cli.main",
            "lesson",
            "run",
            "long-mixed",
            "--out",
            str(out),
        ],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )
    log = out / "lesson.jsonl"
    deadline = time.monotonic() + 60.0
    while time.monotonic() < deadline and (not log.exists() or log.stat().st_size < 20_000):
        time.sleep(0.2)
    process.send_signal(signal.SIGKILL)
    process.wait()
    record = read_log(log)
    assert record.end is None
    assert len(record.ticks) >= 10
    assert [t["t"] for t in record.ticks] == pytest.approx(
        [0.1 * (i + 1) for i in range(len(record.ticks))]
    )
