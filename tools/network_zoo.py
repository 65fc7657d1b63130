#!/usr/bin/env python3
"""Drive the careful autopilot through the network zoo and count its faults.

Usage (from the repository root)::

    citydrive batch batches/network-zoo.yaml --out OUT     # the lessons (any executor)
    python tools/network_zoo.py --out OUT [--json FILE]     # the zoo's tables

    python tools/network_zoo.py [--networks a,b] [--seeds 1,2,3] [--route-km 3]
        [--duration S] [--net-seed N] [--turnarounds] [--workers N] [--out DIR] [--json FILE]

The zoo's lessons are the batch file ``batches/network-zoo.yaml`` (`citydrive.batch`): one
headless lesson per zoo network (`citydrive.city.zoo`, built into ``OUT/networks``) and
seed, a route of ``--route-km`` (or the longest of 3/4, 1/2, 1/3, 1/6 of it that the network
has), a Civic, 200 vehicles/h of traffic, driven to the end of the route (or for at most
``--duration`` seconds). This tool runs that batch into OUT — or the batch its flags give
(``--net-seed`` builds other networks from the same recipes) — the lessons already there
are not run again, so after ``citydrive batch`` it only reads the results. ``--turnarounds``
drives U-turn lessons instead: per seed, one of the network's turnarounds a Civic can make
(drawn from the seed), with a road of at least `UTURN_ROAD` before and after it; it first
prints how many turnarounds each network has and at how many a Civic fits. Prints a Markdown
table of the lessons, one of totals per network and a grand total; ``--json`` writes every
lesson's row.
"""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
import time
import xml.etree.ElementTree as ET
from dataclasses import replace
from pathlib import Path

import numpy as np

from citydrive.batch.executor import ProcessPool
from citydrive.batch.keys import lesson_key
from citydrive.batch.runner import run_batch
from citydrive.batch.spec import load_batch, parse_batch
from citydrive.batch.store import RESULTS_NAME, ResultStore
from citydrive.batch.tasks import LessonTask, expand
from citydrive.city.zoo import ZOO
from citydrive.lesson.spec import spot_lesson
from citydrive.world import CityError, RoadGeometry

DEFAULT_OUT = Path(tempfile.gettempdir()) / "citydrive-zoo"
BATCH_FILE = Path(__file__).resolve().parents[1] / "batches" / "network-zoo.yaml"
"""The zoo's lessons as a batch file."""
UTURN_ROAD = 40.0
"""A U-turn lesson has at least this much road before and after the turnaround [m]."""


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


def uturn_tasks(paths: dict[str, Path], seeds: list[int], duration, out: Path) -> list:
    """One U-turn lesson per network and seed (`uturn_route`), as batch tasks."""
    tasks = []
    for name, path in paths.items():
        geometry = RoadGeometry.load(path)
        for seed in seeds:
            try:
                edges = uturn_route(geometry, np.random.default_rng(seed))
            except CityError as why:
                print(f"  {name} s{seed}: {why}", file=sys.stderr)
                continue
            spec = replace(spot_lesson(path, 0.0, seed), route_edges=edges, route_length=None)
            spec = spec.with_overrides(duration=duration)
            tasks.append(LessonTask(len(tasks), lesson_key(spec), "uturn", name, spec, out))
    return tasks


def zoo_rows(out: Path, tasks: list) -> list[dict]:
    """The rows of `tasks` from the batch's results, each with the route's length
    (``route_m``, from its lesson.json) and its faults by rule (``faults``)."""
    with ResultStore(out / RESULTS_NAME) as store:
        by_key = {row["key"]: row for row in store.rows()}
    rows, geometries = [], {}
    for task in tasks:
        row = dict(by_key[task.key], faults=by_key[task.key]["rules"], route_m=None)
        lesson = out / row["folder"] / "lesson.json"
        if row["error"] is None and lesson.is_file():
            net = out / row["network_file"]
            if net not in geometries:
                geometries[net] = RoadGeometry.load(net)
            edges = json.loads(lesson.read_text(encoding="utf-8"))["route_edges"]
            row["route_m"] = geometries[net].route_length(edges)
        rows.append(row)
    return rows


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
    print("| network | turnarounds open to cars | U-turn routes a Civic fits |")
    print("|---|---|---|")
    for name, path in paths.items():
        places, turnarounds = uturn_places(RoadGeometry.load(path))
        print(f"| {name} | {turnarounds} | {len(places)} |")
    print()


def zoo_batch(args: argparse.Namespace):
    """The shipped zoo batch file, or the batch the flags ask for."""
    flags = ("networks", "seeds", "route_km", "duration", "net_seed")
    if not any(getattr(args, flag) is not None for flag in flags):
        return load_batch(BATCH_FILE)
    names = args.networks.split(",") if args.networks else [recipe.name for recipe in ZOO]
    document = {
        "name": "Network zoo",
        "networks": [f"zoo:{name}" for name in names],
        "seeds": [int(seed) for seed in (args.seeds or "1,2,3").split(",")],
        "route_km": args.route_km or 3.0,
        "duration_s": args.duration,
        "net_seed": args.net_seed or 1,
    }
    return parse_batch(document, Path("command line"))


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--networks", help="comma-separated zoo names (default: all)")
    parser.add_argument("--seeds", help="comma-separated lesson seeds (default: 1,2,3)")
    parser.add_argument("--route-km", type=float, help="route length [km] (default: 3)")
    parser.add_argument(
        "--duration", type=float, help="longest lesson [s] (default: to the end of the route)"
    )
    parser.add_argument("--net-seed", type=int, help="seed the zoo's networks are built with")
    parser.add_argument(
        "--turnarounds", action="store_true", help="U-turn lessons instead of drawn routes"
    )
    parser.add_argument("--workers", type=int, help="lessons at once (default: the cores)")
    parser.add_argument("--out", type=Path, default=DEFAULT_OUT, help="the batch's folder")
    parser.add_argument("--json", type=Path, help="write every lesson's row here")
    args = parser.parse_args(argv)
    out = args.out.resolve()
    started = time.perf_counter()
    try:
        batch = zoo_batch(args)
        tasks = expand(batch, out)
    except (CityError, ValueError) as error:
        print(f"network_zoo: {error}", file=sys.stderr)
        return 2
    paths = {task.network: task.spec.network for task in tasks}
    built = time.perf_counter() - started
    print(f"zoo of {len(paths)} networks ready in {built:.1f} s in {out / 'networks'}\n")
    print_networks(paths)
    if args.turnarounds:
        print_uturn_places(paths)
        seeds = sorted({task.spec.seed for task in tasks})
        tasks = uturn_tasks(paths, seeds, batch.blocks[0].duration, out)
    sys.stdout.flush()
    started = time.perf_counter()
    pool = ProcessPool(args.workers)
    run = run_batch(tasks, out, pool, title="Network zoo")
    ran = time.perf_counter() - started
    rows = zoo_rows(out, tasks)
    print_tables(rows, list(paths))
    print(
        f"\n{len(rows)} lessons ({run.ran} run now, {run.skipped} done before) in {ran:.0f} s "
        f"with {pool.workers} workers; lesson files in {out / 'lessons'}, summary in {run.summary}"
    )
    if args.json:
        args.json.write_text(json.dumps(rows, indent=2), encoding="utf-8")
    return 0


if __name__ == "__main__":
    sys.exit(main())
