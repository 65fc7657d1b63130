"""`SurrogateModel`: the surrogate's trained network with its scaling and provenance, and its
weight file (`.npz`, no pickles).

The file carries fingerprints of what the network was trained from, taken from behaviour,
not from source bytes: what the reference engine does from fixed probe states
(`PROBES`) with each car trained on, the feature layout and the network's layout; and the
values of the cars trained on. A refactor of the physics that keeps its behaviour, a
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
from citydrive.ann.surrogate.features import FEATURE_NAMES, OUTPUT_NAMES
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
SHIPPED_WEIGHTS = Path(__file__).resolve().parent / "weights" / "surrogate.npz"
"""The weight file that ships with citydrive."""
FORMAT_VERSION = 1
"""Version of the weight file layout."""
RETRAIN_HINT = "retrain with `citydrive ann train`"


class SurrogateFileError(ValueError):
    """A surrogate weight file is missing, unreadable, or does not fit this network."""


class SurrogateFingerprintWarning(UserWarning):
    """The weight file was trained from other physics or car files than these."""


class CarRangeWarning(UserWarning):
    """A car lies outside what the surrogate was trained on."""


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


def physics_fingerprint(
    layer_sizes: tuple[int, ...], car_names: Sequence[str] | None = None
) -> str:
    """`behaviour_fingerprint` with the feature and output names and the network's layout."""
    layout = {"features": FEATURE_NAMES, "outputs": OUTPUT_NAMES, "layers": list(layer_sizes)}
    return behaviour_fingerprint(layout, car_names)


def behaviour_fingerprint(layout: dict, car_names: Sequence[str] | None = None) -> str:
    """sha256 over what the reference engine does: the state one `PROBE_STEP` after each of
    `PROBES`, for each car of `car_names` (default: the shipped cars), to `PROBE_DIGITS`
    significant digits; with a network's `layout` (JSON-able: its inputs, outputs, sizes)."""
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
class SurrogateModel:
    """A trained surrogate network and everything needed to use and judge it."""

    layer_sizes: tuple[int, ...]
    weights: np.ndarray
    """Flat weights of `FeedForwardNetwork(layer_sizes, "linear")`."""
    input_min: np.ndarray
    input_max: np.ndarray
    """Range of each input in the training data; mapped onto [-1, 1] [input units]."""
    output_scale: np.ndarray
    """s of the corrections' compression: a network output z is the correction s sinh(z) to
    the estimate's drive_dv [m/s] and slip_change [rad/s], so the network learns small
    corrections as finely as large ones."""
    descriptor_names: tuple[str, ...]
    descriptor_min: np.ndarray
    descriptor_max: np.ndarray
    """Range of each car descriptor over the training fleet (see `car_descriptors`)."""
    physics_fingerprint: str
    cars_fingerprint: str
    info: dict = field(default_factory=dict)
    """How it was trained: seed, epochs, samples, training time [s], errors."""

    def __post_init__(self) -> None:
        sizes = tuple(int(n) for n in self.layer_sizes)
        object.__setattr__(self, "layer_sizes", sizes)
        if sizes[0] != len(FEATURE_NAMES) or sizes[-1] != len(OUTPUT_NAMES):
            raise SurrogateFileError(
                f"network layout {sizes}: expected {len(FEATURE_NAMES)} inputs and "
                f"{len(OUTPUT_NAMES)} outputs; {RETRAIN_HINT}"
            )
        network = self.network
        shapes = {
            "weights": (np.shape(self.weights), (network.parameter_count,)),
            "input_min": (np.shape(self.input_min), (sizes[0],)),
            "input_max": (np.shape(self.input_max), (sizes[0],)),
            "output_scale": (np.shape(self.output_scale), (sizes[-1],)),
            "descriptor_min": (np.shape(self.descriptor_min), (len(self.descriptor_names),)),
            "descriptor_max": (np.shape(self.descriptor_max), (len(self.descriptor_names),)),
        }
        for name, (got, wanted) in shapes.items():
            if got != wanted:
                raise SurrogateFileError(
                    f"{name}: expected shape {wanted} for layout {sizes}, got {got}; {RETRAIN_HINT}"
                )
        for name in ("weights", "input_min", "input_max", "output_scale"):
            if not np.all(np.isfinite(getattr(self, name))):
                raise SurrogateFileError(f"{name}: holds NaN or infinite values; {RETRAIN_HINT}")

    @property
    def network(self) -> FeedForwardNetwork:
        """The network the weights belong to."""
        return FeedForwardNetwork(self.layer_sizes, "linear")

    def scale_inputs(self, inputs: np.ndarray) -> np.ndarray:
        """Physical inputs (samples, features) -> the network's [-1, 1] inputs."""
        gain, offset = self.input_affine()
        return np.asarray(inputs, dtype=float) * gain + offset

    def input_affine(self) -> tuple[np.ndarray, np.ndarray]:
        """(gain, offset) with scaled input = gain x input + offset; constant inputs map to 0."""
        span = self.input_max - self.input_min
        varying = span > 0.0
        gain = np.where(varying, 2.0 / np.where(varying, span, 1.0), 0.0)
        offset = np.where(varying, -1.0 - self.input_min * gain, 0.0)
        return gain, offset

    def corrections(self, inputs: np.ndarray) -> np.ndarray:
        """Corrections to drive_dv [m/s] and slip_change [rad/s] for physical inputs
        (samples, features)."""
        scaled = self.scale_inputs(np.atleast_2d(inputs))
        return self.output_scale * np.sinh(self.network.outputs(self.weights, scaled))

    def save(self, path: Path) -> None:
        """Write the weight file (`.npz`)."""
        meta = {
            "format_version": FORMAT_VERSION,
            "feature_names": list(FEATURE_NAMES),
            "output_names": list(OUTPUT_NAMES),
            "descriptor_names": list(self.descriptor_names),
            "physics_fingerprint": self.physics_fingerprint,
            "cars_fingerprint": self.cars_fingerprint,
            "info": self.info,
        }
        path.parent.mkdir(parents=True, exist_ok=True)
        with path.open("wb") as out:
            np.savez_compressed(
                out,
                meta=np.array(json.dumps(meta, sort_keys=True)),
                layer_sizes=np.array(self.layer_sizes, dtype=np.int64),
                weights=np.asarray(self.weights, dtype=float),
                input_min=np.asarray(self.input_min, dtype=float),
                input_max=np.asarray(self.input_max, dtype=float),
                output_scale=np.asarray(self.output_scale, dtype=float),
                descriptor_min=np.asarray(self.descriptor_min, dtype=float),
                descriptor_max=np.asarray(self.descriptor_max, dtype=float),
            )


