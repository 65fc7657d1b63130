"""The history database (SQLite): candidates, their lessons and the lessons' faults.

One file, in WAL mode so readers never block the writer. The layout's version is SQLite's
`user_version`; opening an older file migrates it step by step inside one transaction. Every
write is one `BEGIN IMMEDIATE` transaction with a busy timeout and retries, so lessons
finishing at once in several processes are all kept. A lesson is identified by the hash of
its log's bytes: recording it again replaces its row instead of adding one.
"""

from __future__ import annotations

import json
import os
import sqlite3
import time
from collections.abc import Callable
from dataclasses import dataclass
from datetime import UTC, datetime
from pathlib import Path
from typing import Any, TypeVar

SCHEMA_VERSION = 3
"""The layout this code writes (`PRAGMA user_version`)."""
BUSY_TIMEOUT = 30.0
"""How long one statement waits for another process's lock [s]."""
RETRIES = 8
"""Attempts at a write transaction before giving up."""
RETRY_PAUSE = 0.05
"""Pause before the first retry, doubled each time [s]."""
DB_NAME = "history.sqlite3"

T = TypeVar("T")


class HistoryError(RuntimeError):
    """The history database cannot be used (newer layout, not a history file, ...)."""


def default_db_path() -> Path:
    """$XDG_DATA_HOME/citydrive/history.sqlite3, else ~/.local/share/citydrive/..."""
    base = os.environ.get("XDG_DATA_HOME") or str(Path.home() / ".local" / "share")
    return Path(base) / "citydrive" / DB_NAME


_V1_TABLES = """
        CREATE TABLE candidates (
            id INTEGER PRIMARY KEY,
            name TEXT NOT NULL UNIQUE
        );
        CREATE TABLE lessons (
            id TEXT PRIMARY KEY,
            candidate_id INTEGER NOT NULL REFERENCES candidates(id),
            name TEXT NOT NULL,
            started_at TEXT,
            recorded_at TEXT NOT NULL,
            profile TEXT NOT NULL,
            passed INTEGER NOT NULL,
            verdict_reason TEXT NOT NULL,
            duration_s REAL NOT NULL,
            distance_m REAL NOT NULL,
            complete INTEGER NOT NULL,
            report_json TEXT NOT NULL
        );
        CREATE TABLE violations (
            lesson_id TEXT NOT NULL REFERENCES lessons(id) ON DELETE CASCADE,
            number INTEGER NOT NULL,
            rule TEXT NOT NULL,
            severity TEXT NOT NULL,
            category TEXT NOT NULL,
            t_start REAL NOT NULL,
            x REAL,
            y REAL,
            message TEXT NOT NULL,
            PRIMARY KEY (lesson_id, number)
        );
"""


def _v1(connection: sqlite3.Connection) -> None:
    # One statement at a time: executescript would commit the migration's transaction.
    for statement in _V1_TABLES.split(";"):
        if statement.strip():
            connection.execute(statement)


def _v2(connection: sqlite3.Connection) -> None:
    """v2: the driving score on lessons, the Turkish mark on violations (filled in from the
    stored reports), and an index for a candidate's lessons in order."""
    connection.execute("ALTER TABLE lessons ADD COLUMN driving_score REAL")
    connection.execute("ALTER TABLE violations ADD COLUMN mark TEXT")
    connection.execute("CREATE INDEX lessons_by_candidate ON lessons (candidate_id, started_at)")
    rows = connection.execute("SELECT id, report_json FROM lessons").fetchall()
    for lesson_id, text in rows:
        document = json.loads(text)
        score = (document.get("score") or {}).get("driving_score")
        connection.execute("UPDATE lessons SET driving_score = ? WHERE id = ?", (score, lesson_id))
        for violation in document.get("violations", []):
            connection.execute(
                "UPDATE violations SET mark = ? WHERE lesson_id = ? AND number = ?",
                (violation.get("mark"), lesson_id, violation["number"]),
            )


def was_assessed(document: dict[str, Any]) -> bool:
    """Whether a stored report's lesson was assessed: its verdict says so (reports of schema
    2 on), else it reached its goal and the whole route (older reports counted a lesson
    whose time ran out as completed)."""
    verdict = document.get("verdict") or {}
    if "assessed" in verdict:
        return bool(verdict["assessed"])
    share = document.get("route_completion")
    return bool(document.get("completed")) and (share is None or share >= 0.999)


def _v3(connection: sqlite3.Connection) -> None:
    """v3: `lessons.assessed` (a lesson that did not reach its route's end is not assessed,
    so it is not passed and has no driving score) and `lessons.report_html`, where the
    lesson's report page was written (unknown for older rows)."""
    connection.execute("ALTER TABLE lessons ADD COLUMN assessed INTEGER NOT NULL DEFAULT 0")
    connection.execute("ALTER TABLE lessons ADD COLUMN report_html TEXT")
    rows = connection.execute("SELECT id, report_json FROM lessons").fetchall()
    for lesson_id, text in rows:
        if was_assessed(json.loads(text)):
            connection.execute("UPDATE lessons SET assessed = 1 WHERE id = ?", (lesson_id,))
    connection.execute("UPDATE lessons SET passed = 0, driving_score = NULL WHERE assessed = 0")


MIGRATIONS: dict[int, Callable[[sqlite3.Connection], None]] = {1: _v1, 2: _v2, 3: _v3}
"""Version -> the step that brings the previous version to it."""


def _busy(error: sqlite3.OperationalError) -> bool:
    text = str(error).lower()
    return "locked" in text or "busy" in text


