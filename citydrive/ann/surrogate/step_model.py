"""`StepModel`: the networks of the network engine (`step_engine`), one per phase of the step
and output, with their input ranges, their outputs' training means (for the ablation), the
car descriptors' training ranges, and the fingerprints of what they were trained from; its
weight file (`.npz`, no pickles).

The fingerprints are taken from behaviour, not from source bytes: what the reference engine
does from fixed probe states (`PROBES`) with each car trained on, with the networks' layout;
and the values of the cars trained on. A refactor of the physics that keeps its behaviour, a
comment, or a new car keeps the weights valid; changed behaviour or an edited training car
gives a warning naming `citydrive ann train`. An unreadable, incomplete or wrong-shaped file
is an error.
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
import warnings
import zipfile
from collections.abc import Sequence
from dataclasses import dataclass, field
from functools import cache
from pathlib import Path

import numpy as np

from citydrive.ann.nn.network import FeedForwardNetwork
from citydrive.ann.surrogate.step import CONSTANT_NAMES, FEATURE_NAMES, PHASES
from citydrive.cars.loader import car_names as car_list
from citydrive.cars.loader import load_car
from citydrive.cars.spec import NOT_PHYSICS, CarSpec
from citydrive.physics.reference import PhysicsEngine
from citydrive.physics.types import Controls, VehicleState

PROBES = (
    # speed [m/s], gear, engine speed [rad/s], throttle, brake, clutch, steer, running
    (0.0, 1, 80.0, 0.0, 0.0, 1.0, 0.0, True),
    (0.0, 1, 150.0, 0.4, 0.0, 0.5, 0.0, True),
    (3.0, 1, 200.0, 1.0, 0.0, 0.0, 0.0, True),
    (8.0, 2, 300.0, 0.6, 0.0, 0.0, 0.2, True),
    (14.0, 3, 350.0, 1.0, 0.0, 0.0, 0.0, True),
    (14.0, 3, 350.0, 0.0, 0.5, 0.0, 0.0, True),
    (14.0, 3, 350.0, 0.0, 0.0, 1.0, -0.3, True),
    (22.0, 4, 450.0, 0.3, 0.0, 0.0, 0.05, True),
    (30.0, 5, 500.0, 1.0, 0.0, 0.0, 0.0, True),
    (30.0, 5, 500.0, 0.0, 1.0, 0.0, 0.0, True),
    (5.0, 0, 80.0, 0.0, 0.0, 0.0, 0.0, True),
    (2.0, 2, 60.0, 0.2, 0.0, 0.0, 0.0, True),
    (10.0, 3, 0.0, 0.0, 0.0, 0.0, 0.0, False),
    (1.0, -1, 120.0, 0.3, 0.0, 0.0, 0.4, True),
)
"""States and controls the reference engine is stepped from for the fingerprint (one 0.1 s
step each): standing, moving off, every gear, braking, coasting, turning, stalled, reverse."""
PROBE_STEP = 0.1
"""[s]"""
PROBE_DIGITS = 9
"""Significant digits of the probed results that count."""
NET_NAMES: tuple[str, ...] = (
    "locked_acceleration",
    "open_acceleration",
    "open_engine",
    "slipping_acceleration",
    "slipping_engine",
)
"""The networks, `<phase>_<output>`: acceleration per g [-], engine speed change [rad/s]
(a locked clutch's engine follows the driveline)."""
STEP_WEIGHTS = Path(__file__).resolve().parent / "weights" / "step.npz"
"""The network engine's weight file that ships with citydrive."""
FORMAT_VERSION = 2
"""Version of the weight file layout."""
RETRAIN_HINT = "retrain with `citydrive ann train`"


class SurrogateFileError(ValueError):
    """A weight file of the network engine is missing, unreadable, or does not fit its nets."""


class SurrogateFingerprintWarning(UserWarning):
    """The weight file was trained from other physics or car files than these."""


class CarRangeWarning(UserWarning):
    """A car lies outside the cars the network engine was trained on."""


def _digest(chunks) -> str:
    sha = hashlib.sha256()
    for name, data in chunks:
        sha.update(name.encode() + b"\0" + hashlib.sha256(data).digest())
    return sha.hexdigest()


def _trained(car_names: Sequence[str] | None) -> list[CarSpec]:
    names = car_names if car_names is not None else car_list()
    return [load_car(name) for name in sorted(names)]


def _rounded(value: float) -> str:
    return f"{value:.{PROBE_DIGITS}g}"


def behaviour_fingerprint(layout: dict, car_names: Sequence[str] | None = None) -> str:
    """sha256 over what the reference engine does: the state one `PROBE_STEP` after each of
    `PROBES`, for each car of `car_names` (default: the shipped cars), to `PROBE_DIGITS`
    significant digits; with the networks' `layout` (JSON-able: inputs, phases, sizes)."""
    chunks = []
    for car in _trained(car_names):
        engine = PhysicsEngine(car)
        for speed, gear, omega, throttle, brake, clutch, steer, running in PROBES:
            state = VehicleState(speed=speed, gear=gear, engine_speed=omega, engine_running=running)
            controls = Controls(throttle=throttle, brake=brake, clutch=clutch, steer=steer)
            after = engine.step(state, controls, PROBE_STEP)
            values = dataclasses.astuple(after)
            chunks.append((car.name, " ".join(_rounded(float(v)) for v in values).encode()))
    chunks.append(("layout", json.dumps(layout, sort_keys=True).encode()))
    return _digest(chunks)


def cars_fingerprint(car_names: Sequence[str] | None = None) -> str:
    """sha256 over the values that move the car (not the file bytes: comments, sources and
    the driver's view do not count) of the cars of `car_names` (default: the shipped cars)."""
    chunks = []
    for car in _trained(car_names):
        values = {k: v for k, v in dataclasses.asdict(car).items() if k not in NOT_PHYSICS}
        chunks.append((car.name, json.dumps(values, sort_keys=True, default=str).encode()))
    return _digest(chunks)


@dataclass(frozen=True)
class PhaseNet:
    """One trained network: `FeedForwardNetwork(layer_sizes, "linear", direct=True)`."""

    layer_sizes: tuple[int, ...]
    weights: np.ndarray
    input_min: np.ndarray
    input_max: np.ndarray
    """Range of each input (`step.FEATURE_NAMES`) in the training data; mapped onto [-1, 1]."""
    output_mean: float
    """Mean of the target over the training data (the ablation's constant output)."""

    def __post_init__(self) -> None:
        sizes = tuple(int(n) for n in self.layer_sizes)
        object.__setattr__(self, "layer_sizes", sizes)
        if sizes[0] != len(FEATURE_NAMES) or sizes[-1] != 1:
            raise SurrogateFileError(
                f"network layout {sizes}: expected {len(FEATURE_NAMES)} inputs and 1 output; "
                f"{RETRAIN_HINT}"
            )
        if np.shape(self.weights) != (self.network.parameter_count,):
            raise SurrogateFileError(f"weights: wrong shape for layout {sizes}; {RETRAIN_HINT}")
        for name in ("weights", "input_min", "input_max"):
            values = getattr(self, name)
            if not np.all(np.isfinite(values)):
                raise SurrogateFileError(f"{name}: holds NaN or infinite values; {RETRAIN_HINT}")

    @property
    def network(self) -> FeedForwardNetwork:
        """The network the weights belong to."""
        return FeedForwardNetwork(self.layer_sizes, "linear", direct=True)

    def input_affine(self) -> tuple[np.ndarray, np.ndarray]:
        """(gain, offset) with scaled input = gain x input + offset; constant inputs map to 0."""
        span = self.input_max - self.input_min
        varying = span > 0.0
        gain = np.where(varying, 2.0 / np.where(varying, span, 1.0), 0.0)
        offset = np.where(varying, -1.0 - self.input_min * gain, 0.0)
        return gain, offset

    def outputs(self, inputs: np.ndarray) -> np.ndarray:
        """The output (samples,) for physical inputs (samples, `FEATURE_NAMES`)."""
        gain, offset = self.input_affine()
        scaled = np.atleast_2d(inputs) * gain + offset
        return self.network.outputs(self.weights, scaled)[:, 0]


@dataclass(frozen=True)
class StepModel:
    """The network engine's trained networks and everything needed to use and judge them."""

    nets: dict[str, PhaseNet]
    descriptor_min: np.ndarray
    descriptor_max: np.ndarray
    """Range of each car constant (`step.CONSTANT_NAMES`) over the training fleet."""
    physics_fingerprint: str
    cars_fingerprint: str
    info: dict = field(default_factory=dict)
    """How it was trained: seed, settings, epochs, errors, times [s]."""

    def __post_init__(self) -> None:
        if tuple(self.nets) != NET_NAMES:
            raise SurrogateFileError(f"networks {tuple(self.nets)}: expected {NET_NAMES}")
        if np.shape(self.descriptor_min) != (len(CONSTANT_NAMES),):
            raise SurrogateFileError(f"descriptor ranges: wrong shape; {RETRAIN_HINT}")

    def layout(self) -> dict:
        """What the fingerprint records of the networks."""
        return layout({name: net.layer_sizes for name, net in self.nets.items()})

    def save(self, path: Path) -> None:
        """Write the weight file (`.npz`)."""
        meta = {
            "format_version": FORMAT_VERSION,
            "feature_names": list(FEATURE_NAMES),
            "net_names": list(NET_NAMES),
            "output_means": {name: net.output_mean for name, net in self.nets.items()},
            "physics_fingerprint": self.physics_fingerprint,
            "cars_fingerprint": self.cars_fingerprint,
            "info": self.info,
        }
        arrays = {"meta": np.array(json.dumps(meta, sort_keys=True))}
        for name, net in self.nets.items():
            arrays[f"{name}.layer_sizes"] = np.array(net.layer_sizes, dtype=np.int64)
            arrays[f"{name}.weights"] = np.asarray(net.weights, dtype=float)
            arrays[f"{name}.input_min"] = np.asarray(net.input_min, dtype=float)
            arrays[f"{name}.input_max"] = np.asarray(net.input_max, dtype=float)
        arrays["descriptor_min"] = np.asarray(self.descriptor_min, dtype=float)
        arrays["descriptor_max"] = np.asarray(self.descriptor_max, dtype=float)
        path.parent.mkdir(parents=True, exist_ok=True)
        with path.open("wb") as out:
            np.savez_compressed(out, **arrays)


def layout(sizes: dict[str, tuple[int, ...]]) -> dict:
    """The networks' inputs, phases and sizes, as the fingerprint records them."""
    return {
        "features": FEATURE_NAMES,
        "phases": PHASES,
        "nets": {n: list(s) for n, s in sizes.items()},
    }


def load_step_model(path: Path, check_fingerprint: bool = True) -> StepModel:
    """Read a weight file.

    Raises:
        SurrogateFileError: the file is missing, not a weight file, or does not fit.

    Warns:
        SurrogateFingerprintWarning: it was trained from other physics or car files.
    """
    path = Path(path)
    if not path.is_file():
        raise SurrogateFileError(f"{path}: no network engine weight file there; {RETRAIN_HINT}")
    try:
        with np.load(path, allow_pickle=False) as data:
            arrays = {key: data[key] for key in data.files}
        meta = json.loads(str(arrays["meta"]))
        if meta.get("format_version") != FORMAT_VERSION:
            raise SurrogateFileError(
                f"weight file format {meta.get('format_version')!r}, expected {FORMAT_VERSION}; "
                f"{RETRAIN_HINT}"
            )
        if tuple(meta["feature_names"]) != FEATURE_NAMES:
            raise SurrogateFileError(f"made for other network inputs; {RETRAIN_HINT}")
        nets = {
            name: PhaseNet(
                layer_sizes=tuple(int(n) for n in arrays[f"{name}.layer_sizes"]),
                weights=arrays[f"{name}.weights"],
                input_min=arrays[f"{name}.input_min"],
                input_max=arrays[f"{name}.input_max"],
                output_mean=float(meta["output_means"][name]),
            )
            for name in meta["net_names"]
        }
        model = StepModel(
            nets=nets,
            descriptor_min=arrays["descriptor_min"],
            descriptor_max=arrays["descriptor_max"],
            physics_fingerprint=str(meta["physics_fingerprint"]),
            cars_fingerprint=str(meta["cars_fingerprint"]),
            info=dict(meta.get("info", {})),
        )
    except SurrogateFileError as error:
        raise SurrogateFileError(f"{path}: {error}") from None
    except (OSError, ValueError, KeyError, TypeError, zipfile.BadZipFile, EOFError) as error:
        raise SurrogateFileError(
            f"{path}: not a readable weight file ({type(error).__name__}: {error}); {RETRAIN_HINT}"
        ) from None
    if check_fingerprint:
        check_step_fingerprints(model, path)
    return model


def check_step_fingerprints(model: StepModel, path: Path | str = "weights") -> list[str]:
    """Warn (and return the messages) where `model` came from other physics or car files."""
    trained = model.info.get("cars")
    messages = []
    if model.physics_fingerprint != behaviour_fingerprint(model.layout(), trained):
        messages.append(
            f"{path}: the network engine was trained on a different version of the physics "
            f"or of its inputs; its results may be off: {RETRAIN_HINT}"
        )
    if model.cars_fingerprint != cars_fingerprint(trained):
        messages.append(
            f"{path}: the values of the cars it was trained on (cars/*.yaml) changed since; "
            f"check them with `citydrive ann check` or {RETRAIN_HINT}"
        )
    for message in messages:
        warnings.warn(message, SurrogateFingerprintWarning, stacklevel=3)
    return messages


@cache
def shipped_step_model() -> StepModel:
    """The network engine's weight file that ships with citydrive, read once."""
    return load_step_model(STEP_WEIGHTS)
