"""How precisely small logsig networks learn the whole 0.1 s step of the reference engine
(`citydrive.ann.surrogate.step`), by phase of the step.

    python tools/fit_step_network.py [--fleet 60] [--steps 1500] [--samples 10000]
        [--hidden 8] [--epochs 150] [--trainer lm|scg] [--seed 0] [--json]

Drives a fleet of the shipped cars and their variants with random drivers through
`PhysicsEngine` (both gearboxes), records every step, and trains nets (inputs, hidden logsig
layer, linear output with direct input-output connections) with Levenberg-Marquardt or SCG
per phase of the step (`step.PHASES`): the step's acceleration (per g), and where the engine
does not follow the driveline, the engine speed change [rad/s]. Prints the held-out
error per kind of step (20 % of the samples).
"""

from __future__ import annotations

import argparse
import json
import time

import numpy as np

from citydrive.ann.nn.lm import LevenbergMarquardtSettings, train_levenberg_marquardt
from citydrive.ann.nn.network import FeedForwardNetwork, nguyen_widrow
from citydrive.ann.nn.scg import ScaledConjugateGradientSettings, train_scaled_conjugate_gradient
from citydrive.ann.nn.training import TrainingData
from citydrive.ann.surrogate.data import REGIMES, balanced_sample, fleet
from citydrive.ann.surrogate.step import FEATURE_NAMES, LOCKED, PHASES
from citydrive.ann.surrogate.step_data import Steps, record_fleet
from citydrive.cars import load_cars
from citydrive.physics.params import GRAVITY


def problems(data: Steps) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """(sample indices, targets) of each problem."""
    y, found = data.targets, {}
    for index, phase in enumerate(PHASES):
        rows = data.phase == index
        found[f"acceleration, {phase}"] = (np.nonzero(rows & ~data.censored)[0], y[:, 0])
        if index != LOCKED:
            found[f"engine speed change, {phase}"] = (np.nonzero(rows)[0], y[:, 1])
    return found


def fit(data: Steps, rows: np.ndarray, target: np.ndarray, args, rng) -> dict:
    """Train one net on a balanced sample of `rows`; its held-out errors per kind of step."""
    chosen = rows[balanced_sample(data.regime[rows], args.samples, rng)]
    x, y, regime = data.inputs[chosen], target[chosen], data.regime[chosen]
    low, high = x.min(axis=0), x.max(axis=0)
    span = np.where(high > low, high - low, 1.0)
    scaled = np.where(high > low, 2.0 * (x - low) / span - 1.0, 0.0)
    cut = int(0.8 * len(chosen))
    train, held = TrainingData(scaled[:cut], y[:cut]), TrainingData(scaled[cut:], y[cut:])
    network = FeedForwardNetwork((x.shape[1], args.hidden, 1), "linear", direct=True)
    initial = nguyen_widrow(network, np.tile([-1.0, 1.0], (network.input_count, 1)), rng)
    if args.trainer == "lm":
        settings = LevenbergMarquardtSettings(epochs=args.epochs, max_fail=20)
        result = train_levenberg_marquardt(network, initial, train, held, settings)
    else:
        settings = ScaledConjugateGradientSettings(epochs=args.epochs, max_fail=20)
        result = train_scaled_conjugate_gradient(network, initial, train, held, settings)
    error = network.outputs(result.weights, held.inputs)[:, 0] - held.targets[:, 0]
    kinds = {}
    for index, name in enumerate(REGIMES):
        mask = regime[cut:] == index
        if mask.any():
            kinds[name] = {
                "rms": float(np.sqrt(np.mean(error[mask] ** 2))),
                "mean": float(np.mean(error[mask])),
                "max": float(np.max(np.abs(error[mask]))),
                "samples": int(mask.sum()),
            }
    return {
        "rms": float(np.sqrt(np.mean(error**2))),
        "mean": float(np.mean(error)),
        "max": float(np.max(np.abs(error))),
        "epochs": result.epochs,
        "stop_reason": str(result.stop_reason),
        "seconds": round(result.seconds, 1),
        "parameters": network.parameter_count,
        "kinds": kinds,
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--fleet", type=int, default=60, help="cars per gearbox")
    parser.add_argument("--steps", type=int, default=1500, help="steps per car")
    parser.add_argument("--samples", type=int, default=10000)
    parser.add_argument("--hidden", type=int, default=8)
    parser.add_argument("--epochs", type=int, default=150)
    parser.add_argument("--trainer", choices=("lm", "scg"), default="lm")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--only", default="", help="train only problems whose name has this")
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()
    rng = np.random.default_rng(args.seed)
    started = time.perf_counter()
    cars = load_cars()
    parts = [
        record_fleet(fleet(cars, args.fleet, rng), automatic, args.steps, rng)
        for automatic in (False, True)
    ]
    data = Steps.concatenate(parts)
    data_seconds = time.perf_counter() - started
    results = {
        name: fit(data, rows, y, args, rng)
        for name, (rows, y) in problems(data).items()
        if args.only in name
    }
    if args.json:
        report = {"settings": vars(args), "data_seconds": round(data_seconds, 1), **results}
        print(json.dumps(report, indent=2))
        return
    print(
        f"{len(data)} steps recorded in {data_seconds:.0f} s "
        f"({np.mean(data.phase == LOCKED):.0%} locked); "
        f"nets ({len(FEATURE_NAMES)}, {args.hidden}, 1) with direct connections, "
        f"{args.trainer}, held-out 20 %\n"
    )
    print("| problem | kind of step | RMS | mean | max | samples |\n|---|---|---|---|---|---|")
    for name, result in results.items():
        unit = f" (x g: {result['rms'] * GRAVITY:.4f} m/s^2)" if "acceleration" in name else ""
        print(
            f"| {name} | all{unit} | {result['rms']:.2e} | {result['mean']:.1e} | "
            f"{result['max']:.2e} | {sum(k['samples'] for k in result['kinds'].values())} |"
        )
        for kind, k in result["kinds"].items():
            print(
                f"| | {kind} | {k['rms']:.2e} | {k['mean']:.1e} | {k['max']:.2e} | {k['samples']} |"
            )
        print(
            f"| | ({result['epochs']} epochs, {result['stop_reason']}, {result['seconds']} s, "
            f"{result['parameters']} weights) | | | | |"
        )


if __name__ == "__main__":
    main()
