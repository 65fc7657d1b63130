"""The report's figures as PNG bytes: the map of the drive, speed against the limit over
distance, and rpm and gear over time.

Figures are drawn on matplotlib's Agg canvas without pyplot (no global state, safe in any
thread), and saved with fixed metadata so the same lesson gives the same bytes.
"""

from __future__ import annotations

import io
import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.collections import LineCollection, PolyCollection
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.ticker import FuncFormatter

from citydrive.report.trace import Trace
from citydrive.units import KMH_PER_M_S
from citydrive.world.geometry import RoadGeometry

DPI = 100
"""Pixels per inch of every figure."""
MAP_MARGIN = 60.0
"""Room around the drive on the map [m]."""
MAP_MIN_SPAN = 300.0
"""The map shows at least this much of the world across [m]."""
ROAD_GREY = "#c8c8c8"
LABEL_SPACING = 0.035
"""Fault numbers on the map are at least this share of the map's width apart [-]."""
SEVERITY_COLOURS = {
    "advice": "#4a90d9",
    "minor": "#e8a33d",
    "serious": "#d9472b",
    "dangerous": "#8e1f8e",
}
"""Marker colour of each severity."""
PNG_METADATA = {"Software": None}
"""Leave out matplotlib's version stamp, so the bytes depend on the figure alone."""


@dataclass(frozen=True)
class MapMarker:
    """A numbered violation marker as drawn on the map."""

    number: int
    x: float
    """[m]"""
    y: float
    """[m]"""


@dataclass(frozen=True)
class MapFigure:
    """The map's PNG, its markers (read back from the drawn artist) and the world shown."""

    png: bytes
    markers: tuple[MapMarker, ...]
    bounds: tuple[float, float, float, float]
    """(x min, y min, x max, y max) shown [m]."""


def _png(figure: Figure) -> bytes:
    FigureCanvasAgg(figure)
    buffer = io.BytesIO()
    figure.savefig(buffer, format="png", dpi=DPI, metadata=PNG_METADATA)
    return buffer.getvalue()


def map_bounds(trace: Trace, violations: Sequence[dict[str, Any]]) -> tuple[float, ...]:
    """The part of the world the map shows: the drive and its violations with a margin [m],
    square, at least `MAP_MIN_SPAN` across."""
    xs = np.concatenate([trace.x, [v["x"] for v in violations]])
    ys = np.concatenate([trace.y, [v["y"] for v in violations]])
    xs, ys = xs[np.isfinite(xs)], ys[np.isfinite(ys)]
    if not len(xs):
        return (0.0, 0.0, MAP_MIN_SPAN, MAP_MIN_SPAN)
    cx, cy = (xs.min() + xs.max()) / 2, (ys.min() + ys.max()) / 2
    span = max(xs.max() - xs.min(), ys.max() - ys.min()) + 2 * MAP_MARGIN
    half = max(span, MAP_MIN_SPAN) / 2
    return (float(cx - half), float(cy - half), float(cx + half), float(cy + half))


def road_polygons(geometry: RoadGeometry, bounds: Sequence[float]) -> list[np.ndarray]:
    """Quadrilaterals covering every lane segment and the junction outlines inside `bounds`."""
    x0, y0, x1, y1 = bounds
    polygons: list[np.ndarray] = []
    for edge in geometry.net.getEdges(withInternal=True):
        for lane in edge.getLanes():
            shape = np.array(lane.getShape(), dtype=float)[:, :2]
            if len(shape) < 2:
                continue
            if (
                shape[:, 0].max() < x0
                or shape[:, 0].min() > x1
                or shape[:, 1].max() < y0
                or shape[:, 1].min() > y1
            ):
                continue
            start, end = shape[:-1], shape[1:]
            along = end - start
            length = np.hypot(along[:, 0], along[:, 1])
            keep = length > 1e-6
            normal = np.stack([-along[keep, 1], along[keep, 0]], axis=1)
            normal *= (lane.getWidth() / 2) / length[keep, None]
            a, b = start[keep], end[keep]
            polygons += list(np.stack([a + normal, b + normal, b - normal, a - normal], axis=1))
    for node in geometry.net.getNodes():
        outline = np.array([p[:2] for p in node.getShape()], dtype=float).reshape(-1, 2)
        if len(outline) >= 3:
            polygons.append(outline)
    return polygons


