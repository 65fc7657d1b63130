"""How well the paper's published LM-7 weights predict v, as a function of the AR and RR constants.

The published net (Table 4, eq. 9, F_i = logsig) is evaluated on the chained PaperEngine rows
below 150 km/h (the paper's v max is 149), with AR = c_a v^2 and RR = c_r v recomputed from each
row's speed over a grid of (c_a, c_r). Eqs. 5-6 have c_a = 0.4257, c_r = 13; Table 5 implies
c_a = 0.368, c_r = 11.04 (`citydrive.ann.paper.table5`). The constants the net fits best are those
of the data it was trained on; against targets rounded to whole km/h it then scores about
what the paper's Table 3 reports for LM7.

    .venv/bin/python tools/bench_ann_published.py [--json]
"""

from __future__ import annotations

import argparse
import json

import numpy as np

from citydrive.ann.paper.dataset import acceleration_samples
from citydrive.ann.paper.metrics import prediction_stats
from citydrive.ann.paper.published import published_speed_kmh
from citydrive.ann.paper.table5 import table5_evidence
from citydrive.cars import load_cars
from citydrive.physics.paper import PAPER_ROLLING_COEFFICIENT, paper_air_resistance

SPEED_LIMIT_KMH = 150.0
"""Rows at or above this speed are left out: the paper's data stopped below it [km/h]."""
DRAG_GRID = np.arange(0.340, 0.4001, 0.002)
"""c_a values tried [N s^2/m^2]."""
ROLLING_GRID = np.arange(10.6, 11.61, 0.02)
"""c_r values tried [N s/m]."""


def evaluate(samples, drag_per_v2: float, rolling_per_v: float, whole_kmh: bool = False) -> dict:
    """Statistics of the published net with AR, RR from the given constants (and the exact
    speeds), against the exact speeds or, with `whole_kmh`, the speeds rounded to km/h."""
    rows = samples.with_resistances(drag_per_v2, rolling_per_v)
    rows = rows.with_whole_kmh() if whole_kmh else rows
    stats = prediction_stats(rows.speed_kmh, published_speed_kmh(rows.inputs, "logsig"))
    return {"c_a": drag_per_v2, "c_r": rolling_per_v, **stats.as_dict()}


def main() -> int:
    """Print the published net's error for eqs. 5-6, Table 5's constants and the best fit."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--json", action="store_true", help="print JSON for machines")
    args = parser.parse_args()
    cars = load_cars()
    every = acceleration_samples(cars)
    samples = every.subset(np.flatnonzero(every.speed_kmh < SPEED_LIMIT_KMH))
    evidence = table5_evidence(cars)
    engine = evaluate(samples, paper_air_resistance(cars[0], 1.0), PAPER_ROLLING_COEFFICIENT)
    table5 = evaluate(samples, evidence.drag_coefficient, evidence.rolling_coefficient)
    best = min(
        (evaluate(samples, c_a, c_r) for c_a in DRAG_GRID for c_r in ROLLING_GRID),
        key=lambda result: result["rms"],
    )
    best["c_r_over_c_a"] = best["c_r"] / best["c_a"]
    whole = evaluate(samples, best["c_a"], best["c_r"], whole_kmh=True)
    report = {
        "rows": len(samples),
        "eqs_5_6": engine,
        "table5": table5,
        "best_fit": best,
        "best_fit_whole_kmh_targets": whole,
    }
    if args.json:
        print(json.dumps(report, indent=2))
        return 0
    print(f"Published LM-7 net, F_i = logsig, on {len(samples)} chained rows below 150 km/h")
    results = (
        ("eqs. 5-6", engine),
        ("Table 5", table5),
        ("best fit", best),
        ("best, km/h", whole),
    )
    for label, result in results:
        print(
            f"  {label:<10} c_a {result['c_a']:.4f}  c_r {result['c_r']:.3f}:  RMS "
            f"{result['rms']:.4f} km/h  R2 paper {result['r2_paper']:.7f}  MAPE "
            f"{result['mape']:.4f} %"
        )
    print(f"  best fit c_r/c_a = {best['c_r_over_c_a']:.2f} m/s; 'best, km/h': targets rounded")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
