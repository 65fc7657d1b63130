"""`ViewerListener`: the view as a lesson listener. Each tick it takes pygame's events (for the
window and for the input sources), updates the HUD's memory, draws the frame and, at a
violation, saves a picture of it; while a paced lesson waits for its next tick it draws
in-between frames (about 60 a second). A candidate's window holds the lesson on a start
screen (the controls and a live wheel and pedal check) until Enter, and keeps the end screen
(the verdict and where the report is) until a key or the close button. A violation's
picture shows the moment of its worst measure (from the frames of the last
`PICTURE_MEMORY` seconds) with its own banner; faults still open when the lesson ends are
pictured then. It reads snapshots only; it never talks to SUMO."""

from __future__ import annotations

import gc
import time
from collections import deque
from collections.abc import Iterable
from dataclasses import replace
from pathlib import Path
from typing import Any

import pygame

from citydrive.physics.types import VehicleState
from citydrive.viewer.camera import DEFAULT_ZOOM
from citydrive.viewer.cameras import check_camera, next_camera
from citydrive.viewer.frame import ViewFrame
from citydrive.viewer.hud_state import Banner, BannerTracker, MessageTracker
from citydrive.viewer.motion import frame_ahead
from citydrive.viewer.next_turn import RouteGuide
from citydrive.viewer.pictures import PictureTaker
from citydrive.viewer.road_limit import RoadLimit
from citydrive.viewer.scene import SceneRenderer
from citydrive.viewer.screen_cards import EndCard, outcome_card
from citydrive.viewer.start_screen import START_PARTY, StartScreen, controls_lines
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
HELP_KEY = pygame.K_F1
"""Shows and hides the controls help."""
GO_KEYS = (pygame.K_RETURN, pygame.K_KP_ENTER, pygame.K_SPACE)
"""Start the lesson from the start screen; close the end screen."""
DEVICE_EVENTS = (pygame.JOYDEVICEADDED, pygame.JOYDEVICEREMOVED)
"""The only events the input sources get while the start screen shows (a button pressed to
start must not also shift a gear)."""
SCREEN_POLL = 1 / 30
"""How often a waiting end screen is drawn and its events read [s]."""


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
        hold: a candidate's window: the start screen holds the lesson (as party
            `START_PARTY`) until Enter or a wheel button, and the end screen stays until a
            key or the close button. False: neither waits.
        watching: a view of a lesson driven elsewhere (the remote view): its start screen
            says it waits for the candidate, and it never holds the start itself.
    """

    def __init__(
        self,
        out_dir: Path | None = None,
        window: Window | None = None,
        consumers: Iterable[Any] = (),
        size: tuple[int, int] = DEFAULT_SIZE,
        zoom: float = DEFAULT_ZOOM,
        camera: str = "map",
        hold: bool = False,
        watching: bool = False,
    ):
        self.window = window
        self.hold, self.watching = hold, watching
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
        self.start: StartScreen | None = None
        self.starting = False
        """True while this view holds the lesson on its start screen."""
        self.show_help = False
        """True while F1's controls help shows."""
        self.help: tuple[tuple[str, str], ...] = ()
        self._start_pose = None
        self.ended: EndCard | None = None
        self.closed = False
        """True once the end screen was closed (a key, or the close button)."""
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
        self.start = StartScreen(info, self.consumers, waiting=self.watching)
        self.title = self.start.card().lesson
        self.help = () if self.watching else controls_lines(self.consumers)
        self.ended, self.closed, self.frame = None, False, None
        self._start_pose = path.pose_at(0.0) if path is not None else None
        if self.hold and not self.watching and self.window is not None and self.control:
            self.starting = True
            self.control.pause(START_PARTY)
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
        self.starting = False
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
            street=self._street_of(tick.snapshot),
            along=guide.along if guide else None,
            help=self.help if self.show_help else (),
        )
        if self.pictures is not None:
            self._remember(self.frame)
            self._picture(tick.violations)
        if self.window is None:
            return
        self.draw(self.frame)
        self.present()

    def _street_of(self, snapshot) -> str:
        """The street the car is on; inside a junction, the one it came from."""
        if self.guide is None:
            return ""
        street = self.guide.street(snapshot.edge_id)
        if not street and snapshot.in_junction and self.frame is not None:
            street = self.frame.street
        return street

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
        """Take the events and show the start screen (while the lesson waits to start) or
        the pause screen with the controls."""
        self.handle_events()
        if self.window is None:
            return
        if START_PARTY in paused_by or self.frame is None:
            self.draw(self.start_frame(paused_by))
        else:
            self.draw(replace(self.frame, paused_by=paused_by, help=self.help))
        self.present()

    def start_frame(self, paused_by: tuple[str, ...] = ()) -> ViewFrame:
        """The start screen over the car's start on the route, the wheel read afresh; the
        pause screen there when the lesson is held by others too."""
        pose = self._start_pose
        ego = (
            VehicleState()
            if pose is None
            else VehicleState(x=pose.x, y=pose.y, heading=pose.heading)
        )
        start = self.start.card() if START_PARTY in paused_by or not paused_by else None
        others = tuple(who for who in paused_by if who != START_PARTY)
        return ViewFrame(0.0, ego, title=self.title, start=start, paused_by=others)

    def lesson_ended(self, outcome) -> None:
        """Picture the faults still open at the end, then show the end screen: why the
        lesson ended, its verdict and its folder; a holding window keeps it until a key or
        the close button."""
        if self.pictures is not None:
            self._picture(getattr(outcome, "open_at_end", ()))
        if self.window is None:
            return
        gc.unfreeze()
        self.starting = False
        self.ended = outcome_card(outcome)
        self.draw_end()
        while self.hold and not self.closed:
            time.sleep(SCREEN_POLL)
            self.handle_events()
            self.draw_end()

    def draw_end(self) -> None:
        """Draw the end screen over the last frame (or the start)."""
        base = self.frame if self.frame is not None else self.start_frame()
        self.draw(replace(base, ended=self.ended, start=None, paused_by=(), help=()))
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
        """Take pygame's pending events once: every consumer sees each (while the start
        screen shows, only devices coming and going), then the window."""
        if self.window is None:
            return
        for event in pygame.event.get():
            if not self.starting or event.type in DEVICE_EVENTS:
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
        elif event.type == pygame.JOYBUTTONDOWN and self.starting:
            self._go()
        elif event.type == pygame.KEYDOWN:
            self._key(event.key)

    def _key(self, key: int) -> None:
        if key == pygame.K_ESCAPE:
            self._end()
        elif key in GO_KEYS and (self.starting or self.ended is not None):
            self._go()
        elif key == pygame.K_p:
            self.toggle_pause()
        elif key == CAMERA_KEY:
            self.switch_camera()
        elif key == HELP_KEY:
            self.show_help = not self.show_help
        elif key in ZOOM_IN_KEYS and self.camera is not None:
            self.camera.zoom_in()
        elif key in ZOOM_OUT_KEYS and self.camera is not None:
            self.camera.zoom_out()

    def _go(self) -> None:
        """Start the lesson from the start screen, or close the end screen."""
        if self.ended is not None:
            self.closed = True
        elif self.starting:
            self.starting = False
            self.control.resume(START_PARTY)

    def toggle_pause(self) -> None:
        """Pause the lesson, or go on if it is paused by the user."""
        if self.control is None:
            return
        if USER_PARTY in self.control.paused_by:
            self.control.resume(USER_PARTY)
        else:
            self.control.pause(USER_PARTY)

    def _end(self) -> None:
        if self.ended is not None:
            self.closed = True
        elif self.control is not None:
            self.control.end(WINDOW_CLOSED)
