"""Set pieces: traffic an examiner arranges on purpose, placed by where the learner is.

A lesson may ask for a car standing on the road, a signal that turns amber as the learner
comes up to it, a car with priority that reaches a junction just after the learner, or a
slow car that pulls in ahead of the learner.
This module holds what a set piece is and how a lesson file writes it;
`citydrive.city.director` puts them into SUMO.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

from citydrive.units import from_kmh, to_kmh
from citydrive.world import link_states

HOLD_DISTANCE = 150.0
"""An amber set piece holds its signal green for the learner from this far off [m]."""


@dataclass(frozen=True)
class StoppedCar:
    """A broken-down car standing on `edge`, lane `lane`, its front `position` metres from
    the start of the edge, hazard lights on, for the whole lesson. It blocks its lane."""

    edge: str
    position: float
    """[m]"""
    lane: int = 0

    kind = "stopped_car"


@dataclass(frozen=True)
class AmberOnApproach:
    """The signal at `junction` shows green to the learner as the car comes up (from
    `HOLD_DISTANCE`) and turns amber when the car is `time_to_line` seconds from the stop
    line at its speed (for `amber_duration`, if given); then the signal plan runs on."""

    junction: str
    time_to_line: float
    """[s]"""
    amber_duration: float | None = None
    """How long this amber lasts [s]; None keeps the signal plan's."""

    kind = "amber_on_approach"


@dataclass(frozen=True)
class PriorityCar:
    """A car with priority on `route` (its first edge leads into `junction`), added when the
    learner is `trigger_distance` metres from its stop line at `junction`, where it reaches
    the junction `arrival_time` seconds later at the speed limit of its road."""

    junction: str
    route: tuple[str, ...]
    trigger_distance: float
    """[m]"""
    arrival_time: float
    """[s]"""

    kind = "priority_car"


@dataclass(frozen=True)
class SlowCar:
    """A car put in `ahead` metres in front of the learner, in its lane, the first tick the
    learner is on `edge`; it drives on along the learner's route at `speed` at most (a car
    to follow, or to close up on)."""

    edge: str
    speed: float
    """[m/s]"""
    ahead: float
    """From the learner's front bumper to the car's rear [m]."""

    kind = "slow_car"


SetPiece = StoppedCar | AmberOnApproach | PriorityCar | SlowCar

FIELDS: dict[str, dict[str, str]] = {
    StoppedCar.kind: {
        "edge": "an edge id",
        "position_m": "a distance from the start of the edge in metres (> 0)",
        "lane": "a lane index (0 is the right-most lane)",
    },
    AmberOnApproach.kind: {
        "junction": "the id of a junction with a traffic light",
        "time_to_line_s": "seconds from the stop line at the car's speed (> 0)",
        "amber_s": "how long the amber lasts in seconds (> 0; default: the signal plan's)",
    },
    PriorityCar.kind: {
        "junction": "the id of the junction where the car with priority comes",
        "route": "a list of two or more edge ids; the first one leads into the junction",
        "trigger_distance_m": "the learner's distance to the stop line when it is added (> 0)",
        "arrival_time_s": "seconds until it reaches the junction (> 0)",
    },
    SlowCar.kind: {
        "edge": "the id of a route edge",
        "speed_kmh": "its speed in km/h (> 0)",
        "ahead_m": "metres from the learner's front to its rear (> 0)",
    },
}
"""The keys of each kind of set piece (beside `kind`) and what each expects."""
OPTIONAL = {"lane", "amber_s"}
"""Keys a set piece may leave out (lane 0; the signal plan's amber)."""


class SetPieceError(ValueError):
    """A set piece's mapping is not right; `key` names the key at fault."""

    def __init__(self, key: str, expected: str, got: Any = None):
        super().__init__(f"expected {expected}" + ("" if got is None else f", got {got!r}"))
        self.key = key
        self.expected = expected
        self.got = got


