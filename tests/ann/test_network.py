"""FeedForwardNetwork: exact gradient and Jacobian against finite differences; initialisation."""

from __future__ import annotations

import numpy as np
import pytest

from citydrive.ann.nn.network import FeedForwardNetwork, logsig, nguyen_widrow

SHAPES = [(1, 1, 1), (2, 3, 1), (4, 5, 2), (3, 4, 3, 1), (10, 7, 1)]


def _problem(shape, activation, seed=0):
    rng = np.random.default_rng(seed)
    network = FeedForwardNetwork(shape, activation)
    weights = rng.normal(0.0, 0.8, network.parameter_count)
    inputs = rng.uniform(-1.0, 1.0, (6, shape[0]))
    targets = rng.uniform(0.1, 0.9, (6, shape[-1]))
    return network, weights, inputs, targets


def _central_difference(function, weights, step=1e-6):
    columns = []
    for index in range(len(weights)):
        up, down = weights.copy(), weights.copy()
        up[index] += step
        down[index] -= step
        columns.append((function(up) - function(down)) / (2.0 * step))
    return np.stack(columns, axis=-1)


@pytest.mark.parametrize("activation", ["logsig", "linear"])
@pytest.mark.parametrize("shape", SHAPES)
def test_sse_gradient_matches_central_differences(shape, activation):
    network, weights, inputs, targets = _problem(shape, activation)
    sse, gradient = network.sse_gradient(weights, inputs, targets)
    numeric = _central_difference(lambda w: np.array(network.sse(w, inputs, targets)), weights)
    assert sse == pytest.approx(network.sse(weights, inputs, targets))
    np.testing.assert_allclose(gradient, numeric, rtol=1e-6, atol=1e-8)


@pytest.mark.parametrize("activation", ["logsig", "linear"])
@pytest.mark.parametrize("shape", SHAPES)
def test_output_jacobian_matches_central_differences(shape, activation):
    network, weights, inputs, _ = _problem(shape, activation, seed=1)
    jacobian = network.output_jacobian(weights, inputs)
    numeric = _central_difference(lambda w: network.outputs(w, inputs), weights)
    assert jacobian.shape == (len(inputs), shape[-1], network.parameter_count)
    np.testing.assert_allclose(jacobian, numeric, rtol=1e-6, atol=1e-9)


def test_jacobian_and_gradient_agree():
    network, weights, inputs, targets = _problem((3, 4, 2), "logsig", seed=2)
    residuals = network.outputs(weights, inputs) - targets
    jacobian = network.output_jacobian(weights, inputs)
    _, gradient = network.sse_gradient(weights, inputs, targets)
    np.testing.assert_allclose(gradient, 2.0 * np.einsum("nk,nkp->p", residuals, jacobian))


def test_layer_views_write_through_and_match_the_layout():
    network = FeedForwardNetwork((3, 2, 1))
    weights = np.arange(network.parameter_count, dtype=float)
    hidden, output = network.layers(weights)
    assert network.parameter_count == 2 * 4 + 3
    np.testing.assert_array_equal(hidden.weights, [[0, 1, 2], [3, 4, 5]])
    np.testing.assert_array_equal(hidden.biases, [6, 7])
    np.testing.assert_array_equal(output.weights, [[8, 9]])
    output.biases[:] = -1.0
    assert weights[-1] == -1.0


def test_forward_pass_by_hand():
    network = FeedForwardNetwork((2, 2, 1), "logsig")
    weights = np.array([1.0, -2.0, 0.5, 0.25, 0.1, -0.3, 2.0, -1.0, 0.2])
    x = np.array([[0.3, 0.7]])
    hidden = logsig(np.array([0.3 - 1.4 + 0.1, 0.15 + 0.175 - 0.3]))
    expected = logsig(2.0 * hidden[0] - hidden[1] + 0.2)
    assert network.outputs(weights, x)[0, 0] == pytest.approx(expected)


def test_logsig_is_stable_far_from_zero():
    values = logsig(np.array([-1e4, -40.0, 0.0, 40.0, 1e4]))
    assert np.all(np.isfinite(values))
    assert values[0] == 0.0 and values[2] == 0.5 and values[-1] == 1.0


