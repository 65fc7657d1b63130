"""`ViewFrame`: everything one picture of the view shows, as plain data."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from citydrive.viewer.hud_state import Banner
from citydrive.viewer.next_turn import NextTurn
from citydrive.viewer.screen_cards import EndCard, StartCard


@dataclass(frozen=True)
class ViewFrame:
    """One frame: the car, the world around it and what the HUD says."""

    t: float
    """Lesson time [s]."""
    ego: Any
    """The learner's `VehicleState`."""
    snapshot: Any = None
    """The tick's `WorldSnapshot` (None before the first tick)."""
    controls: Any = None
    """The tick's `Controls`."""
    banner: Banner | None = None
    messages: tuple[tuple[str, float], ...] = ()
    """Instructor messages: (text, opacity [0, 1])."""
    next_turn: NextTurn | None = None
    paused_by: tuple[str, ...] = ()
    """Who holds the lesson; empty while it runs."""
    title: str = ""
    """The lesson's name."""
    ended: EndCard | None = None
    """The end screen, once the lesson has ended."""
    start: StartCard | None = None
    """The start screen, while the lesson waits to start."""
    help: tuple[tuple[str, str], ...] = ()
    """The controls help (F1, and on the pause screen): (what, how) lines; () hides it."""
    speed_limit: float | None = None
    """The limit of the road the car is on (`RoadLimit`) [m/s]."""
    street: str = ""
    """The name of the street the car is on ('' where the network has none)."""
    along: float | None = None
    """The car's front bumper along the lesson route [m]; None without a route."""
