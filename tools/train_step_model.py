"""Train the network engine's nets and write their weight file.

python tools/train_step_model.py [--seed 0] [--out PATH] [--fleet 40] [--steps 1500]
    [--samples 6000] [--hidden 10] [--epochs 80]
"""

from __future__ import annotations

import argparse
import json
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
    parser.add_argument("--epochs", type=int, default=defaults.epochs)
    parser.add_argument("--scg-epochs", type=int, default=defaults.scg_epochs)
    args = parser.parse_args()
    settings = StepSettings(
        seed=args.seed,
        fleet_size=args.fleet,
        steps=args.steps,
        samples=args.samples,
        hidden=args.hidden,
        epochs=args.epochs,
        scg_epochs=args.scg_epochs,
    )
    model = train_step_model(load_cars(), settings, progress=print)
    model.save(args.out)
    print(json.dumps(model.info["nets"], indent=1))
    print(f"wrote {args.out} in {model.info['seconds']} s")


if __name__ == "__main__":
    main()
