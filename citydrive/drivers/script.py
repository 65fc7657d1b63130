"""`ScriptSource`: plays timed controls from a YAML file.

The file is a list of entries ``{t: SECONDS, steer:, throttle:, brake:, clutch:, gear:,
indicator:}``; each entry holds from its time until the next one. Keys left out keep their
previous value (gear: only applied once, at the entry's time).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import yaml

from citydrive.physics.types import INDICATORS, Controls, VehicleState
from citydrive.world.snapshot import WorldSnapshot

ENTRY_KEYS = ("t", "steer", "throttle", "brake", "clutch", "gear", "indicator")


class ScriptFileError(ValueError):
    """A control script is missing or malformed."""


class ScriptSource:
    """Timed controls from a script file."""

    name = "script"

    def __init__(self, entries: list[dict[str, Any]], source: str = "<script>"):
        self.source = source
        self._entries = _validated(entries, source)
        self._next = 0
        self._held = Controls()

    @classmethod
    def from_file(cls, path: str | Path) -> ScriptSource:
        """Read a script file."""
        path = Path(path)
        if not path.is_file():
            raise ScriptFileError(f"{path}: expected an existing control script")
        try:
            entries = yaml.safe_load(path.read_text(encoding="utf-8"))
        except yaml.YAMLError as error:
            raise ScriptFileError(f"{path}: expected valid YAML ({error})") from error
        return cls(entries, str(path))

    def next_controls(
        self, t: float, state: VehicleState, snapshot: WorldSnapshot | None
    ) -> Controls:
        """The entry in force at `t` [s]."""
        request = None
        while self._next < len(self._entries) and self._entries[self._next]["t"] <= t + 1e-9:
            entry = self._entries[self._next]
            values = {
                k: entry[k]
                for k in ("steer", "throttle", "brake", "clutch", "indicator")
                if k in entry
            }
            self._held = Controls(**{**self._held.__dict__, **values, "gear_request": None})
            request = entry.get("gear", request)
            self._next += 1
        if request is None:
            return self._held
        return Controls(**{**self._held.__dict__, "gear_request": request})


def _validated(entries: Any, source: str) -> list[dict[str, Any]]:
    if not isinstance(entries, list) or not entries:
        raise ScriptFileError(f"{source}: expected a non-empty list of timed entries")
    last_t = -1.0
    for index, entry in enumerate(entries):
        where = f"{source}: entry {index}"
        if not isinstance(entry, dict):
            raise ScriptFileError(f"{where}: expected a mapping, got {entry!r}")
        for key in entry:
            if key not in ENTRY_KEYS:
                raise ScriptFileError(
                    f"{where}: key '{key}': expected one of {', '.join(ENTRY_KEYS)}"
                )
        t = entry.get("t")
        if isinstance(t, bool) or not isinstance(t, int | float) or t < last_t:
            raise ScriptFileError(
                f"{where}: key 't': expected a time [s] >= {max(last_t, 0):g}, got {t!r}"
            )
        last_t = float(t)
        if "indicator" in entry and entry["indicator"] not in INDICATORS:
            raise ScriptFileError(f"{where}: key 'indicator': expected one of {INDICATORS}")
        if "gear" in entry and not (isinstance(entry["gear"], int) and entry["gear"] >= -1):
            raise ScriptFileError(f"{where}: key 'gear': expected -1 (R), 0 (N) or a forward gear")
        try:
            Controls(
                **{k: entry[k] for k in ("steer", "throttle", "brake", "clutch") if k in entry}
            )
        except ValueError as error:
            raise ScriptFileError(f"{where}: {error}") from None
    return entries
