"""`Hud`: the instruments and messages over the view: speed, rev counter, gear, pedals,
indicators, the road's speed limit sign, the lesson clock, the next turn, the street, the
instructor's messages and the warning banner, each in its place of the `HudLayout` (never
over the road ahead)."""

from __future__ import annotations

import math

import pygame

from citydrive.units import to_kmh
from citydrive.viewer import palette
from citydrive.viewer.frame import ViewFrame
from citydrive.viewer.hud_layout import HudLayout
from citydrive.viewer.text import TextCache

DIAL_RADIUS = 54
"""Rev counter [px]."""
DIAL_SWEEP = (225.0, -45.0)
"""Needle angle at 0 rpm and at the dial's top [deg, CCW from the screen's right]."""
BLINK_PERIOD = 0.8
"""Indicator lamp period [s]."""


def gear_text(gear: int) -> str:
    """'R', 'N' or the gear's number."""
    return "R" if gear < 0 else "N" if gear == 0 else str(gear)


class Hud:
    """Draws the HUD of a `ViewFrame`.

    Args:
        text: the text cache.
        redline_rpm: the engine's rev limit [rpm] (the dial's red band).
    """

    def __init__(self, text: TextCache, redline_rpm: float):
        self.text = text
        self.redline_rpm = redline_rpm
        self.dial_max_rpm = math.ceil((redline_rpm + 500.0) / 1000.0) * 1000.0
        self._dial = self._dial_face()

    def draw(self, surface: pygame.Surface, frame: ViewFrame, layout: HudLayout) -> None:
        """Draw every part of the HUD onto `surface`, where `layout` puts it."""
        self._panel(surface, frame, layout.panel)
        self._clock(surface, frame, layout.clock)
        if frame.speed_limit:
            self._limit_sign(surface, to_kmh(frame.speed_limit), layout.limit.center)
        if frame.next_turn is not None:
            self._next_turn(surface, frame.next_turn, layout.next_turn)
        if frame.street:
            self._street(surface, frame.street, layout)
        self._messages(surface, frame.messages, layout.messages)
        if frame.banner is not None:
            self._banner(surface, frame.banner, layout.banner)

    # --- instruments -------------------------------------------------------------------

    def _panel(self, surface: pygame.Surface, frame: ViewFrame, rect: pygame.Rect) -> None:
        pygame.draw.rect(surface, palette.HUD_PANEL, rect, border_radius=10)
        centre = (rect.left + 12 + DIAL_RADIUS, rect.top + 12 + DIAL_RADIUS)
        surface.blit(self._dial, (centre[0] - DIAL_RADIUS, centre[1] - DIAL_RADIUS))
        ego = frame.ego
        rpm = min(max(ego.engine_speed * 60.0 / (2 * math.pi), 0.0), self.dial_max_rpm)
        angle = math.radians(
            DIAL_SWEEP[0] + (DIAL_SWEEP[1] - DIAL_SWEEP[0]) * rpm / self.dial_max_rpm
        )
        pygame.draw.line(surface, palette.HUD_ACCENT, centre, _polar(centre, 10, angle), 3)
        pygame.draw.circle(surface, palette.HUD_TEXT, centre, 5)
        rpm_text = self.text.render(f"{rpm:4.0f}", 18, palette.HUD_DIM)
        surface.blit(rpm_text, rpm_text.get_rect(center=(centre[0], centre[1] + 24)))
        x = rect.left + 2 * DIAL_RADIUS + 36
        speed = self.text.render(f"{to_kmh(abs(ego.speed)):3.0f}", 64, palette.HUD_TEXT, True)
        surface.blit(speed, speed.get_rect(topright=(x + 86, rect.top + 24)))
        unit = self.text.render("km/h", 22, palette.HUD_DIM)
        surface.blit(unit, (x + 90, rect.top + 56))
        gear = self.text.render(gear_text(ego.gear), 48, palette.HUD_ACCENT, True)
        surface.blit(gear, gear.get_rect(center=(x + 40, rect.top + 96)))
        label = self.text.render("gear", 16, palette.HUD_DIM)
        surface.blit(label, label.get_rect(center=(x + 40, rect.top + 120)))
        self._indicators(surface, frame, x, rect.top + 8)
        self._pedals(surface, frame, rect.right - 70, rect.top + 86)

    def _dial_face(self) -> pygame.Surface:
        size = 2 * DIAL_RADIUS
        face = pygame.Surface((size, size), pygame.SRCALPHA)
        centre = (DIAL_RADIUS, DIAL_RADIUS)
        pygame.draw.circle(face, (32, 36, 44), centre, DIAL_RADIUS)
        pygame.draw.circle(face, palette.HUD_DIM, centre, DIAL_RADIUS, 2)
        start, end = DIAL_SWEEP
        red_from = start + (end - start) * self.redline_rpm / self.dial_max_rpm
        arc = pygame.Rect(6, 6, size - 12, size - 12)
        pygame.draw.arc(face, palette.REDLINE, arc, math.radians(end), math.radians(red_from), 6)
        for thousand in range(int(self.dial_max_rpm // 1000) + 1):
            angle = math.radians(start + (end - start) * thousand * 1000 / self.dial_max_rpm)
            pygame.draw.line(
                face, palette.HUD_TEXT, _polar(centre, 14, angle), _polar(centre, 4, angle), 2
            )
            number = self.text.render(str(thousand), 15, palette.HUD_TEXT)
            face.blit(number, number.get_rect(center=_polar(centre, 22, angle)))
        return face

    def _indicators(self, surface: pygame.Surface, frame: ViewFrame, x: int, y: int) -> None:
        indicator = frame.controls.indicator if frame.controls is not None else "off"
        lit = (frame.t % BLINK_PERIOD) < BLINK_PERIOD / 2
        for side, tip_x in (("left", x), ("right", x + 130)):
            on = lit and indicator in (side, "hazard")
            colour = palette.INDICATOR_ON if on else palette.INDICATOR_OFF
            sign = -1 if side == "left" else 1
            base = tip_x - sign * 16
            pygame.draw.polygon(surface, colour, [(tip_x, y + 8), (base, y), (base, y + 16)])

    def _pedals(self, surface: pygame.Surface, frame: ViewFrame, x: int, bottom: int) -> None:
        controls = frame.controls
        values = (
            (0.0, 0.0, 0.0)
            if controls is None
            else (controls.clutch, controls.brake, controls.throttle)
        )
        colours = ((120, 160, 255), (235, 60, 60), (60, 215, 90))
        for k, (value, colour) in enumerate(zip(values, colours, strict=True)):
            left = x + k * 20
            pygame.draw.rect(surface, (45, 48, 56), (left, bottom - 60, 12, 60))
            height = round(60 * value)
            pygame.draw.rect(surface, colour, (left, bottom - height, 12, height))
        label = self.text.render("C  B  T", 16, palette.HUD_DIM)
        surface.blit(label, (x - 1, bottom + 6))

    def _clock(self, surface: pygame.Surface, frame: ViewFrame, rect: pygame.Rect) -> None:
        minutes, seconds = divmod(int(frame.t), 60)
        clock = self.text.render(f"{minutes:02d}:{seconds:02d}", 40, palette.HUD_TEXT, True)
        title = _fit(self.text, frame.title, 18, palette.HUD_DIM, rect.width - 24)
        width = max(clock.get_width(), title.get_width() if frame.title else 0, 96)
        box = pygame.Rect(rect.left, rect.top, min(width + 24, rect.width), rect.height)
        if not frame.title:
            box.height = 50
        pygame.draw.rect(surface, palette.HUD_PANEL, box, border_radius=8)
        surface.blit(clock, (box.left + 12, box.top + 6))
        if frame.title:
            surface.blit(title, (box.left + 12, box.top + 38))

    def _limit_sign(
        self, surface: pygame.Surface, limit_kmh: float, centre: tuple[int, int]
    ) -> None:
        pygame.draw.circle(surface, palette.LIMIT_RING, centre, 36)
        pygame.draw.circle(surface, palette.LIMIT_FACE, centre, 28)
        number = self.text.render(f"{round(limit_kmh / 5) * 5:d}", 34, palette.LIMIT_TEXT, True)
        surface.blit(number, number.get_rect(center=centre))

    # --- messages ----------------------------------------------------------------------

    def _next_turn(self, surface: pygame.Surface, turn, rect: pygame.Rect) -> None:
        pygame.draw.rect(surface, palette.HUD_PANEL, rect, border_radius=8)
        line = _fit(self.text, turn.text, 28, palette.HUD_TEXT, rect.width - 64, bold=True)
        surface.blit(line, (rect.left + 52, rect.top + 10))
        if turn.street:
            onto = _fit(self.text, f"onto {turn.street}", 22, palette.HUD_DIM, rect.width - 64)
            surface.blit(onto, (rect.left + 52, rect.top + 38))
        _turn_arrow(surface, turn.action, (rect.left + 26, rect.centery))

    def _street(self, surface: pygame.Surface, street: str, layout: HudLayout) -> None:
        line = self.text.render(street, 24, palette.HUD_TEXT, True)
        box = line.get_rect().inflate(20, 8)
        if layout.mirror is None:  # below the car
            box.midbottom = (surface.get_width() // 2, layout.banner.top - 6)
        else:  # under the mirror and the banner, in the sky
            box.midtop = (surface.get_width() // 2, layout.banner.bottom + 6)
        pygame.draw.rect(surface, palette.HUD_PANEL, box, border_radius=6)
        surface.blit(line, line.get_rect(center=box.center))

    def _messages(
        self, surface: pygame.Surface, lines: tuple[tuple[str, float], ...], rect: pygame.Rect
    ) -> None:
        y = rect.top
        for text, alpha in lines[-(rect.height // 34) :]:
            line = _fit(self.text, text, 24, palette.HUD_TEXT, rect.width - 24)
            box = pygame.Surface((line.get_width() + 24, 30), pygame.SRCALPHA)
            box.fill((*palette.HUD_PANEL, 210))
            box.blit(line, (12, 6))
            box.set_alpha(round(255 * alpha))
            surface.blit(box, (rect.right - box.get_width(), y))
            y += 34

    def _banner(self, surface: pygame.Surface, banner, rect: pygame.Rect) -> None:
        colour = palette.SEVERITY_COLOURS.get(banner.severity, palette.SEVERITY_COLOURS["minor"])
        plate = pygame.Surface(rect.size)
        plate.fill(colour)
        ink = palette.SEVERITY_TEXT.get(banner.severity, (0, 0, 0))
        label = self.text.render(banner.severity.upper(), 18, ink, True)
        plate.blit(label, (16, (rect.height - label.get_height()) // 2))
        text = _fit(self.text, banner.text, 26, ink, rect.width - 150)
        plate.blit(text, text.get_rect(midleft=(130, rect.height // 2)))
        plate.set_alpha(round(255 * banner.alpha))
        surface.blit(plate, rect)


def _polar(centre: tuple[int, int], inset: float, angle: float) -> tuple[float, float]:
    """The point `inset` [px] inside the dial's rim at `angle` [rad]."""
    radius = DIAL_RADIUS - inset
    return centre[0] + radius * math.cos(angle), centre[1] - radius * math.sin(angle)


def _fit(
    text: TextCache, line: str, size: int, colour, width: int, bold: bool = False
) -> pygame.Surface:
    """`line` rendered, shortened with an ellipsis to fit `width` [px]."""
    rendered = text.render(line, size, colour, bold)
    while rendered.get_width() > width and len(line) > 4:
        line = line[: max(4, int(len(line) * width / rendered.get_width()) - 2)].rstrip() + "…"
        rendered = text.render(line, size, colour, bold)
    return rendered


def _turn_arrow(surface: pygame.Surface, action: str, centre: tuple[int, int]) -> None:
    """A small arrow for the turn (straight up for the end of the route)."""
    x, y = centre
    colour = palette.HUD_ACCENT
    if action == "end":
        pygame.draw.circle(surface, colour, centre, 9, 3)
        return
    sign = -1 if "left" in action else 1
    if action == "U-turn":
        hook = [(x + 6, y + 12), (x + 6, y - 6), (x - 6, y - 6), (x - 6, y + 6)]
        pygame.draw.lines(surface, colour, False, hook, 4)
        pygame.draw.polygon(surface, colour, [(x - 12, y + 4), (x, y + 4), (x - 6, y + 12)])
        return
    bend = 12 if "slight" not in action else 7
    stem = [(x - sign * 4, y + 12), (x - sign * 4, y - 2), (x + sign * (bend - 4), y - 2)]
    pygame.draw.lines(surface, colour, False, stem, 4)
    tip = x + sign * (bend + 4)
    head = [(tip, y - 2), (tip - sign * 8, y - 9), (tip - sign * 8, y + 5)]
    pygame.draw.polygon(surface, colour, head)
