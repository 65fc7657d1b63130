"""The static picture of a network as world-space polygons, without pygame: junction areas,
lane surfaces, lane markings, stop lines and lane arrows, from `RoadGeometry` (sumolib) shapes
and widths.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from citydrive.viewer.lane_arrows import lane_arrows
from citydrive.world import link_states

KERB_WIDTH = 0.3
"""The kerb along a road's outer edges [m]."""
LINE_WIDTH = 0.12
"""Lane and edge lines [m]."""
EDGE_LINE_INSET = 0.25
"""Edge lines sit this far inside the lane's border [m]."""
LANE_DASH = (3.0, 6.0)
"""Dash and gap of lines between lanes and of centre lines [m]."""
STOP_LINE_WIDTH = 0.4
"""Solid stop line (signals, stop signs, all-way stops) [m]."""
GIVE_WAY_WIDTH = 0.25
"""Dashed give-way line [m]."""
GIVE_WAY_DASH = (0.6, 0.3)
"""[m]"""
MAX_MITER = 2.0
"""Offsets at sharp corners grow at most this much [-]."""
"""Link states with a solid stop line (stop sign, all-way stop); signals have one too."""
GIVE_WAY_STATES = frozenset("m=oO")
"""Link states with a dashed give-way line."""


@dataclass(frozen=True)
class StaticShape:
    """One filled polygon of the road layer."""

    kind: str
    """'junction', 'asphalt', 'sidewalk', 'bike', 'kerb', 'marking' or 'stop_line'."""
    points: np.ndarray
    """(n, 2) outline [m]."""

    @property
    def bbox(self) -> tuple[float, float, float, float]:
        """(x min, y min, x max, y max) [m]."""
        low, high = self.points.min(axis=0), self.points.max(axis=0)
        return float(low[0]), float(low[1]), float(high[0]), float(high[1])


def offset_polyline(points: np.ndarray, offset: float) -> np.ndarray:
    """`points` moved `offset` [m] to their left (negative: right), mitred at corners."""
    points = np.asarray(points, dtype=float)
    segments = np.diff(points, axis=0)
    lengths = np.hypot(segments[:, 0], segments[:, 1])
    keep = lengths > 1e-9
    if not keep.any():
        return points.copy()
    directions = segments[keep] / lengths[keep, None]
    normals = np.stack([-directions[:, 1], directions[:, 0]], axis=1)
    vertex_normals, cosine = normals[:1], np.ones(1)
    if len(normals) > 1:
        # an inner vertex moves along the bisector of its two segments' normals, farther by
        # 1 / cos(half the turn) so both segments keep their distance
        bisectors = normals[:-1] + normals[1:]
        norms = np.hypot(bisectors[:, 0], bisectors[:, 1])[:, None]
        bisectors = np.where(norms > 1e-9, bisectors / np.maximum(norms, 1e-9), normals[1:])
        vertex_normals = np.vstack([vertex_normals, bisectors])
        cosine = np.concatenate([cosine, np.sum(bisectors * normals[1:], axis=1)])
    vertex_normals = np.vstack([vertex_normals, normals[-1:]])
    cosine = np.clip(np.concatenate([cosine, [1.0]]), 1.0 / MAX_MITER, 1.0)
    kept_points = points[np.concatenate([[True], keep])]
    return kept_points + vertex_normals * (offset / cosine)[:, None]


def band(points: np.ndarray, left: float, right: float) -> np.ndarray:
    """Outline of the strip between offsets `left` and `right` [m] of a polyline."""
    return np.vstack([offset_polyline(points, left), offset_polyline(points, right)[::-1]])


def dash_segments(points: np.ndarray, dash: float, gap: float) -> list[np.ndarray]:
    """Pieces `dash` [m] long every `dash + gap` [m] along a polyline, each (m, 2)."""
    points = np.asarray(points, dtype=float)
    steps = np.hypot(*np.diff(points, axis=0).T)
    along = np.concatenate([[0.0], np.cumsum(steps)])
    total = along[-1]
    pieces = []
    start = gap / 2.0
    while start < total:
        end = min(start + dash, total)
        inside = (along > start) & (along < end)
        xs = np.concatenate([[start], along[inside], [end]])
        piece = np.column_stack(
            [np.interp(xs, along, points[:, 0]), np.interp(xs, along, points[:, 1])]
        )
        pieces.append(piece)
        start += dash + gap
    return pieces


def _line(points: np.ndarray, width: float) -> np.ndarray:
    if len(points) == 2:  # most dashes: a plain quad, much cheaper than mitring
        (x0, y0), (x1, y1) = points
        length = math.hypot(x1 - x0, y1 - y0) or 1.0
        nx, ny = -(y1 - y0) / length * width / 2, (x1 - x0) / length * width / 2
        return np.array(
            [(x0 + nx, y0 + ny), (x1 + nx, y1 + ny), (x1 - nx, y1 - ny), (x0 - nx, y0 - ny)]
        )
    return band(points, width / 2.0, -width / 2.0)


