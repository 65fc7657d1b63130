"""The world log: everything the rule book reads, tick by tick, so a recorded lesson can be
re-scored (`citydrive report DIR --rescore`): `world.jsonl.gz`, one JSON line per tick with
the `WorldSnapshot` and the `Controls` the rules saw (from the tick's record), gzip-compressed
and sync-flushed once a simulated second, so a lesson that crashes keeps everything up to then
and a cut-off file still reads to its last whole line. The gzip header carries no time, so
the same lesson gives the same bytes."""

from __future__ import annotations

import gzip
import json
import zlib
from collections.abc import Iterator, Mapping
from pathlib import Path
from typing import Any

from citydrive.world.records import controls_from_record, snapshot_from_record

WORLD_LOG = "world.jsonl.gz"
FLUSH_EVERY_TICKS = 10
"""Sync-flush after this many ticks: once a simulated second at dt = 0.1 s."""
COMPRESS_LEVEL = 3
"""gzip level: fast, and a world log still shrinks about tenfold."""


class WorldLog:
    """Writes `directory/world.jsonl.gz`."""

    def __init__(self, directory: Path):
        directory.mkdir(parents=True, exist_ok=True)
        self.path = directory / WORLD_LOG
        self._raw = self.path.open("wb")
        self._file = gzip.GzipFile(
            fileobj=self._raw, mode="wb", compresslevel=COMPRESS_LEVEL, mtime=0
        )
        self._unflushed = 0

    def tick(self, record: Mapping[str, Any]) -> None:
        """One tick from its record (`TickReport.to_record`): the time [s], the snapshot the
        rules read and the controls with it."""
        line = json.dumps(
            {"t": record["t"], "snapshot": record["snapshot"], "controls": record["controls"]},
            separators=(",", ":"),
        )
        self._file.write(line.encode("utf-8") + b"\n")
        self._unflushed += 1
        if self._unflushed >= FLUSH_EVERY_TICKS:
            self._file.flush(zlib.Z_SYNC_FLUSH)
            self._raw.flush()
            self._unflushed = 0

    def close(self) -> None:
        """Finish the file (safe to call twice)."""
        if not self._file.closed:
            self._file.close()
            self._raw.close()


def read_world_log(directory: Path) -> Iterator[tuple[float, Any, Any]]:
    """(t [s], `WorldSnapshot`, `Controls`) of every whole tick of `directory`'s world log,
    also of one cut off mid-write. Raises `FileNotFoundError` if there is none."""
    data = (Path(directory) / WORLD_LOG).read_bytes()
    text = zlib.decompressobj(16 + zlib.MAX_WBITS).decompress(data)
    lines = text.split(b"\n")
    for line in lines[:-1]:
        record = json.loads(line)
        yield (
            record["t"],
            snapshot_from_record(record["snapshot"]),
            controls_from_record(record["controls"]),
        )
