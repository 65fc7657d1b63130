"""Pointers to what the HUD may speak about: the next traffic light on the route and the sign
at the next stop line. Where one is off screen (or under the HUD) a pointer at the screen's
edge shows its colour (or its sign) and how far it is, so nothing is advised about before the
candidate can see it."""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import pygame

from citydrive.rules.book import COMFORT_DECELERATION, RED_AHEAD_MARGIN
from citydrive.viewer.junction_signs import STOP_LINE_KINDS
from citydrive.viewer.palette import HUD_PANEL, HUD_TEXT, POINTER_RING, SIGNAL_OUTLINE
from citydrive.viewer.signals import lamp_colour

EDGE_INSET = 34
"""Pointers stand this far inside the screen's edge [px]."""
RADIUS = 16
"""[px]"""
MIN_RANGE = 60.0
"""Lights and signs get a pointer from this far along the road [m] ..."""
RANGE_TIME = 8.0
"""... or from this long ahead at the car's speed [s] ..."""
ADVICE_SHARE = 1.2
"""... or from this share more than the distance at which the red-light advice fires
(`rules.book`), whichever is farthest."""


def pointer_range(speed: float) -> float:
    """How far ahead [m] lights and signs are pointed at, at `speed` [m/s]."""
    advice = RED_AHEAD_MARGIN * speed * speed / (2 * COMFORT_DECELERATION)
    return max(MIN_RANGE, RANGE_TIME * abs(speed), ADVICE_SHARE * advice)


@dataclass(frozen=True)
class Target:
    """A light or sign ahead that the candidate must be able to see."""

    kind: str
    """'signal', or a stop line's sign kind (`junction_signs.STOP_LINE_KINDS`)."""
    x: float
    """[m]"""
    y: float
    """[m]"""
    distance: float
    """Along the road from the car's front [m]."""
    state: str | None = None
    """A signal's link state."""


class TargetFinder:
    """Finds the targets of a snapshot among a network's signal heads and signs."""

    def __init__(self, heads: Sequence, signs: Sequence):
        self.heads = {(h.tls_id, h.link_index): h for h in heads}
        self.signs = {(s.edge_id, s.junction_id): s for s in signs if s.kind in STOP_LINE_KINDS}

    def targets(self, snapshot) -> list[Target]:
        """The next signal on the route and the sign at the next stop line, if within
        `pointer_range`."""
        if snapshot is None:
            return []
        found = []
        reach = pointer_range(snapshot.ego.speed)
        signal = snapshot.next_signal
        head = None if signal is None else self.heads.get((signal.tls_id, signal.link_index))
        if head is not None and signal.distance <= reach:
            found.append(Target("signal", head.x, head.y, signal.distance, signal.state))
        stop = snapshot.next_stop
        if stop is not None and not stop.tls_id:
            sign = self.signs.get((snapshot.edge_id, stop.junction_id))
            if sign is not None and stop.distance <= reach:
                found.append(Target(sign.kind, sign.x, sign.y, stop.distance))
        return found


def edge_point(
    point: tuple[float, float], origin: tuple[float, float], size: tuple[int, int]
) -> tuple[float, float]:
    """Where the ray from `origin` towards `point` [px] leaves the screen shrunk by
    `EDGE_INSET` [px]."""
    width, height = size
    left, top, right, bottom = EDGE_INSET, EDGE_INSET, width - EDGE_INSET, height - EDGE_INSET
    dx, dy = point[0] - origin[0], point[1] - origin[1]
    if abs(dx) < 1e-9 and abs(dy) < 1e-9:
        return origin
    scales = []
    if dx:
        scales.append(((right if dx > 0 else left) - origin[0]) / dx)
    if dy:
        scales.append(((bottom if dy > 0 else top) - origin[1]) / dy)
    scale = max(0.0, min(s for s in scales if s >= 0.0))
    return origin[0] + dx * scale, origin[1] + dy * scale


def visible(point: tuple[float, float] | None, size, keep_clear: Sequence[pygame.Rect]) -> bool:
    """True if a screen `point` [px] (None: behind the camera) shows: on screen and not under
    a HUD box."""
    if point is None:
        return False
    x, y = point
    if not (0 <= x < size[0] and 0 <= y < size[1]):
        return False
    return not any(box.collidepoint(x, y) for box in keep_clear)


class PointerLayer:
    """Draws the pointers; `pointed` keeps the targets pointed at in the last frame."""

    def __init__(self, text, icons):
        self.text = text
        self.icons = icons
        self.pointed: list[Target] = []

    def draw(self, surface: pygame.Surface, placed, origin, keep_clear, t: float) -> None:
        """`placed`: (target, screen point or None behind the camera, direction point used
        when behind) for each target; `origin`: where pointers point from (the car) [px]."""
        self.pointed = []
        size = surface.get_size()
        for target, point, towards in placed:
            if visible(point, size, keep_clear):
                continue
            x, y = edge_point(point if point is not None else towards, origin, size)
            self.pointed.append(target)
            self._pointer(surface, target, (round(x), round(y)), origin, t)

    def _pointer(self, surface, target: Target, at, origin, t: float) -> None:
        angle = math.atan2(at[1] - origin[1], at[0] - origin[0])
        tip = (at[0] + (RADIUS + 9) * math.cos(angle), at[1] + (RADIUS + 9) * math.sin(angle))
        left = (at[0] + RADIUS * math.cos(angle + 0.5), at[1] + RADIUS * math.sin(angle + 0.5))
        right = (at[0] + RADIUS * math.cos(angle - 0.5), at[1] + RADIUS * math.sin(angle - 0.5))
        pygame.draw.polygon(surface, POINTER_RING, [tip, left, right])
        pygame.draw.circle(surface, POINTER_RING, at, RADIUS + 2)
        if target.kind == "signal":
            pygame.draw.circle(surface, SIGNAL_OUTLINE, at, RADIUS)
            pygame.draw.circle(surface, lamp_colour(target.state, t), at, RADIUS - 4)
        else:
            pygame.draw.circle(surface, HUD_PANEL, at, RADIUS)
            icon = self.icons.icon(target.kind, 2 * RADIUS - 6)
            surface.blit(icon, icon.get_rect(center=at))
        label = self.text.render(f"{target.distance:.0f} m", 18, HUD_TEXT, True)
        box = label.get_rect(midtop=(at[0], at[1] + RADIUS + 4)).inflate(6, 2)
        box.clamp_ip(surface.get_rect())
        pygame.draw.rect(surface, HUD_PANEL, box, border_radius=4)
        surface.blit(label, label.get_rect(center=box.center))
