"""Train the network engine's nets and write their weight file.

python tools/train_step_model.py [--seed 0] [--out PATH] [--fleet 40] [--steps 1500]
    [--samples 6000] [--hidden 10] [--epochs 80]
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from citydrive.ann.surrogate.step_model import STEP_WEIGHTS
from citydrive.ann.surrogate.step_train import StepSettings, train_step_model
from citydrive.cars import load_cars


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    defaults = StepSettings()
    parser.add_argument("--seed", type=int, default=defaults.seed)
    parser.add_argument("--out", type=Path, default=STEP_WEIGHTS)
    parser.add_argument("--fleet", type=int, default=defaults.fleet_size)
    parser.add_argument("--steps", type=int, default=defaults.steps)
    parser.add_argument("--samples", type=int, default=defaults.samples)
    parser.add_argument("--hidden", type=int, default=defaults.hidden)
    parser.add_argument("--locked-hidden", type=int, default=defaults.locked_hidden)
    parser.add_argument("--locked-samples", type=int, default=defaults.locked_samples)
    parser.add_argument("--slipping-hidden", type=int, default=defaults.slipping_hidden)
    parser.add_argument("--slipping-samples", type=int, default=defaults.slipping_samples)
    parser.add_argument("--epochs", type=int, default=defaults.epochs)
    parser.add_argument("--scg-epochs", type=int, default=defaults.scg_epochs)
    parser.add_argument("--leave-out", action="append", default=[], help="train without this car")
    args = parser.parse_args()
    settings = StepSettings(
        seed=args.seed,
        fleet_size=args.fleet,
        steps=args.steps,
        samples=args.samples,
        hidden=args.hidden,
        locked_hidden=args.locked_hidden,
        locked_samples=args.locked_samples,
        slipping_hidden=args.slipping_hidden,
        slipping_samples=args.slipping_samples,
        epochs=args.epochs,
        scg_epochs=args.scg_epochs,
    )
    cars = [c for c in load_cars() if c.name not in set(args.leave_out)]
    model = train_step_model(cars, settings, note, lambda name: bar(name, args.epochs))
    model.save(args.out)
    print(json.dumps(model.info["nets"], indent=1))
    print(f"wrote {args.out} in {model.info['seconds']} s")
    if model.info["interrupted"]:
        sys.exit(130)


def note(text: str) -> None:
    """A line of progress on stderr."""
    print(text, file=sys.stderr, flush=True)


def bar(name: str, epochs: int):
    """A progress bar on stderr for the epochs of net `name`."""

    def show(epoch: int, train: float, validation: float | None, mu: float) -> None:
        filled = round(30 * epoch / max(epochs, 1))
        tail = "\n" if epoch >= epochs else ""
        print(
            f"\r{name:22s} [{'#' * filled}{'.' * (30 - filled)}] {epoch:4d}/{epochs} "
            f"train MSE {train:.3e} validation MSE {validation or 0.0:.3e}{tail}",
            end="",
            file=sys.stderr,
            flush=True,
        )

    return show


if __name__ == "__main__":
    main()
