"""A batch: blocks of axes (lessons or networks × seeds × cars × engines × gearboxes ×
misbehaviour knobs) and the settings every lesson of a block shares, read from a YAML batch
file or from the command line's flags.

A batch file is one block, or a mapping with `blocks:` (a list of blocks) whose other keys
are the defaults of every block. Every key is checked; a bad file raises `BatchFileError`
naming the file, the key and what was expected.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from citydrive.cars.loader import car_names, user_car_names
from citydrive.city.zoo import ZOO
from citydrive.drivers.misbehaviour import parse_knob
from citydrive.files import FileValueError, read_yaml
from citydrive.lesson.catalogue import lesson_files
from citydrive.lesson.engines import ENGINE_NAMES
from citydrive.lesson.spec import GEARBOXES
from citydrive.rules.profile import profile_names
from citydrive.world.set_pieces import SetPiece, SetPieceError, parse_set_piece

ZOO_PREFIX = "zoo:"
"""A network named ``zoo:NAME`` is the zoo's recipe NAME (`citydrive.city.zoo`), built into
the batch's ``OUT/networks``."""
NO_KNOB = "none"
"""A misbehaviour variant of no knob at all (the careful autopilot)."""
DEFAULT_ROUTE_KM = 2.0
"""Route of a lesson made on the spot on a network [km]."""

AXES = {
    "lessons": "a list of lesson names (see `citydrive lesson list`) or lesson file paths",
    "networks": f"a list of SUMO .net.xml paths or zoo names ('{ZOO_PREFIX}NAME')",
    "seeds": "a list of whole numbers",
    "cars": "a list of car names such as 'civic'",
    "engines": f"a list of engines among {', '.join(ENGINE_NAMES)}",
    "gearboxes": f"a list of gearboxes among {', '.join(GEARBOXES)}",
    "misbehave": f"a list of variants, each a knob such as 'speeding=20@edge=J1_J2', a list of "
    f"knobs, or '{NO_KNOB}'",
}
"""The axes of a block: every combination of their values is one lesson."""
SETTINGS = {
    "duration_s": "a number of seconds > 0, or null to drive to the end of the route",
    "profile": f"a marking scheme among {', '.join(profile_names())}",
    "traffic_vph": "a number of vehicles per hour >= 0",
    "route_km": "a number of km > 0 (the route of a lesson made on a network)",
    "net_seed": "a whole number (the seed the zoo networks are built with)",
    "set_pieces": "a list of set-piece mappings, each with 'kind' and its keys",
}
"""Settings every lesson of a block shares."""
TOP_KEYS = {
    "name": "the batch's title, as text",
    "blocks": "a list of blocks, each a mapping of axes and settings",
}


class BatchFileError(FileValueError):
    """A batch file is missing or holds a value that cannot be right."""


@dataclass(frozen=True)
class BatchBlock:
    """One block of a batch: the values of each axis (None: the lesson's own) and the shared
    settings (None: the lesson's own)."""

    lessons: tuple[str, ...] = ()
    """Lesson names or absolute lesson file paths."""
    networks: tuple[str, ...] = ()
    """Absolute .net.xml paths or ``zoo:NAME``: a lesson made on the spot on each."""
    seeds: tuple[int | None, ...] = (None,)
    cars: tuple[str | None, ...] = (None,)
    engines: tuple[str | None, ...] = (None,)
    gearboxes: tuple[str | None, ...] = (None,)
    misbehave: tuple[tuple[str, ...], ...] = ((),)
    """Knob variants, each added to the lesson's own knobs; () adds none."""
    duration: float | None = None
    """Longest lesson [s]; None: the lesson's own."""
    profile: str | None = None
    traffic_vph: float | None = None
    """Background traffic [vehicles/h]; None: the lesson's own."""
    route_km: float = DEFAULT_ROUTE_KM
    """Route of a lesson made on a network [km]."""
    net_seed: int = 1
    set_pieces: tuple[SetPiece, ...] = ()
    """Set pieces added to each lesson's own."""


