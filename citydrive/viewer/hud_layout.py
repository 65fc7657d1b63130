"""Where each part of the HUD goes on a screen, for each camera, so that none covers the road
ahead: the clock and the next turn in the left column, the limit sign and the instructor's
messages in the right column, the instruments and the warning banner in the strip below the
learner's car (chase and map), or the banner in the sky above the road (first-person)."""

from __future__ import annotations

from dataclasses import dataclass

import pygame

MARGIN = 12
"""Gap between the HUD's boxes and the screen's edge [px]."""
COLUMN_SHARE = 0.25
"""Each side column is this share of the screen's width [-]."""
PANEL_SIZE = (400, 132)
"""The instrument panel [px]."""
CAR_SHARE = 0.8
"""The chase camera puts the car this far down the screen [-] (the lower third), higher
only where the instrument panel needs the room below it."""
BANNER_HEIGHT = 46
"""[px]"""
LIMIT_RADIUS = 36
"""The speed limit sign [px]."""
MIRROR_SIZE = (300, 76)
"""The first-person rear-view mirror [px]."""
HORIZON_SHARE = 0.42
"""The first-person horizon lies this far down the screen [-]."""
ABOVE_HORIZON = 80
"""The first-person road ahead reaches this far above the horizon (lights, signs) [px]."""


@dataclass(frozen=True)
class HudLayout:
    """The rectangles of one screen's HUD [px]."""

    clock: pygame.Rect
    next_turn: pygame.Rect
    limit: pygame.Rect
    messages: pygame.Rect
    """The area the instructor's messages are stacked in, top down."""
    banner: pygame.Rect
    panel: pygame.Rect
    mirror: pygame.Rect | None
    """The rear-view mirror (first-person only)."""
    road_ahead: pygame.Rect
    """What the HUD keeps clear: the road in front of the car."""

    def boxes(self) -> list[pygame.Rect]:
        """Every rectangle the HUD draws in (messages and banner at their largest)."""
        drawn = [self.clock, self.next_turn, self.limit, self.messages, self.banner, self.panel]
        return drawn + ([self.mirror] if self.mirror is not None else [])


def car_anchor(size: tuple[int, int]) -> tuple[int, int]:
    """Where the chase camera puts the car: centred, in the lower third, above the
    instrument panel [px]."""
    width, height = size
    return width // 2, min(round(height * CAR_SHARE), height - PANEL_SIZE[1] - MARGIN)


def horizon(size: tuple[int, int]) -> int:
    """The first-person horizon's height on screen [px]."""
    return round(size[1] * HORIZON_SHARE)


def hud_layout(size: tuple[int, int], camera: str) -> HudLayout:
    """The layout for a screen of `size` [px] seen through the camera named `camera`
    ('chase', 'first-person' or 'map')."""
    width, height = size
    column = round(width * COLUMN_SHARE)
    inner = column - 2 * MARGIN
    panel = pygame.Rect(MARGIN, height - MARGIN - PANEL_SIZE[1], *PANEL_SIZE)
    clock = pygame.Rect(MARGIN, MARGIN, inner, 62)
    next_turn = pygame.Rect(MARGIN, clock.bottom + MARGIN, inner, 64)
    limit = pygame.Rect(
        width - MARGIN - 2 * LIMIT_RADIUS, MARGIN, 2 * LIMIT_RADIUS, 2 * LIMIT_RADIUS
    )
    messages = pygame.Rect(width - column + MARGIN, limit.bottom + MARGIN, inner, 3 * 34)
    if camera == "first-person":
        mirror = pygame.Rect(0, MARGIN // 2, *MIRROR_SIZE)
        mirror.centerx = width // 2
        banner = pygame.Rect(column, mirror.bottom + MARGIN, width - 2 * column, BANNER_HEIGHT)
        top = horizon(size) - ABOVE_HORIZON
        road = pygame.Rect(column, top, width - 2 * column, panel.top - top)
        return HudLayout(clock, next_turn, limit, messages, banner, panel, mirror, road)
    banner = pygame.Rect(
        panel.right + MARGIN,
        height - MARGIN - BANNER_HEIGHT,
        width - panel.right - 2 * MARGIN,
        BANNER_HEIGHT,
    )
    road = pygame.Rect(column, 0, width - 2 * column, car_anchor(size)[1])
    return HudLayout(clock, next_turn, limit, messages, banner, panel, None, road)
