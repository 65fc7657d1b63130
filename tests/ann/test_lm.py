"""Levenberg-Marquardt: against MINPACK's LM, early stopping, Ctrl-C, determinism."""

from __future__ import annotations

from itertools import pairwise

import numpy as np
import pytest
from conftest import initial_weights, smooth_problem, teacher_problem
from scipy.optimize import least_squares

from citydrive.ann.nn.lm import LevenbergMarquardtSettings, train_levenberg_marquardt
from citydrive.ann.nn.network import FeedForwardNetwork
from citydrive.ann.nn.training import StopReason


def _minpack(network, weights, data):
    def residuals(w):
        return network.outputs(w, data.inputs).ravel() - data.targets.ravel()

    def jacobian(w):
        return network.output_jacobian(w, data.inputs).reshape(data.targets.size, -1)

    tight = {"xtol": 1e-15, "ftol": 1e-15, "gtol": 1e-15, "max_nfev": 100_000}
    return least_squares(residuals, weights, jac=jacobian, method="lm", **tight)


def test_reaches_zero_error_on_a_realisable_target_as_minpack_does(small_net):
    data, _ = teacher_problem(small_net)
    start = initial_weights(small_net, seed=1)
    ours = train_levenberg_marquardt(
        small_net, start, data, settings=LevenbergMarquardtSettings(epochs=3000)
    )
    theirs = _minpack(small_net, start, data)
    assert 2.0 * theirs.cost < 1e-12
    assert small_net.sse(ours.weights, data.inputs, data.targets) < 1e-12
    assert ours.stop_reason in (StopReason.MIN_GRADIENT, StopReason.GOAL, StopReason.MAX_MU)


def test_converges_to_the_minimum_minpack_finds_on_a_smooth_function(small_net):
    data = smooth_problem()
    minimum = _minpack(small_net, initial_weights(small_net, seed=4), data)
    start = minimum.x + np.random.default_rng(0).normal(0.0, 0.05, len(minimum.x))
    ours = train_levenberg_marquardt(
        small_net, start, data, settings=LevenbergMarquardtSettings(epochs=3000)
    )
    sse = small_net.sse(ours.weights, data.inputs, data.targets)
    assert 2.0 * minimum.cost > 1e-4  # the function is not representable: a true minimum
    assert sse == pytest.approx(2.0 * minimum.cost, rel=1e-6)
    np.testing.assert_allclose(ours.weights, minimum.x, atol=1e-3)


def test_training_error_never_rises_and_mu_follows_the_rule(small_net):
    data = smooth_problem()
    result = train_levenberg_marquardt(
        small_net,
        initial_weights(small_net),
        data,
        settings=LevenbergMarquardtSettings(epochs=60),
    )
    errors = [record.train_error for record in result.history]
    assert all(later <= earlier for earlier, later in pairwise(errors))
    assert errors[-1] < 0.1 * errors[0]
    for before, after in pairwise(result.history):
        assert after.step_accepted
        # k rejected tries (mu x 10 each), then the accepted one (mu x 0.1)
        rejections = np.log10(after.step_parameter / before.step_parameter) + 1.0
        assert rejections == pytest.approx(round(rejections)) and round(rejections) >= 0


def test_early_stopping_returns_the_best_validation_weights(overfitting_case):
    network, train, validation = overfitting_case
    result = train_levenberg_marquardt(network, initial_weights(network), train, validation)
    errors = [record.validation_error for record in result.history]
    assert result.stop_reason is StopReason.VALIDATION
    assert min(errors) < errors[-1]  # the validation error did rise
    assert result.best_epoch == int(np.argmin(errors))
    assert validation.mse(network, result.weights) == pytest.approx(min(errors))
    assert sum(e > min(errors) for e in errors[result.best_epoch :]) == 6  # max_fail


def test_ctrl_c_in_the_progress_callback_returns_the_best_weights_so_far(overfitting_case):
    network, train, validation = overfitting_case
    seen = []

    def progress(epoch, train_error, validation_error, mu):
        seen.append((epoch, validation_error))
        if epoch == 4:
            raise KeyboardInterrupt

    result = train_levenberg_marquardt(
        network, initial_weights(network), train, validation, progress=progress
    )
    assert result.interrupted and result.stop_reason is StopReason.INTERRUPTED
    assert result.epochs == 4
    best_so_far = min(error for _, error in seen)
    assert validation.mse(network, result.weights) == pytest.approx(best_so_far)


def test_same_seed_gives_identical_weights():
    network = FeedForwardNetwork((2, 5, 1), "logsig")
    data = smooth_problem()
    data = type(data)(data.inputs, 0.5 + 0.3 * data.targets)
    runs = [
        train_levenberg_marquardt(
            network,
            initial_weights(network, seed=9),
            data,
            settings=LevenbergMarquardtSettings(epochs=30),
        )
        for _ in range(2)
    ]
    np.testing.assert_array_equal(runs[0].weights, runs[1].weights)
    assert [r.train_error for r in runs[0].history] == [r.train_error for r in runs[1].history]
