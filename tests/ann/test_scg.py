"""Scaled Conjugate Gradient: monotone accepted steps, convergence, early stopping, Ctrl-C."""

from __future__ import annotations

from itertools import pairwise

import numpy as np
import pytest
from conftest import initial_weights, smooth_problem, teacher_problem

from citydrive.ann.nn.network import FeedForwardNetwork
from citydrive.ann.nn.scg import ScaledConjugateGradientSettings, train_scaled_conjugate_gradient
from citydrive.ann.nn.training import StopReason, TrainingData


@pytest.mark.parametrize("activation", ["logsig", "linear"])
def test_accepted_steps_never_raise_the_training_error(activation):
    network = FeedForwardNetwork((2, 6, 1), activation)
    data = smooth_problem(seed=8)
    if activation == "logsig":
        data = TrainingData(data.inputs, 0.5 + 0.4 * data.targets)
    result = train_scaled_conjugate_gradient(
        network,
        initial_weights(network, seed=2),
        data,
        settings=ScaledConjugateGradientSettings(epochs=400),
    )
    history = result.history
    for before, after in pairwise(history):
        if after.step_accepted:
            assert after.train_error <= before.train_error
        else:
            assert after.train_error == before.train_error  # a rejected step keeps the weights
    assert history[-1].train_error < 0.05 * history[0].train_error


def test_fits_a_realisable_target_closely():
    network = FeedForwardNetwork((2, 3, 1), "linear")
    data, _ = teacher_problem(network)
    start = initial_weights(network, seed=2)
    result = train_scaled_conjugate_gradient(
        network, start, data, settings=ScaledConjugateGradientSettings(epochs=3000)
    )
    assert result.stop_reason is StopReason.MIN_GRADIENT
    assert data.mse(network, result.weights) < 1e-5 * data.mse(network, start)


def test_lambda_grows_after_a_rejected_step():
    network = FeedForwardNetwork((2, 6, 1), "linear")
    data = smooth_problem(seed=8)
    result = train_scaled_conjugate_gradient(
        network,
        initial_weights(network, seed=3),
        data,
        settings=ScaledConjugateGradientSettings(epochs=2000, min_grad=0.0),
    )
    pairs = list(pairwise(result.history))
    rejected = [(b, a) for b, a in pairs if not a.step_accepted]
    assert rejected, "expected rejected steps in 2000 epochs"
    assert all(after.step_parameter > before.step_parameter for before, after in rejected)


def test_early_stopping_returns_the_best_validation_weights(overfitting_case):
    network, train, validation = overfitting_case
    result = train_scaled_conjugate_gradient(network, initial_weights(network), train, validation)
    errors = [record.validation_error for record in result.history]
    assert result.stop_reason is StopReason.VALIDATION
    assert min(errors) < errors[-1]
    assert result.best_epoch == int(np.argmin(errors))
    assert validation.mse(network, result.weights) == pytest.approx(min(errors))


def test_ctrl_c_in_the_progress_callback_returns_the_best_weights_so_far(overfitting_case):
    network, train, validation = overfitting_case
    seen = []

    def progress(epoch, train_error, validation_error, lam):
        seen.append(validation_error)
        if epoch == 5:
            raise KeyboardInterrupt

    result = train_scaled_conjugate_gradient(
        network, initial_weights(network), train, validation, progress=progress
    )
    assert result.interrupted and result.epochs == 5
    assert validation.mse(network, result.weights) == pytest.approx(min(seen))


def test_without_validation_the_best_weights_are_the_last(small_net):
    data = smooth_problem()
    result = train_scaled_conjugate_gradient(
        small_net,
        initial_weights(small_net),
        data,
        settings=ScaledConjugateGradientSettings(epochs=50),
    )
    assert result.stop_reason is StopReason.EPOCHS and result.epochs == 50
    assert data.mse(small_net, result.weights) == pytest.approx(result.history[-1].train_error)


def test_same_seed_gives_identical_weights(small_net):
    data = smooth_problem()
    runs = [
        train_scaled_conjugate_gradient(
            small_net,
            initial_weights(small_net, seed=9),
            data,
            settings=ScaledConjugateGradientSettings(epochs=80),
        )
        for _ in range(2)
    ]
    np.testing.assert_array_equal(runs[0].weights, runs[1].weights)
