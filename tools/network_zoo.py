#!/usr/bin/env python3
"""Drive the careful autopilot through the network zoo and count its faults.

Usage (from the repository root)::

    python tools/network_zoo.py [--networks a,b] [--seeds 1,2,3] [--route-km 3]
        [--duration S] [--net-seed N] [--turnarounds] [--workers N] [--out DIR] [--json FILE]

Builds the zoo (`citydrive.city.zoo`) into ``OUT/networks``, then runs one headless lesson
per network and seed: a route of ``--route-km`` (or the longest of 3/4, 1/2, 1/3, 1/6 of
it that the network has), a Civic, 200 vehicles/h of traffic, driven to the end of the
route (or for at most ``--duration`` seconds). ``--net-seed`` builds other networks from
the same recipes. ``--turnarounds`` drives U-turn lessons instead: per seed, one of the
network's turnarounds a Civic can make (drawn from the seed), with a road of at least
`UTURN_ROAD` before and after it; it first prints how many turnarounds each network has
and at how many a Civic fits. Each lesson runs in its own process (libsumo holds one simulation per
process) and keeps its files in ``OUT/lessons/<network>-n<net seed>-s<seed>/``. Prints a
Markdown table of the lessons, one of totals per network and a grand total; ``--json``
writes every lesson's row.
"""

from __future__ import annotations

import argparse
import json
import multiprocessing
import os
import sys
import tempfile
import time
import traceback
import xml.etree.ElementTree as ET
from collections import Counter
from concurrent.futures import ProcessPoolExecutor, as_completed
from concurrent.futures.process import BrokenProcessPool
from dataclasses import replace
from pathlib import Path

from citydrive.city.zoo import ZOO, build_zoo
from citydrive.world import CityError

DEFAULT_OUT = Path(tempfile.gettempdir()) / "citydrive-zoo"
UTURN_ROAD = 40.0
"""A U-turn lesson has at least this much road before and after the turnaround [m]."""
ROUTE_SHARES = (1.0, 0.75, 0.5, 1 / 3, 1 / 6)
"""Route lengths tried, as shares of --route-km, until the network has one."""


def run_one(task: dict) -> dict:
    """One lesson (in a worker process): its row for the tables; never raises."""
    row = empty_row(task)
    started = time.perf_counter()
    try:
        import numpy as np

        from citydrive.lesson.loop import run_lesson
        from citydrive.lesson.spec import spot_lesson
        from citydrive.world import RoadGeometry

        net = Path(task["net"])
        geometry = RoadGeometry.load(net)
        rng = np.random.default_rng(task["seed"])
        if task.get("turnarounds"):
            edges = uturn_route(geometry, rng)
            row["asked_m"] = geometry.route_length(edges)
            spec = replace(spot_lesson(net, 0.0, task["seed"]), route_edges=edges)
            spec = replace(spec, route_length=None)
        else:
            row["asked_m"] = route_length_on(geometry, task)
            spec = spot_lesson(net, row["asked_m"], task["seed"])
        out = Path(task["out_dir"])
        started = time.perf_counter()
        run_lesson(spec.with_overrides(duration=task["duration"]), out)
        row["wall_s"] = time.perf_counter() - started
        summary = json.loads((out / "summary.json").read_text(encoding="utf-8"))
        violations = json.loads((out / "violations.json").read_text(encoding="utf-8"))
        lesson = json.loads((out / "lesson.json").read_text(encoding="utf-8"))
        row["route_m"] = geometry.route_length(lesson["route_edges"])
        row.update(
            distance_m=summary["distance_m"],
            completed=summary["completed"],
            reason=summary["reason"],
            simulated_s=summary["simulated_seconds"],
            faults=dict(Counter(v["rule"] for v in violations["violations"])),
            severities=dict(Counter(v["severity"] for v in violations["violations"])),
        )
    except Exception as error:
        row["wall_s"] = row["wall_s"] or time.perf_counter() - started
        where = traceback.extract_tb(error.__traceback__)[-1]
        row["error"] = (
            f"{type(error).__name__}: {error} ({Path(where.filename).name}:{where.lineno})"
        )
    return row


