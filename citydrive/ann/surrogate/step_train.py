"""Training the network engine's nets (`step_model.NET_NAMES`) from a seed: every step of
randomised drives through the reference engine (`step_data`), a balanced sample per phase,
Levenberg-Marquardt with validation early stopping, and SCG on the same samples for the
record. The same seed and settings give the same weights on the same machine and numpy.

Each net starts from Nguyen-Widrow hidden weights with its direct connections fitted by
least squares (a linear model of the step, the hidden layer silent), so a net that Ctrl-C
stops before or during its training still holds usable weights: the best so far.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass, replace

import numpy as np

from citydrive.ann.nn.lm import LevenbergMarquardtSettings, train_levenberg_marquardt
from citydrive.ann.nn.network import FeedForwardNetwork, nguyen_widrow
from citydrive.ann.nn.scg import ScaledConjugateGradientSettings, train_scaled_conjugate_gradient
from citydrive.ann.nn.training import ProgressCallback, TrainingData
from citydrive.ann.surrogate.step import CONSTANT_NAMES, FEATURE_NAMES, PHASES
from citydrive.ann.surrogate.step_data import Steps, balanced_sample, fleet, record_fleet
from citydrive.ann.surrogate.step_model import (
    NET_NAMES,
    PhaseNet,
    StepModel,
    behaviour_fingerprint,
    cars_fingerprint,
    layout,
)
from citydrive.ann.surrogate.tables import FleetTables
from citydrive.cars.spec import CarSpec

Progress = Callable[[str], None]


@dataclass(frozen=True)
class StepSettings:
    """How the network engine's nets are trained."""

    seed: int = 0
    """Seeds every random draw: fleet variants, drivers, sampling, initial weights."""
    fleet_size: int = 40
    """Cars per gearbox (the given cars and their variants) [-]."""
    steps: int = 1500
    """Steps each car is driven [-] (at 0.1 s: 150 s)."""
    samples: int = 8000
    """Training samples per net [-]."""
    validation_share: float = 0.25
    """Validation samples per training sample [-]."""
    hidden: int = 10
    """Neurons of each net's hidden layer."""
    slipping_hidden: int = 14
    """Neurons of the slipping phase's nets (the phase with the most within-step change)."""
    slipping_samples: int = 10000
    """Training samples of each slipping net [-]."""
    locked_hidden: int = 20
    """Neurons of the locked phase's net."""
    locked_samples: int = 20000
    """Training samples of the locked net [-]."""
    cruise_emphasis: float = 0.02
    """The locked net's sample is half drawn evenly and half with weight
    1 / (|acceleration| + this)^2 [g]: at a steady cruise the restoring force is weak, so a
    bias of 1e-4 g moves the speed the car settles at by about 0.1 m/s, and the steps near
    zero acceleration need a larger share than an even draw gives them."""
    epochs: int = 100
    """Maximum Levenberg-Marquardt epochs per net."""
    scg_epochs: int = 300
    """Maximum SCG epochs per net (reported beside LM, not shipped)."""
    max_fail: int = 20
    """Validation checks before early stopping."""


def net_rows(data: Steps, name: str) -> tuple[np.ndarray, np.ndarray]:
    """(sample indices, targets) of net `name`: its phase's steps; for the acceleration,
    those that did not end at rest (the standstill hold is a rule after the net); for the
    engine speed change, those that did not end locked (the clutch lock is a rule after the
    net: the net learns the slip's course, and the lock takes over where it reaches zero)."""
    phase, output = name.split("_")
    rows = data.phase == PHASES.index(phase)
    if output == "acceleration":
        rows &= ~data.censored
        return np.nonzero(rows)[0], data.targets[:, 0]
    if phase == "slipping":
        rows &= ~data.ends_locked
    return np.nonzero(rows)[0], data.targets[:, 1]


def cruise_weighted_sample(
    acceleration: np.ndarray, total: int, emphasis: float, rng: np.random.Generator
) -> np.ndarray:
    """Indices of `total` samples (all if fewer), half drawn evenly and half with weight
    1 / (|acceleration| + `emphasis`)^2 (see `StepSettings.cruise_emphasis`)."""
    weight = 1.0 / (np.abs(acceleration) + emphasis) ** 2
    chance = 0.5 * weight / weight.sum() + 0.5 / len(acceleration)
    size = min(total, len(acceleration))
    return rng.choice(len(acceleration), size=size, replace=False, p=chance / chance.sum())


def linear_start(
    network: FeedForwardNetwork, train: TrainingData, rng: np.random.Generator
) -> np.ndarray:
    """Nguyen-Widrow hidden weights, output weights 0, the direct connections and the output
    bias by least squares."""
    weights = nguyen_widrow(network, np.tile([-1.0, 1.0], (network.input_count, 1)), rng)
    layers = network.layers(weights)
    layers[-1].weights[:] = 0.0
    design = np.column_stack([train.inputs, np.ones(len(train))])
    solution, *_ = np.linalg.lstsq(design, train.targets[:, 0], rcond=None)
    network.direct_weights(weights)[0] = solution[:-1]
    layers[-1].biases[:] = solution[-1]
    return weights


