"""A map of a whole network with where a cohort's faults happened: the roads in grey, one
dot per fault coloured by severity, the places with the most faults ringed and numbered."""

from __future__ import annotations

from collections import Counter
from collections.abc import Sequence
from typing import Any

from matplotlib.collections import PolyCollection
from matplotlib.figure import Figure

from citydrive.report.plots import ROAD_GREY, SEVERITY_COLOURS, _png, road_polygons
from citydrive.world.geometry import RoadGeometry

MARGIN = 30.0
"""Room around the network on its map [m]."""
SPOT_CELL = 25.0
"""Faults within a square this wide are one spot [m]."""
TOP_SPOTS = 5
"""The spots with the most faults ringed on the map and listed beside it."""


def hot_spots(faults: Sequence[dict[str, Any]], top: int = TOP_SPOTS) -> list[dict[str, Any]]:
    """The `top` spots with the most faults, most first: their centre [m], count, rules
    (most frequent first) and edges; faults are grouped by `SPOT_CELL` squares."""
    cells: dict[tuple[int, int], list[dict[str, Any]]] = {}
    for fault in faults:
        if fault.get("x") is None or fault.get("y") is None:
            continue
        cell = (int(fault["x"] // SPOT_CELL), int(fault["y"] // SPOT_CELL))
        cells.setdefault(cell, []).append(fault)
    ranked = sorted(cells.items(), key=lambda item: (-len(item[1]), item[0]))[:top]
    spots = []
    for _, members in ranked:
        rules = Counter(f["rule"] for f in members)
        edges = Counter(f["edge"] for f in members if f.get("edge"))
        spots.append(
            {
                "x": sum(f["x"] for f in members) / len(members),
                "y": sum(f["y"] for f in members) / len(members),
                "count": len(members),
                "rules": sorted(rules.items(), key=lambda item: (-item[1], item[0])),
                "edges": [edge for edge, _ in sorted(edges.items(), key=lambda i: (-i[1], i[0]))],
            }
        )
    return spots


def network_fault_map(
    geometry: RoadGeometry, faults: Sequence[dict[str, Any]], title: str
) -> bytes:
    """The network's map with its `faults` (mappings with x, y [m] and severity) as PNG."""
    x0, y0, x1, y1 = (float(v) for v in geometry.net.getBoundary())
    bounds = (x0 - MARGIN, y0 - MARGIN, x1 + MARGIN, y1 + MARGIN)
    figure = Figure(figsize=(7.0, 7.0 * (bounds[3] - bounds[1]) / max(bounds[2] - bounds[0], 1)))
    figure.set_layout_engine("constrained")
    ax = figure.add_subplot()
    ax.add_collection(
        PolyCollection(road_polygons(geometry, bounds), facecolors=ROAD_GREY, edgecolors="none")
    )
    placed = [f for f in faults if f.get("x") is not None and f.get("y") is not None]
    if placed:
        ax.scatter(
            [f["x"] for f in placed],
            [f["y"] for f in placed],
            s=22,
            c=[SEVERITY_COLOURS.get(f["severity"], "#000000") for f in placed],
            edgecolors="white",
            linewidths=0.6,
            alpha=0.85,
            zorder=5,
        )
    for number, spot in enumerate(hot_spots(placed), start=1):
        ax.scatter([spot["x"]], [spot["y"]], s=420, facecolors="none", edgecolors="black", zorder=6)
        ax.annotate(str(number), (spot["x"], spot["y"]), xytext=(9, 9), zorder=7,
                    textcoords="offset points", fontsize=9, fontweight="bold")  # fmt: skip
    ax.set_xlim(bounds[0], bounds[2])
    ax.set_ylim(bounds[1], bounds[3])
    ax.set_aspect("equal")
    ax.set_xticks([])
    ax.set_yticks([])
    ax.set_title(title, fontsize=10)
    return _png(figure)