def route_length_on(geometry, task: dict) -> float:
    """The longest of the `ROUTE_SHARES` of the task's route length the network has [m]:
    the lesson draws the same route from the same length and seed."""
    import numpy as np

    for share in ROUTE_SHARES:
        length = task["route_km"] * 1000.0 * share
        try:
            geometry.route_of_length(length, np.random.default_rng(task["seed"]))
        except CityError as why:
            no_route = why
            continue
        return length
    raise no_route


def uturn_places(geometry) -> tuple[list[tuple[str, str, str, str]], int]:
    """Routes (road before, road in, road back, road after) through each turnaround of the
    network that a Civic can make, with at least `UTURN_ROAD` m of road before and after,
    and the number of the network's turnarounds open to cars."""
    from citydrive.cars import load_car
    from citydrive.world.turnaround import turnaround_links

    car = load_car("civic")
    graph = geometry.drive_graph
    places, turnarounds = [], 0
    for edge in sorted(geometry.passenger_edges):
        back = geometry.opposite_edge(edge)
        if back is None or not turnaround_links(geometry, edge, back):
            continue
        turnarounds += 1
        before = sorted(
            e for e in geometry.passenger_edges
            if graph.follows(e, edge) and geometry.edge_length(e) >= UTURN_ROAD
        )  # fmt: skip
        after = sorted(
            e for e, _ in graph.next_edges(back) if geometry.edge_length(e) >= UTURN_ROAD
        )
        if not before or not after or geometry.edge_length(edge) < UTURN_ROAD:
            continue
        route = (before[0], edge, back, after[0])
        try:
            geometry.check_route(route, car)
        except CityError:
            continue
        places.append(route)
    return places, turnarounds


def uturn_route(geometry, rng) -> tuple[str, ...]:
    """One of the network's U-turn routes (`uturn_places`), drawn with `rng`."""
    places, turnarounds = uturn_places(geometry)
    if not places:
        raise CityError(f"none of the {turnarounds} turnarounds of the network fits a Civic")
    return places[int(rng.integers(len(places)))]


def run_all(tasks: list[dict], workers: int) -> list[dict]:
    """Every task's row, `workers` lessons at a time; a task whose worker died is rerun
    alone, so one crash costs one row."""
    rows, crashed = [], []
    context = multiprocessing.get_context("spawn")
    with ProcessPoolExecutor(workers, mp_context=context, max_tasks_per_child=1) as pool:
        futures = {pool.submit(run_one, task): task for task in tasks}
        for future in as_completed(futures):
            task = futures[future]
            try:
                rows.append(future.result())
                how = ending(rows[-1])
            except BrokenProcessPool:
                crashed.append(task)
                how = "worker died; to be run again alone"
            done = f"{len(rows) + len(crashed)}/{len(tasks)}"
            print(f"  {done} {task['network']} s{task['seed']}: {how}", file=sys.stderr, flush=True)
    for task in crashed:
        with ProcessPoolExecutor(1, mp_context=context, max_tasks_per_child=1) as pool:
            try:
                rows.append(pool.submit(run_one, task).result())
            except BrokenProcessPool as error:
                rows.append({**empty_row(task), "error": f"worker process died: {error}"})
    return rows


def empty_row(task: dict) -> dict:
    """The row of a lesson that has not run (yet)."""
    row = {**task, "distance_m": 0.0, "completed": False, "reason": "", "faults": {}}
    row.update(severities={}, simulated_s=0.0, wall_s=0.0, asked_m=None, route_m=None)
    row["error"] = None
    return row


def ending(row: dict) -> str:
    """How a lesson ended, for the table."""
    if row.get("error"):
        text = " ".join(row["error"].split()).replace("|", "/")
        return f"error: {text[:200]}"
    if not row["completed"]:
        return row["reason"]
    if row["route_m"] and row["distance_m"] < 0.95 * row["route_m"]:
        return f"{row['reason']} {row['distance_m'] / row['route_m']:.0%} along the route"
    return "completed"


