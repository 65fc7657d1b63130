"""`ViewerListener`: the view as a lesson listener. Each tick it takes pygame's events (for the
window and for the input sources), updates the HUD's memory, draws the frame and, at a
violation, saves a picture of it; while a paced lesson waits for its next tick it draws
in-between frames (about 60 a second). A violation's picture shows the moment of its worst
measure (from the frames of the last `PICTURE_MEMORY` seconds) with its own banner; faults
still open when the lesson ends are pictured then. It reads snapshots only; it never talks
to SUMO."""

from __future__ import annotations

import gc
from collections import deque
from collections.abc import Iterable
from dataclasses import replace
from pathlib import Path
from typing import Any

import pygame

from citydrive.rules import verdict_title
from citydrive.viewer.camera import DEFAULT_ZOOM
from citydrive.viewer.cameras import check_camera, next_camera
from citydrive.viewer.frame import ViewFrame
from citydrive.viewer.hud_state import Banner, BannerTracker, MessageTracker
from citydrive.viewer.motion import frame_ahead
from citydrive.viewer.next_turn import RouteGuide
from citydrive.viewer.pictures import PictureTaker
from citydrive.viewer.road_limit import RoadLimit
from citydrive.viewer.scene import SceneRenderer
from citydrive.viewer.window import DEFAULT_SIZE, Window

USER_PARTY = "user"
"""Who holds the lesson after P (the pause button of a device holds it as the same party)."""
WINDOW_CLOSED = "window closed"
"""The end reason after the window is closed or Esc is pressed."""
PICTURE_MEMORY = 120.0
"""Frames are kept this long for the pictures of their worst moments [s]."""
ZOOM_IN_KEYS = (pygame.K_PLUS, pygame.K_EQUALS, pygame.K_KP_PLUS)
ZOOM_OUT_KEYS = (pygame.K_MINUS, pygame.K_KP_MINUS)
CAMERA_KEY = pygame.K_v
"""Switches to the next camera (`cameras.next_camera`)."""


def _verdict_line(outcome) -> str:
    """The verdict as the end screen says it ('Incomplete, not assessed' for a lesson that
    did not reach its route's end); '' if the lesson ended before it was judged."""
    verdict = getattr(outcome, "verdict", None)
    return "" if verdict is None else verdict_title(verdict.to_dict()).capitalize()


