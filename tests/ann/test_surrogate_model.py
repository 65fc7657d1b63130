"""The ANN engine's weight file: what ships, provenance checks, clear errors and warnings."""

from __future__ import annotations

import dataclasses
import json
import shutil

import numpy as np
import pytest

from citydrive.ann.surrogate.engine import AnnEngine, car_range_problems
from citydrive.ann.surrogate.model import (
    SHIPPED_WEIGHTS,
    CarRangeWarning,
    SurrogateFileError,
    SurrogateFingerprintWarning,
    cars_fingerprint,
    load_model,
    physics_fingerprint,
    shipped_model,
)
from citydrive.cars import load_car, load_cars
from citydrive.physics.derive import car_params

MAX_WEIGHT_FILE_BYTES = 1_000_000


def test_the_shipped_weights_are_small_and_match_the_physics_and_cars():
    assert SHIPPED_WEIGHTS.stat().st_size < MAX_WEIGHT_FILE_BYTES
    model = shipped_model()
    trained = model.info["cars"]
    assert model.physics_fingerprint == physics_fingerprint(model.layer_sizes, trained)
    assert model.cars_fingerprint == cars_fingerprint(trained)
    assert model.info["trainer"] == "levenberg-marquardt"
    assert set(trained) <= {c.name for c in load_cars()}, "trained on shipped cars"


def test_every_shipped_car_lies_inside_the_training_range():
    model = shipped_model()
    for car in load_cars():
        assert car_range_problems(model, car_params(car)) == [], car.name


def test_save_and_load_give_the_same_model(tmp_path):
    model = shipped_model()
    path = tmp_path / "copy.npz"
    model.save(path)
    again = load_model(path)
    assert again.layer_sizes == model.layer_sizes
    np.testing.assert_array_equal(again.weights, model.weights)
    np.testing.assert_array_equal(again.input_min, model.input_min)
    assert again.info == json.loads(json.dumps(model.info))


def test_a_corrupt_file_is_a_clear_error(tmp_path):
    path = tmp_path / "broken.npz"
    path.write_bytes(b"PK\x03\x04 this is not a weight file" * 10)
    with pytest.raises(SurrogateFileError, match="citydrive ann train") as error:
        load_model(path)
    assert str(path) in str(error.value)
    with pytest.raises(SurrogateFileError, match="no surrogate weight file"):
        load_model(tmp_path / "missing.npz")


def _rewritten(tmp_path, **changes):
    """The shipped file with some of its arrays replaced."""
    with np.load(SHIPPED_WEIGHTS, allow_pickle=False) as data:
        arrays = {key: data[key] for key in data.files}
    meta = json.loads(str(arrays["meta"]))
    meta.update(changes.pop("meta", {}))
    arrays["meta"] = np.array(json.dumps(meta))
    arrays.update(changes)
    path = tmp_path / "changed.npz"
    np.savez(path, **arrays)
    return path


def test_a_wrong_shaped_file_is_a_clear_error(tmp_path):
    weights = shipped_model().weights
    path = _rewritten(tmp_path, weights=weights[:-3])
    with pytest.raises(SurrogateFileError, match=r"weights: expected shape .*citydrive ann train"):
        load_model(path)
    path = _rewritten(tmp_path, layer_sizes=np.array([5, 16, 2]))
    with pytest.raises(SurrogateFileError, match="inputs"):
        load_model(path)
    path = _rewritten(tmp_path, weights=np.full_like(weights, np.nan))
    with pytest.raises(SurrogateFileError, match="NaN"):
        load_model(path)


def test_a_different_physics_fingerprint_warns_naming_the_retrain_command(tmp_path):
    path = _rewritten(tmp_path, meta={"physics_fingerprint": "0" * 64})
    with pytest.warns(SurrogateFingerprintWarning, match="citydrive ann train"):
        model = load_model(path)
    assert model.physics_fingerprint == "0" * 64


def test_changed_car_files_warn(tmp_path):
    path = _rewritten(tmp_path, meta={"cars_fingerprint": "f" * 64})
    with pytest.warns(SurrogateFingerprintWarning, match=r"cars/\*\.yaml"):
        load_model(path)


def test_a_car_outside_the_training_range_warns():
    giant = dataclasses.replace(load_car("civic"), name="truck", mass=6000.0)
    with pytest.warns(CarRangeWarning, match="truck"):
        engine = AnnEngine(giant)
    assert engine.range_problems["truck"]


def test_a_shipped_copy_loads_without_warnings(tmp_path, recwarn):
    path = tmp_path / "surrogate.npz"
    shutil.copy(SHIPPED_WEIGHTS, path)
    load_model(path)
    assert not [w for w in recwarn if issubclass(w.category, SurrogateFingerprintWarning)]


def test_the_fingerprint_follows_behaviour_not_source_bytes(tmp_path, monkeypatch):
    """A comment in a car file keeps the fingerprints; a changed value or a reference engine
    that steps differently changes them."""
    import dataclasses

    from citydrive.ann.surrogate import model as surrogate_model
    from citydrive.cars.loader import cars_directory, load_car
    from citydrive.physics.reference import PhysicsEngine

    model = shipped_model()
    trained = model.info["cars"]
    before = (physics_fingerprint(model.layer_sizes, trained), cars_fingerprint(trained))
    for name in trained:
        text = (cars_directory() / f"{name}.yaml").read_text()
        (tmp_path / f"{name}.yaml").write_text("# a comment added\n" + text)
    monkeypatch.setattr(surrogate_model, "load_car", lambda n: load_car(tmp_path / f"{n}.yaml"))
    commented = (physics_fingerprint(model.layer_sizes, trained), cars_fingerprint(trained))
    assert commented == before
    heavier = lambda n: dataclasses.replace(load_car(n), mass=load_car(n).mass + 1.0)  # noqa: E731
    monkeypatch.setattr(surrogate_model, "load_car", heavier)
    assert cars_fingerprint(trained) != before[1]
    assert physics_fingerprint(model.layer_sizes, trained) != before[0]
    monkeypatch.setattr(surrogate_model, "load_car", load_car)
    original = PhysicsEngine.step
    slower = lambda self, s, c, dt: dataclasses.replace(original(self, s, c, dt), speed=0.0)  # noqa: E731
    monkeypatch.setattr(PhysicsEngine, "step", slower)
    assert physics_fingerprint(model.layer_sizes, trained) != before[0]
