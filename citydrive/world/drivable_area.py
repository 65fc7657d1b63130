"""`DrivableArea`: where a passenger car may be, and how far a point or a footprint lies
beyond it.

The drivable area is every lane a passenger car may use (its centre line widened by half its
width on each side, internal lanes inside junctions included) and every junction's outline,
less the walking areas inside junctions. In a bend of radius R a car sweeps wider than its
own width (its rear axle runs sqrt(R^2 - wheelbase^2) from the centre of the bend, inside
the front), which SUMO's lane widths leave out: a lane gets that much more room on each side
where it bends (`curvature.bend_sweeps`), and so do the ends of the lanes a link across a
junction joins. Sidewalks, bike-only lanes and walking areas are not
drivable. The pieces sit in a square grid built once per network, so a query looks only at
the few pieces near the point.
"""

from __future__ import annotations

import itertools
import math
import weakref
from collections.abc import Iterable, Sequence
from typing import TYPE_CHECKING

from citydrive.world.curvature import bend_sweeps
from citydrive.world.drive_graph import PASSENGER

if TYPE_CHECKING:
    from citydrive.world.geometry import RoadGeometry

CELL_SIZE = 10.0
"""Side of a grid cell [m]."""
MAX_DISTANCE = 50.0
"""Farther than this from the drivable area is reported as this [m]."""
BEND_REACH = 5.0
"""A car sweeps wider from this far before a bend to this far after it (about its length),
also on the lanes before and after a junction [m]."""

Point = tuple[float, float]
_Capsule = tuple[float, float, float, float, float, float]
"""(x0, y0, dx, dy, 1 / length^2, half width) of a lane segment [m, m, m, m, 1/m^2, m]."""


class _Polygon:
    __slots__ = ("points", "x_max", "x_min", "y_max", "y_min")

    def __init__(self, points: Sequence[Point]):
        self.points = tuple(points)
        xs = [p[0] for p in self.points]
        ys = [p[1] for p in self.points]
        self.x_min, self.x_max, self.y_min, self.y_max = min(xs), max(xs), min(ys), max(ys)

    def contains(self, x: float, y: float) -> bool:
        if x < self.x_min or x > self.x_max or y < self.y_min or y > self.y_max:
            return False
        inside = False
        points = self.points
        x0, y0 = points[-1]
        for x1, y1 in points:
            if (y0 > y) != (y1 > y) and x < x0 + (y - y0) * (x1 - x0) / (y1 - y0):
                inside = not inside
            x0, y0 = x1, y1
        return inside


class _Cell:
    __slots__ = ("capsules", "edges", "junctions", "walking")

    def __init__(self) -> None:
        self.capsules: list[_Capsule] = []
        """Car-lane segments reaching into the cell."""
        self.junctions: list[_Polygon] = []
        """Junction outlines overlapping the cell."""
        self.walking: list[_Polygon] = []
        """Walking areas overlapping the cell."""
        self.edges: list[_Capsule] = []
        """Sides of junction outlines reaching into the cell (zero width)."""


def _capsule(a: Point, b: Point, half_width: float) -> _Capsule:
    dx, dy = b[0] - a[0], b[1] - a[1]
    length2 = dx * dx + dy * dy
    return (a[0], a[1], dx, dy, 1.0 / length2 if length2 > 0.0 else 0.0, half_width)


def _beyond_capsule(c: _Capsule, x: float, y: float) -> float:
    """Distance of (x, y) from the capsule's outline, negative inside [m]."""
    x0, y0, dx, dy, inverse, half_width = c
    px, py = x - x0, y - y0
    f = (px * dx + py * dy) * inverse
    if f < 0.0:
        f = 0.0
    elif f > 1.0:
        f = 1.0
    ex, ey = px - f * dx, py - f * dy
    return math.sqrt(ex * ex + ey * ey) - half_width


