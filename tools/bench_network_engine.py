"""Benchmark: cost of one simulated 0.1 s step of the network engine against PhysicsEngine,
measured side by side in one run.

    python tools/bench_network_engine.py [--batch 1000] [--repeat 5] [--json]

One car: the cruise pattern of `bench_engines` (manual Civic); batch: `bench_engines`'
mixed batch of the six cars. Each figure is the best of `--repeat` runs [us per step and
car].
"""

from __future__ import annotations

import argparse
import json

from bench_engines import batch_run_us, cruise_controls, single_car_us

from citydrive.ann.surrogate.step_engine import NetworkEngine
from citydrive.cars import load_car, load_cars
from citydrive.physics import PhysicsEngine


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--batch", type=int, default=1000)
    parser.add_argument("--repeat", type=int, default=5)
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()
    civic = load_car("civic")
    fleet = [load_cars()[i % 6] for i in range(args.batch)]
    controls = cruise_controls(2000)
    figures = {
        "one_car_us_ann": single_car_us(NetworkEngine(civic), controls, args.repeat),
        "one_car_us_physics": single_car_us(PhysicsEngine(civic), controls, args.repeat),
        f"batch{args.batch}_us_per_car_ann": batch_run_us(
            NetworkEngine(fleet), args.batch, 50, args.repeat
        )[0],
        f"batch{args.batch}_us_per_car_physics": batch_run_us(
            PhysicsEngine(fleet), args.batch, 50, args.repeat
        )[0],
    }
    if args.json:
        print(json.dumps({k: round(v, 3) for k, v in figures.items()}, indent=2))
        return
    one = figures["one_car_us_physics"] / figures["one_car_us_ann"]
    many = (
        figures[f"batch{args.batch}_us_per_car_physics"]
        / figures[f"batch{args.batch}_us_per_car_ann"]
    )
    print("| figure | us |\n|---|---|")
    for name, value in figures.items():
        print(f"| {name} | {value:.2f} |")
    print(f"\none car: {one:.2f}x cheaper; batch of {args.batch}: {many:.2f}x cheaper per car")


if __name__ == "__main__":
    main()