def _lane_kind(lane) -> str:
    if lane.allows("passenger"):
        return "asphalt"
    if lane.allows("pedestrian") and not lane.allows("bicycle"):
        return "sidewalk"
    if lane.allows("bicycle"):
        return "bike"
    return "asphalt"


def road_shapes(geometry) -> list[StaticShape]:
    """Every static shape of `geometry`'s network, in drawing order."""
    net = geometry.net
    areas: list[StaticShape] = []
    for node in net.getNodes():
        outline = np.array([(p[0], p[1]) for p in node.getShape()], dtype=float)
        if len(outline) >= 3:
            areas.append(StaticShape("junction", outline))
    surfaces: list[StaticShape] = []
    kerbs: list[StaticShape] = []
    marks: list[StaticShape] = []
    for edge in net.getEdges(withInternal=True):
        if edge.getFunction() in ("walkingarea", "crossing"):
            continue
        for lane in edge.getLanes():
            shape = np.array(lane.getShape(), dtype=float)
            if len(shape) >= 2:
                width = float(lane.getWidth())
                surfaces.append(StaticShape(_lane_kind(lane), band(shape, width / 2, -width / 2)))
        if edge.getFunction() == "":
            kerbs += _kerbs(edge)
            marks += _edge_markings(geometry, edge)
    return areas + surfaces + kerbs + marks


def _kerbs(edge) -> list[StaticShape]:
    """Kerbs along the right edge of an edge's car lanes, and along the left where no road
    runs the other way beside it."""
    car = [
        lane for lane in edge.getLanes() if lane.allows("passenger") and len(lane.getShape()) >= 2
    ]
    if not car:
        return []
    first, last = car[0], car[-1]
    half = first.getWidth() / 2
    kerbs = [StaticShape("kerb", band(np.array(first.getShape()), -half, -half - KERB_WIDTH))]
    if _opposite(edge) is None:
        half = last.getWidth() / 2
        kerbs.append(StaticShape("kerb", band(np.array(last.getShape()), half + KERB_WIDTH, half)))
    return kerbs


def _edge_markings(geometry, edge) -> list[StaticShape]:
    lanes = [lane for lane in edge.getLanes() if len(lane.getShape()) >= 2]
    car = [lane for lane in lanes if lane.allows("passenger")]
    if not car:
        return []
    shapes: list[StaticShape] = []
    for lower in car[:-1]:
        border = offset_polyline(np.array(lower.getShape()), lower.getWidth() / 2)
        shapes += [
            StaticShape("marking", _line(p, LINE_WIDTH)) for p in dash_segments(border, *LANE_DASH)
        ]
    first, last = car[0], car[-1]
    right = offset_polyline(np.array(first.getShape()), -first.getWidth() / 2 + EDGE_LINE_INSET)
    shapes.append(StaticShape("marking", _line(right, LINE_WIDTH)))
    opposite = _opposite(edge)
    left_shape = np.array(last.getShape())
    if opposite is None:
        left = offset_polyline(left_shape, last.getWidth() / 2 - EDGE_LINE_INSET)
        shapes.append(StaticShape("marking", _line(left, LINE_WIDTH)))
    elif edge.getID() < opposite.getID():
        centre = offset_polyline(left_shape, last.getWidth() / 2)
        shapes += [
            StaticShape("marking", _line(p, LINE_WIDTH)) for p in dash_segments(centre, *LANE_DASH)
        ]
    for lane in car:
        shapes += _stop_line(geometry, lane)
        shapes += [StaticShape("marking", arrow) for arrow in lane_arrows(geometry, lane)]
    return shapes


def _opposite(edge):
    start, end = edge.getFromNode(), edge.getToNode()
    for other in end.getOutgoing():
        if other.getToNode() is start and other.getFunction() == "":
            return other
    return None


def _stop_line(geometry, lane) -> list[StaticShape]:
    links = geometry.connections(lane.getID())
    if not links:
        return []
    signalled = any(link.tls_id for link in links)
    states = {link.state for link in links}
    shape = np.array(lane.getShape(), dtype=float)
    end, before = shape[-1], shape[-2]
    direction = (end - before) / max(float(np.hypot(*(end - before))), 1e-9)
    normal = np.array([-direction[1], direction[0]])
    half = lane.getWidth() / 2
    across = np.array([end - normal * half, end + normal * half])
    if signalled or states & link_states.STOP_SIGN:
        return [StaticShape("stop_line", _across(across, direction, STOP_LINE_WIDTH))]
    if states & GIVE_WAY_STATES:
        return [
            StaticShape("stop_line", _across(piece, direction, GIVE_WAY_WIDTH))
            for piece in dash_segments(across, *GIVE_WAY_DASH)
        ]
    return []


def _across(segment: np.ndarray, direction: np.ndarray, width: float) -> np.ndarray:
    """A bar `width` [m] deep behind the line `segment` (upstream of the stop line)."""
    a, b = segment[0], segment[-1]
    back = direction * width
    return np.array([a, b, b - back, a - back])
