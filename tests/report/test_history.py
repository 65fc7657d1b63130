"""The SQLite history: a lesson recorded twice is kept once, two processes recording at once
lose nothing, a v1 database is migrated, and `citydrive history` shows the progress."""

from __future__ import annotations

import argparse
import copy
import hashlib
import json
import sqlite3
import subprocess
import sys
import textwrap
import time

import pytest
from report_lessons import misbehaving_spec

from citydrive.cli import history_command
from citydrive.lesson.loop import run_lesson
from citydrive.report import (
    ReportListener,
    build_report,
    candidate_history,
    default_db_path,
    open_history,
    record_lesson,
)
from citydrive.report.history_db import SCHEMA_VERSION, HistoryError


@pytest.fixture
def report_document(lesson_copy):
    """The uk report of the shared lesson (speeding, then a missed signal)."""
    return build_report(lesson_copy, html=False).document


def _lesson(base, number: int, candidate: str, rules: list[str], day: int):
    """A variant of `base` as another lesson: its own id and date, the given faults."""
    document = copy.deepcopy(base)
    document["lesson_id"] = hashlib.sha256(f"{candidate} {number}".encode()).hexdigest()
    document["candidate"] = candidate
    document["started_at"] = f"2026-03-{day:02d}T10:00:00+00:00"
    by_rule = {v["rule"]: v for v in base["violations"]}
    document["violations"] = [
        {**by_rule[rule], "number": n} for n, rule in enumerate(rules, start=1)
    ]
    return document


def _count(db, table: str) -> int:
    with sqlite3.connect(db) as connection:
        return connection.execute(f"SELECT COUNT(*) FROM {table}").fetchone()[0]


def test_recording_a_lesson_twice_keeps_one(lesson_copy, tmp_path):
    db = tmp_path / "history.sqlite3"
    lesson = json.loads((lesson_copy / "lesson.json").read_text())
    (lesson_copy / "lesson.json").write_text(json.dumps({**lesson, "candidate": "Alice"}))
    first = build_report(lesson_copy, db=db)
    again = build_report(lesson_copy, db=db, html=False)
    assert first.recorded.inserted and not again.recorded.inserted
    assert first.recorded.lesson_id == again.recorded.lesson_id
    assert first.document["candidate"] == "Alice"
    assert (_count(db, "candidates"), _count(db, "lessons"), _count(db, "violations")) == (1, 1, 2)
    with sqlite3.connect(db) as connection:
        assert connection.execute("PRAGMA journal_mode").fetchone()[0] == "wal"
        assert connection.execute("PRAGMA user_version").fetchone()[0] == SCHEMA_VERSION
    history = candidate_history(db, "Alice")
    assert len(history.lessons) == 1 and history.lessons[0].faults == 2
    assert history.lessons[0].by_category == {"signals": 1, "use of speed": 1}


WRITER = textwrap.dedent(
    """
    import hashlib, json, pathlib, sys, time
    from citydrive.report import record_lesson
    db, base, name, count = sys.argv[1], json.load(open(sys.argv[2])), sys.argv[3], int(sys.argv[4])
    folder = pathlib.Path(sys.argv[2]).parent
    (folder / f"ready-{name}").touch()
    while not (folder / "go").exists():
        time.sleep(0.001)
    for i in range(count):
        document = dict(base, candidate=name)
        document["lesson_id"] = hashlib.sha256(f"{name} {i}".encode()).hexdigest()
        assert record_lesson(db, document).inserted
    """
)


