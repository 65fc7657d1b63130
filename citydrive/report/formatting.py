"""Display text for reports: the only place values leave SI (km/h, minutes, km)."""

from __future__ import annotations

import math
from typing import Any

from citydrive.units import KMH_PER_M_S


def clock(seconds: float) -> str:
    """Lesson time as m:ss.s, e.g. 87.0 s -> '1:27.0'."""
    minutes, rest = divmod(max(seconds, 0.0), 60.0)
    return f"{int(minutes)}:{rest:04.1f}"


def kmh(speed: float | None) -> str:
    """A speed [m/s] as whole km/h text."""
    return "-" if speed is None else f"{speed * KMH_PER_M_S:.0f} km/h"


def km(distance: float | None) -> str:
    """A distance [m] as km text with two decimals."""
    return "-" if distance is None else f"{distance / 1000.0:.2f} km"


def evidence(violation: dict[str, Any]) -> str:
    """Measured value against the rule's limit, in words and display units, rounded (one
    decimal, two where one would make them look equal).

    `violation` is a report violation (measured and threshold in the rule's unit, named by
    `unit`; m/s shown as km/h, radians as degrees).
    """
    measured, threshold = violation.get("measured"), violation.get("threshold")
    unit = violation.get("unit") or ""
    context = violation.get("context") or {}
    if violation["rule"] == "speeding" and "peak_kmh" in context:
        peak, limit = context["peak_kmh"], context.get("limit_kmh", 0.0)
        tolerated = "" if threshold is None else f" ({kmh(threshold)} over it tolerated)"
        return f"{peak:.0f} km/h where the limit is {limit:.0f} km/h{tolerated}"
    if measured is None:
        return "-"
    symbol, _, words = unit.partition(" ")
    scale, shown = _display_unit(symbol)
    digits = 1
    if threshold is not None and f"{measured * scale:.1f}" == f"{threshold * scale:.1f}":
        digits = 2
    text = f"{measured * scale:.{digits}f} {shown} {words}".strip()
    if threshold is None or violation["rule"] in NO_LIMIT_SHOWN:
        return text
    side = "at least" if measured < threshold else "at most"
    return f"{text} ({side} {threshold * scale:.{digits}f} {shown})".replace(" )", ")")


NO_LIMIT_SHOWN = ("collision", "off_route")
"""Rules whose threshold is no limit a candidate would be told."""


def _display_unit(symbol: str) -> tuple[float, str]:
    """(factor, display symbol) of a rule's unit symbol."""
    if symbol == "m/s":
        return KMH_PER_M_S, "km/h"
    if symbol == "m/s^2":
        return 1.0, "m/s²"
    if symbol == "rad":
        return math.degrees(1.0), "°"
    return 1.0, symbol


def place(violation: dict[str, Any]) -> str:
    """Where a violation happened, in words: the road by its name and how far into the
    lesson (reports before schema 2: the road's id)."""
    return violation.get("place") or str(violation.get("edge") or "off the road")
