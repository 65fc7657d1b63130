"""`FeedForwardNetwork`: logsig hidden layers, one flat weight vector, exact derivatives.

The weights of all layers live in one flat vector; layer l holds its weight matrix W_l
(neurons x inputs, row-major) followed by its biases b_l. Row i of a hidden layer's W_l and
b_l[i] are thus the paper's Table 4 coefficients C1..C10 and C11 of hidden neuron i. A net
with direct connections (MATLAB's cascade-forward net) also feeds the inputs straight to the
output layer; their weights D (outputs x inputs, row-major) come last in the vector.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

import numpy as np

OutputActivation = Literal["logsig", "linear"]
OUTPUT_ACTIVATIONS: tuple[OutputActivation, ...] = ("logsig", "linear")

LOGSIG_ACTIVE_RANGE = (-4.0, 4.0)
"""Net inputs over which logsig is far from saturation, as MATLAB's logsig('active') [-]."""


def logsig(net_input: np.ndarray) -> np.ndarray:
    """The paper's eq. 8, f(z) = 1 / (1 + e^-z), without overflow for large |z|."""
    return 0.5 * (1.0 + np.tanh(0.5 * np.asarray(net_input, dtype=float)))


@dataclass(frozen=True)
class LayerView:
    """One layer's weights and biases as views into the flat weight vector."""

    weights: np.ndarray
    """Weight matrix, one row per neuron, one column per input of the layer."""
    biases: np.ndarray
    """Bias of each neuron."""


