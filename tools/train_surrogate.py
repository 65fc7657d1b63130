"""Retrain the ANN engine's network and write its weight file, as `citydrive ann train`.

    python tools/train_surrogate.py [--seed 0] [--out FILE] [--epochs N] [--leave-out CAR]

By default it overwrites the shipped citydrive/ann/surrogate/weights/surrogate.npz; the same
seed gives the same weights.
"""

from __future__ import annotations

import sys

from citydrive.cli.main import main

if __name__ == "__main__":
    sys.exit(main(["ann", "train", *sys.argv[1:]]))
