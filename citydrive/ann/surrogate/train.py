"""Training the surrogate from a seed: data from randomised drives through the reference
engine, a balanced sample of transient steps, Levenberg-Marquardt with validation early
stopping, and the weight file's provenance.

The same seed and settings give the same weights, bit for bit, on the same machine and
numpy.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass

import numpy as np

from citydrive.ann.nn.lm import LevenbergMarquardtSettings, train_levenberg_marquardt
from citydrive.ann.nn.network import FeedForwardNetwork, nguyen_widrow
from citydrive.ann.nn.training import ProgressCallback, StopReason, TrainingData
from citydrive.ann.surrogate.data import (
    STEP,
    Transitions,
    balanced_sample,
    drive_fleet,
    fleet,
)
from citydrive.ann.surrogate.features import DESCRIPTOR_NAMES, FEATURE_NAMES, car_descriptors
from citydrive.ann.surrogate.model import SurrogateModel, cars_fingerprint, physics_fingerprint
from citydrive.cars.spec import CarSpec
from citydrive.physics.derive import car_params

Progress = Callable[[str], None]


@dataclass(frozen=True)
class SurrogateSettings:
    """How the surrogate is trained."""

    seed: int = 0
    """Seeds every random draw: fleet variants, drivers, sampling, initial weights."""
    fleet_size: int = 300
    """Cars per gearbox (the given cars and their variants) [-]."""
    steps: int = 3000
    """Steps each car is driven [-] (at 0.1 s: 300 s)."""
    samples: int = 30000
    """Training samples drawn from the transient steps [-]."""
    validation_share: float = 0.25
    """Validation samples per training sample [-]."""
    hidden: tuple[int, ...] = (16, 16)
    """Neurons of each hidden layer."""
    epochs: int = 300
    """Maximum Levenberg-Marquardt epochs."""
    max_fail: int = 30
    """Validation checks before early stopping."""
    compression: tuple[float, float] = (0.01, 2.0)
    """s of the corrections' compression, corrections = s sinh(output) [m/s], [rad/s]."""


@dataclass(frozen=True)
class TrainingOutcome:
    """A trained surrogate and how the training went."""

    model: SurrogateModel
    data_seconds: float
    """Wall time of the data generation [s]."""
    training_seconds: float
    """Wall time of Levenberg-Marquardt [s]."""
    epochs: int
    best_epoch: int
    stop_reason: StopReason
    transient_steps: int
    """Transient steps recorded, out of all steps driven."""
    driven_steps: int


def generate_data(
    cars: Sequence[CarSpec],
    settings: SurrogateSettings,
    rng: np.random.Generator,
    progress: Progress | None = None,
) -> tuple[Transitions, list[CarSpec]]:
    """Drive a fleet of `cars` and their variants with both gearboxes; returns the transient
    steps and the fleet."""
    parts, everyone = [], []
    for automatic in (False, True):
        chosen = fleet(cars, settings.fleet_size, rng)
        everyone += chosen
        parts.append(drive_fleet(chosen, automatic, settings.steps, rng, progress))
    return Transitions.concatenate(parts), everyone


def training_targets(data: Transitions, compression: np.ndarray) -> np.ndarray:
    """The network's targets: the corrections, compressed. A car that came to rest gets the
    correction nearest to none that its bounds allow."""
    corrections = data.targets.copy()
    resting = np.clip(0.0, data.rest_low, data.rest_high)
    corrections[:, 0] = np.where(data.resting, resting, corrections[:, 0])
    return np.arcsinh(corrections / compression)


def descriptor_ranges(cars: Sequence[CarSpec]) -> tuple[np.ndarray, np.ndarray]:
    """Minimum and maximum of each car descriptor over `cars`."""
    values = np.array([car_descriptors(car_params(c), STEP) for c in cars])
    return values.min(axis=0), values.max(axis=0)


def train_surrogate(
    cars: Sequence[CarSpec],
    settings: SurrogateSettings | None = None,
    progress: Progress | None = None,
    epoch_progress: ProgressCallback | None = None,
) -> TrainingOutcome:
    """Generate data from `cars` and train the surrogate's network."""
    s = settings or SurrogateSettings()
    rng = np.random.default_rng(s.seed)
    started = time.perf_counter()
    if progress:
        progress(f"driving {s.fleet_size} cars per gearbox for {s.steps} steps")
    data, everyone = generate_data(cars, s, rng, progress)
    data_seconds = time.perf_counter() - started

    compression = np.asarray(s.compression, dtype=float)
    chosen = balanced_sample(data.regime, round(s.samples * (1.0 + s.validation_share)), rng)
    inputs = data.inputs[chosen]
    targets = training_targets(data.subset(chosen), compression)
    low, high = inputs.min(axis=0), inputs.max(axis=0)
    span = np.where(high > low, high - low, 1.0)
    scaled = np.where(high > low, 2.0 * (inputs - low) / span - 1.0, 0.0)
    cut = min(s.samples, len(chosen) - 1)
    train = TrainingData(scaled[:cut], targets[:cut])
    validation = TrainingData(scaled[cut:], targets[cut:])

    network = FeedForwardNetwork((len(FEATURE_NAMES), *s.hidden, 2), "linear")
    initial = nguyen_widrow(network, np.tile([-1.0, 1.0], (network.input_count, 1)), rng)
    if progress:
        progress(
            f"{len(data)} transient steps of {2 * s.fleet_size * s.steps}; training "
            f"{network.layer_sizes} on {len(train)} samples, validating on {len(validation)}"
        )
    result = train_levenberg_marquardt(
        network,
        initial,
        train,
        validation,
        LevenbergMarquardtSettings(epochs=s.epochs, max_fail=s.max_fail),
        epoch_progress,
    )
    descriptor_min, descriptor_max = descriptor_ranges(everyone)
    best = result.history[min(result.best_epoch, len(result.history) - 1)]
    model = SurrogateModel(
        layer_sizes=network.layer_sizes,
        weights=result.weights,
        input_min=low,
        input_max=high,
        output_scale=compression,
        descriptor_names=DESCRIPTOR_NAMES,
        descriptor_min=descriptor_min,
        descriptor_max=descriptor_max,
        physics_fingerprint=physics_fingerprint(network.layer_sizes, [c.name for c in cars]),
        cars_fingerprint=cars_fingerprint([c.name for c in cars]),
        info={
            "settings": {k: list(v) if isinstance(v, tuple) else v for k, v in asdict(s).items()},
            "cars": [c.name for c in cars],
            "trainer": "levenberg-marquardt",
            "epochs": result.epochs,
            "best_epoch": result.best_epoch,
            "stop_reason": str(result.stop_reason),
            "train_mse": best.train_error,
            "validation_mse": best.validation_error,
            "transient_steps": len(data),
            "driven_steps": 2 * s.fleet_size * s.steps,
            "data_seconds": round(data_seconds, 1),
            "training_seconds": round(result.seconds, 1),
        },
    )
    return TrainingOutcome(
        model=model,
        data_seconds=data_seconds,
        training_seconds=result.seconds,
        epochs=result.epochs,
        best_epoch=result.best_epoch,
        stop_reason=result.stop_reason,
        transient_steps=len(data),
        driven_steps=2 * s.fleet_size * s.steps,
    )
