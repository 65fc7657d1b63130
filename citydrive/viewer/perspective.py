"""`PerspectiveRenderer`: the first-person view, drawn with pygame from a numpy projection: the
sky down to the horizon, the ground (roads, kerbs, markings, stop lines, junction areas and
the route's path), then the other vehicles, traffic lights and signs far to near (painter's
order), the learner's bonnet and a small rear-view mirror."""

from __future__ import annotations

import math

import numpy as np
import pygame

from citydrive.viewer.first_person_camera import EYE_BACK
from citydrive.viewer.palette import (
    BACKGROUND,
    DASHBOARD,
    EGO_BONNET,
    HUD_PANEL,
    SKY_HORIZON,
    SKY_TOP,
)
from citydrive.viewer.perspective_bodies import body_batch, draw_body
from citydrive.viewer.perspective_ground import PerspectiveGround
from citydrive.viewer.perspective_roadside import draw_mast, draw_sign, in_view, signal_masts

MIRROR_FOV = math.radians(46.0)
"""The rear-view mirror's horizontal field of view [rad]."""
MIRROR_FAR = 150.0
"""The mirror shows the road this far back [m]."""
BONNET = ((0.5, 0.44, 0.78), (0.6, 0.5, 1.0))
"""The bonnet's front edge (along from the car's centre as a share of its length, half
width as a share of its width, height [m]) and rear edge (along from the eye [m], half
width share, height [m])."""


class PerspectiveRenderer:
    """Draws frames through a `FirstPersonCamera`.

    Args:
        ground: the road shapes' `PerspectiveGround`.
        geometry: the network (for the traffic lights' masts).
        heads: the signal heads; signs: the junction signs; icons: their pictures.
        car_length, car_width: the learner's car [m] (its bonnet).
    """

    def __init__(self, ground: PerspectiveGround, geometry, heads, signs, icons, car_size):
        self.ground = ground
        self.masts = signal_masts(geometry, heads)
        self.signs = list(signs)
        self.icons = icons
        self.car_length, self.car_width = car_size
        self._skies: dict[tuple[int, int], pygame.Surface] = {}
        self._mirror: pygame.Surface | None = None
        self.drawn_vehicles = 0
        """Vehicles drawn in the last frame."""

    def draw(self, surface: pygame.Surface, frame, camera, route_path, mirror_rect) -> None:
        """Draw `frame` through `camera` (already placed); the mirror into `mirror_rect`."""
        self._scene(surface, frame, camera, route_path)
        self._bonnet(surface, frame, camera)
        if mirror_rect is not None:
            self._draw_mirror(surface, frame, camera, mirror_rect)

    def _scene(self, surface, frame, camera, route_path, far: float | None = None) -> None:
        self._backdrop(surface, camera)
        options = {} if far is None else {"far": far}
        self.ground.draw(surface, camera, route_path, frame.along, **options)
        snapshot = frame.snapshot
        cars = () if snapshot is None else snapshot.nearby
        signals = {} if snapshot is None else snapshot.signals
        batch = body_batch(camera, cars, frame.t)
        items: list[tuple[float, int, int]] = []  # (depth, what, which), drawn far to near
        if batch is not None:
            items += [(d, 0, k) for k, d in enumerate(batch.distance)]
        if far is None:
            for k, mast in enumerate(self.masts):
                depth = in_view(camera, *mast.pole)
                if depth is not None:
                    items.append((depth, 1, k))
            for k, sign in enumerate(self.signs):
                depth = in_view(camera, sign.x, sign.y)
                if depth is not None:
                    items.append((depth, 2, k))
        items.sort(key=lambda item: -item[0])
        self.drawn_vehicles = 0
        for _, what, k in items:
            if what == 0:
                draw_body(surface, batch, k)
                self.drawn_vehicles += 1
            elif what == 1:
                draw_mast(surface, camera, self.masts[k], signals, frame.t)
            else:
                draw_sign(surface, camera, self.signs[k], self.icons)

    def _backdrop(self, surface: pygame.Surface, camera) -> None:
        """The sky down to the horizon, the grass below it."""
        width, height = surface.get_size()
        horizon_y = max(0, min(height, round(camera.horizon_y)))
        size = (width, max(horizon_y, 1))
        sky = self._skies.get(size)
        if sky is None:
            sky = self._skies[size] = _gradient(size, SKY_TOP, SKY_HORIZON)
        surface.blit(sky, (0, 0))
        surface.fill(BACKGROUND, (0, horizon_y, width, height - horizon_y))

    def _bonnet(self, surface: pygame.Surface, frame, camera) -> None:
        """The learner's bonnet: from just in front of the eye to the front bumper."""
        ego = frame.ego
        c, s = math.cos(ego.heading), math.sin(ego.heading)
        (front_share, front_half, front_z), (rear_gap, rear_half, rear_z) = BONNET
        edges = (
            (front_share * self.car_length, front_half * self.car_width, front_z),
            (rear_gap - EYE_BACK * self.car_length, rear_half * self.car_width, rear_z),
        )
        corners = []
        for (along, half, height), sides in zip(edges, ((1.0, -1.0), (-1.0, 1.0)), strict=True):
            for side in sides:
                x = ego.x + along * c - side * half * s
                y = ego.y + along * s + side * half * c
                point = camera.to_screen(x, y, height)
                if point is None:
                    return
                corners.append(point)
        pygame.draw.polygon(surface, EGO_BONNET, corners)
        pygame.draw.line(surface, HUD_PANEL, corners[0], corners[1], 2)
        bottom = surface.get_height() + 1
        rear_right, rear_left = corners[2], corners[3]
        dashboard = [rear_right, rear_left, (rear_left[0], bottom), (rear_right[0], bottom)]
        pygame.draw.polygon(surface, DASHBOARD, dashboard)

    def _draw_mirror(self, surface, frame, camera, rect: pygame.Rect) -> None:
        if self._mirror is None or self._mirror.get_size() != rect.size:
            self._mirror = pygame.Surface(rect.size)
        back = camera.mirror(rect.size, MIRROR_FOV)
        self._scene(self._mirror, frame, back, None, far=MIRROR_FAR)
        surface.blit(self._mirror, rect)
        pygame.draw.rect(surface, HUD_PANEL, rect.inflate(6, 6), 3, border_radius=6)


def _gradient(size: tuple[int, int], top, bottom) -> pygame.Surface:
    """A vertical gradient from colour `top` to colour `bottom`."""
    width, height = size
    share = np.linspace(0.0, 1.0, height)[:, None]
    rows = np.array(top) * (1 - share) + np.array(bottom) * share
    pixels = np.repeat(rows[None, :, :], width, axis=0).astype(np.uint8)
    sky = pygame.surfarray.make_surface(pixels)
    if pygame.display.get_init() and pygame.display.get_surface() is not None:
        sky = sky.convert()  # the display's pixel format: a plain copy each frame
    return sky
