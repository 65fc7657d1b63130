"""A lesson file (`networks/<city>/lessons/*.yaml`): where, in what car, with whom, how long.

Every key is checked; a bad file raises `LessonFileError` naming the file, the key and what
was expected.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

from citydrive.drivers.misbehaviour import KNOBS, parse_knob
from citydrive.files import FileValueError, read_yaml
from citydrive.lesson.engines import ENGINE_NAMES
from citydrive.world.set_pieces import FIELDS as SET_PIECE_FIELDS
from citydrive.world.set_pieces import (
    SetPiece,
    SetPieceError,
    parse_set_piece,
    set_piece_document,
)

GEARBOXES = ("manual", "automatic")
PROFILES = ("uk", "tr")
MISBEHAVIOURS = tuple(KNOBS)
"""Knobs that make the autopilot commit one fault on purpose (see `drivers.misbehaviour`)."""

KEYS = {
    "name": "the lesson's title, as text",
    "network": "the path of a SUMO .net.xml file, relative to the lesson file",
    "route": "a mapping with 'edges' (a list of edge ids) or 'from' and 'to' (edge ids)",
    "car": "a car name such as 'civic'",
    "engine": f"one of {', '.join(ENGINE_NAMES)}",
    "gearbox": f"one of {', '.join(GEARBOXES)}",
    "traffic": "a mapping with 'vehicles_per_hour' (>= 0) and 'seed' (a whole number)",
    "duration_s": "a number of seconds > 0, or null to drive to the end of the route",
    "profile": f"one of {', '.join(PROFILES)}",
    "driver": "'autopilot' or 'script:FILE'",
    "seed": "a whole number",
    "misbehave": "a list of knobs such as 'speeding=20@edge=J5_J6'",
    "set_pieces": "a list of mappings, each with 'kind' (one of "
    f"{', '.join(SET_PIECE_FIELDS)}) and its keys",
}
REQUIRED = ("name", "network", "route", "car")


class LessonFileError(FileValueError):
    """A lesson file is missing or holds a value that cannot be right."""


@dataclass(frozen=True)
class LessonSpec:
    """A lesson, resolved: paths absolute, defaults filled in."""

    name: str
    network: Path
    """The SUMO network [.net.xml]."""
    route_edges: tuple[str, ...] | None
    """The lesson route; None with `route_from`/`route_to` or `route_length`."""
    car: str
    route_from: str | None = None
    route_to: str | None = None
    route_length: float | None = None
    """Length of a route drawn from the seed [m], for a lesson made on the spot."""
    engine: str = "ann"
    gearbox: str = "manual"
    traffic_vph: float = 300.0
    """Background traffic [vehicles/h]."""
    traffic_seed: int = 1
    duration: float | None = None
    """Lesson length [s]; None ends the lesson at the end of the route."""
    profile: str = "uk"
    driver: str = "autopilot"
    seed: int = 1
    misbehave: tuple[str, ...] = ()
    set_pieces: tuple[SetPiece, ...] = ()
    """Traffic arranged on purpose: a stopped car, an amber light, a car with priority."""
    candidate: str | None = None
    """Who drives, for the report and the history."""
    source: Path | None = field(default=None, compare=False)
    """The lesson file it came from, if any."""

    def with_overrides(self, **changes: Any) -> LessonSpec:
        """A copy with the given fields changed (None values are ignored)."""
        return replace(self, **{k: v for k, v in changes.items() if v is not None})

    def to_document(self) -> dict[str, Any]:
        """The resolved lesson as a plain mapping (written beside the lesson log)."""
        route: dict[str, Any]
        if self.route_edges is not None:
            route = {"edges": list(self.route_edges)}
        elif self.route_length is not None:
            route = {"length_m": self.route_length}
        else:
            route = {"from": self.route_from, "to": self.route_to}
        return {
            "name": self.name,
            "network": str(self.network),
            "route": route,
            "car": self.car,
            "engine": self.engine,
            "gearbox": self.gearbox,
            "traffic": {"vehicles_per_hour": self.traffic_vph, "seed": self.traffic_seed},
            "duration_s": self.duration,
            "profile": self.profile,
            "driver": self.driver,
            "seed": self.seed,
            "misbehave": list(self.misbehave),
            "set_pieces": [set_piece_document(piece) for piece in self.set_pieces],
            "candidate": self.candidate,
        }


SPOT_LESSON_TRAFFIC = 200.0
"""Background traffic of a lesson made on the spot on a network [vehicles/h]."""


def spot_lesson(network: Path, route_length: float, seed: int = 1) -> LessonSpec:
    """A lesson made on the spot on any SUMO network: a route of `route_length` [m] and
    the background traffic both drawn from `seed`, a Civic, driven to the end of the route."""
    return LessonSpec(
        name=f"Drive on {network.name}",
        network=network.resolve(),
        route_edges=None,
        route_length=route_length,
        car="civic",
        traffic_vph=SPOT_LESSON_TRAFFIC,
        traffic_seed=seed,
        seed=seed,
    )


def load_lesson(path: str | Path) -> LessonSpec:
    """Read and validate a lesson file."""
    path = Path(path)
    return parse_lesson(read_yaml(path, LessonFileError, "lesson file"), path)


def parse_lesson(document: Any, path: Path) -> LessonSpec:
    """Validate a parsed lesson document."""
    if not isinstance(document, dict):
        raise LessonFileError(path, None, "a mapping of keys to values", document)
    for key in document:
        if key not in KEYS:
            raise LessonFileError(path, key, f"no such key (allowed: {', '.join(KEYS)})")
    for key in REQUIRED:
        if key not in document:
            raise LessonFileError(path, key, "this key to be present")

    def text(key: str) -> str:
        value = document[key]
        if not isinstance(value, str) or not value.strip():
            raise LessonFileError(path, key, KEYS[key], value)
        return value.strip()

    def choice(key: str, options: tuple[str, ...], default: str) -> str:
        value = document.get(key, default)
        if value not in options:
            raise LessonFileError(path, key, KEYS[key], value)
        return value

    network = (path.parent / text("network")).resolve()
    if not network.is_file():
        raise LessonFileError(path, "network", "an existing SUMO network file", str(network))
    route_edges, route_from, route_to = _route(document["route"], path)
    traffic = document.get("traffic", {"vehicles_per_hour": 300, "seed": 1})
    if not isinstance(traffic, dict) or set(traffic) != {"vehicles_per_hour", "seed"}:
        raise LessonFileError(path, "traffic", KEYS["traffic"], traffic)
    vph, traffic_seed = traffic["vehicles_per_hour"], traffic["seed"]
    if isinstance(vph, bool) or not isinstance(vph, int | float) or vph < 0:
        raise LessonFileError(path, "traffic.vehicles_per_hour", "a number >= 0", vph)
    if isinstance(traffic_seed, bool) or not isinstance(traffic_seed, int):
        raise LessonFileError(path, "traffic.seed", "a whole number", traffic_seed)
    duration = document.get("duration_s")
    if duration is not None and (
        isinstance(duration, bool)
        or not isinstance(duration, int | float)
        or not math.isfinite(duration)
        or duration <= 0
    ):
        raise LessonFileError(path, "duration_s", KEYS["duration_s"], duration)
    seed = document.get("seed", 1)
    if isinstance(seed, bool) or not isinstance(seed, int):
        raise LessonFileError(path, "seed", KEYS["seed"], seed)
    driver = document.get("driver", "autopilot")
    if not isinstance(driver, str) or not (driver == "autopilot" or driver.startswith("script:")):
        raise LessonFileError(path, "driver", KEYS["driver"], driver)
    if driver.startswith("script:"):
        driver = "script:" + str((path.parent / driver.removeprefix("script:")).resolve())
    misbehave = document.get("misbehave", [])
    if not isinstance(misbehave, list) or not all(isinstance(m, str) for m in misbehave):
        raise LessonFileError(path, "misbehave", KEYS["misbehave"], misbehave)
    for knob in misbehave:
        try:
            parse_knob(knob)
        except ValueError as error:
            raise LessonFileError(path, "misbehave", str(error)) from None
    set_pieces = _set_pieces(document.get("set_pieces", []), path)
    return LessonSpec(
        name=text("name"),
        network=network,
        route_edges=route_edges,
        route_from=route_from,
        route_to=route_to,
        car=text("car"),
        engine=choice("engine", ENGINE_NAMES, "ann"),
        gearbox=choice("gearbox", GEARBOXES, "manual"),
        traffic_vph=float(vph),
        traffic_seed=traffic_seed,
        duration=None if duration is None else float(duration),
        profile=choice("profile", PROFILES, "uk"),
        driver=driver,
        seed=seed,
        misbehave=tuple(misbehave),
        set_pieces=set_pieces,
        source=path,
    )


def _set_pieces(value: Any, path: Path) -> tuple[SetPiece, ...]:
    if not isinstance(value, list):
        raise LessonFileError(path, "set_pieces", KEYS["set_pieces"], value)
    pieces = []
    for index, mapping in enumerate(value):
        try:
            pieces.append(parse_set_piece(mapping))
        except SetPieceError as error:
            key = f"set_pieces[{index}]" + (f".{error.key}" if error.key else "")
            raise LessonFileError(path, key, error.expected, error.got) from None
    return tuple(pieces)


def _route(value: Any, path: Path) -> tuple[tuple[str, ...] | None, str | None, str | None]:
    if isinstance(value, dict) and set(value) == {"edges"}:
        edges = value["edges"]
        if isinstance(edges, list) and edges and all(isinstance(e, str) for e in edges):
            return tuple(edges), None, None
        raise LessonFileError(path, "route.edges", "a non-empty list of edge ids", edges)
    ends = ("from", "to")
    if (
        isinstance(value, dict)
        and set(value) == set(ends)
        and all(isinstance(value[k], str) for k in ends)
    ):
        return None, value["from"], value["to"]
    raise LessonFileError(path, "route", KEYS["route"], value)