def test_two_processes_recording_at_once_lose_nothing(report_document, tmp_path):
    db = tmp_path / "history.sqlite3"
    base = tmp_path / "report.json"
    base.write_text(json.dumps(report_document))
    per_process = 40
    names = ("Alice", "Bob")
    writers = [
        subprocess.Popen(
            [sys.executable, "-c", WRITER, str(db), str(base), name, str(per_process)],
            stderr=subprocess.PIPE,
            text=True,
        )
        for name in names
    ]
    deadline = time.monotonic() + 30.0
    while not all((tmp_path / f"ready-{name}").exists() for name in names):
        assert time.monotonic() < deadline, "the writers did not start"
        time.sleep(0.01)
    (tmp_path / "go").touch()  # both start on the fresh database at the same moment
    for writer in writers:
        _, errors = writer.communicate(timeout=60)
        assert writer.returncode == 0, errors
    assert _count(db, "lessons") == 2 * per_process
    assert _count(db, "violations") == 2 * per_process * len(report_document["violations"])
    for name in names:
        assert len(candidate_history(db, name).lessons) == per_process


V1_SCHEMA = """
CREATE TABLE candidates (id INTEGER PRIMARY KEY, name TEXT NOT NULL UNIQUE);
CREATE TABLE lessons (id TEXT PRIMARY KEY, candidate_id INTEGER NOT NULL REFERENCES
    candidates(id), name TEXT NOT NULL, started_at TEXT, recorded_at TEXT NOT NULL,
    profile TEXT NOT NULL, passed INTEGER NOT NULL, verdict_reason TEXT NOT NULL,
    duration_s REAL NOT NULL, distance_m REAL NOT NULL, complete INTEGER NOT NULL,
    report_json TEXT NOT NULL);
CREATE TABLE violations (lesson_id TEXT NOT NULL REFERENCES lessons(id) ON DELETE CASCADE,
    number INTEGER NOT NULL, rule TEXT NOT NULL, severity TEXT NOT NULL,
    category TEXT NOT NULL, t_start REAL NOT NULL, x REAL, y REAL, message TEXT NOT NULL,
    PRIMARY KEY (lesson_id, number));
PRAGMA user_version = 1;
"""


def test_a_version_1_database_is_migrated(lesson_copy, tmp_path):
    document = build_report(lesson_copy, profile="tr", html=False).document
    db = tmp_path / "old.sqlite3"
    with sqlite3.connect(db) as connection:
        connection.executescript(V1_SCHEMA)
        connection.execute("INSERT INTO candidates (id, name) VALUES (1, 'Alice')")
        connection.execute(
            "INSERT INTO lessons VALUES (?, 1, ?, ?, '2026-01-01T00:00:00+00:00', 'tr', 0, ?, "
            "?, ?, 1, ?)",
            (
                document["lesson_id"],
                document["lesson"]["name"],
                document["started_at"],
                document["verdict"]["reason"],
                document["duration_s"],
                document["distance_m"],
                json.dumps(document),
            ),
        )
        for v in document["violations"]:
            connection.execute(
                "INSERT INTO violations VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?)",
                (
                    document["lesson_id"],
                    v["number"],
                    v["rule"],
                    v["severity"],
                    v["category"],
                    v["t_start"],
                    v["x"],
                    v["y"],
                    v["message"],
                ),
            )
    connection.close()
    opened = open_history(db)
    try:
        assert opened.execute("PRAGMA user_version").fetchone()[0] == SCHEMA_VERSION
        score = opened.execute("SELECT driving_score FROM lessons").fetchone()[0]
        marks = [row[0] for row in opened.execute("SELECT mark FROM violations ORDER BY number")]
    finally:
        opened.close()
    assert score == document["score"]["driving_score"]
    assert marks == ["yellow", "yellow"]
    history = candidate_history(db, "Alice")
    assert [e.driving_score for e in history.lessons] == [score]
    assert history.lessons[0].recorded_at == "2026-01-01T00:00:00+00:00"
    newer = _lesson(document, 2, "Alice", ["indicator"], day=20)
    assert record_lesson(db, newer).inserted
    assert len(candidate_history(db, "Alice").lessons) == 2


