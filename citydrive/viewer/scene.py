"""`SceneRenderer`: the pure drawing core. It draws a `ViewFrame` onto any pygame Surface (a
window, or an offscreen Surface for pictures and tests) through a camera: the roads with
their lane arrows, the route ahead, the junction signs, the signal lamps, the traffic, the
learner's car, the street names, pointers to lights and signs off screen, the HUD and the
start, pause and end screens. It never talks to SUMO."""

from __future__ import annotations

import math

import pygame

from citydrive.viewer.camera import DEFAULT_ZOOM, Camera
from citydrive.viewer.cameras import check_camera
from citydrive.viewer.chase_camera import ChaseCamera
from citydrive.viewer.first_person_camera import FirstPersonCamera
from citydrive.viewer.flat_roads import FlatRoads
from citydrive.viewer.frame import ViewFrame
from citydrive.viewer.hud import Hud
from citydrive.viewer.hud_layout import hud_layout
from citydrive.viewer.junction_signs import junction_signs
from citydrive.viewer.palette import ROAD_COLOURS
from citydrive.viewer.perspective import PerspectiveRenderer
from citydrive.viewer.perspective_ground import PerspectiveGround
from citydrive.viewer.plan_overlays import PlanOverlays, draw_route
from citydrive.viewer.pointers import PointerLayer, TargetFinder
from citydrive.viewer.road_layer import RoadLayer
from citydrive.viewer.road_shapes import road_shapes
from citydrive.viewer.screens import Screens
from citydrive.viewer.shape_set import ShapeSet
from citydrive.viewer.signals import SignalLayer, signal_heads
from citydrive.viewer.street_labels import street_labels
from citydrive.viewer.text import TextCache
from citydrive.viewer.vehicles import draw_cars, draw_ego
from citydrive.world.route_path import RoutePath, path_turn_radius

RPM_PER_RAD_S = 60.0 / (2 * math.pi)
"""[rpm] per [rad/s]"""
TARGET_HEIGHT = 2.8
"""The first-person camera points at lights and signs this high [m]."""


class SceneRenderer:
    """Draws frames of one network.

    Args:
        geometry: the network's `RoadGeometry`.
        car_length, car_width: the learner's car [m].
        redline_rpm: its rev limit [rpm], for the rev counter.
        route_path: the lesson route's `RoutePath`, None without a route.
        eye_height: the driver's eye above the road [m] (first-person camera).
        field_of_view: the first-person camera's horizontal field of view [rad].
    """

    def __init__(
        self,
        geometry,
        car_length: float = 4.5,
        car_width: float = 1.8,
        redline_rpm: float = 6500,
        route_path: RoutePath | None = None,
        eye_height: float = 1.2,
        field_of_view: float = math.radians(70.0),
    ):
        self.geometry = geometry
        shapes = road_shapes(geometry)
        self.roads = RoadLayer(shapes)
        flat = ShapeSet(shapes, ROAD_COLOURS)
        self.flat_roads = FlatRoads(flat)
        self.driver_view = (eye_height, field_of_view)
        self.signals = SignalLayer(signal_heads(geometry))
        signs = junction_signs(geometry)
        self.car_size = (car_length, car_width)
        self.route_path = route_path
        text = TextCache()
        self.overlays = PlanOverlays(signs, street_labels(geometry), text)
        self.targets = TargetFinder(self.signals.heads, signs)
        self.pointers = PointerLayer(text, self.overlays.icons)
        self.perspective = PerspectiveRenderer(
            PerspectiveGround(flat),
            geometry,
            self.signals.heads,
            signs,
            self.overlays.icons,
            self.car_size,
        )
        self.hud = Hud(text, redline_rpm)
        self.screens = Screens(text)

    @classmethod
    def for_lesson(cls, info) -> SceneRenderer:
        """A renderer for a lesson's `LessonInfo` (its geometry, its route, and its car: size,
        rev limit and the driver's eye height and field of view)."""
        car = info.car
        path = None
        if info.route:
            path = RoutePath(info.geometry, info.route, path_turn_radius(car), car)
        return cls(
            info.geometry,
            car.length,
            car.width,
            car.redline_speed * RPM_PER_RAD_S,
            path,
            eye_height=car.eye_height,
            field_of_view=car.field_of_view,
        )

    def camera(self, size: tuple[int, int], zoom: float = DEFAULT_ZOOM, kind: str = "map"):
        """A camera named `kind` (`cameras.CAMERA_NAMES`) for a surface of `size` [px];
        `zoom` [px/m] is the map camera's."""
        if check_camera(kind) == "chase":
            return ChaseCamera(size)
        if kind == "first-person":
            eye_height, field_of_view = self.driver_view
            return FirstPersonCamera(size, eye_height, field_of_view, self.car_size[0])
        return Camera(size, zoom)

    def draw(self, surface: pygame.Surface, frame: ViewFrame, camera) -> None:
        """Draw `frame` onto `surface` through `camera`, which follows the car."""
        camera.size = surface.get_size()
        camera.follow_frame(frame)
        layout = hud_layout(camera.size, camera.kind)
        if camera.kind == "first-person":
            self._first_person(surface, frame, camera, layout)
        else:
            self._plan(surface, frame, camera, layout)
        self.hud.draw(surface, frame, layout)
        self.screens.draw(surface, frame)

    def _first_person(self, surface, frame: ViewFrame, camera, layout) -> None:
        self.perspective.draw(surface, frame, camera, self.route_path, layout.mirror)
        eye = camera.to_screen(*camera.eye, camera.eye_height - 1.0) or (
            camera.size[0] / 2,
            camera.size[1],
        )
        placed = [
            (t, camera.to_screen(t.x, t.y, TARGET_HEIGHT), camera.towards(t.x, t.y))
            for t in self.targets.targets(frame.snapshot)
        ]
        self.pointers.draw(surface, placed, eye, layout.boxes(), frame.t)

    def _plan(self, surface, frame: ViewFrame, camera, layout) -> None:
        if camera.rotated:
            self.flat_roads.draw(surface, camera)
        else:
            self.roads.draw(surface, camera)
        draw_route(surface, camera, self.route_path, frame.along)
        self.overlays.draw_signs(surface, camera)
        snapshot = frame.snapshot
        if snapshot is not None:
            self.signals.draw(surface, camera, snapshot.signals, frame.t)
            draw_cars(surface, camera, snapshot.nearby, frame.t)
        controls = frame.controls
        draw_ego(
            surface,
            camera,
            frame.ego,
            *self.car_size,
            indicator=controls.indicator if controls is not None else "off",
            t=frame.t,
            braking=controls is not None and controls.brake > 0.05,
        )
        keep_clear = layout.boxes()
        self.overlays.draw_labels(surface, camera, keep_clear)
        origin = camera.to_screen(frame.ego.x, frame.ego.y)
        placed = [(t, camera.to_screen(t.x, t.y), None) for t in self.targets.targets(snapshot)]
        self.pointers.draw(surface, placed, origin, keep_clear, frame.t)
