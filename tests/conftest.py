"""Marks the tests that run SUMO (`sumo`), so that `pytest -m "not sumo"` runs the SUMO-free
rest alone: a test module that reaches the city room, runs a lesson or the command line,
builds a zoo network, or uses the report tests' recorded lesson."""

from __future__ import annotations

from pathlib import Path

import pytest
from hypothesis import settings

# Property tests draw the same examples on every run, as everything else here is seeded: a
# run cannot turn red on a fresh draw (a new example found by hand goes in with @example).
settings.register_profile("seeded", derandomize=True)
settings.load_profile("seeded")

SUMO_HINTS = (
    "citydrive.city",
    "run_lesson",
    "LessonSession(",
    "run_with(",
    "citydrive.cli.interactive",
    "citydrive.cli.main import main",
    "build_network",
    "bare_run",
)
"""Text in a test module that means it starts SUMO."""
SUMO_FIXTURES = frozenset({"lesson_run", "lesson_copy"})
"""Fixtures that run a lesson."""


def pytest_collection_modifyitems(config, items):
    sources: dict[Path, str] = {}
    for item in items:
        path = Path(str(item.fspath))
        source = sources.setdefault(path, path.read_text(encoding="utf-8"))
        if any(hint in source for hint in SUMO_HINTS) or SUMO_FIXTURES & set(item.fixturenames):
            item.add_marker(pytest.mark.sumo)