@dataclass(frozen=True)
class FeedForwardNetwork:
    """A fully connected feed-forward net: logsig hidden layers, logsig or linear output.

    Args:
        layer_sizes: neurons per layer from inputs to outputs, e.g. (10, 7, 1) for the
            paper's nets; any number of hidden layers.
        output_activation: "logsig" (the paper) or "linear".
        direct: also connect the inputs straight to the output layer (cascade-forward).
    """

    layer_sizes: tuple[int, ...]
    output_activation: OutputActivation = "logsig"
    direct: bool = False

    def __post_init__(self) -> None:
        sizes = tuple(int(n) for n in self.layer_sizes)
        if len(sizes) < 2 or min(sizes) < 1:
            raise ValueError(f"layer_sizes: expected >= 2 positive sizes, got {self.layer_sizes}")
        if self.output_activation not in OUTPUT_ACTIVATIONS:
            raise ValueError(
                f"output_activation: expected one of {OUTPUT_ACTIVATIONS}, "
                f"got {self.output_activation!r}"
            )
        object.__setattr__(self, "layer_sizes", sizes)

    @property
    def input_count(self) -> int:
        """Number of inputs."""
        return self.layer_sizes[0]

    @property
    def output_count(self) -> int:
        """Number of outputs."""
        return self.layer_sizes[-1]

    @property
    def parameter_count(self) -> int:
        """Length of the flat weight vector (weights and biases of every layer, and the
        direct connections)."""
        layers = sum(n_out * (n_in + 1) for n_in, n_out in self._layer_shapes())
        return layers + self._direct_count

    @property
    def _direct_count(self) -> int:
        return self.input_count * self.output_count if self.direct else 0

    def direct_weights(self, weights: np.ndarray) -> np.ndarray | None:
        """The direct connections D (outputs x inputs) as a view, or None without them."""
        if not self.direct:
            return None
        start = self.parameter_count - self._direct_count
        return weights[start:].reshape(self.output_count, self.input_count)

    def _layer_shapes(self) -> list[tuple[int, int]]:
        return list(zip(self.layer_sizes[:-1], self.layer_sizes[1:], strict=True))

    def layer_slices(self) -> list[tuple[slice, slice]]:
        """Positions of each layer's (weights, biases) in the flat vector."""
        slices, start = [], 0
        for n_in, n_out in self._layer_shapes():
            weights = slice(start, start + n_in * n_out)
            biases = slice(weights.stop, weights.stop + n_out)
            slices.append((weights, biases))
            start = biases.stop
        return slices

    def layers(self, weights: np.ndarray) -> list[LayerView]:
        """Each layer's weights and biases as views: writing to them changes `weights` (the
        direct connections: `direct_weights`)."""
        if weights.shape != (self.parameter_count,):
            raise ValueError(
                f"weights: expected shape ({self.parameter_count},), got {weights.shape}"
            )
        return [
            LayerView(weights[w].reshape(n_out, n_in), weights[b])
            for (w, b), (n_in, n_out) in zip(self.layer_slices(), self._layer_shapes(), strict=True)
        ]

    def _activations(self, weights: np.ndarray, inputs: np.ndarray) -> list[np.ndarray]:
        """Inputs and the output of every layer, each (samples, neurons)."""
        x = np.atleast_2d(np.asarray(inputs, dtype=float))
        if x.shape[1] != self.input_count:
            raise ValueError(f"inputs: expected {self.input_count} columns, got {x.shape[1]}")
        layers = self.layers(weights)
        direct = self.direct_weights(weights)
        activations = [x]
        for index, layer in enumerate(layers):
            net_input = activations[-1] @ layer.weights.T + layer.biases
            last = index == len(layers) - 1
            if last and direct is not None:
                net_input = net_input + x @ direct.T
            linear = last and self.output_activation == "linear"
            activations.append(net_input if linear else logsig(net_input))
        return activations

    def _activation_slopes(self, output: np.ndarray, last: bool) -> np.ndarray:
        """df/dz of a layer, written in terms of its output f(z)."""
        if last and self.output_activation == "linear":
            return np.ones_like(output)
        return output * (1.0 - output)

    def outputs(self, weights: np.ndarray, inputs: np.ndarray) -> np.ndarray:
        """Network outputs, (samples, outputs)."""
        return self._activations(weights, inputs)[-1]

    def _targets(self, targets: np.ndarray, sample_count: int) -> np.ndarray:
        return np.asarray(targets, dtype=float).reshape(sample_count, self.output_count)

    def sse(self, weights: np.ndarray, inputs: np.ndarray, targets: np.ndarray) -> float:
        """Sum of squared errors over all samples and outputs."""
        y = self.outputs(weights, inputs)
        return float(np.sum((y - self._targets(targets, len(y))) ** 2))

    def sse_gradient(
        self, weights: np.ndarray, inputs: np.ndarray, targets: np.ndarray
    ) -> tuple[float, np.ndarray]:
        """The SSE and its exact gradient with respect to the flat weight vector."""
        activations = self._activations(weights, inputs)
        y = activations[-1]
        error = y - self._targets(targets, len(y))
        layers = self.layers(weights)
        slices = self.layer_slices()
        gradient = np.empty(self.parameter_count)
        delta = 2.0 * error * self._activation_slopes(y, last=True)
        if self.direct:
            gradient[self.parameter_count - self._direct_count :] = (
                delta.T @ activations[0]
            ).ravel()
        for index in range(len(layers) - 1, -1, -1):
            w_slice, b_slice = slices[index]
            gradient[w_slice] = (delta.T @ activations[index]).ravel()
            gradient[b_slice] = delta.sum(axis=0)
            if index > 0:
                below = activations[index]
                delta = (delta @ layers[index].weights) * self._activation_slopes(below, False)
        return float(np.sum(error**2)), gradient

    def output_jacobian(self, weights: np.ndarray, inputs: np.ndarray) -> np.ndarray:
        """d output / d weights per sample, shape (samples, outputs, parameters)."""
        activations = self._activations(weights, inputs)
        layers = self.layers(weights)
        slices = self.layer_slices()
        y = activations[-1]
        samples = len(y)
        jacobian = np.zeros((samples, self.output_count, self.parameter_count))
        output_slope = self._activation_slopes(y, last=True)
        inputs_count, direct_start = self.input_count, self.parameter_count - self._direct_count
        for k in range(self.output_count):
            if self.direct:
                row = slice(direct_start + k * inputs_count, direct_start + (k + 1) * inputs_count)
                jacobian[:, k, row] = output_slope[:, k : k + 1] * activations[0]
            delta = np.zeros_like(y)
            delta[:, k] = output_slope[:, k]
            for index in range(len(layers) - 1, -1, -1):
                w_slice, b_slice = slices[index]
                below = activations[index]
                jacobian[:, k, w_slice] = (delta[:, :, None] * below[:, None, :]).reshape(
                    samples, -1
                )
                jacobian[:, k, b_slice] = delta
                if index > 0:
                    delta = (delta @ layers[index].weights) * self._activation_slopes(below, False)
        return jacobian


