"""`citydrive ann ...` on the command line (parser built here; the lead wires it into main)."""

from __future__ import annotations

import argparse
import json

import pytest
from conftest import run_ann

from citydrive.cli import ann_command
from citydrive.cli.ann_command import run_paper_table

MODELS = ("SCG6", "SCG7", "SCG8", "LM6", "LM7", "LM8")


def test_paper_table_with_tiny_epochs_prints_all_six_rows(capsys):
    assert run_ann(["ann", "paper-table", "--seeds", "1", "--epochs", "3", "--show", "1"]) == 0
    out, err = capsys.readouterr()
    for model in MODELS:
        assert f"\n{model:<5} train" in out and f"\n{model:<5} test" in out
    assert "0.286807" in out and "0.504329" in out  # the paper's LM7 beside ours
    assert "F_i logsig" in out and "F_i linear" in out
    assert "LM7 seed 0: epoch     3" in err and "maximum epochs reached after 3 epochs" in err


def test_paper_table_json(capsys):
    assert run_ann(["ann", "paper-table", "--json", "--seeds", "1", "--epochs", "2"]) == 0
    out, _ = capsys.readouterr()
    result = json.loads(out)
    assert list(result["models"]) == list(MODELS)
    lm7 = result["models"]["LM7"]
    assert set(lm7["test"]) == {"rms", "r2_paper", "r2_determination", "mape"}
    assert lm7["paper"]["test"]["mape"] == 0.504329
    assert len(result["runs"]) == 6 and result["runs"][0]["epochs"] == 2
    assert {e["reading"] for e in result["published"]["eqs. 5-6"]} == {"linear", "logsig"}


def test_ctrl_c_stops_the_table_and_reports_what_was_done(monkeypatch, capsys):
    def interrupt_at_epoch_1(every):
        def progress_for(spec, seed):
            def progress(epoch, *_):
                if spec.name == "SCG7" and epoch == 1:
                    raise KeyboardInterrupt

            return progress

        return progress_for

    monkeypatch.setattr(ann_command, "_progress_printer", interrupt_at_epoch_1)
    args = argparse.Namespace(
        data_seed=0, start="chained", whole_kmh=False, seeds=1, epochs=5, show=1,
        no_early_stopping=False, json=False,
    )  # fmt: skip
    assert run_paper_table(args) == 130
    out, _ = capsys.readouterr()
    assert "SCG6  train" in out and "SCG7  train" in out and "LM7" not in out.split("Training")[0]
    assert "interrupted" in out


def test_dataset_command(capsys):
    assert run_ann(["ann", "dataset"]) == 0
    out, _ = capsys.readouterr()
    assert "2454 rows (chained runs)" in out and "20 (car, gear) groups" in out
    assert "c_r/c_a = 29.97" in out
    assert run_ann(["ann", "dataset", "--json", "--start", "rest"]) == 0
    result = json.loads(capsys.readouterr().out)
    assert result["train"] == 1874 and result["test"] == 40 and len(result["test_counts"]) == 24


def test_bad_numbers_are_refused():
    with pytest.raises(SystemExit):
        run_ann(["ann", "paper-table", "--seeds", "0"])
