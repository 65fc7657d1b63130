"""Other vehicles in perspective, as solid bodies: a box for the body (taller for trucks and
buses) with a narrower box for the cabin on top, and their lamps on the
faces that show: tail lamps (bright while braking), indicators and hazards blinking, head
lamps in front. Every corner of every vehicle in view goes to the screen in one numpy step;
only the faces that turn towards the eye are drawn, far to near by the caller."""

from __future__ import annotations

import functools
import zlib
from collections.abc import Sequence

import numpy as np
import pygame

from citydrive.viewer.first_person_camera import NEAR, clip_near
from citydrive.viewer.palette import (
    BRAKE_LIGHT,
    HEADLIGHT,
    INDICATOR_LIGHT,
    TAIL_LIGHT,
    VEHICLE_BODIES,
    VEHICLE_WINDSCREEN,
)

CAR_HEIGHT = 1.45
"""[m]"""
BODY_TOP = 0.9
"""A car's body ends and its cabin starts this high [m]."""
BODY_BOTTOM = 0.25
"""[m]"""
LONG_VEHICLE = 6.5
"""Vehicles at least this long are trucks and buses: one tall box, no cabin [m]."""
LONG_HEIGHT = 3.0
"""[m]"""
CABIN = (-0.3, 0.18, 0.86)
"""The cabin: from/to along the car as shares of its length from its centre, and its share
of the car's width [-]."""
LAMP_RANGE = 50.0
"""Farther vehicles show only their lit lamps (brake lights, indicators), not their dark
tail lamps and head lamps [m] ..."""
TOP_RANGE = 25.0
"""Farther vehicles are drawn without the top of their body (a sliver from the driver's
eye) [m] ..."""
DETAIL_RANGE = 60.0
"""... farther ones without cabin, showing only their brake lights [m] ..."""
BLOCK_RANGE = 80.0
"""... and farther still as one block: the rectangle their body covers on screen (a few
pixels either way) in the colour of its end facing the eye [m]."""
RANGE = 250.0
"""Vehicles farther than this are not drawn [m]."""
BLINK_PERIOD = 0.8
"""Indicator period [s]."""
BRAKE_BIT, RIGHT_BIT, LEFT_BIT, HAZARD_BIT = 8, 1, 2, 4
"""SUMO signal bits (`NearbyVehicle.signals`)."""
FACES = ((0, 3, 7, 4), (1, 2, 6, 5), (0, 1, 5, 4), (3, 2, 6, 7), (4, 5, 6, 7))
"""A box's faces by corner: rear, front, right, left, top (corners 0-3 at the bottom: rear
right, front right, front left, rear left; 4-7 above them)."""
FACE_CORNERS = np.array(FACES)
SHADES = (0.78, 0.9, 0.66, 0.66, 1.08)
"""How light each face of a body is drawn [-]."""
REAR, FRONT = 0, 1
LAMPS = (
    # (face, across from/to as shares of the width (+ left), z from/to [m], kind)
    (REAR, -0.47, -0.28, 0.62, 0.78, "tail"),
    (REAR, 0.28, 0.47, 0.62, 0.78, "tail"),
    (REAR, -0.48, -0.38, 0.45, 0.56, "right"),
    (REAR, 0.38, 0.48, 0.45, 0.56, "left"),
    (FRONT, -0.45, -0.22, 0.55, 0.68, "head"),
    (FRONT, 0.22, 0.45, 0.55, 0.68, "head"),
    (FRONT, -0.48, -0.4, 0.45, 0.53, "right"),
    (FRONT, 0.4, 0.48, 0.45, 0.53, "left"),
)
"""The lamps on a body's rear and front faces."""


