"""Benchmark: cost of one simulated 0.1 s step, for one car and per car in a batch.

    python tools/bench_engines.py [--batch 1000] [--repeat 5]

Prints a Markdown table for BENCHMARKS.md. Each figure is the best of `--repeat` runs.
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from citydrive.cars import load_car, load_cars
from citydrive.physics import Controls, ControlsBatch, PaperEngine, PhysicsEngine, VehicleBatch
from citydrive.physics.types import KEEP_GEAR

DT = 0.1


def cruise_controls(steps: int) -> list[Controls]:
    """Part throttle in second gear with gentle steering."""
    return [Controls(throttle=0.6, steer=0.1 * np.sin(i / 20.0)) for i in range(steps)]


def single_car_us(engine, controls: list[Controls], repeat: int) -> float:
    """Best time per step for one car driven by `controls` [us] (from second gear unless
    the first control picks a gear)."""
    best = float("inf")
    for _ in range(repeat):
        state = engine.initial_state()
        if controls[0].gear_request is None:
            state = engine.step(state, Controls(gear_request=2), DT)
        start = time.perf_counter()
        for control in controls:
            state = engine.step(state, control, DT)
        best = min(best, (time.perf_counter() - start) / len(controls))
    return best * 1e6


def mixed_batch(engine, size: int) -> tuple[VehicleBatch, ControlsBatch]:
    """`size` cars in second gear at random speeds, with random throttle and steering."""
    rng = np.random.default_rng(1)
    base = PhysicsEngine(engine.cars[0]).initial_state()
    states = VehicleBatch.from_states([base] * size)
    states.gear[:] = 2
    states.speed[:] = rng.uniform(0.0, 30.0, size)
    controls = ControlsBatch(
        steer=rng.uniform(-0.2, 0.2, size),
        throttle=rng.uniform(0.0, 1.0, size),
        brake=np.zeros(size),
        clutch=np.zeros(size),
        gear_request=np.full(size, KEEP_GEAR, dtype=np.int64),
    )
    return states, controls


def batch_run_us(engine, size: int, steps: int, repeat: int):
    """Best time per step and car in a `mixed_batch` of `size` cars [us], and the batch
    after the last run's steps."""
    states, controls = mixed_batch(engine, size)
    best = float("inf")
    for _ in range(repeat):
        batch = states
        start = time.perf_counter()
        for _ in range(steps):
            batch = engine.step_batch(batch, controls, DT)
        best = min(best, (time.perf_counter() - start) / steps)
    return best * 1e6 / size, batch, controls


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--batch", type=int, default=1000)
    parser.add_argument("--repeat", type=int, default=5)
    args = parser.parse_args()
    civic = load_car("civic")
    fleet = [load_cars()[i % 6] for i in range(args.batch)]
    rows = [
        ("PhysicsEngine (manual)", PhysicsEngine(civic), PhysicsEngine(fleet)),
        (
            "PhysicsEngine (automatic)",
            PhysicsEngine(civic, "automatic"),
            PhysicsEngine(fleet, "automatic"),
        ),
        ("PaperEngine", PaperEngine(civic), PaperEngine(fleet)),
    ]
    print(f"| engine | one car [us/step] | batch of {args.batch}, mixed cars [us/car/step] |")
    print("|---|---|---|")
    for name, single, batch in rows:
        one = single_car_us(single, cruise_controls(2000), args.repeat)
        many, _, _ = batch_run_us(batch, args.batch, 50, args.repeat)
        print(f"| {name} | {one:.1f} | {many:.2f} |")


if __name__ == "__main__":
    main()
