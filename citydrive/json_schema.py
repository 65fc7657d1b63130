"""A small JSON Schema (draft 2020-12) validator for the part of JSON Schema our documents use
— type, const, enum, required, properties, additionalProperties, items, prefixItems,
minimum, pattern, oneOf and local ``$ref`` — so that the report, the server's stream and
their clients and tests need no extra dependency; and `object_schema`, the one way our
schemas spell an object.
"""

from __future__ import annotations

import re
from typing import Any

NUMBER = {"type": "number"}
INTEGER = {"type": "integer"}
STRING = {"type": "string"}
BOOLEAN = {"type": "boolean"}
OPT_NUMBER = {"type": ["number", "null"]}
OPT_STRING = {"type": ["string", "null"]}

_TYPES = {
    "null": lambda v: v is None,
    "boolean": lambda v: isinstance(v, bool),
    "integer": lambda v: isinstance(v, int) and not isinstance(v, bool),
    "number": lambda v: isinstance(v, int | float) and not isinstance(v, bool),
    "string": lambda v: isinstance(v, str),
    "array": lambda v: isinstance(v, list),
    "object": lambda v: isinstance(v, dict),
}


def object_schema(
    properties: dict[str, Any], optional: tuple[str, ...] = (), closed: bool = True
) -> dict[str, Any]:
    """An object with `properties`, each required but those in `optional`; `closed` refuses
    keys of its own."""
    schema: dict[str, Any] = {
        "type": "object",
        "properties": properties,
        "required": [key for key in properties if key not in optional],
    }
    if closed:
        schema["additionalProperties"] = False
    return schema


def validate(
    instance: Any, schema: dict[str, Any], root: dict[str, Any] | None = None
) -> list[str]:
    """What is wrong with `instance` against `schema`, one line per fault naming its place
    (``$.violations[0].severity``); [] if it is valid. `root` holds the ``$defs`` that
    ``$ref`` points into (by default `schema` itself)."""
    return _check(instance, schema, "$", schema if root is None else root)


def _check(value: Any, schema: dict[str, Any], path: str, root: dict[str, Any]) -> list[str]:
    if "$ref" in schema:
        name = schema["$ref"].removeprefix("#/$defs/")
        return _check(value, root["$defs"][name], path, root)
    if "oneOf" in schema:
        matching = sum(not _check(value, option, path, root) for option in schema["oneOf"])
        if matching != 1:
            return [f"{path}: matches {matching} of the oneOf alternatives, not 1"]
        return []
    faults: list[str] = []
    if "const" in schema and value != schema["const"]:
        faults.append(f"{path}: expected {schema['const']!r}, got {value!r}")
    if "enum" in schema and value not in schema["enum"]:
        faults.append(f"{path}: expected one of {schema['enum']}, got {value!r}")
    kinds = schema.get("type")
    if kinds is not None:
        kinds = [kinds] if isinstance(kinds, str) else kinds
        if not any(_TYPES[kind](value) for kind in kinds):
            return [*faults, f"{path}: expected {' or '.join(kinds)}, got {value!r}"]
    if "minimum" in schema and _TYPES["number"](value) and value < schema["minimum"]:
        faults.append(f"{path}: {value} is below the minimum {schema['minimum']}")
    pattern = schema.get("pattern")
    if pattern and isinstance(value, str) and not re.search(pattern, value):
        faults.append(f"{path}: {value!r} does not match {pattern}")
    if isinstance(value, dict):
        faults += _check_object(value, schema, path, root)
    if isinstance(value, list):
        faults += _check_array(value, schema, path, root)
    return faults


def _check_object(value: dict, schema: dict[str, Any], path: str, root: dict) -> list[str]:
    faults = [
        f"{path}: missing key '{key}'" for key in schema.get("required", ()) if key not in value
    ]
    properties = schema.get("properties", {})
    extra = schema.get("additionalProperties", True)
    for key, item in value.items():
        if key in properties:
            faults += _check(item, properties[key], f"{path}.{key}", root)
        elif extra is False:
            faults.append(f"{path}: unexpected key '{key}'")
        elif isinstance(extra, dict):
            faults += _check(item, extra, f"{path}.{key}", root)
    return faults


def _check_array(value: list, schema: dict[str, Any], path: str, root: dict) -> list[str]:
    faults: list[str] = []
    prefix = schema.get("prefixItems", [])
    if prefix and len(value) != len(prefix) and schema.get("items") is False:
        faults.append(f"{path}: expected {len(prefix)} items, got {len(value)}")
    for i, item in enumerate(value):
        if i < len(prefix):
            faults += _check(item, prefix[i], f"{path}[{i}]", root)
        elif isinstance(schema.get("items"), dict):
            faults += _check(item, schema["items"], f"{path}[{i}]", root)
    return faults
