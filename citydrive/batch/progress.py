"""The batch's progress on stderr: on a terminal one line rewritten in place (lessons done,
failed, skipped, the estimated time left), elsewhere one line per finished lesson."""

from __future__ import annotations

import sys
import time
from typing import Any, TextIO


def clock(seconds: float) -> str:
    """``1h02m``, ``4m05s`` or ``12s`` [s]."""
    seconds = max(0, round(seconds))
    hours, rest = divmod(seconds, 3600)
    minutes, secs = divmod(rest, 60)
    if hours:
        return f"{hours}h{minutes:02d}m"
    return f"{minutes}m{secs:02d}s" if minutes else f"{secs}s"


class Progress:
    """Counts finished lessons of a batch of `total` to run (after `skipped` already done)
    and shows them on `stream`."""

    def __init__(self, total: int, skipped: int = 0, stream: TextIO | None = None):
        self.total, self.skipped = total, skipped
        self.stream = stream or sys.stderr
        self.live = self.stream.isatty()
        self.done = self.failed = 0
        self.started = time.perf_counter()

    def eta(self) -> float | None:
        """Time left at the pace so far [s]; None before the first lesson finished."""
        if not self.done:
            return None
        elapsed = time.perf_counter() - self.started
        return elapsed / self.done * (self.total - self.done)

    def line(self) -> str:
        """The progress as one line."""
        left = self.eta()
        parts = [f"batch: {self.done}/{self.total} done", f"{self.failed} failed"]
        if self.skipped:
            parts.append(f"{self.skipped} already done")
        parts.append("time left ?" if left is None else f"time left {clock(left)}")
        return ", ".join(parts)

    def start(self) -> None:
        """Show the line before the first lesson ends."""
        if self.live:
            self._write(self.line())

    def finished(self, row: dict[str, Any]) -> None:
        """Count one finished lesson's row."""
        self.done += 1
        self.failed += row.get("error") is not None
        if self.live:
            self._write(self.line())
        else:
            what = "failed" if row.get("error") else row.get("verdict", "")
            name = f"{row['lesson']} {row['network']} s{row['seed']} {row['car']}"
            self.stream.write(f"{self.line()}; {name}: {what}\n")
            self.stream.flush()

    def end(self) -> None:
        """End the live line."""
        if self.live:
            self.stream.write("\n")
            self.stream.flush()

    def _write(self, text: str) -> None:
        self.stream.write("\r\x1b[2K" + text)
        self.stream.flush()
