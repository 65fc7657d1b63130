"""Benchmark: a headless lesson in traffic against bare SUMO with the same traffic and seed.

    python tools/bench_lesson.py [--vph 5000] [--seconds 600] [--lesson long-mixed] [--json]

Prints the wall-time ratio (lesson / bare SUMO), the real-time factor, and the time per tick
spent in each room, as Markdown for BENCHMARKS.md; with `--json` one object instead, with
`ratio`, `sumo_step_ms_per_tick`, `rooms_ms_per_tick` (our rooms: driver, engine, move,
snapshot, rules, log), `rooms_share_of_sumo_step` and one `<room>_ms_per_tick` each.
"""

from __future__ import annotations

import argparse
import json
import tempfile
import time
from pathlib import Path

from citydrive.city.city import bare_run
from citydrive.lesson.catalogue import find_lesson
from citydrive.lesson.loop import run_lesson


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--lesson", default="long-mixed")
    parser.add_argument("--vph", type=float, default=5000.0, help="background departures per hour")
    parser.add_argument("--seconds", type=float, default=600.0)
    parser.add_argument("--json", action="store_true", help="print one JSON object")
    args = parser.parse_args()
    spec = find_lesson(args.lesson).with_overrides(duration=args.seconds, traffic_vph=args.vph)
    bare_run(spec.network, spec.seed, args.vph, 5.0)  # make and cache the traffic file first

    bare = bare_run(spec.network, spec.seed, args.vph, args.seconds)
    with tempfile.TemporaryDirectory() as out:
        began = time.perf_counter()
        outcome = run_lesson(spec, Path(out))
        lesson_wall = time.perf_counter() - began
    times = outcome.times
    per_tick = {
        "driver (autopilot)": times.driver,
        "engine": times.engine,
        "city: move ego": times.city_move,
        "city: simulationStep": times.city_step,
        "snapshot": times.snapshot,
        "rule book": times.rules,
        "log (lesson and world logs)": times.listeners,
    }
    ticks = max(times.ticks, 1)
    ours = {
        "driver": times.driver,
        "engine": times.engine,
        "move": times.city_move,
        "snapshot": times.snapshot,
        "rules": times.rules,
        "log": times.listeners,  # the lesson's only listener here writes its logs
    }
    step_ms = 1e3 * times.city_step / ticks
    rooms_ms = 1e3 * sum(ours.values()) / ticks
    if args.json:
        result = {
            "lesson": spec.name,
            "simulated_s": outcome.simulated_seconds,
            "vph": args.vph,
            "mean_vehicles": bare.mean_vehicles,
            "bare_wall_s": bare.wall_time,
            "lesson_wall_s": lesson_wall,
            "ratio": lesson_wall / bare.wall_time,
            "sumo_step_ms_per_tick": step_ms,
            "rooms_ms_per_tick": rooms_ms,
            "rooms_share_of_sumo_step": rooms_ms / step_ms if step_ms > 0 else None,
            **{f"{room}_ms_per_tick": 1e3 * value / ticks for room, value in ours.items()},
        }
        print(json.dumps(result, indent=2))
        return
    print(
        f"lesson '{spec.name}', {args.seconds:.0f} s simulated, {args.vph:.0f} veh/h "
        f"(mean {bare.mean_vehicles:.0f} vehicles in the network), seed {spec.seed}"
    )
    print()
    print("| run | wall time [s] | real-time factor |")
    print("|---|---|---|")
    print(f"| bare SUMO, no ego | {bare.wall_time:.2f} | {args.seconds / bare.wall_time:.0f}x |")
    print(
        f"| headless lesson | {lesson_wall:.2f} | {outcome.simulated_seconds / lesson_wall:.0f}x |"
    )
    print(f"\nratio lesson / bare SUMO: **{lesson_wall / bare.wall_time:.2f}** (goal <= 1.25)\n")
    print("| room | ms per tick |")
    print("|---|---|")
    for room, seconds in per_tick.items():
        print(f"| {room} | {1e3 * seconds / max(times.ticks, 1):.3f} |")
    print(f"| whole tick (wall / ticks) | {1e3 * lesson_wall / max(times.ticks, 1):.3f} |")
    print(
        f"\nour rooms (driver, engine, move, snapshot, rules, log): {rooms_ms:.3f} ms a tick, "
        f"{100 * rooms_ms / step_ms:.0f} % of SUMO's step ({step_ms:.3f} ms; goal <= 12 %)"
    )


if __name__ == "__main__":
    main()
