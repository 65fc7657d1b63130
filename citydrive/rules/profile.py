"""Rule profiles (`citydrive/rules/profiles/*.yaml`): which rules run, with what thresholds
(by keys with units, `Rule.tunables`) and severities, and how a lesson is judged."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path
from typing import Any

import yaml

from citydrive.rules.violation import SEVERITIES

SCHEMES = ("uk", "tr")
MARKS = ("red", "yellow", "blue")
ENTRY_KEYS = ("severity", "category", "mark", "thresholds")


class ProfileFileError(ValueError):
    """A profile file is missing or malformed."""


@dataclass(frozen=True)
class RuleSetting:
    """How one rule runs under a profile."""

    severity: str | None
    """Fixed severity, or None for the rule's own (speeding is banded)."""
    category: str
    mark: str | None = None
    """The Turkish form's colour: red, yellow or blue."""
    thresholds: dict[str, float] = field(default_factory=dict)
    """Overrides of the rule's constants, by constant name, SI (written in the profile by
    key with unit, `Rule.tunables`)."""


@dataclass(frozen=True)
class Profile:
    """A marking scheme."""

    name: str
    title: str
    scheme: str
    limits: dict[str, int]
    rules: dict[str, RuleSetting]


def profile_names() -> list[str]:
    """The shipped profiles."""
    folder = Path(str(resources.files("citydrive.rules") / "profiles"))
    return sorted(p.stem for p in folder.glob("*.yaml"))


def profile_path(name_or_path: str | Path) -> Path:
    """The file of a shipped profile by name (``uk``), or the path given (``*.yaml``)."""
    path = Path(name_or_path)
    if path.suffix not in (".yaml", ".yml"):
        path = Path(str(resources.files("citydrive.rules") / "profiles" / f"{name_or_path}.yaml"))
    return path


def load_profile(name_or_path: str | Path) -> Profile:
    """A shipped profile by name (``uk``), or a profile file by path."""
    path = profile_path(name_or_path)
    if not path.is_file():
        raise ProfileFileError(
            f"{path}: expected a profile file (shipped: {', '.join(profile_names())})"
        )
    document = yaml.safe_load(path.read_text(encoding="utf-8"))
    return parse_profile(document, path)


def parse_profile(document: Any, path: Path) -> Profile:
    """Validate a parsed profile."""
    from citydrive.rules.registry import RULE_CLASSES

    def fail(key: str, expected: str, got: Any = None) -> ProfileFileError:
        got_text = "" if got is None else f", got {got!r}"
        return ProfileFileError(f"{path}: key '{key}': expected {expected}{got_text}")

    if not isinstance(document, dict) or set(document) != {"title", "scheme", "pass", "rules"}:
        raise ProfileFileError(f"{path}: expected the keys title, scheme, pass and rules")
    if document["scheme"] not in SCHEMES:
        raise fail("scheme", f"one of {', '.join(SCHEMES)}", document["scheme"])
    limits = document["pass"]
    if not isinstance(limits, dict) or not all(
        isinstance(v, int) and v >= 0 for v in limits.values()
    ):
        raise fail("pass", "a mapping of counts (whole numbers >= 0)", limits)
    rules: dict[str, RuleSetting] = {}
    for rule_id, entry in (document["rules"] or {}).items():
        if rule_id not in RULE_CLASSES:
            raise fail(f"rules.{rule_id}", f"a rule among {', '.join(RULE_CLASSES)}")
        if not isinstance(entry, dict) or "category" not in entry or set(entry) - set(ENTRY_KEYS):
            raise fail(
                f"rules.{rule_id}",
                f"a mapping with category and optionally {', '.join(ENTRY_KEYS)}",
                entry,
            )
        severity = entry.get("severity")
        if severity is not None and severity not in SEVERITIES:
            raise fail(f"rules.{rule_id}.severity", f"one of {', '.join(SEVERITIES)}", severity)
        mark = entry.get("mark")
        if mark is not None and mark not in MARKS:
            raise fail(f"rules.{rule_id}.mark", f"one of {', '.join(MARKS)}", mark)
        thresholds = _thresholds(
            RULE_CLASSES[rule_id], entry.get("thresholds"), f"rules.{rule_id}.thresholds", fail
        )
        rules[rule_id] = RuleSetting(severity, str(entry["category"]), mark, thresholds)
    return Profile(path.stem, str(document["title"]), document["scheme"], dict(limits), rules)


def _thresholds(
    rule: Any, given: Any, where: str, fail: Callable[..., ProfileFileError]
) -> dict[str, float]:
    """A rule's `thresholds:` (keys with units, `rule.tunables`) as SI values by constant
    name; `where` is its key path."""
    tunables = {threshold.key: threshold for threshold in rule.tunables}
    keys = f"the keys of {rule.rule_id}: {', '.join(tunables) or 'none'}"
    given = {} if given is None else given
    if not isinstance(given, dict):
        raise fail(where, f"a mapping of threshold keys to numbers ({keys})", given)
    values = {}
    for key, value in given.items():
        threshold = tunables.get(key)
        if threshold is None:
            renamed = next((t for t in rule.tunables if t.constant == key), None)
            if renamed is None:
                raise fail(f"{where}.{key}", f"a threshold key ({keys})")
            raise fail(
                f"{where}.{key}",
                f"{renamed.key} [{renamed.unit.label}], the key that replaces {key} ({keys})",
            )
        if not threshold.accepts(value):
            raise fail(f"{where}.{key}", threshold.expected, value)
        values[threshold.constant] = threshold.to_si(value)
    return values
