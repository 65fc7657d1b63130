"""`citydrive ann train` and `citydrive ann check` on the command line: the ANN engine's
networks."""

from __future__ import annotations

import json

import pytest
from conftest import run_ann

from citydrive.ann.surrogate import step_train
from citydrive.ann.surrogate.step_model import NET_NAMES, load_step_model

TINY = ["--fleet", "6", "--steps", "120", "--samples", "300", "--epochs", "2"]


def test_train_writes_a_loadable_weight_file_with_its_settings(tmp_path, capsys):
    out = tmp_path / "step.npz"
    argv = ["ann", "train", "--seed", "4", "--out", str(out), *TINY, "--leave-out", "megane"]
    assert run_ann(argv) == 0
    model = load_step_model(out)
    assert "megane" not in model.info["cars"] and model.info["settings"]["seed"] == 4
    assert model.info["settings"]["locked_samples"] == 300 and not model.info["interrupted"]
    err = capsys.readouterr().err
    assert "slipping_engine" in err and "2/2" in err


def test_train_takes_each_nets_size(tmp_path):
    out = tmp_path / "step.npz"
    sizes = ["--locked-hidden", "3", "--slipping-samples", "200", "--scg-epochs", "0"]
    assert run_ann(["ann", "train", "--out", str(out), *TINY, *sizes]) == 0
    model = load_step_model(out)
    assert model.nets["locked_acceleration"].layer_sizes[1] == 3
    settings = model.info["settings"]
    assert (settings["locked_samples"], settings["slipping_samples"]) == (300, 200)
    assert settings["scg_epochs"] == 0


def test_ctrl_c_writes_the_best_weights_so_far_and_exits_130(tmp_path, monkeypatch, capsys):
    original = step_train.train_levenberg_marquardt

    def interrupted_at_epoch_1(network, weights, train, validation, settings, progress=None):
        def stop(epoch, *_):
            if epoch == 1:
                raise KeyboardInterrupt

        return original(network, weights, train, validation, settings, stop)

    monkeypatch.setattr(step_train, "train_levenberg_marquardt", interrupted_at_epoch_1)
    out = tmp_path / "step.npz"
    assert run_ann(["ann", "train", "--out", str(out), *TINY]) == 130
    model = load_step_model(out)
    assert model.info["interrupted"] and set(model.nets) == set(NET_NAMES)
    assert "interrupted: the best weights so far" in capsys.readouterr().out


def test_the_engine_option_is_gone():
    with pytest.raises(SystemExit):
        run_ann(["ann", "check", "--engine", "ann-step"])


def test_check_reports_the_figures_as_json(capsys):
    run_ann(["ann", "check", "--car", "civic", "--gearbox", "manual", "--json"])
    report = json.loads(capsys.readouterr().out)
    assert report["fingerprint_problems"] == [] and report["range_problems"] == {"civic": []}
    (row,) = report["acceleration"]
    assert row["car"] == "civic" and row["gearbox"] == "manual" and row["worst_pct"] < 5.0
    assert report["acceleration_worst_pct"] == row["worst_pct"]
    ablated = report["ablation_acceleration_worst_pct"]
    assert ablated == "inf" or ablated > 5.0
    for key in (
        "replay_worst_speed_rms_m_s",
        "replay_worst_horizon_speed_rms_m_s",
        "reference_yardstick_worst_speed_rms_m_s",
    ):
        assert report[key] is None, key
    assert report["replays"] == [] and isinstance(report["goals_met"], bool)


def test_check_prints_markdown(capsys):
    run_ann(["ann", "check", "--car", "megane", "--gearbox", "automatic"])
    out = capsys.readouterr().out
    assert "fingerprints: match" in out and "megane: inside the training range" in out
    assert out.count("| megane | automatic |") == 2  # with the networks and the ablation
