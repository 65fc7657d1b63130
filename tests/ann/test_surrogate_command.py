"""`citydrive ann train` and `citydrive ann check` on the command line."""

from __future__ import annotations

import argparse
import json

import numpy as np

from citydrive.ann.surrogate.model import load_model
from citydrive.cli import ann_command


def _run(argv):
    parser = argparse.ArgumentParser(prog="citydrive")
    commands = parser.add_subparsers(dest="command", required=True)
    ann_command.register(commands)
    args = parser.parse_args(argv)
    return args.run(args)


def test_train_writes_a_loadable_weight_file_from_its_seed(tmp_path, capsys):
    out = tmp_path / "tiny.npz"
    tiny = ["--fleet", "6", "--steps", "120", "--samples", "200", "--epochs", "2"]
    argv = ["ann", "train", "--seed", "3", "--out", str(out), *tiny, "--leave-out", "megane"]
    assert _run(argv) == 0
    model = load_model(out)
    assert "megane" not in model.info["cars"] and model.info["settings"]["seed"] == 3
    first = model.weights.copy()
    assert _run(argv) == 0
    np.testing.assert_array_equal(load_model(out).weights, first)
    _, err = capsys.readouterr()
    assert "epoch    0" in err


def test_check_reports_the_acceleration_figures_as_json(capsys):
    assert _run(["ann", "check", "--car", "civic", "--gearbox", "manual", "--json"]) == 0
    report = json.loads(capsys.readouterr().out)
    assert report["fingerprint_problems"] == [] and report["range_problems"] == {"civic": []}
    (row,) = report["acceleration"]
    assert row["car"] == "civic" and row["worst_pct"] <= 1.0
    assert report["acceleration_worst_pct"] == row["worst_pct"]
    assert report["ablation_acceleration_worst_pct"] >= 0.0
    assert report["replay_worst_speed_rms_m_s"] is None
    assert report["goals_met"] is True


def test_check_prints_markdown(capsys):
    assert _run(["ann", "check", "--car", "megane", "--gearbox", "automatic"]) == 0
    out = capsys.readouterr().out
    assert "fingerprints: match" in out and "| megane | automatic |" in out
