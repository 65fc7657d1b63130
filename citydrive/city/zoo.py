"""The network zoo: small SUMO networks that between them hold what real towns have.

Each `ZooNetwork` is a recipe: a name, what the network holds, and the steps that build it
with the eclipse-sumo wheel's own `netgenerate` and `netconvert` (found through
`_sumo_home`, never through the SUMO_HOME variable), sometimes after a Python step that
writes plain-XML nodes and edges. Every tool call gets ``--seed``. A built network is kept
as ``<name>-s<seed>-<hash>.net.xml``, the hash taken over the recipe's command lines, the
Python steps' source and the SUMO version, so it is rebuilt only when one of them changes.
Every built network is below 3 km² and 400 edges and builds in well under a second.
"""

from __future__ import annotations

import hashlib
import inspect
import math
import os
import subprocess
import tempfile
import xml.etree.ElementTree as ET
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from citydrive.city._sumo_home import SUMO_HOME, sumo_binary
from citydrive.city.traffic import _sumo_version
from citydrive.resources import data_folder
from citydrive.world.errors import CityError

TOOL_TIMEOUT = 120.0
"""Longest wait for one netgenerate or netconvert call [s]."""
NET_FILE = "net.xml"
"""The file the last step of a recipe writes, in the build folder."""
ROAD_SPEED, SLOW_SPEED = 13.89, 8.33
"""Speed limits of the written streets, and of roundabouts and links in a cluster [m/s]."""


class ZooBuildError(CityError):
    """A SUMO tool failed while building a zoo network."""


@dataclass(frozen=True)
class Tool:
    """One call of a wheel program, e.g. ``"netconvert --node-files n.nod.xml -o net.xml"``,
    run in the build folder (file names are relative to it); ``--seed`` is added."""

    command: str


@dataclass(frozen=True)
class Write:
    """A Python step: ``writer(folder, np.random.default_rng(seed), **params)`` writes
    plain XML."""

    writer: Callable[..., None]
    params: dict = field(default_factory=dict)


@dataclass(frozen=True)
class ZooNetwork:
    """A zoo member: `steps` build it, or `shipped` names a network of the project's
    ``networks/`` folder (a relative path) that is used as it is. `description` says what
    it holds."""

    name: str
    description: str
    steps: tuple[Tool | Write, ...] = ()
    shipped: str | None = None

    def command_lines(self, seed: int) -> list[str]:
        """The steps as text, the seed filled in: what the cache hash is taken over."""
        lines = []
        for step in self.steps:
            if isinstance(step, Tool):
                lines.append(f"{step.command} --seed {seed}")
            else:
                source = hashlib.sha256(inspect.getsource(step.writer).encode()).hexdigest()
                lines.append(f"{step.writer.__name__}({step.params!r}, seed={seed}) {source}")
        return lines


Site = tuple[dict[str, tuple[float, float]], list[tuple[str, str, float]], dict[str, str]]
"""A grid site: its nodes (id: x, y [m]), its own edges (from, to, speed [m/s]) and the node
its east, north, west and south street attaches to (by "E", "N", "W", "S")."""
_ANGLES = {"E": 0.0, "N": 90.0, "W": 180.0, "S": 270.0}


def _plain_site(name: str, x: float, y: float) -> Site:
    return {name: (x, y)}, [], dict.fromkeys(_ANGLES, name)