def fault_text(faults: dict) -> str:
    """``off_road×2, indicator×1``, most frequent first; ``-`` for none."""
    ordered = sorted(faults.items(), key=lambda item: (-item[1], item[0]))
    return ", ".join(f"{rule}×{count}" for rule, count in ordered) or "-"


def totals(rows: list[dict]) -> dict:
    """Lessons, km driven, faults, faults per km, errors and real-time factor of `rows`."""
    km = sum(row["distance_m"] for row in rows) / 1000.0
    faults = sum(sum(row["faults"].values()) for row in rows)
    wall = sum(row["wall_s"] for row in rows if not row.get("error"))
    simulated = sum(row["simulated_s"] for row in rows if not row.get("error"))
    return {
        "lessons": len(rows),
        "km": km,
        "faults": faults,
        "faults_per_km": faults / km if km > 0 else float("nan"),
        "errors": sum(bool(row.get("error")) for row in rows),
        "completed": sum(ending(row) == "completed" for row in rows),
        "rtf": simulated / wall if wall > 0 else float("nan"),
    }


def print_tables(rows: list[dict], order: list[str]) -> None:
    """The lessons, the totals per network and the grand total, as Markdown."""
    print("| network | seed | route km | km driven | ended | faults |")
    print("|---|---|---|---|---|---|")
    for row in rows:
        route = f"{row['route_m'] / 1000:.2f}" if row.get("route_m") else "-"
        print(
            f"| {row['network']} | {row['seed']} | {route} | {row['distance_m'] / 1000:.2f} "
            f"| {ending(row)} | {fault_text(row['faults'])} |"
        )
    print()
    print("| network | lessons | completed | km | faults | faults/km | errors | real-time factor |")
    print("|---|---|---|---|---|---|---|---|")
    for name in order:
        t = totals([row for row in rows if row["network"] == name])
        print(
            f"| {name} | {t['lessons']} | {t['completed']} | {t['km']:.2f} | {t['faults']} "
            f"| {t['faults_per_km']:.3f} | {t['errors']} | {t['rtf']:.0f} |"
        )
    t = totals(rows)
    print(
        f"| **all** | {t['lessons']} | {t['completed']} | {t['km']:.2f} | {t['faults']} "
        f"| {t['faults_per_km']:.3f} | {t['errors']} | {t['rtf']:.0f} |"
    )


def network_features(net_path: Path) -> dict[str, object]:
    """What a network holds: road edges, their length [km], bounding-box area [km²],
    junctions by type, cluster junctions, roundabouts, pedestrian-only and bicycle-only
    lanes, U-turn connections, edges under 25 m and the longest lane inside a junction [m]."""
    found = {"edges": 0, "peds": 0, "bikes": 0, "uturns": 0, "rings": 0, "short": 0}
    length = longest_internal = area = 0.0
    junctions: dict[str, int] = {}
    clusters = 0
    for _, element in ET.iterparse(net_path):
        if element.tag == "edge":
            lanes = element.findall("lane")
            lane_lengths = [float(lane.get("length", 0)) for lane in lanes]
            if element.get("function") == "internal":
                longest_internal = max([longest_internal, *lane_lengths])
            elif element.get("function") is None:
                found["edges"] += 1
                length += lane_lengths[0]
                found["short"] += lane_lengths[0] < 25.0
                found["peds"] += sum(lane.get("allow") == "pedestrian" for lane in lanes)
                found["bikes"] += sum(lane.get("allow") == "bicycle" for lane in lanes)
        elif element.tag == "junction" and element.get("type") != "internal":
            junctions[element.get("type")] = junctions.get(element.get("type"), 0) + 1
            clusters += element.get("id").startswith("cluster")
        elif element.tag == "connection" and element.get("dir") == "t":
            found["uturns"] += not element.get("from").startswith(":")
        elif element.tag == "roundabout":
            found["rings"] += 1
        elif element.tag == "location":
            x0, y0, x1, y1 = map(float, element.get("convBoundary").split(","))
            area = (x1 - x0) * (y1 - y0) / 1e6
    return {
        "edges": found["edges"], "road_km": round(length / 1000.0, 2), "area_km2": round(area, 2),
        "junction_types": dict(sorted(junctions.items())), "cluster_junctions": clusters,
        "roundabouts": found["rings"], "pedestrian_only_lanes": found["peds"],
        "bicycle_only_lanes": found["bikes"], "turnaround_connections": found["uturns"],
        "short_edges": found["short"], "longest_internal_lane_m": round(longest_internal, 1),
    }  # fmt: skip