def parse_set_piece(mapping: Any) -> SetPiece:
    """A set piece from its mapping (``{kind: stopped_car, edge: J2_J5, position_m: 90}``).

    Raises:
        SetPieceError: an unknown kind or key, a missing key, or a value of the wrong kind.
    """
    if not isinstance(mapping, Mapping):
        raise SetPieceError("", "a mapping with 'kind' and its keys", mapping)
    kind = mapping.get("kind")
    if kind not in FIELDS:
        raise SetPieceError("kind", f"one of {', '.join(FIELDS)}", kind)
    fields = FIELDS[kind]
    for key in mapping:
        if key != "kind" and key not in fields:
            raise SetPieceError(key, f"no such key for {kind} (allowed: {', '.join(fields)})")
    for key in fields:
        if key not in mapping and key not in OPTIONAL:
            raise SetPieceError(key, "this key to be present")

    def number(key: str) -> float:
        value = mapping[key]
        number_type = isinstance(value, int | float) and not isinstance(value, bool)
        if not number_type or not math.isfinite(value) or value <= 0:
            raise SetPieceError(key, fields[key], value)
        return float(value)

    def text(key: str) -> str:
        value = mapping[key]
        if not isinstance(value, str) or not value:
            raise SetPieceError(key, fields[key], value)
        return value

    if kind == StoppedCar.kind:
        lane = mapping.get("lane", 0)
        if isinstance(lane, bool) or not isinstance(lane, int) or lane < 0:
            raise SetPieceError("lane", fields["lane"], lane)
        return StoppedCar(text("edge"), number("position_m"), lane)
    if kind == AmberOnApproach.kind:
        amber = number("amber_s") if "amber_s" in mapping else None
        return AmberOnApproach(text("junction"), number("time_to_line_s"), amber)
    if kind == SlowCar.kind:
        return SlowCar(text("edge"), from_kmh(number("speed_kmh")), number("ahead_m"))
    route = mapping["route"]
    if not isinstance(route, list) or len(route) < 2 or not all(isinstance(e, str) for e in route):
        raise SetPieceError("route", fields["route"], route)
    return PriorityCar(
        text("junction"), tuple(route), number("trigger_distance_m"), number("arrival_time_s")
    )


def set_piece_document(piece: SetPiece) -> dict[str, Any]:
    """The mapping `parse_set_piece` reads back into `piece`."""
    if isinstance(piece, StoppedCar):
        return {
            "kind": piece.kind,
            "edge": piece.edge,
            "position_m": piece.position,
            "lane": piece.lane,
        }
    if isinstance(piece, AmberOnApproach):
        document = {"kind": piece.kind, "junction": piece.junction}
        document["time_to_line_s"] = piece.time_to_line
        if piece.amber_duration is not None:
            document["amber_s"] = piece.amber_duration
        return document
    if isinstance(piece, SlowCar):
        return {
            "kind": piece.kind,
            "edge": piece.edge,
            "speed_kmh": round(to_kmh(piece.speed), 6),
            "ahead_m": piece.ahead,
        }
    return {
        "kind": piece.kind,
        "junction": piece.junction,
        "route": list(piece.route),
        "trigger_distance_m": piece.trigger_distance,
        "arrival_time_s": piece.arrival_time,
    }


def describe_set_piece(piece: SetPiece) -> str:
    """One line saying what `piece` does, for the instructor."""
    if isinstance(piece, StoppedCar):
        return (
            f"a broken-down car on {piece.edge}, lane {piece.lane}, {piece.position:.0f} m from "
            "its start"
        )
    if isinstance(piece, AmberOnApproach):
        amber = "" if piece.amber_duration is None else f" for {piece.amber_duration:g} s"
        return (
            f"the light at {piece.junction} turns amber{amber} when the car is "
            f"{piece.time_to_line:g} s from its line"
        )
    if isinstance(piece, SlowCar):
        return (
            f"a car driving at {to_kmh(piece.speed):.0f} km/h pulls in {piece.ahead:g} m ahead "
            f"of the car on {piece.edge}"
        )
    return (
        f"a car with priority along {' '.join(piece.route)} reaches {piece.junction} "
        f"{piece.arrival_time:g} s after the car is {piece.trigger_distance:g} m from the line"
    )


def amber_follows_green(states: Sequence[str], link: int) -> bool:
    """Whether a signal plan (its phases' state strings) turns `link` from green to amber
    somewhere (the last phase runs on into the first)."""
    count = len(states)
    return any(
        states[i][link] in link_states.GREEN and states[(i + 1) % count][link] in link_states.AMBER
        for i in range(count)
    )