def write(connection: sqlite3.Connection, work: Callable[[sqlite3.Connection], T]) -> T:
    """Run `work` in one BEGIN IMMEDIATE transaction, retrying while another process holds
    the lock; raises the last error after `RETRIES` attempts."""
    pause = RETRY_PAUSE
    for attempt in range(RETRIES):
        try:
            connection.execute("BEGIN IMMEDIATE")
        except sqlite3.OperationalError as error:
            if not _busy(error) or attempt == RETRIES - 1:
                raise
            time.sleep(pause)
            pause *= 2
            continue
        try:
            result = work(connection)
            connection.execute("COMMIT")
            return result
        except sqlite3.OperationalError as error:
            _rollback(connection)
            if not _busy(error) or attempt == RETRIES - 1:
                raise
        except BaseException:
            _rollback(connection)
            raise
        time.sleep(pause)
        pause *= 2
    raise AssertionError("unreachable")


def _rollback(connection: sqlite3.Connection) -> None:
    if connection.in_transaction:
        connection.execute("ROLLBACK")


def _migrate(connection: sqlite3.Connection) -> None:
    version = connection.execute("PRAGMA user_version").fetchone()[0]
    if version > SCHEMA_VERSION:
        raise HistoryError(
            f"history database layout v{version} is newer than this citydrive (v{SCHEMA_VERSION})"
        )
    for step in range(version + 1, SCHEMA_VERSION + 1):
        MIGRATIONS[step](connection)
    if version != SCHEMA_VERSION:
        connection.execute(f"PRAGMA user_version = {SCHEMA_VERSION}")


def open_history(path: str | Path) -> sqlite3.Connection:
    """Open (creating or migrating) the history database at `path`.

    The connection is in autocommit mode; write through `write`.
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    connection = sqlite3.connect(path, timeout=BUSY_TIMEOUT, isolation_level=None)
    try:
        connection.execute(f"PRAGMA busy_timeout = {int(BUSY_TIMEOUT * 1000)}")
        _retry(lambda: connection.execute("PRAGMA journal_mode = WAL"))
        connection.execute("PRAGMA foreign_keys = ON")
        version = connection.execute("PRAGMA user_version").fetchone()[0]
        if version != SCHEMA_VERSION:
            write(connection, _migrate)
    except sqlite3.DatabaseError as error:
        connection.close()
        raise HistoryError(f"{path}: not a usable history database ({error})") from error
    except BaseException:
        connection.close()
        raise
    return connection


def _retry(action: Callable[[], T]) -> T:
    pause = RETRY_PAUSE
    for attempt in range(RETRIES):
        try:
            return action()
        except sqlite3.OperationalError as error:
            if not _busy(error) or attempt == RETRIES - 1:
                raise
            time.sleep(pause)
            pause *= 2
    raise AssertionError("unreachable")


@dataclass(frozen=True)
class RecordResult:
    """What `record_lesson` did."""

    lesson_id: str
    candidate: str
    inserted: bool
    """False when the lesson was already there (its row was brought up to date)."""


def _store(
    connection: sqlite3.Connection, document: dict[str, Any], report_html: str | None
) -> bool:
    candidate = document["candidate"]
    connection.execute("INSERT OR IGNORE INTO candidates (name) VALUES (?)", (candidate,))
    (candidate_id,) = connection.execute(
        "SELECT id FROM candidates WHERE name = ?", (candidate,)
    ).fetchone()
    lesson_id = document["lesson_id"]
    known = connection.execute("SELECT recorded_at FROM lessons WHERE id = ?", (lesson_id,))
    row = known.fetchone()
    recorded_at = row[0] if row else datetime.now(UTC).isoformat(timespec="seconds")
    connection.execute("DELETE FROM violations WHERE lesson_id = ?", (lesson_id,))
    connection.execute(
        "INSERT OR REPLACE INTO lessons (id, candidate_id, name, started_at, recorded_at, "
        "profile, passed, verdict_reason, duration_s, distance_m, complete, report_json, "
        "driving_score, assessed, report_html) "
        "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)",
        (
            lesson_id,
            candidate_id,
            document["lesson"]["name"],
            document["started_at"],
            recorded_at,
            document["profile"]["name"],
            int(document["verdict"]["passed"]),
            document["verdict"]["reason"],
            document["duration_s"],
            document["distance_m"],
            int(document["complete"]),
            json.dumps(document, separators=(",", ":")),
            document["score"]["driving_score"],
            int(was_assessed(document)),
            report_html,
        ),
    )
    connection.executemany(
        "INSERT INTO violations (lesson_id, number, rule, severity, category, t_start, x, y, "
        "message, mark) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?)",
        [
            (
                lesson_id,
                v["number"],
                v["rule"],
                v["severity"],
                v["category"],
                v["t_start"],
                v["x"],
                v["y"],
                v["message"],
                v["mark"],
            )
            for v in document["violations"]
        ],
    )
    return row is None


def record_lesson(db_path: str | Path, report: Any) -> RecordResult:
    """Record a lesson report (a `Report` or its report.json document) in the history.

    Recording a lesson already there (same log) replaces it, so nothing is counted twice.
    """
    document = report if isinstance(report, dict) else report.document
    html = None if isinstance(report, dict) else report.html_path
    where = None if html is None else str(Path(html).resolve())
    connection = open_history(db_path)
    try:
        inserted = write(connection, lambda c: _store(c, document, where))
    finally:
        connection.close()
    return RecordResult(document["lesson_id"], document["candidate"], inserted)
