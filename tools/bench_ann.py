"""Benchmark: cost of one simulated 0.1 s step of the ANN engine against PhysicsEngine.

    python tools/bench_ann.py [--batch 1000] [--repeat 5] [--json [--engine ann|ann-step]]

Prints Markdown; with `--json`, one object with the cost of the engine `--engine` (default
`ann`; `ann-step`: the network engine) and of PhysicsEngine measured side by side in one run
[us per step and car]: one car (the manual Civic on the cruise pattern) and a batch of
`--batch` mixed cars (`bench_engines`' batch). Each figure is the best of `--repeat` runs.
The ANN engine evaluates its network only on transient steps (clutch slipping, a gear
change ending, an automatic's clutch closing), so its cost depends on the driving: the table
gives three patterns and the share of transient steps in each, and the network's evaluation
alone.
"""

from __future__ import annotations

import argparse
import json
import time

import numpy as np
from bench_engines import DT, batch_run_us, cruise_controls, single_car_us

from citydrive.ann.surrogate.engine import AnnEngine
from citydrive.ann.surrogate.step_engine import NetworkEngine
from citydrive.cars import load_car, load_cars
from citydrive.physics import Controls, PhysicsEngine
from citydrive.physics.acceleration import acceleration_run
from citydrive.physics.mathops import ArrayMath
from citydrive.physics.types import KEEP_GEAR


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


def transient_share(engine: AnnEngine, controls: list[Controls]) -> float:
    """Share of the steps on which the network is evaluated [-]."""
    from citydrive.ann.surrogate.features import step_start
    from citydrive.physics.mathops import ScalarMath

    state = engine.initial_state()
    if controls[0].gear_request is None:
        state = engine.step(state, Controls(gear_request=2), DT)
    count = 0
    for control in controls:
        request = KEEP_GEAR if control.gear_request is None else control.gear_request
        start = step_start(engine.params, state, control, request, engine.automatic, DT, ScalarMath)
        count += bool(start.transient)
        state = engine.step(state, control, DT)
    return count / len(controls)


def batch_per_car_us(engine, size: int, steps: int, repeat: int) -> tuple[float, float]:
    """Best time per step and car in a batch of `size` cars [us], and for the ANN engine
    the share of transient steps in it."""
    best, batch, controls = batch_run_us(engine, size, steps, repeat)
    share = float("nan")
    if isinstance(engine, AnnEngine):
        from citydrive.ann.surrogate.features import step_start

        start = step_start(
            engine.params, batch, controls, controls.gear_request, engine.automatic, DT, ArrayMath
        )
        share = float(np.mean(start.transient))
    return best, share


def network_us(engine: AnnEngine, repeat: int) -> float:
    """The network's evaluation alone, one input vector [us]."""
    inputs = [0.5] * len(engine.network.kept_inputs)
    best = float("inf")
    for _ in range(repeat):
        start = time.perf_counter()
        for _ in range(5000):
            engine.network.one(inputs)
        best = min(best, (time.perf_counter() - start) / 5000)
    return best * 1e6


def side_by_side(engine: str, size: int, repeat: int) -> dict[str, float]:
    """The issue's four cost figures of `engine` ("ann" or "ann-step") and PhysicsEngine."""
    civic = load_car("civic")
    fleet = [load_cars()[i % 6] for i in range(size)]
    make = AnnEngine if engine == "ann" else NetworkEngine
    controls = cruise_controls(2000)
    return {
        "engine": engine,
        "one_car_us_ann": single_car_us(make(civic), controls, repeat),
        "one_car_us_physics": single_car_us(PhysicsEngine(civic), controls, repeat),
        f"batch{size}_us_per_car_ann": batch_run_us(make(fleet), size, 50, repeat)[0],
        f"batch{size}_us_per_car_physics": batch_run_us(PhysicsEngine(fleet), size, 50, repeat)[0],
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--batch", type=int, default=1000)
    parser.add_argument("--repeat", type=int, default=5)
    parser.add_argument("--json", action="store_true")
    parser.add_argument("--engine", choices=("ann", "ann-step"), default="ann")
    args = parser.parse_args()
    if args.json:
        print(json.dumps(side_by_side(args.engine, args.batch, args.repeat), indent=2))
        return
    civic = load_car("civic")
    fleet = [load_cars()[i % 6] for i in range(args.batch)]
    print(
        "| gearbox | pattern | PhysicsEngine [us/step] | AnnEngine [us/step] | ratio | "
        "ANN transient steps |"
    )
    print("|---|---|---|---|---|---|")
    for box in ("manual", "automatic"):
        physics, ann = PhysicsEngine(civic, box), AnnEngine(civic, box)
        patterns = {
            "cruise (bench_engines)": cruise_controls(2000),
            "acceleration test": acceleration_controls(physics),
        }
        for name, controls in patterns.items():
            slow = single_car_us(physics, controls, args.repeat)
            fast = single_car_us(ann, controls, args.repeat)
            share = transient_share(ann, controls)
            print(f"| {box} | one car, {name} | {slow:.1f} | {fast:.1f} | {slow / fast:.2f} | "
                  f"{100 * share:.0f} % |")  # fmt: skip
        slow, _ = batch_per_car_us(PhysicsEngine(fleet, box), args.batch, 50, args.repeat)
        fast, share = batch_per_car_us(AnnEngine(fleet, box), args.batch, 50, args.repeat)
        print(f"| {box} | batch of {args.batch}, mixed cars, per car | {slow:.2f} | {fast:.2f} | "
              f"{slow / fast:.2f} | {100 * share:.0f} % |")  # fmt: skip
    print(
        f"\nNetwork evaluation alone (one car): {network_us(AnnEngine(civic), args.repeat):.1f} us"
    )


if __name__ == "__main__":
    main()
