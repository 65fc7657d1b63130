"""`FirstPersonCamera`: the driver's eye over the bonnet, in perspective. World points go to
the camera's frame (right, up, forward) and onto the screen through a pinhole whose horizon
sits at `hud_layout.horizon` (a shifted lens: upright things stay upright); polygons that
reach behind the eye are clipped against the near plane first. No pygame."""

from __future__ import annotations

import math

import numpy as np

from citydrive.viewer.hud_layout import horizon

NEAR = 0.3
"""The near plane, in front of the eye [m]."""
FAR = 400.0
"""Nothing farther is drawn [m]."""
EYE_SIDE = 0.37
"""The driver sits this far left of the car's centre line (a left-hand drive car for
right-hand traffic) [m]..."""
EYE_BACK = 0.05
"""... and this share of the car's length behind its centre [-]."""
FOV_STEP = math.radians(5.0)
"""+ and - narrow and widen the field of view by this [rad] ..."""
FOV_RANGE = (math.radians(40.0), math.radians(110.0))
"""... within these [rad]."""


class FirstPersonCamera:
    """A pinhole camera at the driver's eye, looking along the car (or back, for the mirror).

    Args:
        size: screen size (width, height) [px].
        eye_height: the eye above the road [m].
        field_of_view: horizontal field of view [rad].
        car_length: the learner's car [m] (where the driver sits).
        look_back: True for the rear-view mirror: looking backwards, left and right swapped.
        horizon_share: where the horizon lies down the screen [-]; None: `hud_layout.horizon`.
    """

    kind = "first-person"
    """The camera's name (`cameras.CAMERA_NAMES`)."""
    rotated = True

    def __init__(
        self,
        size: tuple[int, int],
        eye_height: float = 1.2,
        field_of_view: float = math.radians(70.0),
        car_length: float = 4.5,
        look_back: bool = False,
        horizon_share: float | None = None,
    ):
        self.size = size
        self.eye_height = eye_height
        self.field_of_view = field_of_view
        self.car_length = car_length
        self.look_back = look_back
        self.horizon_share = horizon_share
        self.eye = (0.0, 0.0)
        """The eye's position [m]."""
        self.heading = 0.0
        """Where the camera looks, CCW from east [rad]."""

    @property
    def focal(self) -> float:
        """The focal length [px]."""
        return self.size[0] / 2 / math.tan(self.field_of_view / 2)

    @property
    def horizon_y(self) -> float:
        """The horizon's height on screen [px]."""
        if self.horizon_share is None:
            return horizon(self.size)
        return self.size[1] * self.horizon_share

    def zoom_in(self) -> None:
        """A narrower field of view."""
        self.field_of_view = max(self.field_of_view - FOV_STEP, FOV_RANGE[0])

    def zoom_out(self) -> None:
        """A wider field of view."""
        self.field_of_view = min(self.field_of_view + FOV_STEP, FOV_RANGE[1])

    def follow_frame(self, frame) -> None:
        """Sit in the learner's car of a `ViewFrame`."""
        self.place(frame.ego.x, frame.ego.y, frame.ego.heading)

    def place(self, x: float, y: float, heading: float) -> None:
        """Put the eye in a car whose centre is at (x, y) [m], heading `heading` [rad]."""
        c, s = math.cos(heading), math.sin(heading)
        back = EYE_BACK * self.car_length
        self.eye = (x - back * c - EYE_SIDE * s, y - back * s + EYE_SIDE * c)
        self.heading = heading + (math.pi if self.look_back else 0.0)

    def mirror(self, size: tuple[int, int], field_of_view: float) -> FirstPersonCamera:
        """A camera at the same eye looking back, for a mirror of `size` [px]."""
        back = FirstPersonCamera(
            size, self.eye_height, field_of_view, self.car_length, True, horizon_share=0.45
        )
        back.eye, back.heading = self.eye, self.heading + math.pi
        return back

    def camera_frame(self, points: np.ndarray, z=0.0) -> tuple[np.ndarray, ...]:
        """(right, up, forward) [m] of world points (n, 2) at heights `z` [m] (a number or
        (n,))."""
        c, s = math.cos(self.heading), math.sin(self.heading)
        dx = points[..., 0] - self.eye[0]
        dy = points[..., 1] - self.eye[1]
        right = dx * s - dy * c
        if self.look_back:
            right = -right  # a mirror shows left and right swapped
        return right, np.asarray(z, dtype=float) - self.eye_height, dx * c + dy * s

    def project(self, right, up, forward) -> tuple[np.ndarray, np.ndarray]:
        """Screen (x, y) [px] of camera-frame points in front of the near plane."""
        focal = self.focal
        return self.size[0] / 2 + focal * right / forward, self.horizon_y - focal * up / forward

    def to_screen(self, x: float, y: float, z: float = 0.0) -> tuple[float, float] | None:
        """Screen position of the world point (x, y, z) [m] [px]; None behind the near plane."""
        right, up, forward = self.camera_frame(np.array([x, y], dtype=float), z)
        if forward < NEAR:
            return None
        u, v = self.project(right, up, forward)
        return float(u), float(v)

    def towards(self, x: float, y: float) -> tuple[float, float]:
        """A screen point in the direction of (x, y) [m] seen from above, for pointing at
        what is behind the eye [px]."""
        right, _, forward = self.camera_frame(np.array([x, y], dtype=float))
        width, height = self.size
        return width / 2 + float(right) * 100.0, height / 2 - float(forward) * 100.0

    def world_rect(self, margin: float = 0.0, far: float = FAR) -> tuple[float, ...]:
        """(x min, y min, x max, y max) around the view out to `far` [m], widened by
        `margin` [m]."""
        half = self.field_of_view / 2 * 1.15
        ex, ey = self.eye
        xs, ys = [ex], [ey]
        for angle in (self.heading - half, self.heading, self.heading + half):
            xs.append(ex + far * math.cos(angle))
            ys.append(ey + far * math.sin(angle))
        return min(xs) - margin, min(ys) - margin, max(xs) + margin, max(ys) + margin


def clip_near(right, up, forward, near: float = NEAR) -> np.ndarray:
    """A polygon's camera-frame corners clipped to the part in front of `near` [m]: the
    (m, 3) corners (right, up, forward) [m], m = 0 if none is in front (Sutherland-Hodgman
    against one plane)."""
    kept = []
    count = len(forward)
    for i in range(count):
        j = (i + 1) % count
        a, b = forward[i], forward[j]
        if a >= near:
            kept.append((right[i], up[i], a))
        if (a >= near) != (b >= near):
            share = (near - a) / (b - a)
            kept.append(
                (right[i] + share * (right[j] - right[i]), up[i] + share * (up[j] - up[i]), near)
            )
    return np.array(kept, dtype=float).reshape(-1, 3)
