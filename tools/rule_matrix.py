"""The rule matrix: each misbehaviour demonstration against each rule, violation counts.

    citydrive batch batches/rule-matrix.yaml --out OUT/city     # the lessons (any executor)
    python tools/rule_matrix.py [--zoo] [--networks a,b,c] [--seed N] [--workers N] [--out OUT]

The artificial city's demonstrations (`citydrive.lesson.demonstrations`) and a careful drive
of every shipped lesson are the batch file ``batches/rule-matrix.yaml`` (written from the
demonstrations by ``--write-batch``); this tool runs it into ``OUT/city`` with
`citydrive.batch` (the lessons already there are not run again) and reads the table from
the batch's rows. It prints a Markdown table for BENCHMARKS.md; the diagonal should be 1 and
the rest 0. A last row sums the careful lessons, which should give no violation.

With ``--zoo`` every knob is also demonstrated on the zoo's networks (`citydrive.city.zoo`,
all but the artificial city unless ``--networks`` names some): the careful lesson made on
the spot (`spot_lesson`, seed ``--seed``) is driven on each network, its log gives the place
for each knob (`citydrive.lesson.zoo_demonstrations`), and the same lesson is driven again
with the knob there. Where a network has no place for a knob with that seed, the next two
seeds are tried; a knob placed on fewer than three networks is also tried on networks built
from the same recipes with other seeds (``name/n2``: net seed 2). A second table has one row
per knob and network, and a summary line. These lessons are batches too (``OUT/zoo``).

From the batches' folders it checks that every fault was shown live with the severity it was
recorded with, that the rule book run again over each lesson's world log (``citydrive batch
--rescore``, into ``OUT/rescored``) finds exactly what was recorded, and that no message
names a network id.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import sys
import tempfile
import time
import xml.etree.ElementTree as ET
from collections import Counter
from pathlib import Path

import yaml

from citydrive.batch.executor import ProcessPool, default_workers
from citydrive.batch.keys import lesson_key
from citydrive.batch.rescore_work import rescore_tasks
from citydrive.batch.runner import run_batch
from citydrive.batch.spec import load_batch
from citydrive.batch.store import RESULTS_NAME, ResultStore
from citydrive.batch.tasks import SPOT, LessonTask, expand
from citydrive.city.zoo import ZOO, build_network
from citydrive.lesson.careful_run import CarefulRun
from citydrive.lesson.catalogue import lesson_files
from citydrive.lesson.demonstrations import DEMONSTRATIONS
from citydrive.lesson.spec import spot_lesson
from citydrive.lesson.zoo_demonstrations import FINDERS, KNOB_RULES, NoPlace, plan_demonstration
from citydrive.rules.registry import RULE_CLASSES
from citydrive.world import CityError, RoadGeometry
from citydrive.world.set_pieces import set_piece_document

DEFAULT_OUT = Path(tempfile.gettempdir()) / "citydrive-rule-matrix"
ROUTE_LENGTH = 3000.0
"""Route of the zoo lessons [m] (shorter where a network has no route that long)."""
ROUTE_SHARES = (1.0, 0.75, 0.5, 1 / 3)
SEEDS_PER_NETWORK = 3
"""Seeds tried on a network for a knob without a place there."""
NETWORKS_PER_KNOB = 3
"""Each knob is demonstrated on at least this many zoo networks."""
NET_SEEDS = (1, 2, 3)
"""Seeds of the zoo's network builds tried, in turn, for knobs short of networks."""
RULES = list(RULE_CLASSES)
BATCH_FILE = Path(__file__).resolve().parents[1] / "batches" / "rule-matrix.yaml"
"""The artificial city's demonstrations and careful lessons as a batch file."""


def shown_as_recorded(out: Path, violations: list[dict]) -> list[bool]:
    """Per violation: True if the last live warning of its rule from its start to the tick
    that decided it (the log's violation event; the lesson's end for one still open then)
    had the severity recorded."""
    from citydrive.lesson.log import read_log

    ticks = read_log(out).ticks
    shown = [
        (tick["t"], event["rule"], event["severity"])
        for tick in ticks
        for event in tick["events"]
        if event["type"] == "warning"
    ]
    decided = {
        (event["rule"], event["t_start"]): tick["t"]
        for tick in ticks
        for event in tick["events"]
        if event["type"] == "violation"
    }
    end = ticks[-1]["t"] if ticks else 0.0
    same = []
    for v in violations:
        until = decided.get((v["rule"], v["t_start"]), end)
        last = [s for t, rule, s in shown if rule == v["rule"] and v["t_start"] <= t <= until]
        same.append(bool(last) and last[-1] == v["severity"])
    return same


