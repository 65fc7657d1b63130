"""A car is added by adding a file: the user's own car folder ($XDG_CONFIG_HOME/citydrive/
cars) is read by name, with no reinstall."""

from __future__ import annotations

import json
import shutil

from citydrive.cars.loader import car_names, cars_directory, load_car
from citydrive.cli.main import main


def test_a_car_file_in_the_user_folder_is_found_by_name(tmp_path, monkeypatch, capsys):
    monkeypatch.setenv("XDG_CONFIG_HOME", str(tmp_path))
    own = tmp_path / "citydrive" / "cars"
    own.mkdir(parents=True)
    shutil.copy(cars_directory() / "civic.yaml", own / "mycivic.yaml")
    assert load_car("mycivic").name == "mycivic"
    assert main(["cars", "--json"]) == 0
    rows = json.loads(capsys.readouterr().out)
    assert [r["name"] for r in rows if r["own"]] == ["mycivic"]
    assert [r["name"] for r in rows if not r["own"]] == car_names()
    out = tmp_path / "lesson"
    argv = ["lesson", "run", "first-drive", "--headless", "--car", "mycivic", "--duration", "1"]
    assert main([*argv, "--engine", "physics", "--no-history", "--out", str(out)]) == 0
    assert json.loads((out / "lesson.json").read_text())["car"] == "mycivic"


def test_an_unknown_car_names_the_user_folder(tmp_path, monkeypatch, capsys):
    monkeypatch.setenv("XDG_CONFIG_HOME", str(tmp_path))
    assert main(["lesson", "run", "first-drive", "--headless", "--car", "nosuch"]) == 2
    error = capsys.readouterr().err
    assert "known cars: accent" in error and str(tmp_path / "citydrive" / "cars") in error
