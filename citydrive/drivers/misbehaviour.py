"""Knobs that make the autopilot commit one fault on purpose, at a chosen time or edge.

A knob is written ``NAME[=VALUE][@t=SECONDS|@edge=EDGE_ID]``, e.g. ``speeding=20@edge=J5_J6``
or ``harsh_brake@t=40``. Without a place it applies throughout the lesson.
"""

from __future__ import annotations

from dataclasses import dataclass

KNOBS = {
    "speeding": "drive VALUE km/h over the limit (default 20)",
    "run_red": "drive on through red",
    "run_amber": "drive on through amber even with room to stop",
    "no_yield": "drive into junctions without giving way to traffic with priority",
    "ignore_leader": "do not brake for the vehicle ahead",
    "roll_stop": "roll through stop signs without stopping",
    "no_indicator": "never indicate",
    "tailgate": "keep a 0.5 s gap instead of 2 s",
    "harsh_brake": "brake fully for 1.5 s",
    "stop_in_junction": "stop for 5 s inside the next junction",
    "off_road": "drive beside the road, off the carriageway to the right",
    "wrong_way": "drive on the lane of the opposite direction",
    "drift": "keep a metre right of the lane centre",
    "hesitate": "drive at a third of the limit on a clear road",
    "stall": "let the clutch out against the brake when standing, once",
    "wrong_turn": "at the end of the edge (@edge= needed) take another road than the route's",
}
"""Knobs and what each does."""

WINDOW_AFTER_TIME = 20.0
"""A knob placed at a time acts for this long from then [s] (harsh_brake for 1.5 s)."""
HARSH_BRAKE_TIME = 1.5
"""[s]"""


@dataclass(frozen=True)
class Misbehaviour:
    """One parsed knob."""

    name: str
    value: float | None = None
    at_time: float | None = None
    at_edge: str | None = None

    def active(self, t: float, edge: str | None) -> bool:
        """Whether the knob acts now, at time `t` [s] on `edge`."""
        if self.at_time is not None:
            length = HARSH_BRAKE_TIME if self.name == "harsh_brake" else WINDOW_AFTER_TIME
            return self.at_time <= t < self.at_time + length
        if self.at_edge is not None:
            return edge == self.at_edge
        return True


def parse_knob(text: str) -> Misbehaviour:
    """Parse ``NAME[=VALUE][@t=SECONDS|@edge=EDGE]``.

    Raises:
        ValueError: unknown knob or malformed place.
    """
    head, _, place = text.partition("@")
    name, _, value = head.partition("=")
    if name not in KNOBS:
        raise ValueError(f"misbehave '{text}': expected one of {', '.join(KNOBS)}")
    number = None
    if value:
        try:
            number = float(value)
        except ValueError:
            raise ValueError(f"misbehave '{text}': expected a number after '='") from None
    at_time = at_edge = None
    if place:
        key, _, where = place.partition("=")
        if key == "t":
            try:
                at_time = float(where)
            except ValueError:
                raise ValueError(f"misbehave '{text}': expected @t=SECONDS") from None
        elif key == "edge" and where:
            at_edge = where
        else:
            raise ValueError(f"misbehave '{text}': expected @t=SECONDS or @edge=EDGE_ID")
    return Misbehaviour(name=name, value=number, at_time=at_time, at_edge=at_edge)


def wrong_turn_route(geometry, route: tuple[str, ...], at_edge: str | None) -> list[str]:
    """The lesson route up to `at_edge`, then another road than the route's next one (the
    straight-most that is not a U-turn), and on until the network's shortest way back ends.

    Raises:
        ValueError: `at_edge` is not a route edge with a road to turn into.
    """
    if at_edge is None or at_edge not in route[:-1]:
        raise ValueError(
            f"misbehave 'wrong_turn': expected @edge=ONE_OF_THE_ROUTE_EDGES, got {at_edge}"
        )
    index = route.index(at_edge)
    planned = route[index + 1]
    order = {"s": 0, "r": 1, "l": 2, "R": 1, "L": 2}
    options = [
        (order.get(direction, 9), edge)
        for edge, direction in geometry.next_edges(at_edge)
        if edge != planned and direction not in ("t", "T")
    ]
    if not options:
        raise ValueError(f"misbehave 'wrong_turn': no other road to take after '{at_edge}'")
    other = min(options)[1]
    onward = sorted((order.get(d, 9), edge) for edge, d in geometry.drive_graph.next_edges(other))
    return [*route[: index + 1], other, *[edge for _, edge in onward[:1]]]
