"""The package list in pyproject.toml covers every subpackage, and data folders resolve."""

from __future__ import annotations

import tomllib
from pathlib import Path

from citydrive.resources import data_folder

ROOT = Path(__file__).resolve().parents[1]


def test_every_subpackage_is_listed_in_pyproject():
    listed = set(
        tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["setuptools"]["packages"]
    )
    on_disk = {
        ".".join(init.parent.relative_to(ROOT).parts)
        for init in (ROOT / "citydrive").rglob("__init__.py")
    }
    assert on_disk <= listed
    assert {"citydrive._cars", "citydrive._networks"} <= listed


def test_data_folders_are_the_repository_folders_in_a_checkout():
    assert data_folder("cars") == ROOT / "cars"
    assert (data_folder("networks") / "artificial-city" / "artificial-city.net.xml").is_file()


def test_citydrive_as_imported_from_elsewhere_finds_its_cars_and_lessons(tmp_path):
    """Run from a folder outside the checkout, Python imports the installed citydrive (in CI
    a plain, not editable, install): it must load every car and find every lesson the
    checkout has."""
    import json
    import subprocess
    import sys

    probe = (
        "import citydrive, json; from citydrive.cars import load_cars; "
        "from citydrive.lesson.catalogue import lesson_files; "
        "print(json.dumps([citydrive.__file__, [c.name for c in load_cars()], "
        "sorted(lesson_files())]))"
    )
    done = subprocess.run(
        [sys.executable, "-c", probe], cwd=tmp_path, capture_output=True, text=True, timeout=60
    )
    assert done.returncode == 0, done.stderr
    where, cars, lessons = json.loads(done.stdout)
    assert cars == sorted(p.stem for p in (ROOT / "cars").glob("*.yaml")), where
    assert lessons == sorted(p.stem for p in (ROOT / "networks").glob("*/lessons/*.yaml")), where
    assert "civic" in cars and "first-drive" in lessons, where
