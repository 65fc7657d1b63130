"""What the trainers share: data, the result, the epoch record and validation early stopping.

Errors are MATLAB's default performance, the mean squared error over all samples and outputs
of a set, in the units the net is trained in (for the paper: scaled speed).
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass
from enum import StrEnum

import numpy as np

from citydrive.ann.nn.network import FeedForwardNetwork

ProgressCallback = Callable[[int, float, float | None, float], None]
"""Called once per epoch with (epoch, training MSE, validation MSE or None, mu or lambda).
Raising KeyboardInterrupt from it stops training like Ctrl-C does."""


class StopReason(StrEnum):
    """Why training ended."""

    EPOCHS = "maximum epochs reached"
    GOAL = "performance goal met"
    MIN_GRADIENT = "minimum gradient reached"
    MAX_MU = "maximum mu reached"
    VALIDATION = "validation stop"
    INTERRUPTED = "interrupted"


@dataclass(frozen=True)
class TrainingData:
    """Inputs (samples, inputs) and targets (samples, outputs) in the net's units."""

    inputs: np.ndarray
    targets: np.ndarray

    def __post_init__(self) -> None:
        inputs = np.atleast_2d(np.asarray(self.inputs, dtype=float))
        targets = np.asarray(self.targets, dtype=float).reshape(len(inputs), -1)
        object.__setattr__(self, "inputs", inputs)
        object.__setattr__(self, "targets", targets)

    def __len__(self) -> int:
        return len(self.inputs)

    def mse(self, network: FeedForwardNetwork, weights: np.ndarray) -> float:
        """Mean squared error of the net on this set."""
        return network.sse(weights, self.inputs, self.targets) / self.targets.size


@dataclass(frozen=True)
class EpochRecord:
    """The state at the start of one epoch (epoch 0: the initial weights)."""

    epoch: int
    train_error: float
    """Training MSE of the current weights."""
    validation_error: float | None
    """Validation MSE of the current weights, None without a validation set."""
    step_parameter: float
    """mu (LM) or lambda (SCG) the next step starts from."""
    gradient_norm: float
    """Norm of the gradient of the training MSE."""
    step_accepted: bool
    """Whether the step that led here was accepted (epoch 0: True)."""


@dataclass(frozen=True)
class TrainingResult:
    """The outcome of one training run."""

    weights: np.ndarray
    """Best weights: lowest validation error, or lowest training error without validation."""
    history: tuple[EpochRecord, ...]
    stop_reason: StopReason
    epochs: int
    """Epochs (steps) run."""
    seconds: float
    """Wall time of the run [s]."""
    best_epoch: int
    """Epoch whose weights were returned."""

    @property
    def interrupted(self) -> bool:
        """True when Ctrl-C or the progress callback stopped training."""
        return self.stop_reason is StopReason.INTERRUPTED


class BestWeights:
    """Keeps the best weights so far and counts validation failures, as MATLAB's trainers.

    With a validation set the best weights are those of lowest validation error, and a
    failure is an epoch whose validation error is above the best; without one, the best
    weights are those of lowest training error.
    """

    def __init__(self, weights: np.ndarray, train_error: float, validation_error: float | None):
        self.weights = weights.copy()
        self.train_error = train_error
        self.validation_error = validation_error
        self.epoch = 0
        self.failures = 0

    def update(
        self, weights: np.ndarray, train_error: float, validation_error: float | None, epoch: int
    ) -> None:
        """Look at the weights after epoch `epoch`'s step."""
        if validation_error is None:
            better = train_error < self.train_error
        else:
            better = validation_error < self.validation_error
            if validation_error > self.validation_error:
                self.failures += 1
        if better:
            self.weights = weights.copy()
            self.train_error = train_error
            self.validation_error = validation_error
            self.epoch = epoch
            self.failures = 0

    def look(
        self,
        network: FeedForwardNetwork,
        weights: np.ndarray,
        train_error: float,
        validation: TrainingData | None,
        epoch: int,
    ) -> float | None:
        """`update` with the validation error of `weights` on `validation` (if any); returns
        that error."""
        validation_error = None if validation is None else validation.mse(network, weights)
        self.update(weights, train_error, validation_error, epoch)
        return validation_error

    def result(
        self, history: list[EpochRecord], stop: StopReason, epochs: int, clock: RunClock
    ) -> TrainingResult:
        """The run's outcome with the best weights kept."""
        return TrainingResult(
            weights=self.weights,
            history=tuple(history),
            stop_reason=stop,
            epochs=epochs,
            seconds=clock.seconds(),
            best_epoch=self.epoch,
        )


class RunClock:
    """Wall time since construction [s]."""

    def __init__(self) -> None:
        self.start = time.perf_counter()

    def seconds(self) -> float:
        """Seconds since the clock was made."""
        return time.perf_counter() - self.start
