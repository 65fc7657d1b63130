"""`citydrive accel --car NAME [--engine ...] [--json]`: the magazine acceleration test."""

from __future__ import annotations

import argparse
import json

from citydrive.cars import load_car
from citydrive.lesson.engines import ENGINE_NAMES, make_engine
from citydrive.physics.acceleration import TARGET_SPEEDS_KMH, acceleration_run


def register(commands) -> None:
    """Add the `accel` subcommand."""
    parser = commands.add_parser(
        "accel", help="full throttle from rest: 0-50/0-100/0-130 km/h times"
    )
    parser.add_argument("--car", required=True, help="car name (see `citydrive cars`) or YAML path")
    parser.add_argument("--engine", default="physics", choices=ENGINE_NAMES)
    parser.add_argument("--json", action="store_true", help="print JSON for machines")
    parser.set_defaults(run=run)


def report(car_name: str, engine_name: str) -> dict:
    """The test's result as the JSON object `--json` prints."""
    car = load_car(car_name)
    result = acceleration_run(make_engine(engine_name, car))
    times = {str(k): _round(result.times[k]) for k in TARGET_SPEEDS_KMH}
    reference = None
    deviation = None
    if car.reference_times is not None:
        reference = {str(k): car.reference_times.get(k) for k in TARGET_SPEEDS_KMH}
        deviation = {
            str(k): _round(100.0 * (result.times[k] - ref) / ref, 1)
            if ref is not None and result.times[k] is not None
            else None
            for k, ref in car.reference_times.items()
        }
    return {
        "car": car.name,
        "engine": engine_name,
        "times_s": times,
        "reference_s": reference,
        "deviation_pct": deviation,
        "shift_rule": result.shift_rule,
    }


def run(args: argparse.Namespace) -> int:
    """Run the test and print it."""
    result = report(args.car, args.engine)
    if args.json:
        print(json.dumps(result, indent=2))
        return 0
    print(f"{result['car']} with the {result['engine']} engine; {result['shift_rule']}")
    print(f"{'':>8} {'time s':>8} {'reference s':>12} {'deviation':>10}")
    for key in result["times_s"]:
        time = result["times_s"][key]
        ref = (result["reference_s"] or {}).get(key)
        dev = (result["deviation_pct"] or {}).get(key)
        print(
            f"0-{key:<6} {_text(time, '.2f'):>8} {_text(ref, '.1f'):>12} "
            f"{_text(dev, '+.1f', '%'):>10}"
        )
    return 0


def _round(value: float | None, digits: int = 2) -> float | None:
    return None if value is None else round(value, digits)


def _text(value: float | None, spec: str, unit: str = "") -> str:
    return "-" if value is None else f"{value:{spec}}{unit}"
