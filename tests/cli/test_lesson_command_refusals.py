"""`citydrive lesson run` refuses nonsense before anything runs: one clear line on stderr,
exit 2, no traceback, and no lesson files written."""

from __future__ import annotations

import pytest

from citydrive.cli.main import main

RUN = ["lesson", "run", "first-drive"]


def _refused(argv: list[str], capsys) -> str:
    with pytest.raises(SystemExit) as stopped:
        main(argv)
    assert stopped.value.code == 2
    error = capsys.readouterr().err
    assert "Traceback" not in error
    return error.strip().splitlines()[-1]


@pytest.mark.parametrize("value", ["nan", "inf", "0", "-5", "ten"])
def test_a_duration_must_be_a_finite_number_of_seconds_above_0(value, capsys):
    line = _refused([*RUN, "--headless", f"--duration={value}"], capsys)
    assert "--duration" in line and "seconds > 0" in line and repr(value) in line


@pytest.mark.parametrize("value", ["-3", "0", "nan"])
def test_a_route_length_must_be_above_0_km(value, capsys, tmp_path):
    net = tmp_path / "x.net.xml"
    net.write_text("<net/>")
    line = _refused(["lesson", "run", "--network", str(net), f"--route-km={value}"], capsys)
    assert "--route-km" in line and "km > 0" in line


def test_the_driver_is_the_autopilot_or_a_script_that_exists(capsys, tmp_path):
    line = _refused([*RUN, "--driver", "human"], capsys)
    assert "expected 'autopilot' or 'script:FILE'" in line and "--device" in line
    line = _refused([*RUN, "--driver", f"script:{tmp_path / 'none.yaml'}"], capsys)
    assert "does not exist" in line


def test_an_unknown_knob_is_refused_naming_the_knobs(capsys):
    line = _refused([*RUN, "--misbehave", "fly"], capsys)
    assert "misbehave 'fly'" in line and "run_red" in line


def _error_exit(argv: list[str], capsys) -> str:
    assert main(argv) == 2
    captured = capsys.readouterr()
    assert "Traceback" not in captured.err
    return captured.err.strip().splitlines()[-1]


def test_a_knob_placed_off_the_route_is_refused_naming_the_edge(capsys, tmp_path):
    out = tmp_path / "lesson"
    argv = [*RUN, "--headless", "--misbehave", "run_red@edge=NOPE", "--out", str(out)]
    line = _error_exit(argv, capsys)
    assert "'NOPE' is neither an edge of the lesson's route (J4_J1, " in line
    assert not (out / "lesson.jsonl").exists()


def test_an_unknown_device_names_the_profiles(capsys):
    line = _error_exit([*RUN, "--device", "nosuch"], capsys)
    assert "nosuch" in line and "logitech-g29" in line


def test_a_device_cannot_drive_headless(capsys):
    line = _error_exit([*RUN, "--device", "keyboard", "--headless"], capsys)
    assert "--device drives in a window" in line


def test_a_device_without_a_display_is_an_error_not_the_autopilot(capsys, monkeypatch):
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    monkeypatch.delenv("SDL_VIDEODRIVER", raising=False)  # no display of any kind
    line = _error_exit([*RUN, "--device", "keyboard", "--duration", "1", "--no-history"], capsys)
    assert line.startswith("citydrive: error: --device keyboard:")


def test_out_onto_an_earlier_lesson_needs_force(capsys, tmp_path):
    out = tmp_path / "lesson"
    argv = [*RUN, "--headless", "--duration", "2", "--engine", "physics", "--out", str(out)]
    assert main([*argv, "--no-history"]) == 0
    first = (out / "lesson.jsonl").read_bytes()
    line = _error_exit([*argv, "--no-history"], capsys)
    assert "already holds a lesson" in line and "--force" in line
    assert (out / "lesson.jsonl").read_bytes() == first
    assert main([*argv, "--no-history", "--force"]) == 0


def test_history_is_written_only_for_a_named_candidate(capsys, tmp_path):
    db = tmp_path / "history.sqlite3"
    argv = [*RUN, "--headless", "--duration", "2", "--engine", "physics", "--db", str(db)]
    assert main([*argv, "--out", str(tmp_path / "a")]) == 0
    assert "give --candidate NAME to record the lesson" in capsys.readouterr().out
    assert not db.exists()
    assert main([*argv, "--out", str(tmp_path / "b"), "--candidate", "Cem"]) == 0
    assert "recorded in the history of Cem" in capsys.readouterr().out
    assert db.is_file()


def test_a_history_that_cannot_be_written_says_so_and_fails(capsys, tmp_path):
    db = tmp_path / "not-a-db.sqlite3"
    db.write_text("this is not SQLite")
    out = tmp_path / "lesson"
    argv = [*RUN, "--headless", "--duration", "2", "--engine", "physics", "--out", str(out)]
    assert main([*argv, "--candidate", "Cem", "--db", str(db)]) == 1
    error = capsys.readouterr().err
    assert "the lesson could not be recorded in the history database" in error
    assert "could not be made" not in error
    assert (out / "report.json").is_file()