def messages_with_ids(network: Path, violations: list[dict]) -> list[str]:
    """The messages that name one of the network's edge or junction ids (an id of digits
    only where it stands as a place: after 'on', 'onto' or 'junction')."""
    import re

    from citydrive.world import RoadGeometry

    net = RoadGeometry.load(Path(network)).net
    ids = {e.getID() for e in net.getEdges(withInternal=True)} | {n.getID() for n in net.getNodes()}
    found = []
    for v in violations:
        words = re.findall(r"[\w:#.-]+", v["message"])
        named = [
            word
            for before, word in zip(["", *words], words, strict=False)
            if word in ids and (not word.isdigit() or before in ("on", "onto", "junction"))
        ]
        if named:
            found.append(v["message"])
    return found


FOLDERS: list[Path] = []
"""Every lesson folder of the runs, for the re-scoring check."""
IDS: list[str] = []
"""Messages of the runs that name a network id."""
SHOWN: list[bool] = []
"""Every fault of the runs: was it shown live with the severity recorded?"""


def batch_document() -> dict:
    """`BATCH_FILE`'s content: one block per demonstration, then every shipped lesson
    driven carefully."""
    blocks = []
    for demo in DEMONSTRATIONS:
        block = {"lessons": [demo.lesson], "misbehave": [demo.knob], "duration_s": demo.duration}
        if demo.traffic_vph is not None:
            block["traffic_vph"] = demo.traffic_vph
        if demo.set_pieces:
            block["set_pieces"] = [set_piece_document(piece) for piece in demo.set_pieces]
        blocks.append(block)
    blocks.append({"lessons": list(lesson_files())})
    return {"name": "Rule matrix: the artificial city", "blocks": blocks}


def check_folders(out: Path, rows: list[dict]) -> None:
    """Add the lessons of `rows` (run into `out`) to the checks: shown live as recorded,
    messages naming a network id."""
    for row in rows:
        if row["error"]:
            continue
        folder = out / row["folder"]
        violations = json.loads((folder / "violations.json").read_text())["violations"]
        SHOWN.extend(shown_as_recorded(folder, violations))
        IDS.extend(messages_with_ids(out / row["network_file"], violations))
        FOLDERS.append(folder)


def run_lessons(tasks: list[LessonTask], out: Path, workers: int, what: str) -> list[dict]:
    """Every task's row, in the order of `tasks`: a batch into `out` (what is done there
    already is not run again)."""
    if not tasks:
        return []
    print(f"  {len(tasks)} {what}", file=sys.stderr, flush=True)
    run_batch(tasks, out, ProcessPool(workers), title=f"Rule matrix: {what}")
    with ResultStore(out / RESULTS_NAME) as store:
        by_key = {row["key"]: row for row in store.rows()}
    rows = [by_key[task.key] for task in tasks]
    check_folders(out, rows)
    return rows


def spot_tasks(specs: list[tuple[str, object]], out: Path) -> list[LessonTask]:
    """Batch tasks of lessons made on the spot: (network label, spec) each."""
    return [
        LessonTask(i, lesson_key(spec), SPOT, label.replace("/", "-"), spec, out)
        for i, (label, spec) in enumerate(specs)
    ]


def rescored_as_recorded(out: Path, workers: int) -> list[bool]:
    """Per lesson checked: does the rule book run again over its world log (a re-scoring
    batch into `out`) find exactly the violations it recorded (rule, severity, start, end)?"""
    tasks = rescore_tasks(FOLDERS, None, out)
    run_batch(tasks, out, ProcessPool(workers), title="Rule matrix: re-scored")

    def keys(found):
        return sorted((v["rule"], v["severity"], v["t_start"], v["t_end"]) for v in found)

    with ResultStore(out / RESULTS_NAME) as store:
        rows = {row["source"]: row for row in store.rows()}
    same = []
    for folder in FOLDERS:
        row = rows[str(folder.resolve())]
        recorded = json.loads((folder / "violations.json").read_text())["violations"]
        again = json.loads((out / row["folder"] / "violations.json").read_text())["violations"]
        same.append(row["error"] is None and keys(again) == keys(recorded))
    return same


def cells(counts: dict) -> str:
    return " | ".join(str(counts.get(rule, 0)) for rule in RULES)


