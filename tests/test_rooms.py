"""The rooms of the architecture keep to their imports: only `city` imports libsumo, only the
view and the wheel and keyboard sources import pygame, and the lower rooms never reach up
(physics and the rules stay plain, so they can be tested and reused without SUMO or a screen)."""

from __future__ import annotations

import ast
import subprocess
import sys
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parents[1] / "citydrive"
SPLIT_ROOMS = ("ann",)
"""Rooms whose sub-packages are rooms of their own (`ann.nn`, `ann.paper`, `ann.surrogate`)."""
ROOMS_BELOW = {
    "cars": {"files", "resources", "units"},
    "physics": {"cars", "units"},
    "ann": {"ann.surrogate"},
    "ann.nn": set(),
    "ann.paper": {"ann.nn", "cars", "physics", "units"},
    "ann.surrogate": {"ann.nn", "cars", "physics", "units"},
    "world": {"cars", "physics", "resources", "units"},
    "rules": {"physics", "world", "files", "json_schema", "resources", "units"},
    "city": {"cars", "physics", "world", "resources", "units"},
    "drivers": {"cars", "physics", "world", "units"},
    "viewer": {"drivers", "physics", "rules", "world", "units"},
    "lesson": {"ann", "cars", "city", "drivers", "physics", "rules", "world", "files"}
    | {"resources", "units"},
    "report": {"cars", "lesson", "rules", "world", "json_schema", "resources", "units"},
    "server": {"cars", "lesson", "rules", "world", "json_schema", "resources", "units"},
    "batch": {"cars", "city", "drivers", "lesson", "report", "rules", "world", "files"}
    | {"resources", "units"},
}
"""What each room may import from the rest of citydrive (besides itself); the command line
(`cli`) is the top floor and may import every room."""
TOP_FLOOR = "cli"
SHARED_MODULES = ("files", "json_schema", "resources", "units")
"""Plain modules beside the rooms that any room may use."""
PYGAME_ALLOWED = ("viewer/", "drivers/joystick.py", "drivers/keyboard.py")


def _imports(path: Path) -> set[str]:
    names = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            names.update(alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            names.add(node.module)
    return names


def _room(dotted: str) -> str:
    """The room of a module or package of citydrive, named below citydrive (`ann.nn.lm`)."""
    parts = dotted.split(".")
    if parts[0] in SPLIT_ROOMS and len(parts) > 1 and (PACKAGE / parts[0] / parts[1]).is_dir():
        return f"{parts[0]}.{parts[1]}"
    return parts[0]


MODULES = sorted(PACKAGE.rglob("*.py"))


def test_every_room_has_its_imports_set():
    inside = [p.relative_to(PACKAGE).parent for p in MODULES if p.parent != PACKAGE]
    rooms = {_room(folder.as_posix().replace("/", ".")) for folder in inside}
    rooms |= {p.stem for p in PACKAGE.glob("*.py") if p.stem != "__init__"}
    unlisted = rooms - set(ROOMS_BELOW) - {TOP_FLOOR, *SHARED_MODULES}
    assert not unlisted, f"rooms without a rule for their imports: {sorted(unlisted)}"


@pytest.mark.parametrize("path", MODULES, ids=lambda p: str(p.relative_to(PACKAGE)))
def test_each_module_keeps_to_its_room(path):
    relative = path.relative_to(PACKAGE).as_posix()
    room = _room(relative.removesuffix(".py").replace("/", "."))
    imported = _imports(path)
    tops = {name.split(".")[0] for name in imported}
    if "libsumo" in tops or "traci" in tops:
        assert room == "city", f"{relative} imports libsumo outside the city"
    if "pygame" in tops:
        assert relative.startswith(PYGAME_ALLOWED), f"{relative} imports pygame"
    if room in ROOMS_BELOW:
        reached = {
            _room(name.removeprefix("citydrive."))
            for name in imported
            if name.startswith("citydrive.")
        } - {room}
        assert reached <= ROOMS_BELOW[room], f"{relative} reaches {reached - ROOMS_BELOW[room]}"


PLAIN_ROOMS = (
    "citydrive.world",
    "citydrive.rules",
    "citydrive.report",
    "citydrive.physics",
    "citydrive.ann",
)
"""Rooms that must load without SUMO (libsumo, traci, the SUMO wheel) or a screen."""


def test_the_plain_rooms_load_neither_sumo_nor_pygame():
    """Imported in a fresh interpreter: none of these pulls libsumo, traci, the SUMO wheel
    (`sumo`) or pygame into `sys.modules`."""
    code = (
        "import sys\n"
        + "".join(f"import {room}\n" for room in PLAIN_ROOMS)
        + "import citydrive.world.route_path, citydrive.world.junction_events\n"
        + "import citydrive.report.build, citydrive.rules.book\n"
        + "import citydrive.ann.paper.table, citydrive.ann.surrogate.step_train\n"
        + "from citydrive.ann import NetworkEngine\n"
        + "print(sorted(m for m in sys.modules if m.split('.')[0] in "
        + "('libsumo', 'traci', 'sumo', 'pygame')))"
    )
    loaded = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, check=True
    ).stdout.strip()
    assert loaded == "[]", loaded


def test_the_generic_network_loads_without_the_rest_of_citydrive():
    """`citydrive.ann` imports its engine only when asked: the network and its trainers load
    on their own."""
    code = (
        "import sys\n"
        "import citydrive.ann.nn.lm, citydrive.ann.nn.scg\n"
        "print(sorted(m for m in sys.modules if m.startswith('citydrive')))"
    )
    loaded = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, check=True
    ).stdout.strip()
    assert loaded == str(
        ["citydrive", "citydrive.ann", "citydrive.ann.nn"]
        + [f"citydrive.ann.nn.{name}" for name in ("lm", "network", "scg", "training")]
    )


ACYCLIC_ROOMS = ("physics", "ann")
"""Rooms whose modules import each other without a cycle, counting imports inside functions."""


def _module_name(path: Path) -> str:
    parts = path.relative_to(PACKAGE.parent).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


@pytest.mark.parametrize("room", ACYCLIC_ROOMS)
def test_the_room_imports_without_cycles(room):
    modules = {_module_name(path): path for path in (PACKAGE / room).rglob("*.py")}
    graph = {
        name: {imported for imported in _imports(path) if imported in modules} - {name}
        for name, path in modules.items()
    }
    finished: set[str] = set()

    def walk(name: str, trail: list[str]) -> None:
        if name in trail:
            raise AssertionError(" -> ".join([*trail[trail.index(name) :], name]))
        if name not in finished:
            for target in sorted(graph[name]):
                walk(target, [*trail, name])
            finished.add(name)

    for name in sorted(graph):
        walk(name, [])
