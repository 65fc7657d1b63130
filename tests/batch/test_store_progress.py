"""The results file keeps each row as it comes, replaces a lesson's row when it runs again,
knows which lessons are done, and refuses a newer layout; the progress line counts."""

from __future__ import annotations

import io
import sqlite3

import pytest

from citydrive.batch.progress import Progress, clock
from citydrive.batch.rows import COLUMNS, empty_outcome
from citydrive.batch.store import SCHEMA_VERSION, ResultsError, ResultStore


def row(key: str, position: int, error: str | None = None, faults=()) -> dict:
    fields = {
        "key": key, "position": position, "kind": "lesson", "lesson": "first-drive",
        "title": "First drive", "network": "artificial-city", "network_file": "x.net.xml",
        "seed": 1, "car": "civic", "engine": "ann", "gearbox": "manual", "misbehave": "",
        "duration_s": 10.0, "profile": "uk", "folder": f"lessons/{key}",
    }  # fmt: skip
    outcome = empty_outcome(error)
    outcome.update(faults=list(faults), violations=len(faults), overhead_s=0.1)
    outcome["rules"] = {f["rule"]: 1 for f in faults}
    return {**fields, **outcome}


FAULT = {"rule": "speeding", "severity": "minor", "t_start": 4.0, "t_end": 6.0, "x": 1.0, "y": 2.0,
         "edge": "e"}  # fmt: skip


def test_rows_come_back_in_batch_order_with_their_faults(tmp_path):
    with ResultStore(tmp_path / "r.sqlite") as store:
        store.put(row("b", 1, faults=[FAULT, {**FAULT, "t_start": 5.0}]))
        store.put(row("a", 0))
        rows = store.rows()
        assert [r["key"] for r in rows] == ["a", "b"]
        assert set(rows[0]) == set(COLUMNS)
        assert rows[1]["rules"] == {"speeding": 1} and rows[1]["violations"] == 2
        faults = store.faults()
        found = [(f["key"], f["number"], f["t_start"]) for f in faults]
        assert found == [("b", 1, 4.0), ("b", 2, 5.0)]
        assert faults[0]["network"] == "artificial-city"


def test_a_failed_lesson_is_not_done_and_its_row_is_replaced_when_it_runs_again(tmp_path):
    path = tmp_path / "r.sqlite"
    with ResultStore(path) as store:
        store.put(row("a", 0))
        store.put(row("b", 1, error="ValueError: no", faults=[FAULT]))
        assert store.done_keys() == {"a"}
        store.put(row("b", 1))
    with ResultStore(path) as again:
        assert again.done_keys() == {"a", "b"}
        assert len(again.rows()) == 2 and again.faults() == []


def test_a_newer_layout_or_another_file_is_refused(tmp_path):
    newer = tmp_path / "newer.sqlite"
    sqlite3.connect(newer).execute(f"PRAGMA user_version = {SCHEMA_VERSION + 1}")
    with pytest.raises(ResultsError, match="newer"):
        ResultStore(newer)
    other = tmp_path / "other.sqlite"
    other.write_bytes(b"not a database at all, just text" * 100)
    with pytest.raises(ResultsError, match="not a batch results file"):
        ResultStore(other)


class Stream(io.StringIO):
    def __init__(self, tty: bool):
        super().__init__()
        self.tty = tty

    def isatty(self) -> bool:
        return self.tty


def test_progress_writes_one_line_per_lesson_off_a_terminal():
    stream = Stream(tty=False)
    progress = Progress(3, skipped=2, stream=stream)
    progress.start()
    progress.finished(row("a", 0))
    progress.finished(row("b", 1, error="boom"))
    lines = stream.getvalue().splitlines()
    assert len(lines) == 2
    assert lines[1].startswith("batch: 2/3 done, 1 failed, 2 already done, time left")
    assert lines[1].endswith("first-drive artificial-city s1 civic: failed")


def test_progress_rewrites_one_line_on_a_terminal():
    stream = Stream(tty=True)
    progress = Progress(2, stream=stream)
    progress.start()
    assert "time left ?" in stream.getvalue()
    progress.finished(row("a", 0))
    progress.end()
    text = stream.getvalue()
    assert text.count("\n") == 1 and text.count("\r") == 2
    assert "1/2 done, 0 failed" in text


def test_clock():
    assert [clock(5), clock(65), clock(3725)] == ["5s", "1m05s", "1h02m"]
