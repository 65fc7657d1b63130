"""The JSON stream's schema (JSON Schema, draft 2020-12) and a small validator for the part of
JSON Schema it uses (type, const, enum, required, properties, additionalProperties, items,
minimum, oneOf and local $ref), so clients and tests need no extra dependency.

Positions are SUMO coordinates [m], headings counter-clockwise from east [rad], speeds
[m/s], times lesson time [s].
"""

from __future__ import annotations

from typing import Any

from citydrive.server.protocol import VERSION

_NUMBER = {"type": "number"}
_STRING = {"type": "string"}
_OPT_NUMBER = {"type": ["number", "null"]}
_OPT_STRING = {"type": ["string", "null"]}


def _object(required: dict[str, Any], optional: dict[str, Any] | None = None) -> dict:
    return {
        "type": "object",
        "required": sorted(required),
        "properties": {**required, **(optional or {})},
    }


def _message(kind: str, fields: dict[str, Any]) -> dict:
    return _object({"v": {"const": VERSION}, "type": {"const": kind}, **fields})


_VEHICLE = _object(
    {
        "id": _STRING,
        "x": _NUMBER,
        "y": _NUMBER,
        "heading": _NUMBER,
        "speed": _NUMBER,
        "length": _NUMBER,
        "width": _NUMBER,
        "signals": {"type": "integer", "minimum": 0},
    }
)
_WARNING = _object(
    {
        "t": _NUMBER,
        "rule": _STRING,
        "severity": _STRING,
        "message": _STRING,
        "escalated": {"type": "boolean"},
    }
)
_VIOLATION = _object(
    {
        "rule": _STRING,
        "severity": _STRING,
        "t_start": _NUMBER,
        "t_end": _NUMBER,
        "x": _NUMBER,
        "y": _NUMBER,
        "edge": _OPT_STRING,
        "lane": _OPT_STRING,
        "measured": _OPT_NUMBER,
        "threshold": _OPT_NUMBER,
        "context": {"type": "object"},
        "message": _STRING,
    }
)
_INSTRUCTOR_MESSAGE = _object({"text": _STRING, "from": _STRING, "note": {"type": "boolean"}})

