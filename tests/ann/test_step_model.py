"""The ANN engine's weight file (`step_model`): what ships, provenance checks, clear errors
and warnings."""

from __future__ import annotations

import dataclasses
import json
import shutil

import numpy as np
import pytest

from citydrive.ann.surrogate import step_model
from citydrive.ann.surrogate.step_model import (
    NET_NAMES,
    STEP_WEIGHTS,
    SurrogateFileError,
    SurrogateFingerprintWarning,
    behaviour_fingerprint,
    cars_fingerprint,
    check_step_fingerprints,
    load_step_model,
    shipped_step_model,
)
from citydrive.cars import load_cars
from citydrive.cars.loader import cars_directory, load_car
from citydrive.physics.reference import PhysicsEngine

MAX_WEIGHT_FILE_BYTES = 1_000_000


def test_the_shipped_weights_are_small_and_match_this_physics_and_these_cars():
    assert STEP_WEIGHTS.stat().st_size < MAX_WEIGHT_FILE_BYTES
    model = shipped_step_model()
    assert check_step_fingerprints(model, "step.npz") == []
    assert model.info["trainer"] == "levenberg-marquardt"
    assert set(model.info["cars"]) <= {c.name for c in load_cars()}, "trained on shipped cars"


def test_the_shipped_nets_beat_their_linear_start():
    for name, record in shipped_step_model().info["nets"].items():
        assert record["lm_rms"] < record["linear_rms"], name


def test_the_weight_file_round_trips(tmp_path, tiny_model):
    path = tmp_path / "step.npz"
    tiny_model.save(path)
    again = load_step_model(path)
    assert tuple(again.nets) == NET_NAMES
    for name in NET_NAMES:
        np.testing.assert_array_equal(again.nets[name].weights, tiny_model.nets[name].weights)
        np.testing.assert_array_equal(again.nets[name].input_min, tiny_model.nets[name].input_min)
        assert again.nets[name].output_mean == tiny_model.nets[name].output_mean
    np.testing.assert_array_equal(again.descriptor_max, tiny_model.descriptor_max)
    assert again.info == json.loads(json.dumps(tiny_model.info))


def test_a_damaged_or_missing_file_is_a_clear_error(tmp_path):
    path = tmp_path / "step.npz"
    path.write_bytes(b"PK\x03\x04 this is not a weight file" * 10)
    with pytest.raises(SurrogateFileError, match=r"not a readable.*citydrive ann train") as error:
        load_step_model(path)
    assert str(path) in str(error.value)
    with pytest.raises(SurrogateFileError, match="no network engine weight file"):
        load_step_model(tmp_path / "missing.npz")


def _rewritten(tmp_path, **changes):
    """The shipped file with some of its arrays (and `meta` entries) replaced."""
    with np.load(STEP_WEIGHTS, allow_pickle=False) as data:
        arrays = {key: data[key] for key in data.files}
    meta = json.loads(str(arrays["meta"]))
    meta.update(changes.pop("meta", {}))
    arrays["meta"] = np.array(json.dumps(meta))
    arrays.update(changes)
    path = tmp_path / "changed.npz"
    np.savez(path, **arrays)
    return path


def test_a_wrong_shaped_file_is_a_clear_error(tmp_path):
    weights = shipped_step_model().nets["open_engine"].weights
    path = _rewritten(tmp_path, **{"open_engine.weights": weights[:-3]})
    with pytest.raises(SurrogateFileError, match=r"weights: wrong shape.*citydrive ann train"):
        load_step_model(path)
    path = _rewritten(tmp_path, **{"open_engine.layer_sizes": np.array([5, 16, 1])})
    with pytest.raises(SurrogateFileError, match="inputs"):
        load_step_model(path)
    path = _rewritten(tmp_path, **{"open_engine.weights": np.full_like(weights, np.nan)})
    with pytest.raises(SurrogateFileError, match="NaN"):
        load_step_model(path)
    path = _rewritten(tmp_path, meta={"format_version": 1})
    with pytest.raises(SurrogateFileError, match="format 1"):
        load_step_model(path)


def test_a_different_physics_fingerprint_warns_naming_the_retrain_command(tmp_path):
    path = _rewritten(tmp_path, meta={"physics_fingerprint": "0" * 64})
    with pytest.warns(SurrogateFingerprintWarning, match="citydrive ann train"):
        model = load_step_model(path)
    assert model.physics_fingerprint == "0" * 64


def test_changed_car_files_warn(tmp_path):
    path = _rewritten(tmp_path, meta={"cars_fingerprint": "f" * 64})
    with pytest.warns(SurrogateFingerprintWarning, match=r"cars/\*\.yaml"):
        load_step_model(path)


def test_a_shipped_copy_loads_without_warnings(tmp_path, recwarn):
    path = tmp_path / "step.npz"
    shutil.copy(STEP_WEIGHTS, path)
    load_step_model(path)
    assert not [w for w in recwarn if issubclass(w.category, SurrogateFingerprintWarning)]


def test_the_fingerprint_follows_behaviour_not_source_bytes(tmp_path, monkeypatch):
    """A comment in a car file keeps the fingerprints; a changed value or a reference engine
    that steps differently changes them."""
    model = shipped_step_model()
    trained = model.info["cars"]

    def both():
        return behaviour_fingerprint(model.layout(), trained), cars_fingerprint(trained)

    before = both()
    for name in trained:
        text = (cars_directory() / f"{name}.yaml").read_text()
        (tmp_path / f"{name}.yaml").write_text("# a comment added\n" + text)
    monkeypatch.setattr(step_model, "load_car", lambda n: load_car(tmp_path / f"{n}.yaml"))
    assert both() == before
    heavier = lambda n: dataclasses.replace(load_car(n), mass=load_car(n).mass + 1.0)  # noqa: E731
    monkeypatch.setattr(step_model, "load_car", heavier)
    physics, cars = both()
    assert physics != before[0] and cars != before[1]
    monkeypatch.setattr(step_model, "load_car", load_car)
    original = PhysicsEngine.step
    slower = lambda self, s, c, dt: dataclasses.replace(original(self, s, c, dt), speed=0.0)  # noqa: E731
    monkeypatch.setattr(PhysicsEngine, "step", slower)
    assert both()[0] != before[0]
