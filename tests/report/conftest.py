"""Fixtures of the report tests: one real lesson with known faults, run once headless on the
artificial city (see `report_lessons`), and private copies of its directory."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest
from report_lessons import misbehaving_spec

from citydrive.lesson.loop import run_lesson


@pytest.fixture(scope="session")
def lesson_run(tmp_path_factory) -> Path:
    """The lesson directory of one run (do not modify: copy it with `lesson_copy`)."""
    out = tmp_path_factory.mktemp("lesson") / "run"
    outcome = run_lesson(misbehaving_spec(), out)
    assert outcome.completed, outcome.reason
    return out


@pytest.fixture
def lesson_copy(lesson_run, tmp_path) -> Path:
    """A private copy of the lesson directory, without any report."""
    copy = tmp_path / "lesson"
    shutil.copytree(lesson_run, copy, ignore=shutil.ignore_patterns("report.*"))
    return copy
