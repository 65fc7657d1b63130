"""Re-scoring recorded lessons at scale: each recorded lesson folder is one task, the rule
book of a profile run again over its world log (`report.rescore`), its new verdict and
violations written to the batch's own folder (the recorded folder is left as it is)."""

from __future__ import annotations

import json
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import citydrive
from citydrive.batch.keys import KEY_LAYOUT, SHORT, document_key, file_sha256
from citydrive.batch.lesson_work import error_text, judged_outcome
from citydrive.batch.rows import empty_outcome
from citydrive.batch.tasks import network_name
from citydrive.lesson.log import LOG_NAME
from citydrive.lesson.records import write_json
from citydrive.lesson.world_log import WORLD_LOG
from citydrive.report.build import DEFAULT_PROFILE
from citydrive.report.rescore import rescore
from citydrive.report.source import read_lesson_dir
from citydrive.rules import judge, load_profile
from citydrive.rules.profile import profile_path

RESCORED_DIR = "rescored"
"""The folder of the re-scored lessons' files, in the batch's OUT."""


@dataclass(frozen=True)
class RescoreTask:
    """One recorded lesson to judge again under `profile`."""

    position: int
    key: str
    """Hash of the world log's bytes, the recorded lesson and the profile file."""
    source: Path
    """The recorded lesson's folder."""
    lesson: dict[str, Any]
    """Its `lesson.json`."""
    profile: str
    out: Path

    @property
    def folder(self) -> Path:
        """Where its new `violations.json` goes, relative to the batch's folder."""
        return Path(RESCORED_DIR) / f"{self.source.name}-{self.profile}-{self.key[:SHORT]}"

    def fields(self) -> dict[str, Any]:
        """The row's fields fixed before it runs (the recorded lesson's settings)."""
        lesson = self.lesson
        return {
            "key": self.key,
            "position": self.position,
            "kind": "rescore",
            "lesson": self.source.name,
            "title": lesson.get("name", ""),
            "network": network_name(Path(lesson.get("network", ""))),
            "network_file": lesson.get("network", ""),
            "seed": lesson.get("seed"),
            "car": lesson.get("car"),
            "engine": lesson.get("engine"),
            "gearbox": lesson.get("gearbox"),
            "misbehave": " + ".join(lesson.get("misbehave") or []),
            "duration_s": lesson.get("duration_s"),
            "profile": self.profile,
            "folder": str(self.folder),
            "source": str(self.source),
        }

    def execute(self) -> dict[str, Any]:
        """Judge the recorded lesson again here: the row's outcome fields."""
        started = time.perf_counter()
        try:
            row = rescore_folder(self.source, self.profile, self.out / self.folder)
        except Exception as error:
            row = empty_outcome(error_text(error))
        row["source"] = str(self.source)
        row["wall_s"] = time.perf_counter() - started
        return row


def rescore_folder(source: Path, profile_name: str, out_dir: Path) -> dict[str, Any]:
    """Run the rule book of `profile_name` over the lesson recorded in `source`; write its
    verdict and violations to ``out_dir/violations.json``; the row's outcome fields."""
    recorded = read_lesson_dir(source)
    if recorded.summary is None:
        raise ValueError(f"{source}: no summary.json (the lesson did not end)")
    profile = load_profile(profile_name)
    violations = rescore(recorded, profile)
    summary = recorded.summary
    verdict = judge(violations, profile, completed=bool(summary["completed"]))
    out_dir.mkdir(parents=True, exist_ok=True)
    found = [v.to_dict() for v in violations]
    document = {"profile": profile.name, "verdict": verdict.to_dict(), "violations": found}
    write_json(out_dir / "violations.json", document)
    return judged_outcome(summary, found, verdict.to_dict())


def recorded_folders(folders: list[Path]) -> list[Path]:
    """The recorded lesson folders of `folders`: each one that holds a lesson log, else
    every folder below it that does (sorted); raises `ValueError` naming a folder with
    none."""
    found: list[Path] = []
    for folder in folders:
        if (folder / LOG_NAME).is_file():
            found.append(folder.resolve())
            continue
        below = sorted(log.parent.resolve() for log in folder.rglob(LOG_NAME))
        if not below:
            raise ValueError(f"{folder}: expected a lesson folder, or a folder of lesson folders")
        found += below
    return list(dict.fromkeys(found))


def rescore_tasks(folders: list[Path], profile: str | None, out: Path) -> list[RescoreTask]:
    """One task per recorded lesson of `folders` (`recorded_folders`), in that order, under
    `profile` (None: each lesson's own); copies of one recording are judged once."""
    tasks: list[RescoreTask] = []
    for source in recorded_folders(folders):
        lesson_file = source / "lesson.json"
        lesson = (
            json.loads(lesson_file.read_text(encoding="utf-8")) if lesson_file.is_file() else {}
        )
        name = profile or lesson.get("profile") or DEFAULT_PROFILE
        world = source / WORLD_LOG
        document = {
            "layout": KEY_LAYOUT,
            "citydrive": citydrive.__version__,
            "kind": "rescore",
            "world_log": file_sha256(world) if world.is_file() else None,
            "lesson": lesson,
            "profile_file": file_sha256(profile_path(name)),
        }
        key = document_key(document)
        if all(task.key != key for task in tasks):
            tasks.append(RescoreTask(len(tasks), key, source, lesson, name, out))
    return tasks