def print_networks(paths: dict[str, Path]) -> None:
    """What each zoo network holds, as Markdown."""
    print("| network | edges | road km | km² | junction types | roundabouts | clusters "
          "| ped-only lanes | bike-only lanes | U-turn connections | edges < 25 m |")  # fmt: skip
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for name, path in paths.items():
        f = network_features(path)
        kinds = ", ".join(f"{kind} {n}" for kind, n in f["junction_types"].items())
        print(
            f"| {name} | {f['edges']} | {f['road_km']} | {f['area_km2']} | {kinds} "
            f"| {f['roundabouts']} | {f['cluster_junctions']} | {f['pedestrian_only_lanes']} "
            f"| {f['bicycle_only_lanes']} | {f['turnaround_connections']} | {f['short_edges']} |"
        )
    print()


def print_uturn_places(paths: dict[str, Path]) -> None:
    """How many turnarounds each network has and through how many a Civic's U-turn fits."""
    from citydrive.world import RoadGeometry

    print("| network | turnarounds open to cars | U-turn routes a Civic fits |")
    print("|---|---|---|")
    for name, path in paths.items():
        places, turnarounds = uturn_places(RoadGeometry.load(path))
        print(f"| {name} | {turnarounds} | {len(places)} |")
    print()


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--networks", help="comma-separated zoo names (default: all)")
    parser.add_argument("--seeds", default="1,2,3", help="comma-separated lesson seeds")
    parser.add_argument("--route-km", type=float, default=3.0, help="route length [km]")
    parser.add_argument(
        "--duration", type=float, help="longest lesson [s] (default: to the end of the route)"
    )
    parser.add_argument(
        "--net-seed", type=int, default=1, help="seed the zoo's networks are built with"
    )
    parser.add_argument(
        "--turnarounds", action="store_true", help="U-turn lessons instead of drawn routes"
    )
    parser.add_argument("--workers", type=int, default=os.cpu_count() or 1)
    parser.add_argument("--out", type=Path, default=DEFAULT_OUT, help="networks and lessons")
    parser.add_argument("--json", type=Path, help="write every lesson's row here")
    args = parser.parse_args(argv)
    names = args.networks.split(",") if args.networks else None
    seeds = [int(seed) for seed in args.seeds.split(",")]

    started = time.perf_counter()
    try:
        paths = build_zoo(args.out / "networks", names, seed=args.net_seed)
    except CityError as error:
        print(f"network_zoo: {error}", file=sys.stderr)
        return 2
    built = time.perf_counter() - started
    print(f"zoo of {len(paths)} networks ready in {built:.1f} s in {args.out / 'networks'}\n")
    print_networks(paths)
    if args.turnarounds:
        print_uturn_places(paths)
    sys.stdout.flush()
    tasks = [
        {
            "network": name, "net": str(path), "seed": seed, "route_km": args.route_km,
            "duration": args.duration, "turnarounds": args.turnarounds,
            "out_dir": str(args.out / ("uturns" if args.turnarounds else "lessons")
                           / f"{name}-n{args.net_seed}-s{seed}"),
        }
        for name, path in paths.items()
        for seed in seeds
    ]  # fmt: skip
    started = time.perf_counter()
    rows = run_all(tasks, max(1, args.workers))
    ran = time.perf_counter() - started
    order = [recipe.name for recipe in ZOO if recipe.name in paths]
    rows.sort(key=lambda row: (order.index(row["network"]), row["seed"]))
    print_tables(rows, order)
    print(
        f"\n{len(rows)} lessons in {ran:.0f} s with {args.workers} workers; "
        f"lesson files in {args.out / 'lessons'}"
    )
    if args.json:
        args.json.write_text(json.dumps(rows, indent=2), encoding="utf-8")
    return 0


if __name__ == "__main__":
    sys.exit(main())
