"""`citydrive cars [--json]`: the cars there are, the shipped ones and the user's own
(`cars.user_cars_directory`)."""

from __future__ import annotations

import argparse
import json

from citydrive.cars import load_cars
from citydrive.cars.loader import load_car, user_car_names


def register(commands) -> None:
    """Add the `cars` subcommand."""
    parser = commands.add_parser("cars", help="list the cars (mass, torque, power, gears)")
    parser.add_argument("--json", action="store_true", help="print JSON for machines")
    parser.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    """List every car file."""
    shipped = load_cars()
    known = {car.name for car in shipped}
    own = [load_car(name) for name in user_car_names() if name not in known]
    rows = [
        {
            "name": car.name,
            "own": car in own,
            "model": car.model,
            "mass_kg": car.mass,
            "peak_torque_nm": car.peak_torque,
            "peak_torque_rpm": round(car.peak_torque_rpm),
            "peak_power_kw": round(car.peak_power / 1e3, 1),
            "peak_power_rpm": round(car.peak_power_rpm),
            "gears": list(car.gear_ratios),
            "differential_ratio": car.differential_ratio,
        }
        for car in (*shipped, *own)
    ]
    if args.json:
        print(json.dumps(rows, indent=2))
        return 0
    columns = ("mass kg", "torque Nm@rpm", "power kW@rpm")
    print(f"{'name':<8} {'model':<38} {columns[0]:>7} {columns[1]:>14} {columns[2]:>13}  gears")
    for r in rows:
        torque = f"{r['peak_torque_nm']:.0f}@{r['peak_torque_rpm']}"
        power = f"{r['peak_power_kw']:.1f}@{r['peak_power_rpm']}"
        gears = "/".join(f"{g:g}" for g in r["gears"]) + f" x {r['differential_ratio']:g}"
        mass = f"{r['mass_kg']:.0f}"
        print(f"{r['name']:<8} {r['model']:<38} {mass:>7} {torque:>14} {power:>13}  {gears}")
    return 0