def map_figure(
    trace: Trace, violations: Sequence[dict[str, Any]], geometry: RoadGeometry | None
) -> MapFigure:
    """The roads in grey, the drive coloured by speed, numbered violation markers."""
    bounds = map_bounds(trace, violations)
    figure = Figure(figsize=(8.0, 7.2), layout="constrained")
    ax = figure.add_subplot()
    if geometry is not None:
        ax.add_collection(
            PolyCollection(road_polygons(geometry, bounds), facecolors=ROAD_GREY, edgecolors="none")
        )
    if len(trace) >= 2:
        points = np.stack([trace.x, trace.y], axis=1)
        segments = np.stack([points[:-1], points[1:]], axis=1)
        line = LineCollection(segments, cmap="viridis", linewidths=2.5, capstyle="round")
        line.set_array(trace.speed[1:] * KMH_PER_M_S)
        ax.add_collection(line)
        figure.colorbar(line, ax=ax, shrink=0.8, label="speed [km/h]")
        ax.plot(trace.x[0], trace.y[0], marker="^", color="black", markersize=9, label="start")
        ax.plot(trace.x[-1], trace.y[-1], marker="s", color="black", markersize=8, label="end")
        ax.legend(loc="upper right", fontsize=8)
    markers: tuple[MapMarker, ...] = ()
    if violations:
        scatter = ax.scatter(
            [v["x"] for v in violations],
            [v["y"] for v in violations],
            s=40,
            c=[SEVERITY_COLOURS[v["severity"]] for v in violations],
            edgecolors="white",
            linewidths=1.0,
            zorder=5,
        )
        spots = label_spots(
            [(v["x"], v["y"]) for v in violations], LABEL_SPACING * (bounds[2] - bounds[0])
        )
        for v, spot in zip(violations, spots, strict=True):
            ax.annotate(
                str(v["number"]),
                (v["x"], v["y"]),
                xytext=spot,
                textcoords="data",
                ha="center",
                va="center",
                fontsize=8,
                fontweight="bold",
                zorder=6,
                bbox={
                    "boxstyle": "circle,pad=0.3",
                    "facecolor": "white",
                    "edgecolor": SEVERITY_COLOURS[v["severity"]],
                    "linewidth": 2.0,
                },
                arrowprops={"arrowstyle": "-", "color": "#333333", "linewidth": 0.8},
            )
        markers = tuple(
            MapMarker(v["number"], float(x), float(y))
            for v, (x, y) in zip(violations, scatter.get_offsets(), strict=True)
        )
    ax.set_xlim(bounds[0], bounds[2])
    ax.set_ylim(bounds[1], bounds[3])
    ax.set_aspect("equal")
    if len(trace):
        _ticks_from(ax.xaxis, float(trace.x[0]), bounds[0], bounds[2])
        _ticks_from(ax.yaxis, float(trace.y[0]), bounds[1], bounds[3])
    ax.set_xlabel("east of the start [m]")
    ax.set_ylabel("north of the start [m]")
    _severity_legend(figure)
    ax.set_title("The drive, coloured by speed; numbers mark the faults")
    return MapFigure(_png(figure), markers, tuple(bounds))


def label_spots(points: Sequence[tuple[float, float]], spacing: float) -> list[tuple[float, float]]:
    """Where to put each point's label so that no two labels are nearer than `spacing`
    [m]: on the point where it is free, else on the nearest free spot of rings around it."""
    spots: list[tuple[float, float]] = []
    for x, y in points:
        candidates = [(x, y)] + [
            (x + ring * spacing * math.cos(a), y + ring * spacing * math.sin(a))
            for ring in range(1, 6)
            for a in np.linspace(math.pi / 4, math.pi / 4 + 2 * math.pi, 8 * ring, endpoint=False)
        ]
        spot = next(
            (
                c
                for c in candidates
                if all(math.hypot(c[0] - sx, c[1] - sy) >= spacing for sx, sy in spots)
            ),
            candidates[-1],
        )
        spots.append(spot)
    return spots


