"""Lesson files: the shipped ones load; bad ones fail naming the file and the key."""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml

from citydrive.cli.main import main
from citydrive.lesson.catalogue import lesson_files
from citydrive.lesson.spec import LessonFileError, load_lesson

FIRST_DRIVE = lesson_files()["first-drive"]


def test_four_lessons_ship_for_the_artificial_city():
    city = {"first-drive", "signals-and-stops", "long-mixed", "junction-decisions"}
    assert city <= set(lesson_files())
    for name, path in lesson_files().items():
        spec = load_lesson(path)
        assert spec.route_edges and spec.network.is_file(), name
        if name in city:
            assert spec.network.name == "artificial-city.net.xml", name


def _bad(tmp_path: Path, change) -> Path:
    document = yaml.safe_load(FIRST_DRIVE.read_text())
    document["network"] = str(FIRST_DRIVE.parent.parent / "artificial-city.net.xml")
    change(document)
    path = tmp_path / "bad.yaml"
    path.write_text(yaml.safe_dump(document))
    return path


BAD = [
    ("unknown key", lambda d: d.update(weather="rain"), "weather", "no such key"),
    ("missing route", lambda d: d.pop("route"), "route", "present"),
    (
        "missing network",
        lambda d: d.update(network="nowhere.net.xml"),
        "network",
        "existing SUMO network",
    ),
    ("bad engine", lambda d: d.update(engine="steam"), "engine", "one of physics, paper"),
    ("retired engine", lambda d: d.update(engine="ann-step"), "engine", "paper, ann, got"),
    (
        "bad traffic",
        lambda d: d.update(traffic={"vehicles_per_hour": -5, "seed": 1}),
        "traffic.vehicles_per_hour",
        ">= 0",
    ),
    ("bad duration", lambda d: d.update(duration_s=0), "duration_s", "> 0"),
    ("bad knob", lambda d: d.update(misbehave=["fly"]), "misbehave", "speeding"),
    ("empty route", lambda d: d.update(route={"edges": []}), "route.edges", "non-empty"),
]


@pytest.mark.parametrize(("what", "change", "key", "expected"), BAD, ids=[b[0] for b in BAD])
def test_bad_lesson_file_names_file_and_key(tmp_path, what, change, key, expected):
    path = _bad(tmp_path, change)
    with pytest.raises(LessonFileError) as caught:
        load_lesson(path)
    assert str(path) in str(caught.value)
    assert f"key '{key}'" in str(caught.value)
    assert expected in str(caught.value)


def test_unknown_car_and_route_edge_are_clear_errors(tmp_path, capsys):
    path = _bad(tmp_path, lambda d: d.update(car="trabant"))
    assert main(["lesson", "run", str(path), "--out", str(tmp_path / "o")]) == 2
    assert "trabant" in capsys.readouterr().err
    path = _bad(tmp_path, lambda d: d.update(route={"edges": ["J4_J1", "J9_J10"]}))
    assert main(["lesson", "run", str(path), "--out", str(tmp_path / "o2")]) == 2
    assert "J9_J10" in capsys.readouterr().err


def test_unknown_lesson_name_lists_the_known_ones(capsys):
    assert main(["lesson", "run", "night-drive"]) == 2
    assert "first-drive" in capsys.readouterr().err
