"""The lesson's ticks as arrays, for plots and for the distance and route progress."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np


@dataclass(frozen=True)
class Trace:
    """One value per tick of the log, in the log's order."""

    t: np.ndarray
    """Lesson time [s]."""
    x: np.ndarray
    """[m]"""
    y: np.ndarray
    """[m]"""
    heading: np.ndarray
    """Counter-clockwise from east [rad]."""
    speed: np.ndarray
    """[m/s]"""
    limit: np.ndarray
    """Speed limit of the lane [m/s]; NaN off any lane."""
    rpm: np.ndarray
    """Engine speed [1/min]."""
    gear: np.ndarray
    """Gear engaged: -1 reverse, 0 neutral, 1..n."""
    distance: np.ndarray
    """Distance driven since the start [m]: speed integrated over the ticks."""
    edges: tuple[str | None, ...]
    lane_pos: tuple[float | None, ...]
    """Position along the lane [m]."""

    @classmethod
    def from_ticks(cls, ticks: Sequence[dict[str, Any]], step: float) -> Trace:
        """Arrays from the log's tick records; `step` is the loop's tick [s]."""

        def column(key: str, default: float = np.nan) -> np.ndarray:
            values = [tick.get(key) for tick in ticks]
            return np.array([default if v is None else v for v in values], dtype=float)

        speed = column("speed", 0.0)
        return cls(
            t=column("t"),
            x=column("x"),
            y=column("y"),
            heading=column("heading", 0.0),
            speed=speed,
            limit=column("limit"),
            rpm=column("rpm", 0.0),
            gear=column("gear", 0.0),
            distance=np.cumsum(np.abs(speed) * step),
            edges=tuple(tick.get("edge") for tick in ticks),
            lane_pos=tuple(tick.get("lane_pos") for tick in ticks),
        )

    def __len__(self) -> int:
        return len(self.t)

    @property
    def duration(self) -> float:
        """Lesson time of the last tick [s]; 0 without ticks."""
        return float(self.t[-1]) if len(self) else 0.0

    @property
    def total_distance(self) -> float:
        """[m]"""
        return float(self.distance[-1]) if len(self) else 0.0

    def distance_at(self, t: float) -> float:
        """Distance driven at lesson time `t` [s] (the nearest tick at or before it) [m]."""
        if not len(self):
            return 0.0
        index = int(np.searchsorted(self.t, t + 1e-6, side="right")) - 1
        return float(self.distance[max(index, 0)])


def route_progress(
    trace: Trace, route: Sequence[str], edge_lengths: dict[str, float]
) -> tuple[float, float] | None:
    """(where the car started, how far it got) along the route [m], following the route's
    edges in order.

    Internal (junction) edges and edges off the route are passed over; a route that visits an
    edge twice is followed occurrence by occurrence. None without edge lengths.
    """
    if not route or any(edge not in edge_lengths for edge in route):
        return None
    start_of = np.concatenate([[0.0], np.cumsum([edge_lengths[e] for e in route])])
    index = 0
    start = best = None
    for edge, lane_pos in zip(trace.edges, trace.lane_pos, strict=True):
        if edge is None or edge.startswith(":"):
            continue
        if edge != route[index]:
            following = [i for i in range(index + 1, len(route)) if route[i] == edge]
            if not following:
                continue
            index = following[0]
        along = float(start_of[index] + min(lane_pos or 0.0, edge_lengths[edge]))
        start = along if start is None else start
        best = along if best is None else max(best, along)
    if start is None:
        return 0.0, 0.0
    return start, min(best, float(start_of[-1]))