@dataclass(frozen=True)
class BatchSpec:
    """A batch: its title, its blocks and the file it came from (None: the flags)."""

    name: str
    blocks: tuple[BatchBlock, ...]
    source: Path | None = None


def load_batch(path: str | Path) -> BatchSpec:
    """Read and validate a batch file."""
    path = Path(path)
    return parse_batch(read_yaml(path, BatchFileError, "batch file"), path)


def parse_batch(document: Any, path: Path) -> BatchSpec:
    """Validate a parsed batch document."""
    if not isinstance(document, dict):
        raise BatchFileError(path, None, "a mapping of keys to values", document)
    allowed = {**TOP_KEYS, **AXES, **SETTINGS}
    for key in document:
        if key not in allowed:
            raise BatchFileError(path, key, f"no such key (allowed: {', '.join(allowed)})")
    name = document.get("name", path.stem)
    if not isinstance(name, str) or not name.strip():
        raise BatchFileError(path, "name", TOP_KEYS["name"], name)
    defaults = {k: v for k, v in document.items() if k not in TOP_KEYS}
    if "blocks" not in document:
        return BatchSpec(name.strip(), (_block(defaults, path, ""),), path)
    blocks = document["blocks"]
    if not isinstance(blocks, list) or not blocks:
        raise BatchFileError(path, "blocks", TOP_KEYS["blocks"], blocks)
    parsed = []
    for index, block in enumerate(blocks):
        where = f"blocks[{index}]"
        if not isinstance(block, dict):
            raise BatchFileError(path, where, "a mapping of axes and settings", block)
        for key in block:
            if key not in AXES and key not in SETTINGS:
                allowed_here = ", ".join([*AXES, *SETTINGS])
                raise BatchFileError(path, f"{where}.{key}", f"no such key ({allowed_here})")
        parsed.append(_block({**defaults, **block}, path, f"{where}."))
    return BatchSpec(name.strip(), tuple(parsed), path)


def _block(values: dict[str, Any], path: Path, where: str) -> BatchBlock:
    """One block from its merged mapping; `where` prefixes the keys named in errors."""

    def fail(key: str, expected: str, got: Any) -> BatchFileError:
        return BatchFileError(path, f"{where}{key}", expected, got)

    def items(key: str) -> list[Any] | None:
        if key not in values:
            return None
        value = values[key]
        if not isinstance(value, list) or not value:
            raise fail(key, "a non-empty " + AXES[key].removeprefix("a "), value)
        return value

    lessons = tuple(_lesson(v, path, fail) for v in items("lessons") or [])
    networks = tuple(_network(v, path, fail) for v in items("networks") or [])
    if not lessons and not networks:
        raise BatchFileError(path, f"{where}lessons", "'lessons' or 'networks' to be given")
    knob_variants = items("misbehave")
    setting = {key: values.get(key) for key in SETTINGS}
    return BatchBlock(
        lessons=lessons,
        networks=networks,
        seeds=_whole_numbers(items("seeds"), fail),
        cars=_choices(items("cars"), "cars", [*car_names(), *user_car_names()], fail),
        engines=_choices(items("engines"), "engines", ENGINE_NAMES, fail),
        gearboxes=_choices(items("gearboxes"), "gearboxes", GEARBOXES, fail),
        misbehave=((),) if knob_variants is None else tuple(_knobs(v, fail) for v in knob_variants),
        duration=_duration(setting["duration_s"], fail),
        profile=_profile(setting["profile"], fail),
        traffic_vph=_traffic(setting["traffic_vph"], fail),
        route_km=_route_km(setting["route_km"], fail),
        net_seed=_net_seed(setting["net_seed"], fail),
        set_pieces=_set_pieces(setting["set_pieces"], fail),
    )