TICK = _message(
    "tick",
    {
        "t": _NUMBER,
        "pose": _object({"x": _NUMBER, "y": _NUMBER, "heading": _NUMBER}),
        "speed": _NUMBER,
        "rpm": _NUMBER,
        "gear": {"type": "integer"},
        "engine_running": {"type": "boolean"},
        "odometer": _NUMBER,
        "controls": _object(
            {
                "steer": _NUMBER,
                "throttle": _NUMBER,
                "brake": _NUMBER,
                "clutch": _NUMBER,
                "indicator": {"enum": ["off", "left", "right", "hazard"]},
            }
        ),
        "road": _object(
            {
                "lane": _OPT_STRING,
                "edge": _OPT_STRING,
                "in_junction": {"type": "boolean"},
                "lane_pos": _OPT_NUMBER,
                "limit": _OPT_NUMBER,
            }
        ),
        "leader": {
            "oneOf": [
                {"type": "null"},
                _object({"id": _STRING, "gap": _NUMBER, "speed": _NUMBER}),
            ]
        },
        "next_signal": {
            "oneOf": [
                {"type": "null"},
                _object(
                    {
                        "tls": _STRING,
                        "link_index": {"type": "integer"},
                        "distance": _NUMBER,
                        "state": _STRING,
                    }
                ),
            ]
        },
        "nearby": {"type": "array", "items": _VEHICLE},
        "signals": {"type": "object", "additionalProperties": _STRING},
        "collisions": {"type": "array", "items": _STRING},
        "warnings": {"type": "array", "items": _WARNING},
        "violations": {"type": "array", "items": _VIOLATION},
        "messages": {"type": "array", "items": _INSTRUCTOR_MESSAGE},
    },
)
HELLO = _message(
    "hello",
    {
        "server": {"const": "citydrive"},
        "format": {"enum": ["paper", "json"]},
        "peer": _STRING,
        "lesson": {"type": ["object", "null"]},
        "max_line": {"type": "integer"},
        "queue_lines": {"type": "integer"},
    },
)
ACK = _message("ack", {"cmd": _STRING, "t": _OPT_NUMBER})
ERROR = _message("error", {"error": _STRING, "fatal": {"type": "boolean"}})
PAUSE = _message("pause", {"t": _NUMBER, "paused_by": {"type": "array", "items": _STRING}})
END = _message(
    "end",
    {
        "reason": _STRING,
        "t": _OPT_NUMBER,
        "completed": {"type": ["boolean", "null"]},
        "sent": {"type": "integer", "minimum": 0},
        "dropped": {"type": "integer", "minimum": 0},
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

_TYPES = {
    "null": lambda v: v is None,
    "boolean": lambda v: isinstance(v, bool),
    "integer": lambda v: isinstance(v, int) and not isinstance(v, bool),
    "number": lambda v: isinstance(v, int | float) and not isinstance(v, bool),
    "string": lambda v: isinstance(v, str),
    "array": lambda v: isinstance(v, list),
    "object": lambda v: isinstance(v, dict),
}


def validate(instance: Any, schema: dict[str, Any] = SCHEMA) -> list[str]:
    """What is wrong with `instance` against `schema`, one line per fault; empty if valid.

    A message of a known ``"type"`` is checked against that type's schema directly, which
    gives clearer faults than the top-level oneOf.
    """
    if schema is SCHEMA and isinstance(instance, dict):
        kind = instance.get("type")
        if kind in MESSAGE_TYPES:
            return _check(instance, MESSAGE_TYPES[kind], "$", SCHEMA)
    return _check(instance, schema, "$", schema)


def _check(value: Any, schema: dict[str, Any], path: str, root: dict[str, Any]) -> list[str]:
    if "$ref" in schema:
        name = schema["$ref"].removeprefix("#/$defs/")
        return _check(value, root["$defs"][name], path, root)
    faults: list[str] = []
    if "oneOf" in schema:
        matching = sum(not _check(value, option, path, root) for option in schema["oneOf"])
        if matching != 1:
            faults.append(f"{path}: matches {matching} of the oneOf alternatives, not 1")
        return faults
    kinds = schema.get("type")
    if kinds is not None:
        kinds = [kinds] if isinstance(kinds, str) else kinds
        if not any(_TYPES[k](value) for k in kinds):
            return [f"{path}: expected {' or '.join(kinds)}, got {type(value).__name__}"]
    if "const" in schema and value != schema["const"]:
        faults.append(f"{path}: expected {schema['const']!r}, got {value!r}")
    if "enum" in schema and value not in schema["enum"]:
        faults.append(f"{path}: expected one of {schema['enum']}, got {value!r}")
    if "minimum" in schema and _TYPES["number"](value) and value < schema["minimum"]:
        faults.append(f"{path}: {value} is below the minimum {schema['minimum']}")
    if isinstance(value, dict):
        faults += _check_object(value, schema, path, root)
    if isinstance(value, list) and "items" in schema:
        for i, item in enumerate(value):
            faults += _check(item, schema["items"], f"{path}[{i}]", root)
    return faults


def _check_object(value: dict, schema: dict[str, Any], path: str, root: dict) -> list[str]:
    faults = [f"{path}: missing {key!r}" for key in schema.get("required", ()) if key not in value]
    properties = schema.get("properties", {})
    extra = schema.get("additionalProperties", True)
    for key, item in value.items():
        if key in properties:
            faults += _check(item, properties[key], f"{path}.{key}", root)
        elif extra is False:
            faults.append(f"{path}: unexpected {key!r}")
        elif isinstance(extra, dict):
            faults += _check(item, extra, f"{path}.{key}", root)
    return faults
