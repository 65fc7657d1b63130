"""The `report.json` schema (JSON Schema, draft 2020-12), checked with `citydrive.json_schema`.

Bump `SCHEMA_VERSION` on any change that removes or changes the meaning of a field; adding an
optional field keeps the version. `SCHEMA.md` beside this file explains every field.
"""

from __future__ import annotations

from typing import Any

from citydrive import json_schema
from citydrive.json_schema import (
    BOOLEAN,
    NUMBER,
    OPT_NUMBER,
    OPT_STRING,
    STRING,
    object_schema,
)
from citydrive.rules.violation import VIOLATION_RECORD_SCHEMA

SCHEMA_ID = "citydrive-lesson-report"
SCHEMA_VERSION = 2
"""Version of the `report.json` layout."""

_COUNTS = {"type": "object", "additionalProperties": {"type": "integer", "minimum": 0}}

VIOLATION_SCHEMA = object_schema(
    {
        "number": {"type": "integer", "minimum": 1},
        **VIOLATION_RECORD_SCHEMA["properties"],
        "category": STRING,
        "mark": {"enum": ["red", "yellow", "blue", None]},
        "distance_m": NUMBER,
        "place": STRING,
        "unit": STRING,
        "evidence": STRING,
        "penalty": NUMBER,
        "picture": OPT_STRING,
    }
)
"""A violation as the report lists it: the recorded one (`rules.VIOLATION_RECORD_SCHEMA`)
with its number, marking, place and evidence."""

REPORT_SCHEMA: dict[str, Any] = {
    "$schema": "https://json-schema.org/draft/2020-12/schema",
    "title": "citydrive lesson report",
    **object_schema(
        {
            "schema": {"const": SCHEMA_ID},
            "schema_version": {"const": SCHEMA_VERSION},
            "lesson_id": {"type": "string", "pattern": "^[0-9a-f]{64}$"},
            "candidate": STRING,
            "lesson": object_schema(
                {
                    "name": STRING,
                    "network": STRING,
                    "network_name": STRING,
                    "route_edges": {"type": "array", "items": STRING},
                    "driver": OPT_STRING,
                    "misbehave": {"type": "array", "items": STRING},
                    "planned_duration_s": OPT_NUMBER,
                    "traffic_vph": OPT_NUMBER,
                    "set_pieces": {"type": "array", "items": {"type": "object"}},
                },
                optional=("set_pieces",),
            ),
            "car": STRING,
            "engine": STRING,
            "gearbox": OPT_STRING,
            "seed": {"type": ["integer", "null"]},
            "started_at": OPT_STRING,
            "duration_s": NUMBER,
            "distance_m": NUMBER,
            "route_length_m": OPT_NUMBER,
            "route_completion": OPT_NUMBER,
            "complete": BOOLEAN,
            "completed": BOOLEAN,
            "end_reason": STRING,
            "log": object_schema(
                {
                    "file": STRING,
                    "sha256": {"type": "string", "pattern": "^[0-9a-f]{64}$"},
                    "ticks": {"type": "integer", "minimum": 0},
                    "has_end": BOOLEAN,
                    "torn_last_line": BOOLEAN,
                    "summary_file": BOOLEAN,
                    "violations_file": BOOLEAN,
                    "violations_from": {"enum": ["violations.json", "log", "rescore"]},
                }
            ),
            "profile": object_schema(
                {
                    "name": STRING,
                    "title": STRING,
                    "scheme": {"enum": ["uk", "tr"]},
                    "limits": _COUNTS,
                    "lesson_profile": OPT_STRING,
                }
            ),
            "verdict": object_schema(
                {"assessed": BOOLEAN, "passed": BOOLEAN, "reason": STRING, "counts": _COUNTS}
            ),
            "score": object_schema(
                {
                    "driving_score": OPT_NUMBER,
                    "completion": OPT_NUMBER,
                    "penalty": NUMBER,
                    "counts": _COUNTS,
                }
            ),
            "categories": {
                "type": "array",
                "items": object_schema(
                    {"category": STRING, "counts": _COUNTS, "faults": {"type": "integer"}}
                ),
            },
            "violations": {"type": "array", "items": VIOLATION_SCHEMA},
            "advice": {
                "type": "array",
                "items": object_schema(
                    {
                        "category": STRING,
                        "faults": {"type": "integer"},
                        "rules": {"type": "array", "items": STRING},
                        "text": STRING,
                    }
                ),
            },
            "instructor": {
                "type": "array",
                "items": object_schema(
                    {"t": NUMBER, "from": STRING, "text": STRING, "note": BOOLEAN}
                ),
            },
        },
        optional=("instructor",),
    ),
}
"""The JSON Schema of `report.json`."""


def validate(document: Any, schema: dict[str, Any] = REPORT_SCHEMA) -> list[str]:
    """Problems of `document` against `schema` (by default the report's); [] if none."""
    return json_schema.validate(document, schema)
