"""A batch's lessons: every block's axes multiplied out into `LessonTask`s, each with its
resolved `LessonSpec`, its key and its folder."""

from __future__ import annotations

import itertools
import re
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

from citydrive.batch.keys import SHORT, lesson_key
from citydrive.batch.spec import ZOO_PREFIX, BatchBlock, BatchSpec
from citydrive.city.zoo import ZOO, build_network
from citydrive.lesson.catalogue import find_lesson
from citydrive.lesson.spec import LessonSpec, spot_lesson

LESSONS_DIR = "lessons"
"""The folder of the lessons' own folders, in the batch's OUT."""
NETWORKS_DIR = "networks"
"""Where the zoo networks a batch names are built, in its OUT."""
SPOT = "spot"
"""The lesson name of a lesson made on the spot on a network."""


@dataclass(frozen=True)
class LessonTask:
    """One lesson of a batch, resolved: what to run, where its files go and its row's fixed
    fields."""

    position: int
    """Its place in the batch, from 0 (the rows' order)."""
    key: str
    """`keys.lesson_key` of its spec."""
    lesson: str
    """The lesson's name as the batch gives it (a file's stem), or `SPOT`."""
    network: str
    """The network's name: the zoo recipe, else the file name without .net.xml."""
    spec: LessonSpec
    out: Path
    """The batch's folder."""

    @property
    def folder(self) -> Path:
        """The lesson's own folder, relative to the batch's."""
        label = f"{self.lesson}-{self.network}" if self.lesson == SPOT else self.lesson
        name = f"{label}-s{self.spec.seed}-{self.spec.car}-{self.key[:SHORT]}"
        return Path(LESSONS_DIR) / re.sub(r"[^\w.-]+", "_", name)

    def fields(self) -> dict[str, Any]:
        """The row's fields fixed before the lesson runs."""
        spec = self.spec
        return {
            "key": self.key,
            "position": self.position,
            "kind": "lesson",
            "lesson": self.lesson,
            "title": spec.name,
            "network": self.network,
            "network_file": str(_inside(spec.network, self.out)),
            "seed": spec.seed,
            "car": spec.car,
            "engine": spec.engine,
            "gearbox": spec.gearbox,
            "misbehave": " + ".join(spec.misbehave),
            "duration_s": spec.duration,
            "profile": spec.profile,
            "folder": str(self.folder),
        }

    def execute(self) -> dict[str, Any]:
        """Run the lesson here (in a fresh process): the row's outcome fields."""
        from citydrive.batch.lesson_work import run_lesson_task

        row = run_lesson_task(self.spec, self.out / self.folder)
        if row["report"] is not None:
            row["report"] = str(self.folder / row["report"])
        return row


def expand(batch: BatchSpec, out: Path) -> list[LessonTask]:
    """Every lesson of `batch` in order (blocks, then lessons and networks, seeds, cars,
    engines, gearboxes, knob variants); a lesson met twice with the same key is kept once.
    Zoo networks are built into ``out/networks`` first."""
    tasks: list[LessonTask] = []
    seen: set[str] = set()
    for block in batch.blocks:
        for lesson, network, base in _sources(block, out):
            for seed, car, engine, gearbox, knobs in itertools.product(
                block.seeds, block.cars, block.engines, block.gearboxes, block.misbehave
            ):
                spec = _resolve(base, block, seed, car, engine, gearbox, knobs)
                key = lesson_key(spec)
                if key in seen:
                    continue
                seen.add(key)
                tasks.append(LessonTask(len(tasks), key, lesson, network, spec, out))
    return tasks


def _sources(block: BatchBlock, out: Path) -> list[tuple[str, str, LessonSpec]]:
    """(lesson name, network name, lesson) of each of the block's lessons and networks."""
    found = []
    for name in block.lessons:
        spec = find_lesson(name)
        found.append((Path(name).stem, network_name(spec.network), spec))
    for network in block.networks:
        if network.startswith(ZOO_PREFIX):
            recipe = next(r for r in ZOO if r.name == network.removeprefix(ZOO_PREFIX))
            path = build_network(recipe, out / NETWORKS_DIR, block.net_seed)
            label = recipe.name if block.net_seed == 1 else f"{recipe.name}-n{block.net_seed}"
        else:
            path, label = Path(network), network_name(Path(network))
        found.append((SPOT, label, spot_lesson(path, block.route_km * 1000.0)))
    return found


def _inside(path: Path, out: Path) -> Path:
    """`path` relative to the batch's folder when it lies in it (a zoo network built there),
    so the rows do not depend on where the folder is; else as it is."""
    try:
        return path.relative_to(out)
    except ValueError:
        return path


def network_name(path: Path) -> str:
    """A network's name: its file name without ``.net.xml``."""
    return path.name.removesuffix(".xml").removesuffix(".net")


def _resolve(
    spec: LessonSpec,
    block: BatchBlock,
    seed: int | None,
    car: str | None,
    engine: str | None,
    gearbox: str | None,
    knobs: tuple[str, ...],
) -> LessonSpec:
    """The lesson with one combination of the axes and the block's settings; a seed sets
    SUMO's, the traffic's and every draw's, as `citydrive lesson run --seed` does."""
    resolved = spec.with_overrides(
        seed=seed,
        traffic_seed=seed,
        car=car,
        engine=engine,
        gearbox=gearbox,
        duration=block.duration,
        profile=block.profile,
        traffic_vph=block.traffic_vph,
    )
    return replace(
        resolved,
        misbehave=tuple(spec.misbehave) + knobs,
        set_pieces=tuple(spec.set_pieces) + block.set_pieces,
    )