def _scaled(inputs: np.ndarray, low: np.ndarray, high: np.ndarray) -> np.ndarray:
    span = np.where(high > low, high - low, 1.0)
    return np.where(high > low, 2.0 * (inputs - low) / span - 1.0, 0.0)


def train_net(
    data: Steps,
    name: str,
    s: StepSettings,
    rng: np.random.Generator,
    epoch_progress: ProgressCallback | None = None,
) -> tuple[PhaseNet, dict]:
    """Train net `name` on a balanced sample of its steps; the net and its record."""
    rows, targets = net_rows(data, name)
    phase = name.split("_")[0]
    hidden = {"slipping": s.slipping_hidden, "locked": s.locked_hidden}.get(phase, s.hidden)
    samples = {"slipping": s.slipping_samples, "locked": s.locked_samples}.get(phase, s.samples)
    total = round(samples * (1 + s.validation_share))
    if phase == "locked":
        chosen = rows[cruise_weighted_sample(targets[rows], total, s.cruise_emphasis, rng)]
    else:
        chosen = rows[balanced_sample(data.regime[rows], total, rng)]
    x, y = data.inputs[chosen], targets[chosen][:, None]
    low, high = data.inputs[rows].min(axis=0), data.inputs[rows].max(axis=0)
    scaled = _scaled(x, low, high)
    cut = round(len(chosen) / (1 + s.validation_share))
    train, validation = TrainingData(scaled[:cut], y[:cut]), TrainingData(scaled[cut:], y[cut:])
    network = FeedForwardNetwork((len(FEATURE_NAMES), hidden, 1), "linear", direct=True)
    initial = linear_start(network, train, rng)
    linear_rms = float(np.sqrt(validation.mse(network, initial)))
    lm = train_levenberg_marquardt(
        network,
        initial,
        train,
        validation,
        LevenbergMarquardtSettings(epochs=s.epochs, max_fail=s.max_fail),
        epoch_progress,
    )
    record = {
        "samples": len(train),
        "validation_samples": len(validation),
        "linear_rms": linear_rms,
        "lm_rms": float(np.sqrt(validation.mse(network, lm.weights))),
        "lm_epochs": lm.epochs,
        "lm_stop": str(lm.stop_reason),
        "lm_seconds": round(lm.seconds, 1),
    }
    if not lm.interrupted and s.scg_epochs > 0:
        scg = train_scaled_conjugate_gradient(
            network,
            initial,
            train,
            validation,
            ScaledConjugateGradientSettings(epochs=s.scg_epochs, max_fail=s.max_fail),
        )
        record |= {
            "scg_rms": float(np.sqrt(validation.mse(network, scg.weights))),
            "scg_epochs": scg.epochs,
            "scg_seconds": round(scg.seconds, 1),
        }
        interrupted = scg.interrupted
    else:
        interrupted = lm.interrupted
    net = PhaseNet(network.layer_sizes, lm.weights, low, high, float(np.mean(y[:cut])))
    return net, record | {"interrupted": interrupted}


def train_step_model(
    cars: Sequence[CarSpec],
    settings: StepSettings | None = None,
    progress: Progress | None = None,
    epoch_progress: Callable[[str], ProgressCallback] | None = None,
) -> StepModel:
    """Record drives of `cars` and their variants with both gearboxes and train the nets.

    Args:
        epoch_progress: given a net's name, the callback for its epochs.
    """
    s = settings or StepSettings()
    rng = np.random.default_rng(s.seed)
    started = time.perf_counter()
    parts, everyone = [], []
    for automatic in (False, True):
        chosen = fleet(cars, s.fleet_size, rng)
        everyone.append(FleetTables(chosen, automatic).constants.reshape(-1, len(CONSTANT_NAMES)))
        if progress:
            progress(f"driving {len(chosen)} cars, {'automatic' if automatic else 'manual'}")
        parts.append(record_fleet(chosen, automatic, s.steps, rng))
    data = Steps.concatenate(parts)
    constants = np.concatenate(everyone)
    info = {
        "settings": asdict(s),
        "cars": [c.name for c in cars],
        "trainer": "levenberg-marquardt",
        "recorded_steps": len(data),
        "data_seconds": round(time.perf_counter() - started, 1),
        "nets": {},
    }
    nets, interrupted = {}, False
    for name in NET_NAMES:
        if progress:
            progress(f"training {name}")
        if interrupted:  # the nets after a Ctrl-C keep their linear start
            net, record = train_net(data, name, replace(s, epochs=0, scg_epochs=0), rng)
        else:
            callback = epoch_progress(name) if epoch_progress else None
            net, record = train_net(data, name, s, rng, callback)
        interrupted = interrupted or record["interrupted"]
        nets[name] = net
        info["nets"][name] = record
    info["interrupted"] = interrupted
    info["seconds"] = round(time.perf_counter() - started, 1)
    names = [c.name for c in cars]
    return StepModel(
        nets=nets,
        descriptor_min=constants.min(axis=0),
        descriptor_max=constants.max(axis=0),
        physics_fingerprint=_fingerprint(nets, names),
        cars_fingerprint=cars_fingerprint(names),
        info=info,
    )


def _fingerprint(nets: dict[str, PhaseNet], names: list[str]) -> str:
    return behaviour_fingerprint(layout({n: net.layer_sizes for n, net in nets.items()}), names)