def _site_grid(folder: Path, columns: int, rows: int, spacing: float, site) -> None:
    """nodes.nod.xml and edges.edg.xml: a grid of two-way one-lane streets [ROAD_SPEED]
    between sites `spacing` [m] apart, ``site(i, j, x, y)`` giving each site's `Site`."""
    nodes: dict[str, tuple[float, float]] = {}
    edges: list[tuple[str, str, float]] = []
    ports: dict[tuple[int, int], dict[str, str]] = {}
    for i in range(columns):
        for j in range(rows):
            site_nodes, site_edges, ports[i, j] = site(i, j, i * spacing, j * spacing)
            nodes.update(site_nodes)
            edges += site_edges
    for (i, j), here in ports.items():
        for (di, dj), out, back in (((1, 0), "E", "W"), ((0, 1), "N", "S")):
            if (i + di, j + dj) in ports:
                there = ports[i + di, j + dj][back]
                edges += [(here[out], there, ROAD_SPEED), (there, here[out], ROAD_SPEED)]
    node_root, edge_root = ET.Element("nodes"), ET.Element("edges")
    for node_id, (x, y) in nodes.items():
        ET.SubElement(node_root, "node", id=node_id, x=f"{x:.2f}", y=f"{y:.2f}", type="priority")
    for a, b, speed in edges:
        attributes = {"id": f"{a}_{b}", "from": a, "to": b, "speed": f"{speed:.2f}"}
        ET.SubElement(edge_root, "edge", attributes, numLanes="1")
    for root, name in ((node_root, "nodes.nod.xml"), (edge_root, "edges.edg.xml")):
        ET.ElementTree(root).write(folder / name, encoding="utf-8", xml_declaration=True)


def write_roundabout_grid(
    folder: Path,
    rng: np.random.Generator,
    *,
    grid: tuple[int, int, float],
    rings: tuple,
    radius: float,
) -> None:
    """A street grid (columns, rows, spacing [m]) where the `rings` sites (i, j) are
    roundabouts: 8 nodes on a circle of `radius` [m] joined by one-way anticlockwise
    edges [SLOW_SPEED]."""

    def site(i: int, j: int, x: float, y: float) -> Site:
        if (i, j) not in rings:
            return _plain_site(f"n{i}x{j}", x, y)
        ids = [f"n{i}x{j}r{k}" for k in range(8)]
        angles = [2.0 * math.pi * k / 8 for k in range(8)]
        points = [(x + radius * math.cos(a), y + radius * math.sin(a)) for a in angles]
        nodes = dict(zip(ids, points, strict=True))
        ring = [(ids[k], ids[(k + 1) % 8], SLOW_SPEED) for k in range(8)]
        return nodes, ring, {d: ids[round(a / 45.0)] for d, a in _ANGLES.items()}

    _site_grid(folder, *grid, site)


def write_cluster_grid(
    folder: Path,
    rng: np.random.Generator,
    *,
    grid: tuple[int, int, float],
    square: tuple,
    gap: tuple,
    shares: tuple[float, float],
) -> None:
    """A street grid (columns, rows, spacing [m]) drawn the way OpenStreetMap often has it:
    a share `shares[0]` of the inner sites are four nodes on a jittered square, its side
    drawn from `square` (min, max) [m], joined by two-way edges [SLOW_SPEED]; a share
    `shares[1]` are two such joined nodes `gap` (min, max) [m] apart."""

    def site(i: int, j: int, x: float, y: float) -> Site:
        name, draw = f"n{i}x{j}", rng.random()
        inner = 0 < i < grid[0] - 1 and 0 < j < grid[1] - 1
        if inner and draw < shares[0]:
            half, signs = rng.uniform(*square) / 2.0, ((1, 1), (-1, 1), (-1, -1), (1, -1))
            ids = [f"{name}{corner}" for corner in ("NE", "NW", "SW", "SE")]
            points = [(x + sx * half + rng.uniform(-1, 1), y + sy * half) for sx, sy in signs]
            nodes = dict(zip(ids, points, strict=True))
            sides = [(ids[k], ids[(k + 1) % 4], SLOW_SPEED) for k in range(4)]
            sides += [(b, a, speed) for a, b, speed in sides]
            return nodes, sides, dict(zip("ENWS", ids, strict=True))
        if inner and draw < shares[0] + shares[1]:
            half, a, b = rng.uniform(*gap) / 2.0, f"{name}a", f"{name}b"
            link = [(a, b, SLOW_SPEED), (b, a, SLOW_SPEED)]
            return {a: (x + half, y), b: (x - half, y)}, link, {"E": a, "N": a, "W": b, "S": b}
        return _plain_site(name, x, y)

    _site_grid(folder, *grid, site)