class BodyBatch:
    """The vehicles in view, ready to draw: the outlines of the faces that turn towards the
    eye and of the lamps that are lit, on screen as plain lists (whole pixels), with their
    colours, grouped by vehicle; vehicles reaching behind the eye keep their camera-frame
    corners to be clipped.

    Args:
        ids: per vehicle, its index into the vehicles given; distance: from the eye [m].
        frames: (right, up, forward) of every box corner, (n, 2 boxes, 8) [m].
        screen: the corners on screen, (n, 2, 8, 2) [px].
        shows: (n, 2, 5): face k of box b turns towards the eye.
        lamps: (n, len(LAMPS), 4, 2) lamp corners on screen [px]; lamp_inks: (n, len(LAMPS))
            index into `LAMP_INKS`, -1 for a lamp not lit.
        colours: (n,) index into `VEHICLE_BODIES`; long: (n,) trucks and buses.
        camera: the camera they were seen with.
    """

    def __init__(
        self, ids, distance, frames, screen, shows, lamps, lamp_inks, colours, long, camera
    ):
        count = len(ids)
        self.ids = ids.tolist()
        self.distance = distance.tolist()
        self.frames = frames
        self.camera = camera
        clipped = (frames[2] < NEAR).any(axis=(1, 2))
        self.clipped = clipped.tolist()
        """Per vehicle: some corner lies behind the near plane (drawn clipped, no lamps)."""
        detailed = distance < DETAIL_RANGE
        block = (distance >= BLOCK_RANGE) & ~clipped
        self.blocks = _blocks(screen, block).tolist()
        """Per vehicle: the screen rectangle (left, top, width, height) it is drawn as far
        away, or [0, 0, 0, 0] where it is drawn face by face [px]."""
        self.block_inks = [
            FACE_INKS[c * 10 + (0 if rear else 1)]
            for c, rear in zip(colours.tolist(), shows[:, 0, 0].tolist(), strict=True)
        ]
        drawn = shows.copy()
        drawn[block] = False
        drawn[:, 0, 4] &= distance < TOP_RANGE
        drawn[:, 1, :] &= (detailed & ~long)[:, None]  # far or long: no cabin
        self.drawn = drawn
        """(n, 2, 5) the faces drawn."""
        drawn = drawn & ~clipped[:, None, None]
        vehicle, box, face = np.nonzero(drawn)
        corners = np.take_along_axis(screen[vehicle, box], FACE_CORNERS[face][..., None], axis=1)
        self.faces = _pixels(corners).tolist()
        """Face outlines on screen, vehicle by vehicle [px]."""
        ink_ids = (colours[vehicle] * 2 + box) * 5 + face
        self.face_inks = [FACE_INKS[i] for i in ink_ids.tolist()]
        self.face_starts = np.searchsorted(vehicle, np.arange(count + 1)).tolist()
        lit = (lamp_inks >= 0) & shows[:, 0, LAMP_FACES] & ~clipped[:, None]
        lamp_vehicle, lamp = np.nonzero(lit)
        self.lamps = _pixels(lamps[lamp_vehicle, lamp]).tolist()
        self.lamp_inks = [LAMP_INKS[i] for i in lamp_inks[lamp_vehicle, lamp].tolist()]
        self.lamp_starts = np.searchsorted(lamp_vehicle, np.arange(count + 1)).tolist()
        self.long = long.tolist()
        self.colours = colours.tolist()


def _blocks(screen: np.ndarray, block: np.ndarray) -> np.ndarray:
    """(n, 4) screen rectangles of the body boxes of the vehicles marked `block`, zeros for
    the others [px]."""
    body = screen[:, 0]
    low, high = body.min(axis=1), body.max(axis=1)
    rects = np.concatenate([low, np.maximum(high - low, 1.0)], axis=1)
    return np.where(block[:, None], _pixels(rects), 0)


def _pixels(points: np.ndarray) -> np.ndarray:
    """Screen points as whole pixels (pygame rounds them anyway; whole numbers make plain
    lists much faster), kept within what a pixel index holds."""
    return np.clip(np.rint(points), -(2**30), 2**30).astype(np.int32)


def shade(colour: tuple[int, int, int], factor: float) -> tuple[int, int, int]:
    """`colour` lightened or darkened by `factor`."""
    return tuple(min(255, round(c * factor)) for c in colour)


