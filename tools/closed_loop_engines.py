"""The careful autopilot drives every shipped lesson with two engines: faults, and the
distance driven after `--seconds` of lesson.

    python tools/closed_loop_engines.py [--engine ann] [--seconds 600] [--json]

Each lesson runs as shipped (its car, gearbox and seeds) with `PhysicsEngine` and with
`--engine`, for at most `--seconds` (a lesson that ends earlier is compared at its end).
"""

from __future__ import annotations

import argparse
import json
import tempfile
from pathlib import Path

from citydrive.lesson.catalogue import find_lesson, lesson_files
from citydrive.lesson.loop import run_lesson


def drive(name: str, engine: str, seconds: float, folder: Path) -> dict:
    """One lesson with `engine`: distance [m], faults, completed, time driven [s]."""
    spec = find_lesson(name)
    limit = seconds if spec.duration is None else min(seconds, spec.duration)
    spec = spec.with_overrides(engine=engine, duration=limit)
    out = folder / f"{name}-{engine}"
    run_lesson(spec, out)
    summary = json.loads((out / "summary.json").read_text())
    violations = json.loads((out / "violations.json").read_text())["violations"]
    return {
        "distance_m": summary["distance_m"],
        "faults": len(violations),
        "completed": summary["completed"],
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--engine", default="ann")
    parser.add_argument("--seconds", type=float, default=600.0)
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()
    rows = []
    with tempfile.TemporaryDirectory() as scratch:
        for name in sorted(lesson_files()):
            reference = drive(name, "physics", args.seconds, Path(scratch))
            other = drive(name, args.engine, args.seconds, Path(scratch))
            difference = other["distance_m"] - reference["distance_m"]
            rows.append(
                {
                    "lesson": name,
                    "physics": reference,
                    args.engine: other,
                    "distance_difference_pct": 100.0 * difference / reference["distance_m"],
                }
            )
    if args.json:
        print(json.dumps(rows, indent=2))
        return
    print(f"| lesson | physics: distance [m], faults | {args.engine}: distance [m], faults | "
          "distance difference |\n|---|---|---|---|")  # fmt: skip
    for row in rows:
        a, b = row["physics"], row[args.engine]
        print(
            f"| {row['lesson']} | {a['distance_m']:.0f}, {a['faults']} | {b['distance_m']:.0f}, "
            f"{b['faults']} | {row['distance_difference_pct']:+.2f} % |"
        )


if __name__ == "__main__":
    main()