def _random_unit_rows(rows: int, columns: int, rng: np.random.Generator) -> np.ndarray:
    """Rows drawn uniformly in [-1, 1] and scaled to unit length (MATLAB's randnr)."""
    draws = rng.uniform(-1.0, 1.0, size=(rows, columns))
    return draws / np.linalg.norm(draws, axis=1, keepdims=True)


def _nguyen_widrow_layer(
    input_ranges: np.ndarray, neurons: int, rng: np.random.Generator
) -> tuple[np.ndarray, np.ndarray]:
    """Weights and biases of one logsig layer by Nguyen-Widrow, as MATLAB's calcnw."""
    ranges = np.asarray(input_ranges, dtype=float)
    varying = ranges[:, 0] != ranges[:, 1]
    weights = np.zeros((neurons, len(ranges)))
    if not varying.any():
        return weights, np.zeros(neurons)
    spans = ranges[varying]
    magnitude = 0.7 * neurons ** (1.0 / len(spans))
    w = magnitude * _random_unit_rows(neurons, len(spans), rng)
    if neurons == 1:
        b = np.zeros(1)
    else:
        b = magnitude * np.linspace(-1.0, 1.0, neurons) * np.sign(w[:, 0])
    low, high = LOGSIG_ACTIVE_RANGE
    half_width, centre = 0.5 * (high - low), 0.5 * (high + low)
    w, b = half_width * w, half_width * b + centre
    # net inputs were laid out for inputs in [-1, 1]; map the real input ranges onto that
    gain = 2.0 / (spans[:, 1] - spans[:, 0])
    offset = 1.0 - spans[:, 1] * gain
    b = w @ offset + b
    weights[:, varying] = w * gain
    return weights, b


def nguyen_widrow(
    network: FeedForwardNetwork, input_ranges: np.ndarray, rng: np.random.Generator
) -> np.ndarray:
    """Initial flat weights as MATLAB's initnw.

    Logsig layers get Nguyen-Widrow weights spreading their active regions over the inputs'
    ranges (the layer below's outputs span [0, 1]); inputs that never vary get zero weights.
    A linear output layer, having no finite active region, gets uniform draws in [-1, 1];
    direct connections start at zero.

    Args:
        network: the net to initialise.
        input_ranges: (inputs, 2) minimum and maximum of each input as the net sees it.
        rng: the only source of randomness.
    """
    weights = np.zeros(network.parameter_count)
    layers = network.layers(weights)
    ranges = np.asarray(input_ranges, dtype=float).reshape(network.input_count, 2)
    for index, layer in enumerate(layers):
        neurons = layer.weights.shape[0]
        last = index == len(layers) - 1
        if last and network.output_activation == "linear":
            layer.weights[:] = rng.uniform(-1.0, 1.0, size=layer.weights.shape)
            layer.biases[:] = rng.uniform(-1.0, 1.0, size=neurons)
        else:
            layer.weights[:], layer.biases[:] = _nguyen_widrow_layer(ranges, neurons, rng)
        ranges = np.tile([0.0, 1.0], (neurons, 1))
    return weights
