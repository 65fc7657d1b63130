"""Scaled Conjugate Gradient training (Møller 1993), as MATLAB's trainscg.

The objective E is the training MSE and r = -E'(w). One iteration, in Møller's step order:
  2. if the last step succeeded: sigma_k = sigma/|p|, s = (E'(w + sigma_k p) - E'(w))/sigma_k,
     delta = p^T s;
  3. scale: delta += (lambda - lambda_bar)|p|^2;
  4. if delta <= 0 make the Hessian estimate positive definite:
     lambda_bar = 2(lambda - delta/|p|^2), delta = -delta + lambda|p|^2, lambda = lambda_bar;
  5. mu = p^T r, alpha = mu/delta;
  6. comparison parameter Delta = 2 delta (E(w) - E(w + alpha p))/mu^2;
  7. if Delta >= 0 accept: w += alpha p, lambda_bar = 0; new direction p = r (every P-th
     iteration, P the number of weights) or p = r + beta p with
     beta = (|r_new|^2 - r_new^T r)/mu; if Delta >= 0.75, lambda /= 4.
     Otherwise lambda_bar = lambda and the step is rejected;
  8. if Delta < 0.25: lambda += delta (1 - Delta)/|p|^2 (p of this iteration).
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


@dataclass(frozen=True)
class ScaledConjugateGradientSettings:
    """trainscg's defaults."""

    sigma: float = 5e-5
    """Step for the finite-difference curvature estimate, per |p| [-]."""
    lambda_: float = 5e-7
    """Initial scale of the Hessian regularisation [-]."""
    epochs: int = 1000
    """Maximum number of epochs (iterations)."""
    goal: float = 0.0
    """Stop when the training MSE is at or below this."""
    min_grad: float = 1e-6
    """Stop when the norm of the training-MSE gradient is at or below this."""
    max_fail: int = 6
    """Stop when, since the best validation error, this many epochs were worse than it."""


class _Objective:
    """Training MSE and its gradient."""

    def __init__(self, network: FeedForwardNetwork, data: TrainingData):
        self.network, self.data = network, data
        self.count = data.targets.size

    def error(self, weights: np.ndarray) -> float:
        return self.data.mse(self.network, weights)

    def gradient(self, weights: np.ndarray) -> np.ndarray:
        _, gradient = self.network.sse_gradient(weights, self.data.inputs, self.data.targets)
        return gradient / self.count


def train_scaled_conjugate_gradient(
    network: FeedForwardNetwork,
    initial_weights: np.ndarray,
    train: TrainingData,
    validation: TrainingData | None = None,
    settings: ScaledConjugateGradientSettings | None = None,
    progress: ProgressCallback | None = None,
) -> TrainingResult:
    """Train `network` from `initial_weights` by Scaled Conjugate Gradient.

    Ctrl-C (or a KeyboardInterrupt raised by `progress`) ends training; the result is then
    marked interrupted and holds the best weights so far.
    """
    s = settings or ScaledConjugateGradientSettings()
    clock = RunClock()
    objective = _Objective(network, train)
    restart_every = network.parameter_count
    weights = np.array(initial_weights, dtype=float)
    perf = objective.error(weights)
    vperf = None if validation is None else validation.mse(network, weights)
    best = BestWeights(weights, perf, vperf)
    steepest = -objective.gradient(weights)  # r
    direction = steepest.copy()  # p
    lam, lam_bar = s.lambda_, 0.0
    success, accepted = True, True
    delta = 0.0
    history: list[EpochRecord] = []
    stop = StopReason.EPOCHS
    epoch = 0
    try:
        for epoch in range(s.epochs + 1):
            gradient_norm = float(np.linalg.norm(steepest))
            history.append(EpochRecord(epoch, perf, vperf, lam, gradient_norm, accepted))
            if progress is not None:
                progress(epoch, perf, vperf, lam)
            reason = _stop_reason(s, epoch, perf, gradient_norm, best.failures, validation)
            if reason is not None:
                stop = reason
                break
            p_squared = float(direction @ direction)
            if p_squared == 0.0:
                stop = StopReason.MIN_GRADIENT
                break
            if success:
                sigma_k = s.sigma / np.sqrt(p_squared)
                probe = objective.gradient(weights + sigma_k * direction)
                delta = float(direction @ (probe + steepest)) / sigma_k
            delta += (lam - lam_bar) * p_squared
            if delta <= 0.0:
                lam_bar = 2.0 * (lam - delta / p_squared)
                delta = -delta + lam * p_squared
                lam = lam_bar
            mu = float(direction @ steepest)
            alpha = mu / delta
            trial = weights + alpha * direction
            trial_perf = objective.error(trial)
            comparison = 2.0 * delta * (perf - trial_perf) / mu**2
            if not np.isfinite(comparison):
                comparison = -1.0  # an overflowing step counts as a failed one
            accepted = comparison >= 0.0
            if accepted:
                weights, perf = trial, trial_perf
                new_steepest = -objective.gradient(weights)
                if (epoch + 1) % restart_every == 0:
                    direction = new_steepest.copy()
                else:
                    beta = float(new_steepest @ new_steepest - new_steepest @ steepest) / mu
                    direction = new_steepest + beta * direction
                steepest = new_steepest
                lam_bar = 0.0
                success = True
                if comparison >= 0.75:
                    lam *= 0.25
            else:
                lam_bar = lam
                success = False
            if comparison < 0.25:
                lam += delta * (1.0 - comparison) / p_squared
            vperf = best.look(network, weights, perf, validation, epoch + 1)
    except KeyboardInterrupt:
        stop = StopReason.INTERRUPTED
    return best.result(history, stop, epoch, clock)


def _stop_reason(
    s: ScaledConjugateGradientSettings,
    epoch: int,
    perf: float,
    gradient_norm: float,
    failures: int,
    validation: TrainingData | None,
) -> StopReason | None:
    if perf <= s.goal:
        return StopReason.GOAL
    if epoch == s.epochs:
        return StopReason.EPOCHS
    if gradient_norm <= s.min_grad:
        return StopReason.MIN_GRADIENT
    if validation is not None and failures >= s.max_fail:
        return StopReason.VALIDATION
    return None