def load_model(path: Path, check_fingerprint: bool = True) -> SurrogateModel:
    """Read a weight file.

    Raises:
        SurrogateFileError: the file is missing, not a weight file, or does not fit.

    Warns:
        SurrogateFingerprintWarning: it was trained from other physics or car files.
    """
    path = Path(path)
    if not path.is_file():
        raise SurrogateFileError(f"{path}: no surrogate weight file there; {RETRAIN_HINT}")
    try:
        with np.load(path, allow_pickle=False) as data:
            arrays = {key: data[key] for key in data.files}
        meta = json.loads(str(arrays["meta"]))
        if meta.get("format_version") != FORMAT_VERSION:
            raise SurrogateFileError(
                f"{path}: weight file format {meta.get('format_version')!r}, expected "
                f"{FORMAT_VERSION}; {RETRAIN_HINT}"
            )
        if (
            tuple(meta["feature_names"]) != FEATURE_NAMES
            or tuple(meta["output_names"]) != OUTPUT_NAMES
        ):
            raise SurrogateFileError(
                f"{path}: made for other network inputs or outputs; {RETRAIN_HINT}"
            )
        model = SurrogateModel(
            layer_sizes=tuple(int(n) for n in arrays["layer_sizes"]),
            weights=arrays["weights"],
            input_min=arrays["input_min"],
            input_max=arrays["input_max"],
            output_scale=arrays["output_scale"],
            descriptor_names=tuple(meta["descriptor_names"]),
            descriptor_min=arrays["descriptor_min"],
            descriptor_max=arrays["descriptor_max"],
            physics_fingerprint=str(meta["physics_fingerprint"]),
            cars_fingerprint=str(meta["cars_fingerprint"]),
            info=dict(meta.get("info", {})),
        )
    except SurrogateFileError as error:
        if str(path) in str(error):
            raise
        raise SurrogateFileError(f"{path}: {error}") from None
    except (OSError, ValueError, KeyError, TypeError, zipfile.BadZipFile, EOFError) as error:
        raise SurrogateFileError(
            f"{path}: not a readable surrogate weight file ({type(error).__name__}: {error}); "
            f"{RETRAIN_HINT}"
        ) from None
    if check_fingerprint:
        check_fingerprints(model, path)
    return model


def check_fingerprints(model: SurrogateModel, path: Path | str = "weights") -> list[str]:
    """Warn (and return the messages) where `model` came from other physics or car files."""
    messages = []
    trained = model.info.get("cars")
    missing = [name for name in trained or () if name not in car_list()]
    if missing:
        names = ", ".join(missing)
        message = (
            f"{path}: the surrogate was trained on cars that are gone ({names}): {RETRAIN_HINT}"
        )
        warnings.warn(message, SurrogateFingerprintWarning, stacklevel=3)
        return [message]
    if model.physics_fingerprint != physics_fingerprint(model.layer_sizes, trained):
        messages.append(
            f"{path}: the surrogate was trained on a different version of the physics "
            "(citydrive/physics sources or the feature code changed since); its results may "
            f"be off: {RETRAIN_HINT}"
        )
    if model.cars_fingerprint != cars_fingerprint(trained):
        messages.append(
            f"{path}: the values of the cars it was trained on (cars/*.yaml) changed since; "
            "edited cars are served through their parameters, but check them with "
            f"`citydrive ann check` or {RETRAIN_HINT}"
        )
    for message in messages:
        warnings.warn(message, SurrogateFingerprintWarning, stacklevel=3)
    return messages


@cache
def shipped_model() -> SurrogateModel:
    """The weight file that ships with citydrive, read once."""
    return load_model(SHIPPED_WEIGHTS)
