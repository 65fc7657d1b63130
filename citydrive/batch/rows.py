"""The row of a batch lesson: its columns in `results.sqlite`, what each holds, and which of
them are measurements that differ from run to run (everything else is the same for the same
batch, whatever the executor)."""

from __future__ import annotations

from typing import Any

COLUMNS = {
    "key": ("TEXT PRIMARY KEY", "hash of the lesson's resolved settings (`batch.keys`)"),
    "position": ("INTEGER NOT NULL", "place in the batch, from 0"),
    "kind": ("TEXT NOT NULL", "'lesson' (driven) or 'rescore' (judged again from its log)"),
    "lesson": ("TEXT NOT NULL", "the lesson's name, 'spot' for one made on a network"),
    "title": ("TEXT NOT NULL", "the lesson's title"),
    "network": ("TEXT NOT NULL", "the network's name"),
    "network_file": ("TEXT NOT NULL", "the network file (relative to OUT when inside it)"),
    "seed": ("INTEGER", "seed of SUMO, the traffic and every draw"),
    "car": ("TEXT", "car name"),
    "engine": ("TEXT", "engine"),
    "gearbox": ("TEXT", "gearbox"),
    "misbehave": ("TEXT NOT NULL", "the knobs, joined by ' + ' ('' for none)"),
    "duration_s": ("REAL", "longest lesson [s]; NULL: to the route's end"),
    "profile": ("TEXT", "marking scheme"),
    "distance_m": ("REAL NOT NULL", "distance driven [m]"),
    "simulated_s": ("REAL NOT NULL", "simulated time [s]"),
    "completed": ("INTEGER NOT NULL", "1 when the route was driven to its end"),
    "reason": ("TEXT NOT NULL", "why the lesson ended"),
    "violations": ("INTEGER NOT NULL", "number of violations"),
    "rules": ("TEXT NOT NULL", "violations by rule, JSON"),
    "verdict": ("TEXT NOT NULL", "passed, failed or incomplete, not assessed; '' after an error"),
    "error": ("TEXT", "why the lesson failed; NULL when it ran"),
    "folder": ("TEXT NOT NULL", "the lesson's folder (log, world log, report), relative to OUT"),
    "report": ("TEXT", "its report page, relative to OUT"),
    "source": ("TEXT", "the recorded lesson's folder, for a re-scored one"),
    "wall_s": ("REAL NOT NULL", "wall time of the lesson itself [s]"),
    "overhead_s": ("REAL NOT NULL", "the executor's own time for it: start, result [s]"),
    "max_rss_mb": ("REAL", "peak memory of the lesson's process [MiB]"),
    "cpu_s": ("REAL", "CPU time of the lesson's process [s]"),
}
"""Column -> (SQLite type, what it holds)."""
MEASURED = ("wall_s", "overhead_s", "max_rss_mb", "cpu_s")
"""Columns that are measurements, not results: they differ from run to run."""


def empty_outcome(error: str | None) -> dict[str, Any]:
    """The outcome fields of a lesson that did not run to the end, with `error`."""
    return {
        "distance_m": 0.0,
        "simulated_s": 0.0,
        "completed": False,
        "reason": "",
        "violations": 0,
        "rules": {},
        "faults": [],
        "verdict": "",
        "report": None,
        "source": None,
        "error": error,
        "wall_s": 0.0,
    }