def write_mixed_junctions(
    folder: Path, rng: np.random.Generator, *, source: str, edges: str, target: str, types: dict
) -> None:
    """Copy the plain node file `source` to `target`, giving each node with three or more
    neighbours (in the edge file `edges`) a junction type drawn from `types` (type: weight)."""
    neighbours: dict[str, set[str]] = {}
    for edge in ET.parse(folder / edges).getroot().iter("edge"):
        neighbours.setdefault(edge.get("from"), set()).add(edge.get("to"))
        neighbours.setdefault(edge.get("to"), set()).add(edge.get("from"))
    tree = ET.parse(folder / source)
    for node in sorted(tree.getroot().iter("node"), key=lambda n: n.get("id")):
        if len(neighbours.get(node.get("id"), ())) >= 3:
            weights = np.array(list(types.values()), dtype=float)
            node.set("type", str(rng.choice(list(types), p=weights / weights.sum())))
    tree.write(folder / target, encoding="utf-8", xml_declaration=True)


_PLAIN = "netconvert --node-files nodes.nod.xml --edge-files edges.edg.xml"
_RANDOM = "netgenerate --rand --rand.iterations 120 --rand.max-distance 150 --rand.min-distance 60"
_MIXED = {"priority": 3, "right_before_left": 3, "traffic_light": 2, "priority_stop": 1,
          "allway_stop": 1}  # fmt: skip

# fmt: off
ZOO: tuple[ZooNetwork, ...] = (
    ZooNetwork("artificial-city", "the project's own town: signals, stop signs, a roundabout, "
               "two-lane roads", shipped="artificial-city/artificial-city.net.xml"),
    ZooNetwork("grid-turnarounds", "netgenerate's plain 5x5 grid of 150 m blocks with its "
               "defaults: priority junctions, U-turns allowed everywhere",
               (Tool("netgenerate --grid --grid.number 5 --grid.length 150 -o net.xml"),)),
    ZooNetwork("grid-multilane", "4x4 grid of 200 m blocks, two lanes each way, a traffic light "
               "at every junction",
               (Tool("netgenerate --grid --grid.number 4 --grid.length 200 --default.lanenumber 2 "
                     "--default.junctions.type traffic_light -o net.xml"),)),
    ZooNetwork("spider", "spider web: 6 arms, 4 rings 100 m apart, an unregulated six-way "
               "junction in the middle",
               (Tool("netgenerate --spider --spider.arm-number 6 --spider.circle-number 4 "
                     "--spider.space-radius 100 -o net.xml"),)),
    ZooNetwork("random", "random streets 60-150 m long, one or two lanes, priority roads of "
               "random rank, traffic lights where the incoming lanes' speeds add up to > 85 m/s",
               (Tool(f"{_RANDOM} --default.lanenumber 2 --random-lanenumber --random-priority "
                     "--default.priority 3 --tls.guess --tls.guess.threshold 85 -o net.xml"),)),
    ZooNetwork("oneway-mixed", "random streets, 30% of them one-way; junctions drawn among "
               "priority, right-before-left, traffic light, stop sign and all-way stop", (
        Tool(f"{_RANDOM} --bidi-probability 0.7 --plain-output-prefix plain -o raw.net.xml"),
        Write(write_mixed_junctions, {"source": "plain.nod.xml", "edges": "plain.edg.xml",
                                      "target": "nodes.nod.xml", "types": _MIXED}),
        Tool("netconvert --node-files nodes.nod.xml --edge-files plain.edg.xml -o net.xml"),
    )),
    ZooNetwork("roundabouts", "4x4 street grid of 180 m blocks, three sites replaced by 8-node "
               "roundabouts of 18 m radius (two with four arms, one with three)", (
        Write(write_roundabout_grid, {"grid": (4, 4, 180.0), "radius": 18.0,
                                      "rings": ((1, 1), (2, 2), (3, 1))}),
        Tool(f"{_PLAIN} --roundabouts.guess -o net.xml"),
    )),
    ZooNetwork("sidewalks-bikelanes", "4x4 grid of 150 m blocks, every road with a sidewalk and "
               "a bike lane beside the car lane, zebra crossings at the junctions",
               (Tool("netgenerate --grid --grid.number 4 --grid.length 150 --sidewalks.guess "
                     "--bikelanes.guess --crossings.guess -o net.xml"),)),
    ZooNetwork("short-edge-clusters", "6x6 grid of 150 m blocks drawn like OpenStreetMap: 40% of "
               "the inner junctions squares of four nodes 3-8 m apart, 45% two nodes 26-40 m "
               "apart; joined into cluster junctions with long internal lanes, or left with "
               "10-20 m edges between", (
        Write(write_cluster_grid, {"grid": (6, 6, 150.0), "square": (3.0, 8.0),
                                   "gap": (26.0, 40.0), "shares": (0.4, 0.45)}),
        Tool(f"{_PLAIN} --junctions.join --junctions.join-dist 10 -o net.xml"),
    )),
)
"""The zoo, in the order it is reported."""
# fmt: on


