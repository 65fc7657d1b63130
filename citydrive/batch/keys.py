"""The key of a batch lesson: a hash of everything that decides how it goes, so a rerun into
the same folder skips the lessons already done.

What counts: the resolved lesson (`LessonSpec.to_document`: its title, route, car, engine,
gearbox, traffic, duration, profile, driver, seed, knobs, set pieces, candidate), the bytes
of its network file, car file, profile file and driver script (not their paths: a moved
checkout keeps its keys), and citydrive's version. What does not: comments and layout of a
lesson or batch file, the batch's other lessons, the folder, the executor. A change of the
code that keeps the version is not seen: run such a batch into a new folder.
"""

from __future__ import annotations

import hashlib
import json
from functools import lru_cache
from pathlib import Path
from typing import Any

import citydrive
from citydrive.cars.loader import cars_directory, user_cars_directory
from citydrive.lesson.spec import LessonSpec
from citydrive.rules.profile import profile_path

KEY_LAYOUT = 1
"""Raised when what goes into a key changes, so older rows are not taken for newer ones."""
SHORT = 12
"""Hex digits of the key in a lesson's folder name."""


def file_sha256(path: str | Path) -> str:
    """SHA-256 of a file's bytes (hex); the same file is read once per change."""
    path = Path(path)
    stat = path.stat()
    return _sha256(str(path.resolve()), stat.st_mtime_ns, stat.st_size)


@lru_cache(maxsize=256)
def _sha256(path: str, mtime_ns: int, size: int) -> str:
    digest = hashlib.sha256()
    with open(path, "rb") as file:
        for chunk in iter(lambda: file.read(1 << 20), b""):
            digest.update(chunk)
    return digest.hexdigest()


def car_file(name_or_path: str) -> Path | None:
    """The file a car name loads (the shipped cars first, then the user's), or None."""
    path = Path(name_or_path)
    if path.suffix in (".yaml", ".yml"):
        return path if path.is_file() else None
    for folder in (cars_directory(), user_cars_directory()):
        if (folder / f"{name_or_path}.yaml").is_file():
            return folder / f"{name_or_path}.yaml"
    return None


def _optional_sha256(path: Path | None) -> str | None:
    return None if path is None or not path.is_file() else file_sha256(path)


def key_document(spec: LessonSpec) -> dict[str, Any]:
    """What the key of `spec` is taken over, as a plain mapping."""
    lesson = spec.to_document()
    lesson["network"] = {"file": spec.network.name, "sha256": file_sha256(spec.network)}
    if spec.driver.startswith("script:"):
        script = Path(spec.driver.removeprefix("script:"))
        lesson["driver"] = {"script": script.name, "sha256": _optional_sha256(script)}
    return {
        "layout": KEY_LAYOUT,
        "citydrive": citydrive.__version__,
        "lesson": lesson,
        "car_file": _optional_sha256(car_file(spec.car)),
        "profile_file": _optional_sha256(profile_path(spec.profile)),
    }


def document_key(document: dict[str, Any]) -> str:
    """SHA-256 (hex) of a mapping's canonical JSON."""
    text = json.dumps(document, sort_keys=True, separators=(",", ":"), ensure_ascii=True)
    return hashlib.sha256(text.encode("utf-8")).hexdigest()


def lesson_key(spec: LessonSpec) -> str:
    """The key of a batch lesson (SHA-256, hex)."""
    return document_key(key_document(spec))
