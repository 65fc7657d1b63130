"""The batch's results (`OUT/results.sqlite`): table `lessons`, one row per lesson
(`rows.COLUMNS`), and table `faults`, one row per violation with where it happened.

One file in WAL mode, so a reader (the summary, another process) never blocks the batch. The
layout's version is SQLite's `user_version`. Each finished lesson is one transaction, so a
batch stopped at any moment keeps every row it had finished.
"""

from __future__ import annotations

import contextlib
import json
import sqlite3
from collections.abc import Iterator
from pathlib import Path
from typing import Any

from citydrive.batch.rows import COLUMNS

RESULTS_NAME = "results.sqlite"
SCHEMA_VERSION = 1
"""The layout this code writes (`PRAGMA user_version`)."""
BUSY_TIMEOUT = 30.0
"""How long a statement waits for another process's lock [s]."""
FAULT_COLUMNS = {
    "key": "TEXT NOT NULL REFERENCES lessons(key) ON DELETE CASCADE",
    "number": "INTEGER NOT NULL",
    "rule": "TEXT NOT NULL",
    "severity": "TEXT NOT NULL",
    "t_start": "REAL NOT NULL",
    "t_end": "REAL NOT NULL",
    "x": "REAL",
    "y": "REAL",
    "edge": "TEXT",
}
"""Columns of table `faults`: the lesson's key, the violation's number from 1, its rule,
severity, start and end [s], place [m] and edge."""


class ResultsError(ValueError):
    """The results file cannot be used (a newer layout, not a results file)."""


class ResultStore:
    """The results file of a batch folder, opened (and made) for reading and writing."""

    def __init__(self, path: str | Path):
        self.path = Path(path)
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self._db = sqlite3.connect(self.path, timeout=BUSY_TIMEOUT, isolation_level=None)
        self._db.row_factory = sqlite3.Row
        try:
            self._db.execute("PRAGMA journal_mode=WAL")
            self._db.execute("PRAGMA foreign_keys=ON")
            self._create()
        except sqlite3.DatabaseError as error:
            self._db.close()
            raise ResultsError(f"{self.path}: not a batch results file ({error})") from None

    def _create(self) -> None:
        version = self._db.execute("PRAGMA user_version").fetchone()[0]
        if version > SCHEMA_VERSION:
            raise ResultsError(
                f"{self.path}: results of layout {version}, newer than this citydrive's "
                f"{SCHEMA_VERSION}"
            )
        if version == SCHEMA_VERSION:
            return
        lessons = ", ".join(f"{name} {kind}" for name, (kind, _) in COLUMNS.items())
        faults = ", ".join(f"{name} {kind}" for name, kind in FAULT_COLUMNS.items())
        with self._transaction():
            self._db.execute(f"CREATE TABLE lessons ({lessons})")
            self._db.execute(f"CREATE TABLE faults ({faults}, PRIMARY KEY (key, number))")
            self._db.execute(f"PRAGMA user_version = {SCHEMA_VERSION}")

    @contextlib.contextmanager
    def _transaction(self) -> Iterator[None]:
        """One write transaction: committed at the end, rolled back on an exception."""
        self._db.execute("BEGIN IMMEDIATE")
        try:
            yield
        except BaseException:
            self._db.execute("ROLLBACK")
            raise
        self._db.execute("COMMIT")

    def done_keys(self) -> set[str]:
        """Keys of the lessons that ran to their end (a failed one is run again)."""
        found = self._db.execute("SELECT key FROM lessons WHERE error IS NULL")
        return {row[0] for row in found}

    def put(self, row: dict[str, Any]) -> None:
        """Keep one lesson's row and its faults (replacing an earlier row of its key)."""
        values = {name: row.get(name) for name in COLUMNS}
        values["rules"] = json.dumps(row.get("rules") or {}, sort_keys=True)
        values["completed"] = int(bool(row.get("completed")))
        names = ", ".join(values)
        marks = ", ".join("?" for _ in values)
        with self._transaction():
            self._db.execute("DELETE FROM lessons WHERE key = ?", (row["key"],))
            self._db.execute(
                f"INSERT INTO lessons ({names}) VALUES ({marks})", list(values.values())
            )
            for number, fault in enumerate(row.get("faults") or [], start=1):
                self._db.execute(
                    "INSERT INTO faults VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?)",
                    (row["key"], number, fault["rule"], fault["severity"], fault["t_start"],
                     fault["t_end"], fault.get("x"), fault.get("y"), fault.get("edge")),
                )  # fmt: skip

    def rows(self, kind: str | None = None) -> list[dict[str, Any]]:
        """Every lesson's row (of `kind`, if given) in batch order, `rules` parsed."""
        where, args = ("WHERE kind = ?", (kind,)) if kind else ("", ())
        found = self._db.execute(f"SELECT * FROM lessons {where} ORDER BY position, key", args)
        rows = [dict(row) for row in found]
        for row in rows:
            row["rules"] = json.loads(row["rules"])
            row["completed"] = bool(row["completed"])
        return rows

    def faults(self, kind: str | None = None) -> list[dict[str, Any]]:
        """Every fault with its lesson's network, network file and kind, in batch order."""
        where, args = ("WHERE l.kind = ?", (kind,)) if kind else ("", ())
        found = self._db.execute(
            "SELECT f.*, l.network, l.network_file, l.kind FROM faults f "
            f"JOIN lessons l ON l.key = f.key {where} ORDER BY l.position, l.key, f.number",
            args,
        )
        return [dict(row) for row in found]

    def close(self) -> None:
        """Close the file."""
        self._db.close()

    def __enter__(self) -> ResultStore:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
