"""Benchmark: cost of one simulated 0.1 s step of the ANN engine against PhysicsEngine.

    python tools/bench_ann.py [--batch 1000] [--repeat 5] [--json]

Prints Markdown; with `--json`, one object with the cost of the ANN engine (`NetworkEngine`)
and of PhysicsEngine measured side by side in one run [us per step and car]: one car (the
manual Civic on the cruise pattern) and a batch of `--batch` mixed cars (`bench_engines`'
batch). Each figure is the best of `--repeat` runs. The table gives two driving patterns per
gearbox, the batch, and the locked phase's network evaluated alone.
"""

from __future__ import annotations

import argparse
import json
import time

from bench_engines import batch_run_us, cruise_controls, single_car_us

from citydrive.ann.surrogate.step import VARYING_NAMES
from citydrive.ann.surrogate.step_engine import NetworkEngine
from citydrive.cars import load_car, load_cars
from citydrive.physics import Controls, PhysicsEngine
from citydrive.physics.acceleration import acceleration_run


def acceleration_controls(engine) -> list[Controls]:
    """The acceleration test's controls, as the reference drives it."""
    recorded = []

    class Recorder:
        car, params = engine.car, engine.params

        def initial_state(self, *pose):
            return engine.initial_state(*pose)

        def step(self, state, control, dt):
            recorded.append(control)
            return engine.step(state, control, dt)

    acceleration_run(Recorder())
    return recorded


def network_us(engine: NetworkEngine, repeat: int) -> float:
    """The locked phase's network evaluated alone, one input vector in second gear [us]."""
    inputs = [0.5] * len(VARYING_NAMES)
    best = float("inf")
    for _ in range(repeat):
        start = time.perf_counter()
        for _ in range(5000):
            engine.locked.one(inputs, 2)
        best = min(best, (time.perf_counter() - start) / 5000)
    return best * 1e6


def side_by_side(size: int, repeat: int) -> dict[str, float]:
    """The four cost figures of the ANN engine and PhysicsEngine [us per step and car]."""
    civic = load_car("civic")
    fleet = [load_cars()[i % 6] for i in range(size)]
    controls = cruise_controls(2000)
    return {
        "one_car_us_ann": single_car_us(NetworkEngine(civic), controls, repeat),
        "one_car_us_physics": single_car_us(PhysicsEngine(civic), controls, repeat),
        f"batch{size}_us_per_car_ann": batch_run_us(NetworkEngine(fleet), size, 50, repeat)[0],
        f"batch{size}_us_per_car_physics": batch_run_us(PhysicsEngine(fleet), size, 50, repeat)[0],
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--batch", type=int, default=1000)
    parser.add_argument("--repeat", type=int, default=5)
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()
    if args.json:
        print(json.dumps(side_by_side(args.batch, args.repeat), indent=2))
        return
    civic = load_car("civic")
    fleet = [load_cars()[i % 6] for i in range(args.batch)]
    print("| gearbox | pattern | PhysicsEngine [us/step] | NetworkEngine [us/step] | ratio |")
    print("|---|---|---|---|---|")
    for box in ("manual", "automatic"):
        physics, ann = PhysicsEngine(civic, box), NetworkEngine(civic, box)
        patterns = {
            "cruise (bench_engines)": cruise_controls(2000),
            "acceleration test": acceleration_controls(physics),
        }
        for name, controls in patterns.items():
            slow = single_car_us(physics, controls, args.repeat)
            fast = single_car_us(ann, controls, args.repeat)
            print(f"| {box} | one car, {name} | {slow:.1f} | {fast:.1f} | {slow / fast:.2f} |")
        slow = batch_run_us(PhysicsEngine(fleet, box), args.batch, 50, args.repeat)[0]
        fast = batch_run_us(NetworkEngine(fleet, box), args.batch, 50, args.repeat)[0]
        print(f"| {box} | batch of {args.batch}, mixed cars, per car | {slow:.2f} | {fast:.2f} | "
              f"{slow / fast:.2f} |")  # fmt: skip
    network = network_us(NetworkEngine(civic), args.repeat)
    print(f"\nLocked phase's network evaluated alone (one car): {network:.1f} us")


if __name__ == "__main__":
    main()