def _ticks_from(axis, origin: float, low: float, high: float) -> None:
    """Round ticks [m] counted from `origin` (the start), labelled from it."""
    steps = (10, 20, 50, 100, 200, 500, 1000, 2000, 5000)
    step = next(
        (s for s in steps if (high - low) / s <= 8), 10 ** math.ceil(math.log10(high - low))
    )
    first, last = math.ceil((low - origin) / step), math.floor((high - origin) / step)
    axis.set_ticks([origin + k * step for k in range(first, last + 1)])
    axis.set_major_formatter(FuncFormatter(lambda v, _: f"{v - origin:.0f}"))


def _severity_legend(figure: Figure) -> None:
    """What the marker colours mean, under the plot."""
    handles = [
        Line2D([], [], marker="o", linestyle="", color=colour, label=severity)
        for severity, colour in SEVERITY_COLOURS.items()
    ]
    figure.legend(handles=handles, loc="outside lower center", ncols=len(handles), fontsize=8)


def speed_figure(trace: Trace, violations: Sequence[dict[str, Any]]) -> bytes:
    """Speed and the speed limit [km/h] over lesson time [s] (the distance driven [km] on
    the top axis), faults shaded."""
    figure = Figure(figsize=(9.0, 3.6), layout="constrained")
    ax = figure.add_subplot()
    distance_km = trace.distance / 1000.0
    ax.plot(
        trace.t,
        trace.limit * KMH_PER_M_S,
        drawstyle="steps-post",
        color="#555555",
        linewidth=1.2,
        label="limit",
    )
    ax.plot(trace.t, trace.speed * KMH_PER_M_S, color="#1f6fb4", linewidth=1.4, label="speed")
    top = max(
        float(np.nanmax(trace.speed, initial=0.0)), float(np.nanmax(trace.limit, initial=0.0))
    )
    top = top * KMH_PER_M_S * 1.15 + 5.0
    for v in violations:
        start, end = v["t_start"], v["t_end"]
        colour = SEVERITY_COLOURS[v["severity"]]
        if end - start > 0.05:
            ax.axvspan(start, end, color=colour, alpha=0.25, linewidth=0)
        else:
            ax.axvline(start, color=colour, linewidth=1.5)
        ax.annotate(
            str(v["number"]),
            (start, top * 0.97),
            ha="center",
            va="top",
            fontsize=8,
            fontweight="bold",
            color=colour,
        )
    ax.set_ylim(0.0, top)
    if len(trace) >= 2:
        ax.set_xlim(0.0, max(float(trace.t[-1]), 0.1))
        along = np.maximum.accumulate(distance_km) + np.arange(len(distance_km)) * 1e-9
        top_axis = ax.secondary_xaxis(
            "top",
            functions=(
                lambda t: np.interp(t, trace.t, along),
                lambda d: np.interp(d, along, trace.t),
            ),
        )
        top_axis.set_xlabel("distance driven [km]")
    ax.set_xlabel("lesson time [s]")
    ax.set_ylabel("speed [km/h]")
    ax.grid(alpha=0.3)
    ax.legend(loc="lower right", fontsize=8)
    return _png(figure)


def engine_figure(trace: Trace) -> bytes:
    """Engine speed [1/min] and gear over lesson time [s]."""
    figure = Figure(figsize=(9.0, 4.0), layout="constrained")
    rpm_ax, gear_ax = figure.subplots(2, 1, sharex=True, height_ratios=(2, 1))
    rpm_ax.plot(trace.t, trace.rpm, color="#b4451f", linewidth=1.0)
    rpm_ax.set_ylabel("engine [rpm]")
    rpm_ax.grid(alpha=0.3)
    gear_ax.plot(trace.t, trace.gear, drawstyle="steps-post", color="#333333", linewidth=1.2)
    gear_ax.set_ylabel("gear")
    gear_ax.set_xlabel("lesson time [s]")
    low = int(np.min(trace.gear, initial=0.0))
    high = int(np.max(trace.gear, initial=1.0))
    gear_ax.set_yticks(range(low, high + 1))
    gear_ax.grid(alpha=0.3)
    return _png(figure)
