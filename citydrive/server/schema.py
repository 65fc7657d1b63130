"""The JSON stream's schema (JSON Schema, draft 2020-12), checked with `citydrive.json_schema`.
A tick's schema is derived from the lesson's tick record itself.

Positions are SUMO coordinates [m], headings counter-clockwise from east [rad], speeds
[m/s], times lesson time [s].
"""

from __future__ import annotations

from typing import Any

from citydrive import json_schema
from citydrive.json_schema import BOOLEAN, INTEGER, NUMBER, OPT_NUMBER, STRING
from citydrive.lesson.listeners import TICK_RECORD_SCHEMA
from citydrive.server.protocol import VERSION


def _message(kind: str, fields: dict[str, Any]) -> dict:
    return {
        "type": "object",
        "required": ["v", "type", *sorted(fields)],
        "properties": {"v": {"const": VERSION}, "type": {"const": kind}, **fields},
    }


TICK = _message("tick", TICK_RECORD_SCHEMA["properties"])
"""A tick: the lesson's record of a tick (`lesson.listeners.TICK_RECORD_SCHEMA`)."""
HELLO = _message(
    "hello",
    {
        "server": {"const": "citydrive"},
        "format": {"enum": ["paper", "json"]},
        "peer": STRING,
        "lesson": {"type": ["object", "null"]},
        "max_line": INTEGER,
        "queue_lines": INTEGER,
    },
)
ACK = _message("ack", {"cmd": STRING, "t": OPT_NUMBER})
ERROR = _message("error", {"error": STRING, "fatal": BOOLEAN})
PAUSE = _message("pause", {"t": NUMBER, "paused_by": {"type": "array", "items": STRING}})
END = _message(
    "end",
    {
        "reason": STRING,
        "t": OPT_NUMBER,
        "completed": {"type": ["boolean", "null"]},
        "sent": {"type": "integer", "minimum": 0},
        "dropped": {"type": "integer", "minimum": 0},
        "verdict": {
            "type": ["object", "null"],
            "required": ["assessed", "passed", "reason", "counts"],
            "properties": {
                "assessed": BOOLEAN,
                "passed": BOOLEAN,
                "reason": STRING,
                "counts": {"type": "object"},
            },
        },
        "lesson_dir": {"type": ["string", "null"]},
    },
)

MESSAGE_TYPES = {
    "tick": TICK,
    "hello": HELLO,
    "ack": ACK,
    "error": ERROR,
    "pause": PAUSE,
    "end": END,
}
"""The schema of each message type, by its ``"type"``."""

SCHEMA: dict[str, Any] = {
    "$schema": "https://json-schema.org/draft/2020-12/schema",
    "$id": f"https://citydrive.invalid/server/stream-v{VERSION}.json",
    "title": f"citydrive server JSON stream, version {VERSION}: one object a line",
    "$defs": MESSAGE_TYPES,
    "oneOf": [{"$ref": f"#/$defs/{name}"} for name in MESSAGE_TYPES],
}
"""Every line of the JSON stream is valid against this."""


def validate(instance: Any, schema: dict[str, Any] = SCHEMA) -> list[str]:
    """What is wrong with `instance` against `schema`, one line per fault; empty if valid.

    A message of a known ``"type"`` is checked against that type's schema directly, which
    gives clearer faults than the top-level oneOf.
    """
    if schema is SCHEMA and isinstance(instance, dict):
        kind = instance.get("type")
        if kind in MESSAGE_TYPES:
            return json_schema.validate(instance, MESSAGE_TYPES[kind], SCHEMA)
    return json_schema.validate(instance, schema)
