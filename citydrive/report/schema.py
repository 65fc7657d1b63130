"""The `report.json` schema (JSON Schema, draft 2020-12 subset) and a small validator for it.

Bump `SCHEMA_VERSION` on any change that removes or changes the meaning of a field; adding an
optional field keeps the version. `SCHEMA.md` beside this file explains every field.
"""

from __future__ import annotations

import re
from typing import Any

SCHEMA_ID = "citydrive-lesson-report"
SCHEMA_VERSION = 2
"""Version of the `report.json` layout."""

_NUMBER = {"type": "number"}
_OPT_NUMBER = {"type": ["number", "null"]}
_STRING = {"type": "string"}
_OPT_STRING = {"type": ["string", "null"]}
_BOOL = {"type": "boolean"}
_COUNTS = {"type": "object", "additionalProperties": {"type": "integer", "minimum": 0}}


def _object(properties: dict[str, Any], optional: tuple[str, ...] = ()) -> dict[str, Any]:
    return {
        "type": "object",
        "properties": properties,
        "required": [key for key in properties if key not in optional],
        "additionalProperties": False,
    }


VIOLATION_SCHEMA = _object(
    {
        "number": {"type": "integer", "minimum": 1},
        "rule": _STRING,
        "severity": {"enum": ["advice", "minor", "serious", "dangerous"]},
        "category": _STRING,
        "mark": {"enum": ["red", "yellow", "blue", None]},
        "t_start": _NUMBER,
        "t_end": _NUMBER,
        "x": _NUMBER,
        "y": _NUMBER,
        "edge": _OPT_STRING,
        "lane": _OPT_STRING,
        "distance_m": _NUMBER,
        "place": _STRING,
        "measured": _OPT_NUMBER,
        "threshold": _OPT_NUMBER,
        "unit": _STRING,
        "evidence": _STRING,
        "context": {"type": "object"},
        "message": _STRING,
        "penalty": _NUMBER,
        "picture": _OPT_STRING,
    }
)

REPORT_SCHEMA: dict[str, Any] = {
    "$schema": "https://json-schema.org/draft/2020-12/schema",
    "title": "citydrive lesson report",
    **_object(
        {
            "schema": {"const": SCHEMA_ID},
            "schema_version": {"const": SCHEMA_VERSION},
            "lesson_id": {"type": "string", "pattern": "^[0-9a-f]{64}$"},
            "candidate": _STRING,
            "lesson": _object(
                {
                    "name": _STRING,
                    "network": _STRING,
                    "network_name": _STRING,
                    "route_edges": {"type": "array", "items": _STRING},
                    "driver": _OPT_STRING,
                    "misbehave": {"type": "array", "items": _STRING},
                    "planned_duration_s": _OPT_NUMBER,
                    "traffic_vph": _OPT_NUMBER,
                    "set_pieces": {"type": "array", "items": {"type": "object"}},
                },
                optional=("set_pieces",),
            ),
            "car": _STRING,
            "engine": _STRING,
            "gearbox": _OPT_STRING,
            "seed": {"type": ["integer", "null"]},
            "started_at": _OPT_STRING,
            "duration_s": _NUMBER,
            "distance_m": _NUMBER,
            "route_length_m": _OPT_NUMBER,
            "route_completion": _OPT_NUMBER,
            "complete": _BOOL,
            "completed": _BOOL,
            "end_reason": _STRING,
            "log": _object(
                {
                    "file": _STRING,
                    "sha256": {"type": "string", "pattern": "^[0-9a-f]{64}$"},
                    "ticks": {"type": "integer", "minimum": 0},
                    "has_end": _BOOL,
                    "torn_last_line": _BOOL,
                    "summary_file": _BOOL,
                    "violations_file": _BOOL,
                    "violations_from": {"enum": ["violations.json", "log", "rescore"]},
                }
            ),
            "profile": _object(
                {
                    "name": _STRING,
                    "title": _STRING,
                    "scheme": {"enum": ["uk", "tr"]},
                    "limits": _COUNTS,
                    "lesson_profile": _OPT_STRING,
                }
            ),
            "verdict": _object(
                {"assessed": _BOOL, "passed": _BOOL, "reason": _STRING, "counts": _COUNTS}
            ),
            "score": _object(
                {
                    "driving_score": _OPT_NUMBER,
                    "completion": _OPT_NUMBER,
                    "penalty": _NUMBER,
                    "counts": _COUNTS,
                }
            ),
            "categories": {
                "type": "array",
                "items": _object(
                    {"category": _STRING, "counts": _COUNTS, "faults": {"type": "integer"}}
                ),
            },
            "violations": {"type": "array", "items": VIOLATION_SCHEMA},
            "advice": {
                "type": "array",
                "items": _object(
                    {
                        "category": _STRING,
                        "faults": {"type": "integer"},
                        "rules": {"type": "array", "items": _STRING},
                        "text": _STRING,
                    }
                ),
            },
            "instructor": {
                "type": "array",
                "items": _object({"t": _NUMBER, "from": _STRING, "text": _STRING, "note": _BOOL}),
            },
        },
        optional=("instructor",),
    ),
}
"""The JSON Schema of `report.json`."""

_TYPES = {
    "object": dict,
    "array": list,
    "string": str,
    "boolean": bool,
    "null": type(None),
}


def _is_type(value: Any, name: str) -> bool:
    if name == "integer":
        return isinstance(value, int) and not isinstance(value, bool)
    if name == "number":
        return isinstance(value, int | float) and not isinstance(value, bool)
    return isinstance(value, _TYPES[name])


def validate(document: Any, schema: dict[str, Any] = REPORT_SCHEMA, path: str = "$") -> list[str]:
    """Problems of `document` against `schema` (the keywords this schema uses: type, enum,
    const, properties, required, additionalProperties, items, minimum, pattern); [] if none."""
    problems: list[str] = []
    if "const" in schema and document != schema["const"]:
        problems.append(f"{path}: expected {schema['const']!r}, got {document!r}")
    if "enum" in schema and document not in schema["enum"]:
        problems.append(f"{path}: expected one of {schema['enum']}, got {document!r}")
    kinds = schema.get("type")
    if kinds is not None:
        kinds = [kinds] if isinstance(kinds, str) else kinds
        if not any(_is_type(document, kind) for kind in kinds):
            return [*problems, f"{path}: expected {' or '.join(kinds)}, got {document!r}"]
    if "minimum" in schema and _is_type(document, "number") and document < schema["minimum"]:
        problems.append(f"{path}: {document} is below {schema['minimum']}")
    pattern = schema.get("pattern")
    if pattern and isinstance(document, str) and not re.search(pattern, document):
        problems.append(f"{path}: {document!r} does not match {schema['pattern']}")
    if isinstance(document, dict):
        properties = schema.get("properties", {})
        for key in schema.get("required", []):
            if key not in document:
                problems.append(f"{path}: missing key '{key}'")
        extra = schema.get("additionalProperties", True)
        for key, value in document.items():
            if key in properties:
                problems += validate(value, properties[key], f"{path}.{key}")
            elif extra is False:
                problems.append(f"{path}: unexpected key '{key}'")
            elif isinstance(extra, dict):
                problems += validate(value, extra, f"{path}.{key}")
    if isinstance(document, list) and "items" in schema:
        for i, item in enumerate(document):
            problems += validate(item, schema["items"], f"{path}[{i}]")
    return problems
