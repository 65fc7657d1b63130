"""Small training problems shared by the trainer tests, and a tiny trained network engine."""

from __future__ import annotations

import argparse

import numpy as np
import pytest

from citydrive.ann.nn.network import FeedForwardNetwork, nguyen_widrow
from citydrive.ann.nn.training import TrainingData
from citydrive.ann.surrogate.step_train import StepSettings, train_step_model
from citydrive.cars import load_cars
from citydrive.cli import ann_command

TINY = StepSettings(
    fleet_size=6,
    steps=120,
    samples=300,
    hidden=3,
    locked_samples=300,
    locked_hidden=3,
    slipping_samples=300,
    slipping_hidden=3,
    epochs=2,
    scg_epochs=2,
)
"""Settings of a network engine trained in seconds."""


def smooth_problem(samples: int = 60, seed: int = 3) -> TrainingData:
    """A smooth function of two inputs in [-1, 1]."""
    rng = np.random.default_rng(seed)
    x = rng.uniform(-1.0, 1.0, (samples, 2))
    return TrainingData(x, np.sin(1.5 * x[:, 0]) * np.cos(x[:, 1]))


def teacher_problem(network: FeedForwardNetwork, samples: int = 50, seed: int = 5):
    """Targets made by `network` with random weights: a net can fit them exactly."""
    rng = np.random.default_rng(seed)
    teacher = rng.normal(0.0, 1.5, network.parameter_count)
    x = rng.uniform(-1.0, 1.0, (samples, network.input_count))
    return TrainingData(x, network.outputs(teacher, x)), teacher


def initial_weights(network: FeedForwardNetwork, seed: int = 0) -> np.ndarray:
    """Nguyen-Widrow weights for inputs in [-1, 1]."""
    ranges = np.tile([-1.0, 1.0], (network.input_count, 1))
    return nguyen_widrow(network, ranges, np.random.default_rng(seed))


@pytest.fixture
def small_net() -> FeedForwardNetwork:
    """A 2-3-1 net with a linear output."""
    return FeedForwardNetwork((2, 3, 1), "linear")


@pytest.fixture
def overfitting_case():
    """Training targets f, validation targets 0.5 f at other inputs: as the net learns f, the
    validation error first falls (passing near 0.5 f) and then rises."""
    rng = np.random.default_rng(11)
    x_train = rng.uniform(-1.0, 1.0, (40, 2))
    x_val = rng.uniform(-1.0, 1.0, (20, 2))

    def f(x):
        return 0.5 + 0.35 * np.sin(2.0 * x[:, 0]) * x[:, 1]

    network = FeedForwardNetwork((2, 4, 1), "logsig")
    train = TrainingData(x_train, f(x_train))
    validation = TrainingData(x_val, 0.5 + 0.5 * (f(x_val) - 0.5) - 0.2)
    return network, train, validation


@pytest.fixture(scope="session")
def tiny_model():
    """The network engine's nets trained with `TINY` on the shipped cars."""
    return train_step_model(load_cars(), TINY)


def run_ann(argv: list[str]) -> int:
    """Run `citydrive ann ...` with the arguments `argv` (from "ann" on); its exit code."""
    parser = argparse.ArgumentParser(prog="citydrive")
    commands = parser.add_subparsers(dest="command", required=True)
    ann_command.register(commands)
    args = parser.parse_args(argv)
    return args.run(args)
