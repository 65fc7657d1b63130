"""One record of a tick: a `WorldSnapshot` (and the `Controls` the rules saw) as plain JSON
data and back, exactly — every float as Python writes it, so a recorded lesson re-scored
gives the rule book the very values it had live.

The codec follows the dataclasses' own fields and type hints: nested snapshot parts,
tuples of them, mappings and optional fields; nothing to keep in step by hand. So does the
JSON Schema of a record (`record_schema`), which the server's stream publishes.
"""

from __future__ import annotations

import dataclasses
import functools
import operator
import types
import typing
from collections.abc import Callable, Mapping
from typing import Any

from citydrive.physics.types import Controls
from citydrive.world.snapshot import JunctionFoe, NearbyVehicle, WorldSnapshot

ROWS = (NearbyVehicle, JunctionFoe)
"""Parts that come many to a tick, written as lists of their fields' values in field order
(no keys), which keeps the world log small and quick to write."""


def to_record(value: Any) -> Any:
    """A dataclass, tuple, mapping or plain value as JSON-ready data (dataclasses as
    mappings of their fields, `ROWS` as lists of their values)."""
    if isinstance(value, str | int | float | bool) or value is None:
        return value
    kind = type(value)
    if dataclasses.is_dataclass(kind):
        return _encoder(kind)(value)
    if isinstance(value, tuple | list):
        return [to_record(v) for v in value]
    if isinstance(value, Mapping):
        return {str(k): to_record(v) for k, v in value.items()}
    return value


@functools.cache
def _encoder(cls: type) -> Callable[[Any], Any]:
    """`to_record` for instances of the dataclass `cls`: its fields read at once, each
    written by a converter chosen once from its type hint."""
    names = _field_names(cls)
    if cls in ROWS:
        read_row = operator.attrgetter(*names)
        return lambda value: list(read_row(value))
    hints = _hints(cls)
    converters = tuple(
        (name, convert) for name in names if (convert := _converter(hints[name])) is not None
    )

    def encode(value: Any) -> dict[str, Any]:
        record = {name: getattr(value, name) for name in names}
        for name, convert in converters:
            field_value = record[name]
            if field_value is not None:
                record[name] = convert(field_value)
        return record

    return encode


def _converter(hint: Any) -> Callable[[Any], Any] | None:
    """How `to_record` writes a non-None value of a field typed `hint`; None when it writes
    the value as it is (plain values)."""
    origin = typing.get_origin(hint)
    if hint in _PLAIN_SCHEMAS or origin is typing.Literal:
        return None
    if origin in (typing.Union, types.UnionType):
        options = [a for a in typing.get_args(hint) if a is not type(None)]
        return _converter(options[0]) if len(options) == 1 else to_record
    if dataclasses.is_dataclass(hint):
        return _encoder(hint)
    if origin is tuple:
        args = typing.get_args(hint)
        if args and args[0] is not Any and _converter(args[0]) is None:
            return list
        if args and dataclasses.is_dataclass(args[0]):
            item = _encoder(args[0])
            return lambda values: [item(v) for v in values]
    return to_record


@functools.cache
def _field_names(cls: type) -> tuple[str, ...]:
    return tuple(f.name for f in dataclasses.fields(cls))


def snapshot_from_record(record: Mapping[str, Any]) -> WorldSnapshot:
    """The `WorldSnapshot` that `to_record` wrote."""
    return _build(WorldSnapshot, record)


def controls_from_record(record: Mapping[str, Any]) -> Controls:
    """The `Controls` that `to_record` wrote."""
    return _build(Controls, record)


@functools.cache
def _hints(cls: type) -> dict[str, Any]:
    return typing.get_type_hints(cls)


def _build(cls: type, record: Mapping[str, Any]) -> Any:
    hints = _hints(cls)
    names = {f.name for f in dataclasses.fields(cls)}
    return cls(**{k: _value(hints[k], v) for k, v in record.items() if k in names})


def _value(hint: Any, value: Any) -> Any:
    if value is None:
        return None
    origin = typing.get_origin(hint)
    if origin in (typing.Union, types.UnionType):
        options = [a for a in typing.get_args(hint) if a is not type(None)]
        return _value(options[0], value) if len(options) == 1 else value
    if dataclasses.is_dataclass(hint):
        return hint(*value) if isinstance(value, list) else _build(hint, value)
    if origin is tuple:
        args = typing.get_args(hint)
        item = args[0] if args else Any
        return tuple(_value(item, v) for v in value)
    if origin in (Mapping, dict) or hint in (Mapping, dict):
        return dict(value)
    if hint is float and isinstance(value, int):
        return float(value)
    return value


_PLAIN_SCHEMAS = {
    float: {"type": "number"},
    int: {"type": "integer"},
    bool: {"type": "boolean"},
    str: {"type": "string"},
}


def record_schema(hint: Any) -> dict[str, Any]:
    """The JSON Schema of what `to_record` writes for a value of type `hint` (a dataclass
    such as `WorldSnapshot`, or a type hint of one of its fields)."""
    if hint in _PLAIN_SCHEMAS:
        return dict(_PLAIN_SCHEMAS[hint])
    origin = typing.get_origin(hint)
    if origin is typing.Literal:
        return {"enum": list(typing.get_args(hint))}
    if origin in (typing.Union, types.UnionType):
        options = [a for a in typing.get_args(hint) if a is not type(None)]
        inner = record_schema(options[0]) if len(options) == 1 else {}
        return {"oneOf": [{"type": "null"}, inner]}
    if dataclasses.is_dataclass(hint):
        hints = _hints(hint)
        fields = {name: record_schema(hints[name]) for name in _field_names(hint)}
        if hint in ROWS:
            return {"type": "array", "prefixItems": list(fields.values()), "items": False}
        return {
            "type": "object",
            "properties": fields,
            "required": list(fields),
            "additionalProperties": False,
        }
    if origin is tuple:
        args = typing.get_args(hint)
        return {"type": "array", "items": record_schema(args[0]) if args else {}}
    if origin in (Mapping, dict) or hint in (Mapping, dict):
        args = typing.get_args(hint)
        return {
            "type": "object",
            "additionalProperties": record_schema(args[1]) if args else {},
        }
    return {}
