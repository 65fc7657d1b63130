"""Train the ANN engine's nets and write their weight file: `citydrive ann train`.

python tools/train_step_model.py [--seed 0] [--out PATH] [--leave-out CAR] [--fleet 40]
    [--steps 1500] [--samples N] [--hidden 10] [--locked-hidden 20] [--locked-samples 20000]
    [--slipping-hidden 14] [--slipping-samples 10000] [--epochs 100] [--scg-epochs 300]
"""

from __future__ import annotations

import sys

from citydrive.cli.main import main

if __name__ == "__main__":
    sys.exit(main(["ann", "train", *sys.argv[1:]]))
