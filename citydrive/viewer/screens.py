"""Screens over the view: the start screen (the lesson, the car, the controls and a live
wheel and pedal check), the pause screen, the end screen (why it ended, the verdict and
where the report is) and the controls help of F1."""

from __future__ import annotations

import pygame

from citydrive.viewer import palette
from citydrive.viewer.frame import ViewFrame
from citydrive.viewer.screen_cards import EndCard, StartCard
from citydrive.viewer.text import TextCache

PAUSE_TEXT = {
    "user": "Paused - press P (or the pause button) to go on",
    "wheel": "The wheel is unplugged - plug it back in to go on",
    "start": "Waiting for the candidate to start the lesson",
}
"""What the pause screen says for each party holding the lesson."""
START_PROMPT = "Press Enter (or a button on the wheel) to start"
END_PROMPT = "Press Enter or Esc to close"
CARD_WIDTH = 960
"""The widest a screen's card gets [px]."""
LINE = 24
"""Line height of the help and the axis check [px]."""
BAR_WIDTH = 200
"""An axis's bar in the check [px]."""
VERDICT_COLOURS = {True: (40, 200, 90), False: (225, 50, 50), None: (240, 190, 40)}
"""The verdict's colour: passed, failed, not assessed."""


class Screens:
    """Draws the screen a `ViewFrame` asks for (start, paused, ended, help), if any."""

    def __init__(self, text: TextCache):
        self.text = text
        self._shade: pygame.Surface | None = None

    def draw(self, surface: pygame.Surface, frame: ViewFrame) -> None:
        """Shade the view and draw the frame's screen over it."""
        if frame.ended is not None:
            self.shade(surface)
            self._end(surface, frame.ended)
        elif frame.start is not None:
            self.shade(surface)
            self._start(surface, frame.start)
        elif frame.paused_by:
            self.shade(surface)
            self._pause(surface, frame)
        elif frame.help:
            self._help_card(surface, frame.help)

    def shade(self, surface: pygame.Surface) -> None:
        """Darken the whole view."""
        if self._shade is None or self._shade.get_size() != surface.get_size():
            self._shade = pygame.Surface(surface.get_size(), pygame.SRCALPHA)
            self._shade.fill(palette.PAUSE_SHADE)
        surface.blit(self._shade, (0, 0))

    # --- the screens -------------------------------------------------------------------

    def _card(self, surface: pygame.Surface, height: int) -> pygame.Rect:
        width = min(CARD_WIDTH, surface.get_width() - 24)
        card = pygame.Rect(0, 0, width, min(height, surface.get_height() - 24))
        card.center = (surface.get_width() // 2, surface.get_height() // 2)
        pygame.draw.rect(surface, palette.HUD_PANEL, card, border_radius=12)
        return card

    def _start(self, surface: pygame.Surface, start: StartCard) -> None:
        rows = max(len(start.controls), 2 * len(start.axes) + 1)
        card = self._card(surface, 150 + LINE * rows + 60)
        y = self._line(surface, start.lesson, 40, palette.HUD_TEXT, card, card.top + 18, True)
        facts = f"{start.car}  -  {start.gearbox} gearbox"
        if start.driver:
            facts += f"  -  driving with {start.driver}"
        y = self._line(surface, facts, 24, palette.HUD_DIM, card, y + 6)
        half = card.width // 2
        self._controls(surface, start.controls, pygame.Rect(card.left + 24, y + 20, half - 36, 0))
        self._axes(surface, start.axes, pygame.Rect(card.left + half + 12, y + 20, half - 36, 0))
        prompt = PAUSE_TEXT["start"] if start.waiting else START_PROMPT
        self._line(surface, prompt, 30, palette.HUD_ACCENT, card, card.bottom - 44, True)

    def _pause(self, surface: pygame.Surface, frame: ViewFrame) -> None:
        lines = [PAUSE_TEXT.get(who, f"Paused by {who}") for who in frame.paused_by]
        card = self._card(surface, 110 + 44 * len(lines) + LINE * len(frame.help))
        y = self._line(surface, "Paused", 44, palette.HUD_TEXT, card, card.top + 18, True)
        for text in lines:
            y = self._line(surface, text, 28, palette.HUD_TEXT, card, y + 10)
        inner = pygame.Rect(card.left + card.width // 4, y + 18, card.width // 2, 0)
        self._controls(surface, frame.help, inner)

    def _end(self, surface: pygame.Surface, end: EndCard) -> None:
        card = self._card(surface, 330)
        y = self._line(surface, "Lesson over", 44, palette.HUD_TEXT, card, card.top + 20, True)
        y = self._line(surface, end.reason, 26, palette.HUD_DIM, card, y + 8)
        if end.verdict:
            colour = VERDICT_COLOURS[end.passed]
            y = self._line(surface, end.verdict, 56, colour, card, y + 18, True)
            y = self._line(surface, end.why, 24, palette.HUD_TEXT, card, y + 6)
        if end.report:
            text = f"Report and lesson files: {end.report}"
            y = self._line(surface, text, 22, palette.HUD_DIM, card, y + 18)
        self._line(surface, END_PROMPT, 26, palette.HUD_ACCENT, card, card.bottom - 40, True)

    def _help_card(self, surface: pygame.Surface, lines: tuple[tuple[str, str], ...]) -> None:
        card = self._card(surface, 70 + LINE * len(lines))
        y = self._line(surface, "Controls (F1 to close)", 30, palette.HUD_TEXT, card, card.top + 14)
        inner = pygame.Rect(card.left + card.width // 4, y + 10, card.width // 2, 0)
        self._controls(surface, lines, inner)

    # --- parts -------------------------------------------------------------------------

    def _line(self, surface, text, size, colour, card, y, bold=False) -> int:
        """`text` centred in `card` at `y`, shortened to fit; the y below it [px]."""
        line = self.text.render(text, size, colour, bold)
        if line.get_width() > card.width - 32:
            keep = max(4, int(len(text) * (card.width - 32) / line.get_width()) - 2)
            line = self.text.render(text[:keep] + "…", size, colour, bold)
        surface.blit(line, line.get_rect(midtop=(card.centerx, y)))
        return y + line.get_height()

    def _controls(self, surface, lines, area: pygame.Rect) -> None:
        """Two columns: what (dim), how (bright)."""
        y = area.top
        for what, how in lines:
            name = self.text.render(what, 20, palette.HUD_DIM)
            keys = self.text.render(how, 20, palette.HUD_TEXT, True)
            surface.blit(name, (area.left, y))
            surface.blit(keys, (area.left + area.width // 2, y))
            y += LINE

    def _axes(self, surface, axes, area: pygame.Rect) -> None:
        """The wheel and pedal check: a bar per axis, the pedal's travel or the reading, and
        a warning line under an axis at full travel at rest."""
        if not axes:
            line = self.text.render("no wheel or pedals: the keyboard drives", 20, palette.HUD_DIM)
            surface.blit(line, (area.left, area.top))
            return
        y = area.top
        for row in axes:
            label = f"{row.name or 'axis'} ({row.axis})"
            surface.blit(self.text.render(label, 20, palette.HUD_TEXT), (area.left, y))
            bar = pygame.Rect(area.right - BAR_WIDTH, y + 2, BAR_WIDTH, LINE - 8)
            pygame.draw.rect(surface, (45, 48, 56), bar)
            colour = palette.INDICATOR_ON if row.moved else palette.HUD_ACCENT
            if row.travel is not None:
                fill = bar.copy()
                fill.width = round(BAR_WIDTH * row.travel)
                pygame.draw.rect(surface, colour, fill)
            else:
                x = bar.left + round((row.reading + 1.0) / 2.0 * (BAR_WIDTH - 4))
                pygame.draw.rect(surface, colour, (x, bar.top, 4, bar.height))
            y += LINE
            if row.warning:
                warning = self.text.render(row.warning, 18, palette.SEVERITY_COLOURS["serious"])
                surface.blit(warning, (area.left, y))
            y += LINE