FACE_INKS = [
    ink
    for colour in VEHICLE_BODIES
    for ink in (
        *(shade(colour, factor) for factor in SHADES),  # the body
        *([VEHICLE_WINDSCREEN] * 4),  # the cabin: glass all round ...
        shade(colour, SHADES[4]),  # ... and its roof
    )
]
"""The colour of face f of box b of a vehicle of body colour c: `FACE_INKS[(c*2 + b)*5 + f]`."""
LAMP_INKS = (BRAKE_LIGHT, TAIL_LIGHT, HEADLIGHT, INDICATOR_LIGHT)
LAMP_FACES = np.array([lamp[0] for lamp in LAMPS])


@functools.lru_cache(maxsize=4096)
def colour_index(vehicle_id: str) -> int:
    """A stable body colour (index into `VEHICLE_BODIES`) for a vehicle id, the same as the
    plan view's."""
    return zlib.crc32(vehicle_id.encode()) % len(VEHICLE_BODIES)


def lamp_inks(signals: np.ndarray, distance: np.ndarray, t: float) -> np.ndarray:
    """(n, len(LAMPS)) index into `LAMP_INKS` of each lamp of vehicles with SUMO signal bits
    `signals` (n,) at `distance` from the eye (n,) [m], at lesson time `t` [s]; -1 for a
    lamp not drawn."""
    detailed = distance < DETAIL_RANGE
    near = distance < LAMP_RANGE
    braking = (signals & BRAKE_BIT) > 0
    blink = (t % BLINK_PERIOD) < BLINK_PERIOD / 2
    inks = np.full((len(signals), len(LAMPS)), -1, dtype=int)
    for lamp, (*_, kind) in enumerate(LAMPS):
        if kind == "tail":
            inks[:, lamp] = np.where(braking, 0, np.where(near, 1, -1))
        elif kind == "head":
            inks[:, lamp] = np.where(near, 2, -1)
        elif blink:
            side = LEFT_BIT if kind == "left" else RIGHT_BIT
            inks[:, lamp] = np.where(detailed & ((signals & (side | HAZARD_BIT)) > 0), 3, -1)
    return inks


def body_batch(camera, cars: Sequence, t: float = 0.0) -> BodyBatch | None:
    """The vehicles of `cars` (`NearbyVehicle`s) in front of the camera within `RANGE`, at
    lesson time `t` [s] (for the blinking indicators)."""
    if not cars:
        return None
    fields = np.array([(c.x, c.y, c.heading, c.length, c.width) for c in cars], dtype=float)
    x, y, heading, length, width = fields.T
    right0, _, forward0 = camera.camera_frame(fields[:, :2], 0.0)
    reach = np.hypot(length, width) / 2
    spread = np.tan(camera.field_of_view / 2) * 1.1
    near = (forward0 + reach > NEAR) & (forward0 - reach < RANGE)
    near &= np.abs(right0) - reach < (forward0 + reach) * spread
    index = np.flatnonzero(near)
    if not len(index):
        return None
    x, y, heading, length, width = x[index], y[index], heading[index], length[index], width[index]
    long = length >= LONG_VEHICLE
    c, s = np.cos(heading), np.sin(heading)
    body_top = np.where(long, LONG_HEIGHT, BODY_TOP)
    boxes = np.stack(
        [
            np.stack([-length / 2, length / 2, width / 2, np.full_like(x, BODY_BOTTOM), body_top]),
            np.stack(
                [
                    CABIN[0] * length,
                    CABIN[1] * length,
                    CABIN[2] * width / 2,
                    body_top,
                    np.where(long, LONG_HEIGHT, CAR_HEIGHT),
                ]
            ),
        ],
        axis=1,
    ).transpose(2, 1, 0)  # (n, 2 boxes, 5 values)
    back, front, half, bottom, top = (boxes[..., k] for k in range(5))
    along = np.stack([back, front, front, back] * 2, axis=-1)
    across = np.stack([-half, -half, half, half] * 2, axis=-1)
    height = np.concatenate(
        [np.repeat(bottom[..., None], 4, -1), np.repeat(top[..., None], 4, -1)], -1
    )
    cx, cy = c[:, None, None], s[:, None, None]
    world = np.stack(
        [x[:, None, None] + along * cx - across * cy, y[:, None, None] + along * cy + across * cx],
        axis=-1,
    )
    frames = camera.camera_frame(world, height)
    u, v = camera.project(frames[0], frames[1], np.maximum(frames[2], NEAR))
    eye_x, eye_y = camera.eye
    to_eye_x, to_eye_y = eye_x - x, eye_y - y
    ahead = to_eye_x * c + to_eye_y * s  # the eye along the vehicle, from its centre
    beside = -to_eye_x * s + to_eye_y * c
    shows = np.stack(
        [
            ahead[:, None] < back,
            ahead[:, None] > front,
            beside[:, None] < -half,
            beside[:, None] > half,
            np.broadcast_to(camera.eye_height > top, back.shape),
        ],
        axis=-1,
    )
    distance = np.hypot(to_eye_x, to_eye_y)
    screen = np.stack([u, v], axis=-1)
    lamps = _lamps(camera, x, y, c, s, length, width)
    signals = np.array([cars[i].signals for i in index.tolist()], dtype=int)
    colours = np.array([colour_index(cars[i].id) for i in index.tolist()], dtype=int)
    inks = lamp_inks(signals, distance, t)
    return BodyBatch(index, distance, frames, screen, shows, lamps, inks, colours, long, camera)


