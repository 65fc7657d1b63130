"""Pictures of the junction signs (stop, give way, crossroads, priority road, traffic signals
ahead), drawn once per size and kept: the map and chase cameras blit them beside the road,
the first-person camera stands them on posts."""

from __future__ import annotations

import math

import pygame

from citydrive.viewer.palette import SIGNAL_COLOURS
from citydrive.viewer.text import TextCache

RED = (200, 20, 30)
WHITE = (245, 245, 245)
YELLOW = (250, 200, 0)
INK = (20, 20, 20)
MIN_SIZE = 4
"""Smaller signs are not drawn [px]."""
MAX_SIZE = 160
"""[px]"""
SIGNALS_LAMPS = (("red", 0.46), ("amber", 0.58), ("green", 0.7))
"""The traffic-signals sign's lamps, top down: colour and height as a share of the sign [-]."""


class SignIcons:
    """Sign pictures by kind and size (a square of `size` px, transparent around)."""

    def __init__(self, text: TextCache):
        self.text = text
        self._icons: dict[tuple[str, int], pygame.Surface] = {}

    def icon(self, kind: str, size: int) -> pygame.Surface:
        """The picture of a `kind` sign `size` [px] across."""
        size = min(max(int(size), MIN_SIZE), MAX_SIZE)
        key = (kind, size)
        icon = self._icons.get(key)
        if icon is None:
            icon = self._icons[key] = self._draw(kind, size)
        return icon

    def _draw(self, kind: str, size: int) -> pygame.Surface:
        icon = pygame.Surface((size, size), pygame.SRCALPHA)
        half = size / 2
        border = max(1, round(size * 0.1))
        if kind == "stop":
            octagon = [
                (half + half * math.cos(math.pi / 8 + k * math.pi / 4),
                 half + half * math.sin(math.pi / 8 + k * math.pi / 4))
                for k in range(8)
            ]  # fmt: skip
            pygame.draw.polygon(icon, WHITE, octagon)
            inner = [(half + 0.86 * (x - half), half + 0.86 * (y - half)) for x, y in octagon]
            pygame.draw.polygon(icon, RED, inner)
            if size >= 18:
                word = self.text.render("STOP", max(8, round(size * 0.42)), WHITE, True)
                icon.blit(word, word.get_rect(center=(half, half)))
        elif kind == "give_way":
            outer = [(0, size * 0.08), (size - 1, size * 0.08), (half, size - 1)]
            pygame.draw.polygon(icon, RED, outer)
            inner = _shrunk(outer, 1.0 - 4.0 * border / size)
            pygame.draw.polygon(icon, WHITE, inner)
        elif kind in ("crossroads", "signals"):  # a warning triangle
            outer = [(half, 0), (size - 1, size * 0.9), (0, size * 0.9)]
            pygame.draw.polygon(icon, RED, outer)
            pygame.draw.polygon(icon, WHITE, _shrunk(outer, 1.0 - 4.0 * border / size))
            if kind == "signals":
                _lamps(icon, size)
            else:
                cx, cy, arm = half, size * 0.6, size * 0.16
                width = max(1, border)
                pygame.draw.line(icon, INK, (cx - arm, cy - arm), (cx + arm, cy + arm), width)
                pygame.draw.line(icon, INK, (cx - arm, cy + arm), (cx + arm, cy - arm), width)
        else:  # priority road: a yellow diamond on white
            diamond = [(half, 0), (size - 1, half), (half, size - 1), (0, half)]
            pygame.draw.polygon(icon, WHITE, diamond)
            pygame.draw.polygon(icon, INK, diamond, 1)
            pygame.draw.polygon(icon, YELLOW, _shrunk(diamond, 0.62))
        return icon


def _lamps(icon: pygame.Surface, size: int) -> None:
    """A traffic light's housing with its three lamps lit, inside the warning triangle."""
    radius = max(1, round(size * 0.05))
    housing = pygame.Rect(0, 0, 2 * radius + max(2, round(size * 0.05)), round(size * 0.36))
    housing.center = (round(size / 2), round(size * 0.58))
    pygame.draw.rect(icon, INK, housing)
    for colour, height in SIGNALS_LAMPS:
        centre = (round(size / 2), round(size * height))
        pygame.draw.circle(icon, SIGNAL_COLOURS[colour], centre, radius)


def _shrunk(points, factor: float) -> list[tuple[float, float]]:
    """`points` scaled by `factor` about their centroid."""
    cx = sum(p[0] for p in points) / len(points)
    cy = sum(p[1] for p in points) / len(points)
    return [(cx + factor * (x - cx), cy + factor * (y - cy)) for x, y in points]