class ViewerListener:
    """Shows a lesson in a window, or offscreen for its pictures only.

    Args:
        out_dir: the lesson's folder; violation pictures go to its `pictures/`. None: none.
        window: the window to draw in; None draws offscreen, and only for pictures.
        consumers: input sources given every pygame event (`handle_event`), e.g. the
            keyboard or joystick source driving the lesson.
        size: offscreen picture size [px] (a window has its own).
        zoom: the map camera's starting zoom [px/m].
        camera: the camera the window starts with (`cameras.CAMERA_NAMES`); pictures of
            faults are always taken with the map camera.
    """

    def __init__(
        self,
        out_dir: Path | None = None,
        window: Window | None = None,
        consumers: Iterable[Any] = (),
        size: tuple[int, int] = DEFAULT_SIZE,
        zoom: float = DEFAULT_ZOOM,
        camera: str = "map",
    ):
        self.window = window
        self.camera_name = check_camera(camera)
        self.consumers = list(consumers)
        self.pictures = PictureTaker(out_dir) if out_dir is not None else None
        self.banner = BannerTracker()
        self.messages = MessageTracker()
        self._size, self._zoom = size, zoom
        self._offscreen: pygame.Surface | None = None
        self.renderer: SceneRenderer | None = None
        self.camera = None
        self._cameras: dict[str, Any] = {}
        self.picture_camera = None
        """The map camera the pictures of faults are drawn with."""
        self.guide: RouteGuide | None = None
        self.limit: RoadLimit | None = None
        self.control = None
        self.title = ""
        self.frame: ViewFrame | None = None
        """The frame of the last tick."""
        self.frames_between = 0
        """In-between frames drawn (see `lesson_between`)."""
        self._recent: deque[ViewFrame] = deque()
        """The frames of the last `PICTURE_MEMORY` seconds, oldest first."""

    @property
    def picture_surface(self) -> pygame.Surface:
        """Where pictures of faults are drawn: offscreen, at the picture size."""
        if self._offscreen is None:
            self._offscreen = pygame.Surface(self._size)
        return self._offscreen

    @property
    def surface(self) -> pygame.Surface:
        """Where frames are drawn."""
        if self.window is not None:
            return self.window.surface
        return self.picture_surface

    # --- LessonListener ----------------------------------------------------------------

    def lesson_started(self, info) -> None:
        """Build the renderer for the lesson's network and car."""
        self.renderer = SceneRenderer.for_lesson(info)
        self._cameras = {}
        self.camera = self._camera(self.camera_name)
        self.picture_camera = self.renderer.camera(self._size, self._zoom)
        path = self.renderer.route_path
        self.guide = RouteGuide(info.geometry, path, info.car) if path is not None else None
        self.limit = RoadLimit(info.geometry)
        self.control = info.control
        spec = info.spec
        self.title = spec.get("name") if isinstance(spec, dict) else getattr(spec, "name", "")
        self.title = self.title or ""
        self.handle_events()

    def _camera(self, name: str):
        """The camera named `name`, made once per lesson (each keeps its own smoothing)."""
        camera = self._cameras.get(name)
        if camera is None:
            camera = self._cameras[name] = self.renderer.camera(
                self.surface.get_size(), self._zoom, name
            )
        return camera

    def switch_camera(self, name: str | None = None) -> None:
        """Show the view through camera `name` (the next one if None)."""
        self.camera_name = check_camera(name or next_camera(self.camera_name))
        if self.renderer is not None:
            self.camera = self._camera(self.camera_name)

    def lesson_tick(self, tick) -> None:
        """Take the events, then draw the tick (and picture its violations)."""
        if self.window is not None and self.frame is None:
            # the network, the city and the view are built: keep the collector from rescanning
            # them (a full collection over a large network stalls a frame by tens of ms)
            gc.collect()
            gc.freeze()
        self.handle_events()
        self.banner.update(tick.t, tick.warnings)
        self.messages.update(tick.t, tick.messages)
        guide = self.guide
        self.frame = ViewFrame(
            t=tick.t,
            ego=tick.state,
            snapshot=tick.snapshot,
            controls=tick.controls,
            banner=self.banner.banner(tick.t),
            messages=tuple(self.messages.lines(tick.t)),
            next_turn=guide.update(tick.state) if guide else None,
            title=self.title,
            speed_limit=self.limit.update(tick.snapshot),
            street=guide.street(tick.snapshot.edge_id) if guide else "",
            along=guide.along if guide else None,
        )
        if self.pictures is not None:
            self._remember(self.frame)
            self._picture(tick.violations)
        if self.window is None:
            return
        self.draw(self.frame)
        self.present()

    def _remember(self, frame: ViewFrame) -> None:
        self._recent.append(frame)
        while self._recent and self._recent[0].t < frame.t - PICTURE_MEMORY:
            self._recent.popleft()

    def _picture(self, violations: Iterable[Any]) -> None:
        """Save a picture of each violation at the moment of its worst measure (its start
        for a fault of one moment), with its banner, full strength."""
        for violation in violations:
            worst = violation.context.get("t_worst", violation.t_start)
            frame = min(self._recent, key=lambda f, w=worst: abs(f.t - w), default=self.frame)
            if frame is None:
                continue
            banner = Banner(violation.message, violation.severity, violation.rule, 1.0)
            picture = replace(frame, banner=banner, ended=None, paused_by=())
            self.renderer.draw(self.picture_surface, picture, self.picture_camera)
            self.pictures.save(self.picture_surface, frame.t, violation)

    def lesson_between(self, since: float) -> None:
        """Take the events and draw the last tick carried forward by `since` [s] of
        simulated time since it was drawn (a window only: pictures are of ticks)."""
        self.handle_events()
        if self.window is None or self.frame is None:
            return
        self.draw(frame_ahead(self.frame, since))
        self.present()
        self.frames_between += 1

    def lesson_paused(self, t: float, paused_by: tuple[str, ...]) -> None:
        """Take the events and show the pause screen."""
        self.handle_events()
        if self.window is not None and self.frame is not None:
            self.draw(replace(self.frame, paused_by=paused_by))
            self.present()

    def lesson_ended(self, outcome) -> None:
        """Picture the faults still open at the end, then show why the lesson ended."""
        if self.pictures is not None:
            self._picture(getattr(outcome, "open_at_end", ()))
        if self.window is not None:
            gc.unfreeze()
        if self.window is not None and self.frame is not None:
            ended = outcome.reason + "\n" + _verdict_line(outcome)
            self.draw(replace(self.frame, ended=ended.strip(), paused_by=()))
            self.present()

    # --- drawing and events ------------------------------------------------------------

    def draw(self, frame: ViewFrame) -> None:
        """Draw `frame` onto the surface."""
        self.renderer.draw(self.surface, frame, self.camera)

    def save_screenshot(self, path: Path) -> None:
        """Save what the surface shows now as an image (PNG by the file name)."""
        pygame.image.save(self.surface, str(path))

    def present(self) -> None:
        """Show the surface in the window, if there is one."""
        if self.window is not None:
            self.window.present()

    def handle_events(self) -> None:
        """Take pygame's pending events once: every consumer sees each, then the window."""
        if self.window is None:
            return
        for event in pygame.event.get():
            for consumer in self.consumers:
                consumer.handle_event(event)
            self._window_event(event)

    def _window_event(self, event) -> None:
        if event.type == pygame.QUIT:
            self._end()
        elif event.type in (pygame.VIDEORESIZE, pygame.WINDOWSIZECHANGED):
            self.window.resized()
        elif event.type == pygame.MOUSEWHEEL and self.camera is not None:
            (self.camera.zoom_in if event.y > 0 else self.camera.zoom_out)()
        elif event.type == pygame.KEYDOWN:
            if event.key == pygame.K_ESCAPE:
                self._end()
            elif event.key == pygame.K_p:
                self.toggle_pause()
            elif event.key == CAMERA_KEY:
                self.switch_camera()
            elif event.key in ZOOM_IN_KEYS and self.camera is not None:
                self.camera.zoom_in()
            elif event.key in ZOOM_OUT_KEYS and self.camera is not None:
                self.camera.zoom_out()

    def toggle_pause(self) -> None:
        """Pause the lesson, or go on if it is paused by the user."""
        if self.control is None:
            return
        if USER_PARTY in self.control.paused_by:
            self.control.resume(USER_PARTY)
        else:
            self.control.pause(USER_PARTY)

    def _end(self) -> None:
        if self.control is not None:
            self.control.end(WINDOW_CLOSED)
