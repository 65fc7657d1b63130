"""`Violation`: one traffic-rule fault, with its evidence, and the severities."""

from __future__ import annotations

from dataclasses import asdict, dataclass, field
from typing import Any

from citydrive.json_schema import NUMBER, OPT_NUMBER, OPT_STRING, STRING, object_schema

SEVERITIES = ("advice", "minor", "serious", "dangerous")
"""From least to most severe."""

VIOLATION_RECORD_SCHEMA = object_schema(
    {
        "rule": STRING,
        "severity": {"enum": list(SEVERITIES)},
        "t_start": NUMBER,
        "t_end": NUMBER,
        "x": NUMBER,
        "y": NUMBER,
        "edge": OPT_STRING,
        "lane": OPT_STRING,
        "measured": OPT_NUMBER,
        "threshold": OPT_NUMBER,
        "context": {"type": "object"},
        "message": STRING,
    }
)
"""JSON Schema of `Violation.to_dict`: a violation as `violations.json` and the server's
stream carry it; the report's violations extend it."""


@dataclass(frozen=True)
class Violation:
    """A fault the candidate committed.

    measured and threshold are in the rule's unit (named in `context["unit"]`); positions
    are SUMO coordinates [m]; times are lesson time [s].
    """

    rule: str
    severity: str
    t_start: float
    t_end: float
    x: float
    y: float
    edge: str | None
    lane: str | None
    measured: float | None
    threshold: float | None
    context: dict[str, Any] = field(default_factory=dict)
    message: str = ""

    def to_dict(self) -> dict[str, Any]:
        """The violation as a plain mapping (the `violations.json` form)."""
        record = asdict(self)
        for key in ("t_start", "t_end", "x", "y", "measured", "threshold"):
            if isinstance(record[key], float):
                record[key] = round(record[key], 3)
        return record