def _lamps(camera, x, y, c, s, length, width) -> np.ndarray:
    spec = np.array([lamp[:5] for lamp in LAMPS], dtype=float)
    face, a0, a1, z0, z1 = spec.T
    along = np.where(face == REAR, -0.502, 0.502)[None, :, None] * length[:, None, None]
    across = np.stack([a0, a1, a1, a0], axis=-1)[None] * width[:, None, None]
    height = np.broadcast_to(np.stack([z0, z0, z1, z1], axis=-1)[None], across.shape)
    along = np.broadcast_to(along, across.shape)
    cx, cy = c[:, None, None], s[:, None, None]
    world = np.stack(
        [x[:, None, None] + along * cx - across * cy, y[:, None, None] + along * cy + across * cx],
        axis=-1,
    )
    right, up, forward = camera.camera_frame(world, height)
    u, v = camera.project(right, up, np.maximum(forward, NEAR))
    return np.stack([u, v], axis=-1)


def draw_body(surface: pygame.Surface, batch: BodyBatch, k: int) -> None:
    """Draw vehicle `k` of `batch`: its faces, then its lit lamps."""
    if batch.clipped[k]:
        _clipped(surface, batch, k)
        return
    block = batch.blocks[k]
    if block[2]:
        pygame.draw.rect(surface, batch.block_inks[k], block)
    polygon = pygame.draw.polygon
    faces, inks = batch.faces, batch.face_inks
    for i in range(batch.face_starts[k], batch.face_starts[k + 1]):
        polygon(surface, inks[i], faces[i])
    lamps, lamp_inks_ = batch.lamps, batch.lamp_inks
    for i in range(batch.lamp_starts[k], batch.lamp_starts[k + 1]):
        polygon(surface, lamp_inks_[i], lamps[i])


def _clipped(surface, batch: BodyBatch, k: int) -> None:
    """A vehicle reaching behind the eye: its faces clipped to the near plane."""
    right, up, forward = (f[k] for f in batch.frames)
    camera = batch.camera
    for box in (0, 1):
        for face, corners in enumerate(FACES):
            if not batch.drawn[k, box, face]:
                continue
            picked = list(corners)
            kept = clip_near(right[box][picked], up[box][picked], forward[box][picked])
            if len(kept) >= 3:
                u, v = camera.project(kept[:, 0], kept[:, 1], kept[:, 2])
                ink = FACE_INKS[(batch.colours[k] * 2 + box) * 5 + face]
                pygame.draw.polygon(surface, ink, np.stack([u, v], axis=1).tolist())
