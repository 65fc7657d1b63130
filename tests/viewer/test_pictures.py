"""Pictures of violations for the report: a real headless lesson with a harsh brake leaves a
PNG of the moment under pictures/, named by time and rule, listed in the index."""

from __future__ import annotations

import json

import pygame

from citydrive.lesson.catalogue import find_lesson
from citydrive.lesson.loop import run_lesson
from citydrive.viewer import palette
from citydrive.viewer.hud_layout import hud_layout
from citydrive.viewer.listener import ViewerListener
from citydrive.viewer.pictures import picture_name
from citydrive.viewer.window import DEFAULT_SIZE


def test_picture_names_carry_the_time_with_one_decimal_and_the_rule():
    assert picture_name(53.6, "wrong_way") == "053.6_wrong_way.png"
    assert picture_name(120.04, "speeding") == "120.0_speeding.png"


def test_a_violation_leaves_a_picture_of_the_moment(tmp_path):
    spec = find_lesson("first-drive").with_overrides(duration=20.0, misbehave=("harsh_brake@t=15",))
    viewer = ViewerListener(tmp_path, window=None)
    run_lesson(spec, tmp_path, listeners=[viewer])
    violations = json.loads((tmp_path / "violations.json").read_text())["violations"]
    harsh = next(v for v in violations if v["rule"] == "harsh_braking")
    index = json.loads((tmp_path / "pictures" / "index.json").read_text())
    entry = next(p for p in index if p["rule"] == "harsh_braking")
    assert entry["t_start"] == harsh["t_start"] and entry["severity"] == harsh["severity"]
    assert entry["file"] == picture_name(entry["t"], "harsh_braking")
    picture = pygame.image.load(str(tmp_path / "pictures" / entry["file"]))
    assert picture.get_size() == DEFAULT_SIZE
    corner = hud_layout(DEFAULT_SIZE, "map").banner.move(4, 4).topleft
    assert tuple(picture.get_at(corner))[:3] == palette.SEVERITY_COLOURS[harsh["severity"]]
    centre = (DEFAULT_SIZE[0] // 2, DEFAULT_SIZE[1] // 2)
    assert tuple(picture.get_at(centre))[:3] == palette.EGO_BODY
