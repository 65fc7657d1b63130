"""`Hud`: the instruments and messages over the map: speed, rev counter, gear, pedals,
indicators, the speed limit sign, the lesson clock, the next turn, instructor messages, the
warning banner, and the pause screen."""

from __future__ import annotations

import math

import pygame

from citydrive.units import to_kmh
from citydrive.viewer import palette
from citydrive.viewer.frame import ViewFrame
from citydrive.viewer.text import TextCache

DIAL_RADIUS = 66
"""Rev counter [px]."""
DIAL_SWEEP = (225.0, -45.0)
"""Needle angle at 0 rpm and at the dial's top [deg, CCW from the screen's right]."""
BLINK_PERIOD = 0.8
"""Indicator lamp period [s]."""
PAUSE_TEXT = {
    "user": "Paused - press P (or the pause button) to go on",
    "wheel": "The wheel is unplugged - plug it back in to go on",
}
"""What the pause screen says for each party holding the lesson."""


def banner_rect(size: tuple[int, int]) -> pygame.Rect:
    """Where the warning banner goes on a screen of `size` [px]."""
    width, _ = size
    return pygame.Rect(round(width * 0.15), 64, round(width * 0.7), 46)


def panel_rect(size: tuple[int, int]) -> pygame.Rect:
    """The instrument panel, bottom left [px]."""
    return pygame.Rect(12, size[1] - 170, 400, 158)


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
        self._shade: pygame.Surface | None = None

    def draw(self, surface: pygame.Surface, frame: ViewFrame) -> None:
        """Draw every part of the HUD onto `surface`."""
        size = surface.get_size()
        self._panel(surface, frame, panel_rect(size))
        self._clock(surface, frame)
        if frame.snapshot is not None and frame.snapshot.speed_limit:
            self._limit_sign(surface, to_kmh(frame.snapshot.speed_limit), (size[0] - 52, 52))
        if frame.next_turn is not None:
            self._next_turn(surface, frame.next_turn.text, frame.next_turn.action)
        self._messages(surface, frame.messages)
        if frame.banner is not None:
            self._banner(surface, frame.banner)
        if frame.paused_by or frame.ended:
            self._pause_screen(surface, frame)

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
        surface.blit(rpm_text, rpm_text.get_rect(center=(centre[0], centre[1] - 22)))
        x = rect.left + 2 * DIAL_RADIUS + 36
        speed = self.text.render(f"{to_kmh(abs(ego.speed)):3.0f}", 64, palette.HUD_TEXT, True)
        surface.blit(speed, speed.get_rect(topright=(x + 86, rect.top + 30)))
        unit = self.text.render("km/h", 22, palette.HUD_DIM)
        surface.blit(unit, (x + 90, rect.top + 62))
        gear = self.text.render(gear_text(ego.gear), 48, palette.HUD_ACCENT, True)
        surface.blit(gear, gear.get_rect(center=(x + 40, rect.top + 120)))
        label = self.text.render("gear", 16, palette.HUD_DIM)
        surface.blit(label, label.get_rect(center=(x + 40, rect.top + 146)))
        self._indicators(surface, frame, x, rect.top + 14)
        self._pedals(surface, frame, rect.right - 70, rect.top + 90)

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
            number = self.text.render(str(thousand), 16, palette.HUD_TEXT)
            face.blit(number, number.get_rect(center=_polar(centre, 24, angle)))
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

    def _clock(self, surface: pygame.Surface, frame: ViewFrame) -> None:
        minutes, seconds = divmod(int(frame.t), 60)
        clock = self.text.render(f"{minutes:02d}:{seconds:02d}", 40, palette.HUD_TEXT, True)
        title = self.text.render(frame.title, 18, palette.HUD_DIM) if frame.title else None
        width = max(clock.get_width(), title.get_width() if title else 0, 96)
        box = pygame.Rect(12, 12, width + 24, 60 if title else 50)
        pygame.draw.rect(surface, palette.HUD_PANEL, box, border_radius=8)
        surface.blit(clock, (24, 18))
        if title is not None:
            surface.blit(title, (24, 50))

    def _limit_sign(
        self, surface: pygame.Surface, limit_kmh: float, centre: tuple[int, int]
    ) -> None:
        pygame.draw.circle(surface, palette.LIMIT_RING, centre, 36)
        pygame.draw.circle(surface, palette.LIMIT_FACE, centre, 28)
        number = self.text.render(f"{round(limit_kmh / 5) * 5:d}", 34, palette.LIMIT_TEXT, True)
        surface.blit(number, number.get_rect(center=centre))

    # --- messages ----------------------------------------------------------------------

    def _next_turn(self, surface: pygame.Surface, text: str, action: str) -> None:
        line = self.text.render(text, 28, palette.HUD_TEXT, True)
        width = line.get_width() + 64
        box = pygame.Rect(0, 12, width, 42)
        box.centerx = surface.get_width() // 2
        pygame.draw.rect(surface, palette.HUD_PANEL, box, border_radius=8)
        surface.blit(line, (box.left + 52, box.top + 10))
        _turn_arrow(surface, action, (box.left + 26, box.centery))

    def _messages(self, surface: pygame.Surface, lines: tuple[tuple[str, float], ...]) -> None:
        width, height = surface.get_size()
        y = height - 60 - 34 * len(lines)
        for text, alpha in lines:
            line = self.text.render(text, 26, palette.HUD_TEXT)
            box = pygame.Surface((line.get_width() + 24, 30), pygame.SRCALPHA)
            box.fill((*palette.HUD_PANEL, 210))
            box.blit(line, (12, 5))
            box.set_alpha(round(255 * alpha))
            left = max((width - box.get_width()) // 2, panel_rect((width, height)).right + 12)
            surface.blit(box, (left, y))
            y += 34

    def _banner(self, surface: pygame.Surface, banner) -> None:
        rect = banner_rect(surface.get_size())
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

    def _pause_screen(self, surface: pygame.Surface, frame: ViewFrame) -> None:
        if self._shade is None or self._shade.get_size() != surface.get_size():
            self._shade = pygame.Surface(surface.get_size(), pygame.SRCALPHA)
            self._shade.fill(palette.PAUSE_SHADE)
        surface.blit(self._shade, (0, 0))
        if frame.ended:
            first, *more = frame.ended.split("\n")
            lines = [f"Lesson over: {first}", *more]
        else:
            lines = [PAUSE_TEXT.get(who, f"Paused by {who}") for who in frame.paused_by]
        y = surface.get_height() // 2 - 24 * len(lines)
        for text in lines:
            line = self.text.render(text, 34, palette.HUD_TEXT, True)
            surface.blit(line, line.get_rect(midtop=(surface.get_width() // 2, y)))
            y += 48


def _polar(centre: tuple[int, int], inset: float, angle: float) -> tuple[float, float]:
    """The point `inset` [px] inside the dial's rim at `angle` [rad]."""
    radius = DIAL_RADIUS - inset
    return centre[0] + radius * math.cos(angle), centre[1] - radius * math.sin(angle)


def _fit(text: TextCache, line: str, size: int, colour, width: int) -> pygame.Surface:
    """`line` rendered, shortened with an ellipsis to fit `width` [px]."""
    rendered = text.render(line, size, colour)
    while rendered.get_width() > width and len(line) > 4:
        line = line[: max(4, int(len(line) * width / rendered.get_width()) - 2)].rstrip() + "…"
        rendered = text.render(line, size, colour)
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