def _lesson(value: Any, path: Path, fail) -> str:
    expected = f"a lesson name among {', '.join(lesson_files())} or a lesson file path"
    if not isinstance(value, str) or not value:
        raise fail("lessons", expected, value)
    if Path(value).suffix in (".yaml", ".yml"):
        file = (path.parent / value).resolve()
        if not file.is_file():
            raise fail("lessons", "an existing lesson file", str(file))
        return str(file)
    if value not in lesson_files():
        raise fail("lessons", expected, value)
    return value


def _network(value: Any, path: Path, fail) -> str:
    zoo = [recipe.name for recipe in ZOO]
    expected = f"a .net.xml path or one of {', '.join(ZOO_PREFIX + name for name in zoo)}"
    if not isinstance(value, str) or not value:
        raise fail("networks", expected, value)
    if value.startswith(ZOO_PREFIX):
        if value.removeprefix(ZOO_PREFIX) not in zoo:
            raise fail("networks", expected, value)
        return value
    file = (path.parent / value).resolve()
    if not file.is_file() or not file.name.endswith(".net.xml"):
        raise fail("networks", "an existing SUMO network file (.net.xml)", str(file))
    return str(file)


def _whole_numbers(values: list[Any] | None, fail) -> tuple[int | None, ...]:
    if values is None:
        return (None,)
    for value in values:
        if isinstance(value, bool) or not isinstance(value, int):
            raise fail("seeds", AXES["seeds"], value)
    return tuple(dict.fromkeys(values))


def _choices(values: list[Any] | None, key: str, options, fail) -> tuple[str | None, ...]:
    if values is None:
        return (None,)
    for value in values:
        if value not in options:
            raise fail(key, f"each among {', '.join(options)}", value)
    return tuple(dict.fromkeys(values))


def _knobs(value: Any, fail) -> tuple[str, ...]:
    if value == NO_KNOB or value is None:
        return ()
    knobs = [value] if isinstance(value, str) else value
    if not isinstance(knobs, list) or not all(isinstance(k, str) for k in knobs):
        raise fail("misbehave", AXES["misbehave"], value)
    for knob in knobs:
        try:
            parse_knob(knob)
        except ValueError as error:
            raise fail("misbehave", str(error).split(": expected ")[-1], knob) from None
    return tuple(knobs)


def _number(value: Any) -> bool:
    return isinstance(value, int | float) and not isinstance(value, bool) and math.isfinite(value)


def _duration(value: Any, fail) -> float | None:
    if value is None:
        return None
    if not _number(value) or value <= 0:
        raise fail("duration_s", SETTINGS["duration_s"], value)
    return float(value)


def _profile(value: Any, fail) -> str | None:
    if value is not None and value not in profile_names():
        raise fail("profile", SETTINGS["profile"], value)
    return value


def _traffic(value: Any, fail) -> float | None:
    if value is None:
        return None
    if not _number(value) or value < 0:
        raise fail("traffic_vph", SETTINGS["traffic_vph"], value)
    return float(value)


def _route_km(value: Any, fail) -> float:
    if value is None:
        return DEFAULT_ROUTE_KM
    if not _number(value) or value <= 0:
        raise fail("route_km", SETTINGS["route_km"], value)
    return float(value)


def _net_seed(value: Any, fail) -> int:
    if value is None:
        return 1
    if isinstance(value, bool) or not isinstance(value, int):
        raise fail("net_seed", SETTINGS["net_seed"], value)
    return value


def _set_pieces(value: Any, fail) -> tuple[SetPiece, ...]:
    if value is None:
        return ()
    if not isinstance(value, list):
        raise fail("set_pieces", SETTINGS["set_pieces"], value)
    pieces = []
    for index, mapping in enumerate(value):
        try:
            pieces.append(parse_set_piece(mapping))
        except SetPieceError as error:
            key = f"set_pieces[{index}]" + (f".{error.key}" if error.key else "")
            raise fail(key, error.expected, error.got) from None
    return tuple(pieces)