class DrivableArea:
    """The drivable area of one network, in a grid of `cell_size` [m] squares.

    Args:
        geometry: the network; None for an empty area to add lanes and junctions to.
        cell_size: side of a grid cell [m].
    """

    def __init__(self, geometry: RoadGeometry | None, cell_size: float = CELL_SIZE):
        self.cell_size = cell_size
        self._cells: dict[tuple[int, int], _Cell] = {}
        self._last: _Capsule | None = None
        if geometry is None:
            return
        net = self._net = geometry.net
        car_nodes = set()
        for edge in net.getEdges(withInternal=True):
            function = edge.getFunction()
            for lane in edge.getLanes():
                shape = [(float(p[0]), float(p[1])) for p in lane.getShape()]
                if function == "walkingarea" and len(shape) >= 3:
                    self._add_polygon(_Polygon(shape), "walking")
                elif function in ("", "internal") and lane.allows(PASSENGER):
                    self.add_lane(shape, float(lane.getWidth()))
                    if function == "":
                        car_nodes.update((edge.getFromNode(), edge.getToNode()))
                        for link in lane.getOutgoing():
                            self._add_link(link)
        for node in car_nodes:
            outline = [(float(p[0]), float(p[1])) for p in node.getShape()]
            if len(outline) >= 3:
                self.add_junction(outline)

    # --- building ----------------------------------------------------------------------

    def add_lane(self, shape: Sequence[Point], width: float) -> None:
        """Add a lane: its centre line [m] widened by half its `width` [m] on each side, and
        by the room a car sweeps where it bends."""
        if len(shape) == 1:
            shape = [shape[0], shape[0]]
        extra = bend_sweeps(shape, BEND_REACH)
        for k, (a, b) in enumerate(itertools.pairwise(shape)):
            half = 0.5 * width + max(extra[k], extra[k + 1])
            capsule = _capsule(a, b, half)
            for cell in self._cells_over(a, b, half):
                cell.capsules.append(capsule)

    def _add_link(self, link) -> None:
        """Add the way of a sumolib link across its junction, from `BEND_REACH` before the
        stop line to `BEND_REACH` after the junction, with the room a car sweeps in it.
        A turnaround's link is left out: its curve is far tighter than any car turns, and a
        car that turns round has to find the room on the roads and the junction itself."""
        to_lane = link.getToLane()
        if not to_lane.allows(PASSENGER) or not link.getViaLaneID():
            return
        if link.getDirection() in ("t", "T"):
            return
        path = _tail([(float(p[0]), float(p[1])) for p in link.getFromLane().getShape()])
        lane = self._net_lane(link.getViaLaneID())
        for _ in range(8):  # a link runs through a few internal lanes at most
            if lane is None or not lane.getID().startswith(":"):
                break
            path += [(float(p[0]), float(p[1])) for p in lane.getShape()]
            onward = lane.getOutgoing()
            lane = self._net_lane(onward[0].getViaLaneID()) if onward else None
        after = [(float(p[0]), float(p[1])) for p in to_lane.getShape()]
        path += _tail(after[::-1])[::-1]
        if any(sweep > 0.0 for sweep in bend_sweeps(path, BEND_REACH)):
            self.add_lane(path, float(to_lane.getWidth()))

    def _net_lane(self, lane_id: str | None):
        if not lane_id:
            return None
        try:
            return self._net.getLane(lane_id)
        except KeyError:
            return None

    def add_junction(self, outline: Sequence[Point]) -> None:
        """Add a junction's outline [m] (drivable inside)."""
        polygon = _Polygon(outline)
        self._add_polygon(polygon, "junctions")
        points = polygon.points
        for a, b in zip(points, points[1:] + points[:1], strict=True):
            side = _capsule(a, b, 0.0)
            for cell in self._cells_over(a, b, 0.0):
                cell.edges.append(side)

    def _add_polygon(self, polygon: _Polygon, kind: str) -> None:
        size = self.cell_size
        for i in range(math.floor(polygon.x_min / size), math.floor(polygon.x_max / size) + 1):
            for j in range(math.floor(polygon.y_min / size), math.floor(polygon.y_max / size) + 1):
                getattr(self._cell(i, j), kind).append(polygon)

    def _cells_over(self, a: Point, b: Point, margin: float) -> Iterable[_Cell]:
        """The cells a segment widened by `margin` [m] may reach (its bounding box)."""
        size = self.cell_size
        i0 = math.floor((min(a[0], b[0]) - margin) / size)
        i1 = math.floor((max(a[0], b[0]) + margin) / size)
        j0 = math.floor((min(a[1], b[1]) - margin) / size)
        j1 = math.floor((max(a[1], b[1]) + margin) / size)
        return [self._cell(i, j) for i in range(i0, i1 + 1) for j in range(j0, j1 + 1)]

    def _cell(self, i: int, j: int) -> _Cell:
        cell = self._cells.get((i, j))
        if cell is None:
            cell = self._cells[(i, j)] = _Cell()
        return cell

    # --- queries -----------------------------------------------------------------------

    def distance_beyond(self, x: float, y: float) -> float:
        """How far (x, y) [m] lies outside the drivable area [m]: 0 on it, at most
        `MAX_DISTANCE`."""
        size = self.cell_size
        ci, cj = math.floor(x / size), math.floor(y / size)
        last = self._last
        if last is not None and _beyond_capsule(last, x, y) <= 0.0:
            return 0.0
        cell = self._cells.get((ci, cj))
        walking = False
        if cell is not None:
            for capsule in cell.capsules:
                if _beyond_capsule(capsule, x, y) <= 0.0:
                    self._last = capsule
                    return 0.0
            walking = any(p.contains(x, y) for p in cell.walking)
            if not walking and any(p.contains(x, y) for p in cell.junctions):
                return 0.0
        return self._nearest(x, y, ci, cj, walking)

    def _nearest(self, x: float, y: float, ci: int, cj: int, walking: bool) -> float:
        """Distance to the nearest lane or junction outline, searched in rings of cells
        around (ci, cj) until no nearer piece can be left; inside a walking area also to
        its outline (the way back onto the carriageway is across it)."""
        size = self.cell_size
        best = MAX_DISTANCE
        cells = self._cells
        for ring in range(int(MAX_DISTANCE / size) + 2):
            for i in range(ci - ring, ci + ring + 1):
                side = i in (ci - ring, ci + ring)
                for j in range(cj - ring, cj + ring + 1) if side else (cj - ring, cj + ring):
                    cell = cells.get((i, j))
                    if cell is None:
                        continue
                    for piece in cell.capsules:
                        d = _beyond_capsule(piece, x, y)
                        if d < best:
                            best = d
                    for piece in cell.edges:
                        d = _beyond_capsule(piece, x, y)
                        if d < best:
                            best = d
                    if walking and ring == 0:
                        for polygon in cell.walking:
                            if polygon.contains(x, y):
                                best = min(best, _to_outline(polygon, x, y))
            if best <= ring * size:
                break
        return max(best, 0.0)

    def footprint_beyond(self, corners: Iterable[Point]) -> float:
        """How far the farthest of a footprint's corners [m] lies outside the drivable
        area [m]: 0 when all of them are on it."""
        worst = 0.0
        for x, y in corners:
            d = self.distance_beyond(x, y)
            if d > worst:
                worst = d
        return worst


def _tail(shape: list[Point], length: float = BEND_REACH) -> list[Point]:
    """The last `length` [m] of a polyline."""
    kept = [shape[-1]]
    remaining = length
    for (x1, y1), (x0, y0) in itertools.pairwise(shape[::-1]):
        step = math.hypot(x1 - x0, y1 - y0)
        if step >= remaining:
            f = remaining / step if step > 0 else 0.0
            kept.append((x1 + f * (x0 - x1), y1 + f * (y0 - y1)))
            break
        kept.append((x0, y0))
        remaining -= step
    return kept[::-1]


def _to_outline(polygon: _Polygon, x: float, y: float) -> float:
    points = polygon.points
    return min(
        _beyond_capsule(_capsule(a, b, 0.0), x, y)
        for a, b in zip(points, points[1:] + points[:1], strict=True)
    )


_AREAS: weakref.WeakKeyDictionary[RoadGeometry, DrivableArea] = weakref.WeakKeyDictionary()


def drivable_area(geometry: RoadGeometry) -> DrivableArea:
    """The drivable area of `geometry`'s network, built once per `RoadGeometry`."""
    area = _AREAS.get(geometry)
    if area is None:
        area = _AREAS[geometry] = DrivableArea(geometry)
    return area
