"""A careful lesson read back for placing demonstrations: its route, its log split into
visits of places (edges, and junctions by their id), and when its first fault came.
`citydrive.lesson.zoo_demonstrations` finds the places for the misbehaviour knobs in it."""

from __future__ import annotations

import itertools
import json
import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from citydrive.lesson.log import read_log
from citydrive.units import from_kmh

STEP = 0.1
"""The log's tick [s]."""
FAULT_MARGIN, EARLIEST = 5.0, 10.0
"""Places end 5 s before the careful run's first fault; none is reached before 10 s, while
the car moves off [s]."""
STANDING, QUIET_GAP = 0.1, 60.0
"""Slower than this the car stands [m/s]; a leader farther than this does not count [m]."""
STRAIGHT_TURN = math.radians(15.0)
"""A straight edge turns less than this, end to end and at every vertex [rad]."""


@dataclass(frozen=True)
class Visit:
    """The careful run at one place (an edge, or a junction by its id): its ticks there."""

    place: str
    ticks: tuple[dict[str, Any], ...]
    along: float
    """Distance driven when the car got there [m]."""

    @property
    def t_in(self) -> float:
        """[s]"""
        return self.ticks[0]["t"]

    @property
    def t_out(self) -> float:
        """[s]"""
        return self.ticks[-1]["t"]

    @property
    def limit(self) -> float:
        """The speed limit at the start [m/s] (50 km/h where the log has none)."""
        return self.ticks[0]["limit"] or from_kmh(50.0)


class CarefulRun:
    """A careful lesson's route, log and fault times [s], split into visits of places
    (ticks off the road are left out; the visits on either side of them are one)."""

    def __init__(
        self, route: Sequence[str], ticks: Sequence[dict[str, Any]], faults: Sequence[float] = ()
    ):
        self.route = tuple(route)
        self.ticks = tuple(ticks)
        self.clear_until = min(faults, default=math.inf) - FAULT_MARGIN
        """Anything placed on the run ends by then, before its first fault [s]."""
        self.visits: list[Visit] = []
        along = 0.0
        for tick in self.ticks:
            along += max(tick["speed"], 0.0) * STEP
            if tick["edge"] is None:
                continue
            if self.visits and self.visits[-1].place == tick["edge"]:
                last = self.visits[-1]
                self.visits[-1] = Visit(last.place, (*last.ticks, tick), last.along)
            else:
                self.visits.append(Visit(tick["edge"], (tick,), along))

    @classmethod
    def read(cls, directory: Path) -> CarefulRun:
        """The careful run from its lesson folder (lesson.json, violations.json, the log)."""
        directory = Path(directory)
        lesson = json.loads((directory / "lesson.json").read_text(encoding="utf-8"))
        found = json.loads((directory / "violations.json").read_text(encoding="utf-8"))
        faults = [v["t_start"] for v in found["violations"]]
        return cls(lesson["route_edges"], read_log(directory).ticks, faults)

    def single(self, edges_only: bool = False) -> list[tuple[int, Visit]]:
        """The visits, by index, to places visited once (edges on the route once), from
        `EARLIEST` to `FAULT_MARGIN` before `clear_until`; not the route's first or last."""
        count: dict[str, int] = {}
        for visit in self.visits:
            count[visit.place] = count.get(visit.place, 0) + 1
        return [
            (i, v)
            for i, v in enumerate(self.visits)
            if count[v.place] == 1
            and v.t_in >= EARLIEST
            and v.t_out <= self.clear_until - FAULT_MARGIN
            and v.place not in (self.route[0], self.route[-1])
            and self.route.count(v.place) <= 1
            and (v.place in self.route or not edges_only)
        ]

    def junction_after(self, index: int) -> tuple[Visit | None, dict | None, dict | None]:
        """The visit after visit `index` (the junction at the edge's end), and its entry and
        exit events (an exit is logged on the first tick after the junction)."""
        if index + 1 >= len(self.visits):
            return None, None, None
        junction = self.visits[index + 1]
        ticks = [
            *junction.ticks,
            *(self.visits[index + 2].ticks[:1] if index + 2 < len(self.visits) else ()),
        ]
        found = {
            e["type"]: e
            for t in reversed(ticks)
            for e in t["events"]
            if e.get("junction") == junction.place
        }
        return junction, found.get("junction_entry"), found.get("junction_exit")

    def clear_edges(self, geometry: Any, length: float) -> Iterable[Visit]:
        """Visits (`single`) to straight edges at least `length` long [m], with no standing
        and no leader within `QUIET_GAP`."""
        for _, visit in self.single(edges_only=True):
            clear = all(
                (t["leader_gap"] is None or t["leader_gap"] > QUIET_GAP) and t["speed"] > 1.0
                for t in visit.ticks
            )
            edge = visit.place
            if clear and geometry.edge_length(edge) >= length and straight(geometry, edge):
                yield visit

    def stood_between(self, start: float, end: float) -> bool:
        """Whether the car stood anywhere from `start` to `end` of the distance driven [m]."""
        along = 0.0
        for tick in self.ticks:
            along += max(tick["speed"], 0.0) * STEP
            if start <= along <= end and tick["speed"] < 0.5:
                return True
        return False

    def since_indicator(self) -> dict[float, float]:
        """For each tick's time, how long since an indicator was last on [s]."""
        last, since = -math.inf, {}
        for tick in self.ticks:
            last = tick["t"] if tick["indicator"] != "off" else last
            since[tick["t"]] = tick["t"] - last
        return since


def longest(conditions: Iterable[bool]) -> float:
    """The longest run of consecutive ticks whose condition holds [s]."""
    best = run = 0.0
    for holds in conditions:
        run = run + STEP if holds else 0.0
        best = max(best, run)
    return best


def straight(geometry: Any, edge: str) -> bool:
    """Whether `edge` turns less than `STRAIGHT_TURN`, end to end and at every vertex."""
    shape = geometry.lane_shape(geometry.edge_lanes(edge)[0])
    headings = [
        math.atan2(b[1] - a[1], b[0] - a[0])
        for a, b in itertools.pairwise(shape)
        if math.dist(a, b) > 0.5
    ]
    turns = [math.remainder(b - a, math.tau) for a, b in itertools.pairwise(headings)]
    return abs(sum(turns)) < STRAIGHT_TURN and all(abs(turn) < STRAIGHT_TURN for turn in turns)