def city_table(workers: int, out: Path) -> None:
    """The artificial city's demonstrations and the careful shipped lessons (`BATCH_FILE`)."""
    tasks = expand(load_batch(BATCH_FILE), out)
    rows = run_lessons(tasks, out, workers, "artificial-city lessons")
    demos = {(demo.lesson, demo.knob): demo for demo in DEMONSTRATIONS}
    print("| scenario | " + " | ".join(RULES) + " |")
    print("|---|" + "---|" * len(RULES))
    careful, lessons = Counter(), 0
    for row in rows:
        demo = demos.get((row["lesson"], row["misbehave"]))
        if demo is None:
            careful.update(row["rules"])
            lessons += 1
            continue
        print(f"| `{demo.knob}` ({demo.lesson}) | {cells(row['rules'])} |" + error(row))
    print(f"| careful, all {lessons} shipped lessons | {cells(careful)} |")


def error(row: dict) -> str:
    return f" error: {row['error']}" if row.get("error") else ""


def fingerprint(path: Path) -> str:
    """The network's XML without its comments (which name the build's options and seed)."""
    return hashlib.sha256(ET.tostring(ET.parse(path).getroot())).hexdigest()


class Zoo:
    """The zoo networks tried, their careful runs and the knobs' places on them."""

    def __init__(self, names: list[str], seed: int, workers: int, out: Path):
        self.names, self.seed, self.workers, self.out = names, seed, workers, out
        self.networks: dict[str, Path] = {}
        """label -> net file, in the order tried."""
        self.prints: set[str] = set()
        self.geometries: dict[str, RoadGeometry] = {}
        self.careful: dict[tuple[str, int], tuple[CarefulRun | None, float, str]] = {}
        """(label, seed) -> (careful run or None, route length [m], why none)."""

    def add_networks(self, net_seed: int) -> list[str]:
        """Build the recipes with `net_seed`; the labels of those unlike any before."""
        added = []
        for recipe in (r for r in ZOO if r.name in self.names):
            path = build_network(recipe, self.out / "networks", net_seed)
            if (print_ := fingerprint(path)) in self.prints:
                continue
            self.prints.add(print_)
            label = recipe.name if net_seed == 1 else f"{recipe.name}/n{net_seed}"
            self.networks[label] = path
            added.append(label)
        return added

    def drive_careful(self, pairs: list[tuple[str, int]]) -> None:
        """Drive the careful lessons of (network label, seed) not yet driven (a batch into
        ``OUT/zoo``)."""
        wanted, specs = [], []
        for label, seed in dict.fromkeys(p for p in pairs if p not in self.careful):
            net = self.networks[label]
            length = route_length(net, seed)
            if length is None:
                self.careful[label, seed] = (None, 0.0, "no route of 1 km or more")
                continue
            wanted.append((label, seed, length))
            specs.append((label, spot_lesson(net, length, seed)))
        batch = self.out / "zoo"
        rows = run_lessons(spot_tasks(specs, batch), batch, self.workers, "careful zoo lessons")
        for (label, seed, length), row in zip(wanted, rows, strict=True):
            if row["error"]:
                self.careful[label, seed] = (None, length, f"careful run failed: {row['error']}")
            else:
                self.careful[label, seed] = (CarefulRun.read(batch / row["folder"]), length, "")

    def place(self, knob: str, label: str, seed: int):
        """(demonstration, route length) of `knob` on `label` with `seed`, or (None, why)."""
        run, length, why = self.careful[label, seed]
        if run is None:
            return None, why
        try:
            if label not in self.geometries:
                self.geometries[label] = RoadGeometry.load(self.networks[label])
            demo = plan_demonstration(knob, run, self.geometries[label])
        except NoPlace as error:
            return None, str(error)
        return demo, length


def route_length(net: Path, seed: int) -> float | None:
    """The longest of `ROUTE_SHARES` of `ROUTE_LENGTH` the network has a route of [m]."""
    import numpy as np

    geometry = RoadGeometry.load(net)
    for share in ROUTE_SHARES:
        try:  # the lesson draws the same route: the same length and seed
            geometry.route_of_length(ROUTE_LENGTH * share, np.random.default_rng(seed))
        except (CityError, ValueError):
            continue
        return ROUTE_LENGTH * share
    return None