def test_rejects_bad_shapes_and_activations():
    with pytest.raises(ValueError, match="layer_sizes"):
        FeedForwardNetwork((3,))
    with pytest.raises(ValueError, match="output_activation"):
        FeedForwardNetwork((3, 2, 1), "tansig")
    with pytest.raises(ValueError, match="inputs"):
        FeedForwardNetwork((3, 2, 1)).outputs(np.zeros(11), np.zeros((4, 2)))


def test_nguyen_widrow_is_deterministic_and_spreads_neurons_over_the_inputs():
    network = FeedForwardNetwork((3, 8, 1))
    ranges = np.array([[0.1, 0.9], [0.3, 0.3], [-2.0, 4.0]])
    first = nguyen_widrow(network, ranges, np.random.default_rng(7))
    again = nguyen_widrow(network, ranges, np.random.default_rng(7))
    other = nguyen_widrow(network, ranges, np.random.default_rng(8))
    np.testing.assert_array_equal(first, again)
    assert not np.array_equal(first, other)
    hidden, _ = network.layers(first)
    assert np.all(hidden.weights[:, 1] == 0.0)  # a constant input gets no weight
    # in [-1, 1] units each row has length 0.7 s^(1/r) scaled to logsig's active range [-4, 4]
    unit_weights = hidden.weights[:, [0, 2]] * (ranges[[0, 2], 1] - ranges[[0, 2], 0]) / 2.0
    np.testing.assert_allclose(np.linalg.norm(unit_weights, axis=1), 4.0 * 0.7 * 8 ** (1 / 2))
    # the net inputs at the middle of the input box are spread evenly across the active range
    centre = ranges.mean(axis=1)
    net_input = hidden.weights @ centre + hidden.biases
    np.testing.assert_allclose(np.sort(np.abs(net_input)), np.sort(np.abs(
        4.0 * 0.7 * 8 ** 0.5 * np.linspace(-1, 1, 8))))  # fmt: skip


def test_nguyen_widrow_linear_output_draws_uniformly():
    network = FeedForwardNetwork((2, 3, 2), "linear")
    weights = nguyen_widrow(network, np.array([[0.0, 1.0], [0.0, 1.0]]), np.random.default_rng(0))
    _, output = network.layers(weights)
    assert np.all(np.abs(output.weights) <= 1.0) and np.all(np.abs(output.biases) <= 1.0)


@pytest.mark.parametrize("activation", ["logsig", "linear"])
@pytest.mark.parametrize("shape", [(2, 3, 1), (4, 5, 2), (3, 4, 3, 1)])
def test_direct_connections_have_exact_derivatives(shape, activation):
    rng = np.random.default_rng(3)
    network = FeedForwardNetwork(shape, activation, direct=True)
    assert network.parameter_count == FeedForwardNetwork(shape).parameter_count + (
        shape[0] * shape[-1]
    )
    weights = rng.normal(0.0, 0.8, network.parameter_count)
    inputs = rng.uniform(-1.0, 1.0, (6, shape[0]))
    targets = rng.uniform(0.1, 0.9, (6, shape[-1]))
    _, gradient = network.sse_gradient(weights, inputs, targets)
    numeric = _central_difference(lambda w: np.array(network.sse(w, inputs, targets)), weights)
    np.testing.assert_allclose(gradient, numeric, rtol=1e-6, atol=1e-8)
    jacobian = network.output_jacobian(weights, inputs)
    numeric = _central_difference(lambda w: network.outputs(w, inputs), weights)
    np.testing.assert_allclose(jacobian, numeric, rtol=1e-6, atol=1e-9)


def test_direct_connections_feed_the_inputs_to_the_output_layer():
    network = FeedForwardNetwork((3, 2, 2), "linear", direct=True)
    weights = nguyen_widrow(network, np.tile([-1.0, 1.0], (3, 1)), np.random.default_rng(0))
    direct = network.direct_weights(weights)
    assert direct.shape == (2, 3) and np.all(direct == 0.0)  # they start at zero
    _, output = network.layers(weights)
    output.weights[:] = 0.0
    output.biases[:] = [0.5, -1.0]
    direct[:] = [[1.0, 2.0, 3.0], [0.0, -1.0, 0.5]]  # a view: writes through
    inputs = np.array([[0.1, 0.2, 0.3], [-1.0, 0.0, 1.0]])
    expected = inputs @ direct.T + [0.5, -1.0]
    np.testing.assert_allclose(network.outputs(weights, inputs), expected)
    assert FeedForwardNetwork((3, 2, 2)).direct_weights(np.zeros(14)) is None
