"""The ground in perspective: the road shapes of a `ShapeSet` (junction areas, lanes, kerbs,
markings, stop lines, lane arrows) moved into the first-person camera's frame in one numpy
step, culled (behind the eye, beyond `FAR`, beside the view, smaller than a pixel), clipped
against the near plane where they reach behind the eye, and drawn in their layers' order
(the ground is flat: what lies on it is drawn over what it lies on)."""

from __future__ import annotations

import numpy as np
import pygame

from citydrive.viewer.first_person_camera import FAR, NEAR, clip_near
from citydrive.viewer.palette import ROUTE_ON_ROAD
from citydrive.viewer.road_shapes import offset_polyline
from citydrive.viewer.shape_set import ShapeSet

MIN_AREA = 1.0
"""Shapes smaller on screen than this are left out [px^2]."""
MARKING_FAR = 150.0
"""Markings farther than this are left out (thinner than a pixel) [m]."""
ROUTE_AHEAD = (2.0, 160.0)
"""The route's path on the road, from/to this far ahead of the car's front [m]..."""
ROUTE_HALF_WIDTH = 0.35
"""... this wide either side of the path [m]."""
UNDER_MARKS = ("junction", "asphalt", "sidewalk", "bike", "kerb")
"""Kinds drawn before the route's path; the markings go over it."""


class PerspectiveGround:
    """Draws a `ShapeSet` through a `FirstPersonCamera`.

    Args:
        shapes: the static road shapes, in drawing order.
    """

    def __init__(self, shapes: ShapeSet):
        self.shapes = shapes
        marks = [k for k, kind in enumerate(shapes.kinds) if kind not in UNDER_MARKS]
        self.first_mark = marks[0] if marks else len(shapes)
        """Shapes from here on are markings (drawn over the route's path)."""
        self.is_mark = np.array([kind not in UNDER_MARKS for kind in shapes.kinds], dtype=bool)
        self._ground = np.zeros(len(shapes.points))
        self.drawn = 0
        """Shapes drawn in the last frame."""

    def draw(
        self,
        surface: pygame.Surface,
        camera,
        path=None,
        along: float | None = None,
        far: float = FAR,
    ) -> None:
        """Draw the ground shapes in view out to `far` [m], and the route's path ahead of the
        car (`path`, a `RoutePath`, with the car's front `along` it [m])."""
        shapes = self.shapes
        self.drawn = 0
        candidates = shapes.inside(camera.world_rect(2.0, far))
        if not len(candidates):
            self._route(surface, camera, path, along)
            return
        # only the candidates' points go to the camera: their outlines, end to end
        counts = shapes.starts[candidates + 1] - shapes.starts[candidates]
        first = np.cumsum(counts) - counts
        picked = np.arange(counts.sum()) + np.repeat(shapes.starts[candidates] - first, counts)
        right, up, forward = camera.camera_frame(shapes.points[picked], self._ground[picked])
        u, v = camera.project(right, up, np.maximum(forward, NEAR))
        d_min = np.minimum.reduceat(forward, first)
        d_max = np.maximum.reduceat(forward, first)
        spread = np.tan(camera.field_of_view / 2) * 1.05
        left_out = np.maximum.reduceat(right + forward * spread, first) < 0.0
        right_out = np.minimum.reduceat(right - forward * spread, first) > 0.0
        area = (np.maximum.reduceat(u, first) - np.minimum.reduceat(u, first)) * (
            np.maximum.reduceat(v, first) - np.minimum.reduceat(v, first)
        )
        keep = (d_max > NEAR) & (d_min < far) & ~left_out & ~right_out
        keep &= ~(self.is_mark[candidates] & (d_min > MARKING_FAR))
        keep &= (area >= MIN_AREA) | (d_min < NEAR)
        clipped = (d_min < NEAR).tolist()
        colours = shapes.colours
        polygon = pygame.draw.polygon
        screen = np.stack([u, v], axis=1)
        ends = (first + counts).tolist()
        starts = first.tolist()
        route_drawn = False
        for j, k in zip(np.flatnonzero(keep).tolist(), candidates[keep].tolist(), strict=True):
            if not route_drawn and k >= self.first_mark:
                self._route(surface, camera, path, along)
                route_drawn = True
            a, b = starts[j], ends[j]
            if clipped[j]:
                corners = clip_near(right[a:b], up[a:b], forward[a:b])
                if len(corners) < 3:
                    continue
                cu, cv = camera.project(corners[:, 0], corners[:, 1], corners[:, 2])
                polygon(surface, colours[k], np.stack([cu, cv], axis=1).tolist())
            else:
                polygon(surface, colours[k], screen[a:b].tolist())
            self.drawn += 1
        if not route_drawn:
            self._route(surface, camera, path, along)

    def _route(self, surface, camera, path, along) -> None:
        """The route's path as a subtle band on the road ahead."""
        if path is None or along is None:
            return
        first = int(np.searchsorted(path.distance, along + ROUTE_AHEAD[0]))
        last = int(np.searchsorted(path.distance, along + ROUTE_AHEAD[1]))
        centre = path.points[first : last + 1]
        if len(centre) < 2:
            return
        outline = np.vstack(
            [
                offset_polyline(centre, ROUTE_HALF_WIDTH),
                offset_polyline(centre, -ROUTE_HALF_WIDTH)[::-1],
            ]
        )
        right, up, forward = camera.camera_frame(outline, np.zeros(len(outline)))
        if forward.min() < NEAR:
            corners = clip_near(right, up, forward)
            if len(corners) < 3:
                return
            right, up, forward = corners[:, 0], corners[:, 1], corners[:, 2]
        u, v = camera.project(right, up, forward)
        pygame.draw.polygon(surface, ROUTE_ON_ROAD, np.stack([u, v], axis=1).tolist())
