"""What stands at the roadside in perspective: traffic lights on masts (a post at the right
of the road, an arm over it, a head over each signalled link with its red, amber and green
lamps, lit as the link's state says) and the junction signs on their posts. Seen from
behind, a head shows no lamps and a sign only its grey back."""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import pygame

from citydrive.viewer.first_person_camera import NEAR
from citydrive.viewer.palette import POST, SIGNAL_COLOURS, SIGNAL_HOUSING, SIGNAL_STATE_COLOURS
from citydrive.viewer.signals import BLINK_PERIOD, SignalHead

ARM_HEIGHT = 3.6
"""The mast's arm over the road [m]."""
HOUSING = (2.6, 3.5, 0.34)
"""A head's housing: bottom, top and width [m]."""
LAMP_HEIGHTS = {"red": 3.3, "amber": 3.05, "green": 2.8}
"""[m]"""
LAMP_RADIUS = 0.11
"""[m]"""
UNLIT = (48, 48, 50)
POST_WIDTH = 0.12
"""[m]"""
POLE_SIDE = 0.8
"""A mast's post stands this far right of the road's edge [m]."""
SIGN_HEIGHT = 2.3
"""A sign's centre above the road [m] ..."""
SIGN_SIZE = 0.75
"""... and its size [m]."""
RANGE = 220.0
"""Lights and signs farther than this are not drawn [m]."""
LIT = {
    "red": ("red",),
    "red_amber": ("red", "amber"),
    "amber": ("amber",),
    "green": ("green",),
    "off": (),
    "unknown": (),
}
"""Which lamps of a head are lit for each signal colour."""


@dataclass(frozen=True)
class Mast:
    """The traffic lights of one road's approach."""

    tls_id: str
    pole: tuple[float, float]
    """The post's foot [m]."""
    heads: tuple[SignalHead, ...]
    heading: float
    """The approach's direction: the heads face traffic coming this way [rad]."""


def signal_masts(geometry, heads: Sequence[SignalHead]) -> list[Mast]:
    """One mast per signalled road approach."""
    by_edge: dict[str, list[SignalHead]] = {}
    for head in heads:
        by_edge.setdefault(geometry.lane(head.from_lane).edge_id, []).append(head)
    masts = []
    for edge_id, group in by_edge.items():
        lane = geometry.edge_lanes(edge_id)[0]
        info = geometry.lane(lane)
        x, y, heading = geometry.lane_pose(lane, info.length)
        side = info.width / 2 + POLE_SIDE
        c, s = math.cos(heading), math.sin(heading)
        pole = (x + c + side * s, y + s - side * c)
        masts.append(Mast(group[0].tls_id, pole, tuple(group), heading))
    return masts


def head_colour_name(state: str | None, t: float) -> str:
    """The signal colour a head shows for SUMO link `state` at `t` [s]."""
    if state is None:
        return "unknown"
    name = SIGNAL_STATE_COLOURS.get(state, "unknown")
    if state == "o" and (t % BLINK_PERIOD) >= BLINK_PERIOD / 2:
        name = "off"
    return name


def _upright(camera, x: float, y: float, bottom: float, top: float):
    """Screen ends of an upright segment at (x, y) [m], its depth [m]; None behind."""
    low = camera.to_screen(x, y, bottom)
    high = camera.to_screen(x, y, top)
    if low is None or high is None:
        return None
    _, _, forward = camera.camera_frame(_point(x, y))
    return low, high, float(forward)


def _point(x: float, y: float) -> np.ndarray:
    return np.array([x, y], dtype=float)


def _facing(camera, x: float, y: float, heading: float) -> bool:
    """True if the eye is upstream of a thing facing traffic that comes along `heading`."""
    ex, ey = camera.eye
    return (x - ex) * math.cos(heading) + (y - ey) * math.sin(heading) > 0.0


def draw_mast(surface: pygame.Surface, camera, mast: Mast, states, t: float) -> None:
    """A mast: its post, its arm and its heads, lit by `states` (tls id -> state string)."""
    focal = camera.focal
    post = _upright(camera, *mast.pole, 0.0, ARM_HEIGHT)
    if post is not None:
        low, high, depth = post
        pygame.draw.line(surface, POST, low, high, max(1, round(focal * POST_WIDTH / depth)))
        far_head = mast.heads[-1]
        end = camera.to_screen(far_head.x, far_head.y, ARM_HEIGHT)
        if end is not None:
            width = max(1, round(focal * POST_WIDTH * 0.7 / depth))
            pygame.draw.line(surface, POST, high, end, width)
    front = _facing(camera, mast.heads[0].x, mast.heads[0].y, mast.heading)
    signal = states.get(mast.tls_id)
    for head in mast.heads:
        state = None
        if signal is not None and 0 <= head.link_index < len(signal):
            state = signal[head.link_index]
        _head(surface, camera, head, head_colour_name(state, t) if front else None)


def _head(surface, camera, head: SignalHead, colour: str | None) -> None:
    bottom, top, width = HOUSING
    box = _upright(camera, head.x, head.y, bottom, top)
    if box is None:
        return
    low, high, depth = box
    focal = camera.focal
    half = max(1.0, focal * width / 2 / depth)
    rect = pygame.Rect(0, 0, round(2 * half), max(2, round(low[1] - high[1])))
    rect.midbottom = (round(low[0]), round(low[1]))
    pygame.draw.rect(surface, SIGNAL_HOUSING, rect)
    hanger = camera.to_screen(head.x, head.y, ARM_HEIGHT)
    if hanger is not None:
        pygame.draw.line(surface, POST, (low[0], high[1]), hanger, 1)
    if colour is None:
        return
    radius = max(1, round(focal * LAMP_RADIUS / depth))
    lit = LIT.get(colour, ())
    for name, z in LAMP_HEIGHTS.items():
        centre = camera.to_screen(head.x, head.y, z)
        if centre is None:
            continue
        ink = SIGNAL_COLOURS[colour] if name in lit else UNLIT
        pygame.draw.circle(surface, ink, (round(centre[0]), round(centre[1])), radius)


def draw_sign(surface: pygame.Surface, camera, sign, icons) -> None:
    """A sign on its post: its face towards traffic coming its way, else its grey back."""
    post = _upright(camera, sign.x, sign.y, 0.0, SIGN_HEIGHT)
    if post is None:
        return
    low, high, depth = post
    focal = camera.focal
    pygame.draw.line(surface, POST, low, high, max(1, round(focal * POST_WIDTH * 0.6 / depth)))
    size = round(focal * SIGN_SIZE / depth)
    if size < 3:
        return
    centre = (round(high[0]), round(high[1]))
    if _facing(camera, sign.x, sign.y, sign.heading):
        icon = icons.icon(sign.kind, size)
        surface.blit(icon, icon.get_rect(center=centre))
    else:
        pygame.draw.circle(surface, POST, centre, max(1, size // 2))


def in_view(camera, x: float, y: float) -> float | None:
    """The distance from the eye [m] of a roadside thing at (x, y) if it may show, else
    None: the measure vehicles are sorted by too (`BodyBatch.distance`), so that all of them
    are drawn far to near in one order."""
    right, _, forward = camera.camera_frame(_point(x, y))
    forward, right = float(forward), float(right)
    if forward < NEAR or forward > RANGE:
        return None
    if abs(right) > (forward + 4.0) * math.tan(camera.field_of_view / 2) * 1.1 + 4.0:
        return None
    return math.hypot(forward, right)