def test_a_newer_database_is_refused(tmp_path):
    db = tmp_path / "future.sqlite3"
    with sqlite3.connect(db) as connection:
        connection.execute(f"PRAGMA user_version = {SCHEMA_VERSION + 1}")
    connection.close()
    with pytest.raises(HistoryError, match="newer"):
        open_history(db)
    garbage = tmp_path / "garbage.sqlite3"
    garbage.write_bytes(b"this is not a database, just text" * 100)
    with pytest.raises(HistoryError, match="not a usable history database"):
        open_history(garbage)
    parser = argparse.ArgumentParser()
    history_command.register(parser.add_subparsers(dest="command", required=True))
    for path in (db, garbage):
        args = parser.parse_args(["history", "Alice", "--db", str(path)])
        assert args.run(args) == 2


def test_history_shows_what_improved(report_document, tmp_path, capsys):
    db = tmp_path / "history.sqlite3"
    plan = [
        ["speeding", "indicator"],
        ["speeding", "speeding", "indicator"],
        ["speeding", "indicator"],
        ["indicator", "indicator"],
        ["indicator", "indicator"],
        ["indicator", "indicator"],
    ]
    for number, rules in enumerate(plan, start=1):
        record_lesson(db, _lesson(report_document, number, "Alice", rules, day=number))
    record_lesson(db, _lesson(report_document, 99, "Bob", ["speeding"], day=1))
    history = candidate_history(db, "Alice")
    assert [e.faults for e in history.lessons] == [len(rules) for rules in plan]
    trends = {t.category: t.change for t in history.trends}
    assert trends == {"use of speed": "improved", "signals": "worse"}

    parser = argparse.ArgumentParser()
    history_command.register(parser.add_subparsers(dest="command", required=True))
    page = tmp_path / "alice.html"
    args = parser.parse_args(["history", "Alice", "--db", str(db), "--html", str(page), "--json"])
    assert args.run(args) == 0
    printed = json.loads(capsys.readouterr().out)
    assert printed["candidate"] == "Alice" and len(printed["lessons"]) == len(plan)
    assert printed["faults_per_km"]["use of speed"][-1] == 0.0
    html = page.read_text()
    assert html.count("data:image/png;base64,") == 1
    assert "Better than before: use of speed." in html and "Still to work on: signals." in html
    args = parser.parse_args(["history", "Alice", "--db", str(db)])
    assert args.run(args) == 0
    assert "improved" in capsys.readouterr().out
    args = parser.parse_args(["history", "Carol", "--db", str(db)])
    assert args.run(args) == 1
    assert "candidates: Alice, Bob" in capsys.readouterr().err
    args = parser.parse_args(["history", "Alice", "--db", str(tmp_path / "none.sqlite3")])
    assert args.run(args) == 1


def test_default_database_lives_in_the_user_data_directory(tmp_path, monkeypatch):
    monkeypatch.setenv("XDG_DATA_HOME", str(tmp_path / "data"))
    assert default_db_path() == tmp_path / "data" / "citydrive" / "history.sqlite3"
    monkeypatch.delenv("XDG_DATA_HOME")
    monkeypatch.setenv("HOME", str(tmp_path / "home"))
    assert default_db_path() == tmp_path / "home" / ".local/share/citydrive/history.sqlite3"


def test_report_listener_reports_and_records_each_lesson_run(tmp_path):
    db = tmp_path / "history.sqlite3"
    listener = ReportListener(db=db)
    outcome = run_lesson(misbehaving_spec(duration=70.0), tmp_path / "run", listeners=[listener])
    assert listener.error is None and listener.report is not None
    assert listener.report.json_path == outcome.out_dir / "report.json"
    assert (outcome.out_dir / "report.html").is_file()
    assert [v["rule"] for v in listener.report.violations] == ["speeding"]
    assert listener.report.recorded.inserted
    assert len(candidate_history(db, "unknown").lessons) == 1


def test_report_listener_can_say_instead_of_raising(tmp_path):
    said = []
    listener = ReportListener(say=said.append)

    class Outcome:
        out_dir = tmp_path / "nothing here"

    listener.lesson_ended(Outcome())
    assert listener.report is None and isinstance(listener.error, ValueError)
    assert said and "could not be made" in said[0]
