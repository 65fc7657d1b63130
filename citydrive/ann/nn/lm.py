"""Levenberg-Marquardt training as MATLAB's trainlm (Hagan & Menhaj 1994).

Each epoch, with r the residuals (outputs - targets) and J = dr/dw, try
dw = -(J^T J + mu I)^-1 J^T r; accept it when the training error falls (then mu <- mu mu_dec),
otherwise raise mu <- mu mu_inc and try again, up to mu_max. Stops as trainlm does, checked
at the start of each epoch in trainlm's order, and returns the best-validation weights.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from citydrive.ann.nn.network import FeedForwardNetwork
from citydrive.ann.nn.training import (
    BestWeights,
    EpochRecord,
    ProgressCallback,
    RunClock,
    StopReason,
    TrainingData,
    TrainingResult,
)

MU_FLOOR = 1e-20
"""trainlm never lets mu fall below this [-]."""


@dataclass(frozen=True)
class LevenbergMarquardtSettings:
    """trainlm's defaults."""

    mu: float = 1e-3
    """Initial damping [-]."""
    mu_dec: float = 0.1
    """Factor on mu after an accepted step [-]."""
    mu_inc: float = 10.0
    """Factor on mu after a rejected step [-]."""
    mu_max: float = 1e10
    """Stop when mu reaches this [-]."""
    epochs: int = 1000
    """Maximum number of epochs."""
    goal: float = 0.0
    """Stop when the training MSE is at or below this."""
    min_grad: float = 1e-7
    """Stop when the norm of the training-MSE gradient is at or below this."""
    max_fail: int = 6
    """Stop when, since the best validation error, this many epochs were worse than it."""


def _residuals_and_jacobian(
    network: FeedForwardNetwork, weights: np.ndarray, data: TrainingData
) -> tuple[np.ndarray, np.ndarray]:
    outputs = network.outputs(weights, data.inputs)
    residuals = (outputs - data.targets).ravel()
    jacobian = network.output_jacobian(weights, data.inputs).reshape(residuals.size, -1)
    return residuals, jacobian


def _damped_step(normal: np.ndarray, gradient_half: np.ndarray, mu: float) -> np.ndarray | None:
    """-(J^T J + mu I)^-1 J^T r, or None when the system is singular."""
    try:
        step = np.linalg.solve(normal + mu * np.eye(len(normal)), -gradient_half)
    except np.linalg.LinAlgError:
        return None
    return step if np.all(np.isfinite(step)) else None


def train_levenberg_marquardt(
    network: FeedForwardNetwork,
    initial_weights: np.ndarray,
    train: TrainingData,
    validation: TrainingData | None = None,
    settings: LevenbergMarquardtSettings | None = None,
    progress: ProgressCallback | None = None,
) -> TrainingResult:
    """Train `network` from `initial_weights` by Levenberg-Marquardt.

    Ctrl-C (or a KeyboardInterrupt raised by `progress`) ends training; the result is then
    marked interrupted and holds the best weights so far.
    """
    s = settings or LevenbergMarquardtSettings()
    clock = RunClock()
    weights = np.array(initial_weights, dtype=float)
    perf = train.mse(network, weights)
    vperf = None if validation is None else validation.mse(network, weights)
    best = BestWeights(weights, perf, vperf)
    mu = s.mu
    history: list[EpochRecord] = []
    accepted = True
    stop = StopReason.EPOCHS
    epoch = 0
    try:
        for epoch in range(s.epochs + 1):
            residuals, jacobian = _residuals_and_jacobian(network, weights, train)
            gradient_half = jacobian.T @ residuals
            gradient_norm = 2.0 * float(np.linalg.norm(gradient_half)) / residuals.size
            history.append(EpochRecord(epoch, perf, vperf, mu, gradient_norm, accepted))
            if progress is not None:
                progress(epoch, perf, vperf, mu)
            reason = _stop_reason(s, epoch, perf, gradient_norm, mu, best.failures, validation)
            if reason is not None:
                stop = reason
                break
            normal = jacobian.T @ jacobian
            accepted = False
            while mu <= s.mu_max:
                step = _damped_step(normal, gradient_half, mu)
                if step is not None:
                    trial = weights + step
                    trial_perf = train.mse(network, trial)
                    if trial_perf < perf:
                        weights, perf, accepted = trial, trial_perf, True
                        mu = max(mu * s.mu_dec, MU_FLOOR)
                        break
                mu *= s.mu_inc
            vperf = best.look(network, weights, perf, validation, epoch + 1)
    except KeyboardInterrupt:
        stop = StopReason.INTERRUPTED
    return best.result(history, stop, epoch, clock)


def _stop_reason(
    s: LevenbergMarquardtSettings,
    epoch: int,
    perf: float,
    gradient_norm: float,
    mu: float,
    failures: int,
    validation: TrainingData | None,
) -> StopReason | None:
    if perf <= s.goal:
        return StopReason.GOAL
    if epoch == s.epochs:
        return StopReason.EPOCHS
    if gradient_norm <= s.min_grad:
        return StopReason.MIN_GRADIENT
    if mu >= s.mu_max:
        return StopReason.MAX_MU
    if validation is not None and failures >= s.max_fail:
        return StopReason.VALIDATION
    return None
