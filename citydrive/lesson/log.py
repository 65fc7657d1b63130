"""The lesson log: one JSON object a line, written as the lesson runs.

Line 1 is the header (the resolved lesson, car, engine, seed), then one line a tick, then
an end line with why the lesson ended (and, under `events`, any instructor message that came
after the last tick). Lines are flushed at least once a simulated second,
so a killed process leaves a readable log up to its last second; `read_log` skips a torn
last line. Nothing in it depends on the wall clock: the same lesson and seed give the same
bytes.
"""

from __future__ import annotations

import json
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any, TextIO

LOG_NAME = "lesson.jsonl"
FLUSH_EVERY_TICKS = 10
"""Flush after this many ticks: once a simulated second at dt = 0.1 s."""


class LessonLog:
    """Appends header, ticks and the end record to `directory/lesson.jsonl`."""

    def __init__(self, directory: Path):
        directory.mkdir(parents=True, exist_ok=True)
        self.path = directory / LOG_NAME
        self._file: TextIO = self.path.open("w", encoding="utf-8")
        self._unflushed = 0

    def _write(self, record: dict[str, Any]) -> None:
        self._file.write(json.dumps(record, separators=(",", ":"), allow_nan=False) + "\n")

    def header(self, record: dict[str, Any]) -> None:
        """The first line: what lesson this is."""
        self._write({"type": "header", **record})
        self._file.flush()

    def tick(self, record: dict[str, Any]) -> None:
        """One tick; flushed every `FLUSH_EVERY_TICKS`."""
        self._write({"type": "tick", **record})
        self._unflushed += 1
        if self._unflushed >= FLUSH_EVERY_TICKS:
            self._file.flush()
            self._unflushed = 0

    def end(self, record: dict[str, Any]) -> None:
        """The last line: why the lesson ended."""
        self._write({"type": "end", **record})
        self.close()

    def close(self) -> None:
        """Flush and close (safe to call twice)."""
        if not self._file.closed:
            self._file.flush()
            self._file.close()


@dataclass(frozen=True)
class LessonRecord:
    """A lesson log read back: header, ticks, and the end record (None if it never ended)."""

    header: dict[str, Any]
    ticks: list[dict[str, Any]]
    end: dict[str, Any] | None


def _lines(path: Path) -> Iterator[dict[str, Any]]:
    text = path.read_text(encoding="utf-8")
    lines = text.split("\n")
    for number, line in enumerate(lines, start=1):
        if not line:
            continue
        try:
            yield json.loads(line)
        except json.JSONDecodeError:
            if number == len(lines):  # a torn last line from a killed process
                return
            raise ValueError(f"{path}: line {number} is not JSON") from None


def read_log(path: Path) -> LessonRecord:
    """Read a lesson log (a file or the lesson's directory)."""
    if path.is_dir():
        path = path / LOG_NAME
    header: dict[str, Any] | None = None
    ticks: list[dict[str, Any]] = []
    end = None
    for record in _lines(path):
        kind = record.get("type")
        if kind == "header":
            header = record
        elif kind == "tick":
            ticks.append(record)
        elif kind == "end":
            end = record
    if header is None:
        raise ValueError(f"{path}: no header line; not a lesson log")
    return LessonRecord(header=header, ticks=ticks, end=end)