def recipe_hash(recipe: ZooNetwork, seed: int) -> str:
    """12 hex digits over the recipe's command lines, its writers' source and SUMO's version."""
    text = "\n".join([_sumo_version(), recipe.name, *recipe.command_lines(seed)])
    return hashlib.sha256(text.encode()).hexdigest()[:12]


def build_network(recipe: ZooNetwork, folder: Path, seed: int = 1) -> Path:
    """The recipe's `.net.xml` in `folder`, built there unless it is there already (older
    builds of the recipe are removed); a shipped network is returned where it lies.

    Raises `ZooBuildError` with the command and SUMO's message if a tool fails."""
    if recipe.shipped is not None:
        return data_folder("networks") / recipe.shipped
    folder = Path(folder)
    target = folder / f"{recipe.name}-s{seed}-{recipe_hash(recipe, seed)}.net.xml"
    if target.is_file():
        return target
    folder.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory(prefix=f".{recipe.name}-", dir=folder) as work:
        for step in recipe.steps:
            if isinstance(step, Tool):
                _run_tool(step.command, Path(work), seed, recipe.name)
            else:
                step.writer(Path(work), np.random.default_rng(seed), **step.params)
        if not (Path(work) / NET_FILE).is_file():
            raise ZooBuildError(f"zoo network '{recipe.name}': no step wrote {NET_FILE}")
        (Path(work) / NET_FILE).replace(target)  # atomic: a reader never sees half a file
    for stale in folder.glob(f"{recipe.name}-s{seed}-*.net.xml"):
        if stale != target:
            stale.unlink(missing_ok=True)
    return target


def build_zoo(folder: Path, names: Iterable[str] | None = None, seed: int = 1) -> dict[str, Path]:
    """Build the zoo, or its members `names` (in the zoo's order), into `folder`; an unknown
    name raises `CityError` before anything is built."""
    wanted = {recipe.name for recipe in ZOO} if names is None else set(names)
    if unknown := wanted - {recipe.name for recipe in ZOO}:
        raise CityError(f"no zoo network {', '.join(sorted(unknown))}: see citydrive.city.zoo.ZOO")
    chosen = [recipe for recipe in ZOO if recipe.name in wanted]
    return {recipe.name: build_network(recipe, folder, seed) for recipe in chosen}


def _run_tool(command: str, work: Path, seed: int, name: str) -> None:
    program, *args = command.split()
    shown = f"{command} --seed {seed}"
    # SUMO_HOME for the child only: lets it check its inputs against the wheel's schemas.
    env = dict(os.environ, SUMO_HOME=str(SUMO_HOME))
    try:
        result = subprocess.run(
            [str(sumo_binary(program)), *args, "--seed", str(seed)], cwd=work, env=env,
            capture_output=True, text=True, timeout=TOOL_TIMEOUT, check=False,
        )  # fmt: skip
    except (OSError, subprocess.TimeoutExpired) as error:
        raise ZooBuildError(f"zoo network '{name}': `{shown}` did not finish: {error}") from error
    if result.returncode != 0:
        detail = "\n    ".join((result.stderr or result.stdout).strip().splitlines()[-10:])
        why = f"failed (exit code {result.returncode}):\n    {detail}"
        raise ZooBuildError(f"zoo network '{name}': `{shown}` {why}")
