"""Background traffic: reproducible random trips from SUMO's `randomTrips.py`.

The same network, seed and density always give the same trip file, byte for byte: the file
is cached under a hash of everything that goes into it, and the generator's comment header
(date, absolute paths) is left out.
"""

from __future__ import annotations

import hashlib
import importlib.metadata
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile
from dataclasses import dataclass
from pathlib import Path

from citydrive.city._sumo_home import SUMO_HOME, sumo_tool
from citydrive.world.errors import CityError

TRIP_PREFIX = "bg"
"""Id prefix of background vehicles, so they never clash with the ego's id."""

DEFAULT_CACHE_DIR = Path(tempfile.gettempdir()) / "citydrive-traffic"
"""Where trip files are cached unless told otherwise."""

GENERATOR_TIMEOUT = 600.0
"""Longest wait for randomTrips.py [s]."""

_HEADER_COMMENT = re.compile(r"<!--.*?-->\s*", re.DOTALL)
_DEPART_EDGE = re.compile(r'<trip [^>]*\bfrom="([^"]*)"')


@dataclass(frozen=True)
class TrafficSpec:
    """What background traffic to make.

    vehicles_per_hour: departures per hour over the whole network [1/h]; 0 means none.
    begin, end: first and last departure time [s].
    fringe_factor: weight of trips starting and ending at the network's edge (randomTrips
        ``--fringe-factor``); None keeps its default.
    min_distance: shortest straight-line trip [m]; None keeps randomTrips' default.
    """

    seed: int
    vehicles_per_hour: float
    begin: float = 0.0
    end: float = 3600.0
    fringe_factor: float | None = None
    min_distance: float | None = None

    def __post_init__(self) -> None:
        if self.vehicles_per_hour < 0:
            raise CityError(
                f"traffic density must be >= 0 vehicles/h, got {self.vehicles_per_hour}"
            )
        if self.end <= self.begin:
            raise CityError(f"traffic end ({self.end} s) must be after its begin ({self.begin} s)")

    @property
    def period(self) -> float:
        """Time between departures [s] (3600 / vehicles per hour; infinite for none)."""
        return 3600.0 / self.vehicles_per_hour if self.vehicles_per_hour > 0 else math.inf

    def random_trips_options(self) -> list[str]:
        """randomTrips.py options for this traffic, network and output left out."""
        options = [
            "--seed", str(self.seed),
            "--validate",
            "--vehicle-class", "passenger",
            "--prefix", TRIP_PREFIX,
            "--begin", f"{self.begin:g}",
            "--end", f"{self.end:g}",
            "--period", f"{self.period:.6g}",
            "--trip-attributes", 'departLane="best" departSpeed="max"',
        ]  # fmt: skip
        if self.fringe_factor is not None:
            options += ["--fringe-factor", f"{self.fringe_factor:g}"]
        if self.min_distance is not None:
            options += ["--min-distance", f"{self.min_distance:g}"]
        return options


def traffic_file(
    net_path: str | Path, spec: TrafficSpec, cache_dir: str | Path | None = None
) -> Path | None:
    """The trip file for `spec` on the network, generated on first use; None for no traffic.

    Raises `CityError` if randomTrips.py fails.
    """
    if spec.vehicles_per_hour == 0:
        return None
    net = Path(net_path).resolve()
    if not net.is_file():
        raise CityError(f"network file not found: {net}")
    cache = Path(cache_dir) if cache_dir is not None else DEFAULT_CACHE_DIR
    target = cache / f"trips-{_cache_key(net, spec)}.rou.xml"
    if target.is_file():
        return target
    cache.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory(prefix="citydrive-trips-") as work:
        raw = Path(work) / "trips.rou.xml"
        _run_random_trips(net, spec, raw, Path(work))
        text = _HEADER_COMMENT.sub("", raw.read_text(encoding="utf-8"), count=1)
        staged = cache / f".{target.name}.{os.getpid()}.tmp"
        staged.write_text(text, encoding="utf-8")
        staged.replace(target)  # atomic, so a concurrent reader never sees half a file
    return target


def without_departures_from(trip_file: Path, edges: frozenset[str] | set[str]) -> Path:
    """The trip file less the trips that depart from `edges` (the learner's start edge, so
    nothing is inserted onto the car standing there), cached beside it."""
    key = hashlib.sha256("\0".join(sorted(edges)).encode()).hexdigest()[:12]
    target = trip_file.with_name(f"{trip_file.name.removesuffix('.rou.xml')}-clear-{key}.rou.xml")
    if target.is_file():
        return target
    kept = [
        line
        for line in trip_file.read_text(encoding="utf-8").splitlines(keepends=True)
        if _departure_edge(line) not in edges
    ]
    staged = target.with_name(f".{target.name}.{os.getpid()}.tmp")
    staged.write_text("".join(kept), encoding="utf-8")
    staged.replace(target)
    return target


def _departure_edge(line: str) -> str | None:
    """The edge a trip line departs from, None for any other line."""
    found = _DEPART_EDGE.search(line)
    return found.group(1) if found else None


def _cache_key(net: Path, spec: TrafficSpec) -> str:
    digest = hashlib.sha256()
    with net.open("rb") as stream:
        for block in iter(lambda: stream.read(1 << 20), b""):
            digest.update(block)
    digest.update(_sumo_version().encode())
    digest.update("\0".join(spec.random_trips_options()).encode())
    return digest.hexdigest()[:20]


def _sumo_version() -> str:
    try:
        return importlib.metadata.version("eclipse-sumo")
    except importlib.metadata.PackageNotFoundError:
        return "unknown"


def _run_random_trips(net: Path, spec: TrafficSpec, output: Path, work: Path) -> None:
    command = [
        sys.executable,
        str(sumo_tool("randomTrips.py")),
        "--net-file", str(net),
        "--output-trip-file", str(output),
        *spec.random_trips_options(),
    ]  # fmt: skip
    # randomTrips finds duarouter through SUMO_HOME: set it for the child only.
    env = dict(os.environ, SUMO_HOME=str(SUMO_HOME))
    try:
        result = subprocess.run(
            command,
            cwd=work,
            env=env,
            capture_output=True,
            text=True,
            timeout=GENERATOR_TIMEOUT,
            check=False,
        )
    except subprocess.TimeoutExpired as error:
        raise CityError(
            f"randomTrips.py took longer than {GENERATOR_TIMEOUT:.0f} s on {net}"
        ) from error
    if result.returncode != 0 or not output.is_file():
        detail = (result.stderr or result.stdout).strip().splitlines()[-5:]
        raise CityError(
            f"randomTrips.py failed on {net} (exit code {result.returncode}):\n    "
            + "\n    ".join(detail)
        )


def remove_cached_traffic(cache_dir: str | Path | None = None) -> None:
    """Delete every cached trip file."""
    cache = Path(cache_dir) if cache_dir is not None else DEFAULT_CACHE_DIR
    shutil.rmtree(cache, ignore_errors=True)