def plan_zoo(zoo: Zoo) -> list[dict]:
    """Rows of the zoo table: a demonstration (with `spec`) or why there is none."""
    rows: dict[tuple[str, str], dict] = {}
    knobs = list(FINDERS)
    for net_seed in NET_SEEDS:
        short = [k for k in knobs if placed(rows, k) < NETWORKS_PER_KNOB]
        if not short:
            break
        labels = zoo.add_networks(net_seed)
        for offset in range(SEEDS_PER_NETWORK):
            seed = zoo.seed + offset
            wanted = [(k, n) for k in short for n in labels if not rows.get((k, n), {}).get("demo")]
            if not wanted:
                break
            zoo.drive_careful([(n, seed) for _, n in wanted])
            for knob, label in wanted:
                demo, detail = zoo.place(knob, label, seed)
                if demo is not None:
                    rows[knob, label] = {"demo": demo, "length": detail, "seed": seed}
                else:
                    tried = f"seed {zoo.seed}" if offset == 0 else f"seeds {zoo.seed}-{seed}"
                    rows[knob, label] = {"why": f"no place ({tried}): {detail}"}
    ordered = []
    for knob in knobs:
        for label in zoo.networks:
            if (knob, label) in rows:
                ordered.append({"knob": knob, "network": label, **rows[knob, label]})
    return ordered


def placed(rows: dict, knob: str) -> int:
    return sum(1 for (k, _), row in rows.items() if k == knob and row.get("demo"))


def zoo_table(zoo: Zoo) -> None:
    """Plan, drive and print the zoo's demonstrations."""
    plans = plan_zoo(zoo)
    specs = []
    for row in plans:
        if "demo" in row:
            demo = row["demo"]
            spec = demo.lesson_spec(zoo.networks[row["network"]], row["length"], row["seed"])
            specs.append((row["network"], spec))
    batch = zoo.out / "zoo"
    results = iter(run_lessons(spot_tasks(specs, batch), batch, zoo.workers, "zoo demonstrations"))
    print("| knob | network | seed | place | " + " | ".join(RULES) + " |")
    print("|---|---|---|---|" + "---|" * len(RULES))
    diagonal = demonstrated = off = 0
    networks: dict[str, int] = Counter()
    for row in plans:
        if "demo" not in row:
            print(f"| `{row['knob']}` | {row['network']} | | {row['why']} |" + " |" * len(RULES))
            continue
        demo, result = row["demo"], next(results)
        counts = result["rules"]
        demonstrated += 1
        hit = counts.get(demo.rule, 0) == 1 and not result["error"]
        diagonal += hit
        networks[row["knob"]] += 1
        off += sum(n for rule, n in counts.items() if rule != demo.rule)
        pieces = "".join(f" + {piece.kind}" for piece in demo.set_pieces)
        print(
            f"| `{row['knob']}` | {row['network']} | {row['seed']} | `{demo.knob}`{pieces} "
            f"| {cells(counts)} |" + error(result)
        )
    print()
    print(f"diagonal {diagonal} of {demonstrated}, off-diagonal {off}")
    fewer = [k for k in FINDERS if networks[k] < NETWORKS_PER_KNOB]
    if fewer:
        print(f"on fewer than {NETWORKS_PER_KNOB} networks: {', '.join(fewer)}")


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--zoo", action="store_true", help="also demonstrate on the zoo")
    parser.add_argument("--networks", help="comma-separated zoo names (default: all but the city)")
    parser.add_argument("--seed", type=int, default=1, help="seed of the zoo lessons")
    parser.add_argument("--workers", type=int, default=default_workers())
    parser.add_argument("--out", type=Path, default=DEFAULT_OUT, help="networks and lessons")
    parser.add_argument(
        "--write-batch", action="store_true", help=f"write {BATCH_FILE.name} and stop"
    )
    args = parser.parse_args(argv)
    if args.write_batch:
        header = "# Written by tools/rule_matrix.py --write-batch from the demonstrations.\n"
        BATCH_FILE.write_text(header + yaml.safe_dump(batch_document(), sort_keys=False))
        print(f"wrote {BATCH_FILE}")
        return 0
    known = [recipe.name for recipe in ZOO]
    names = args.networks.split(",") if args.networks else known[1:]
    if unknown := set(names) - set(known):
        print(f"rule_matrix: no zoo network {', '.join(sorted(unknown))}", file=sys.stderr)
        return 2
    assert set(FINDERS) == set(KNOB_RULES), "every knob has a place finder"
    workers = max(1, args.workers)
    started = time.perf_counter()
    city_table(workers, args.out / "city")
    if args.zoo:
        print()
        zoo_table(Zoo(names, args.seed, workers, args.out))
    print(f"\nshown live with the severity recorded: {sum(SHOWN)} of {len(SHOWN)} faults")
    rescored = rescored_as_recorded(args.out / "rescored", workers)
    print(f"lessons re-scored from their log as recorded: {sum(rescored)} of {len(rescored)}")
    print(f"messages naming a network id: {len(IDS)}" + "".join(f"\n  {m}" for m in IDS[:10]))
    print(f"\n{time.perf_counter() - started:.0f} s with {workers} workers", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
