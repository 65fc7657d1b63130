"""A lesson driven by a person: the window with the view, a wheel (or the keyboard), and the
lesson held to real time. `citydrive lesson run` calls `run_interactive_lesson` when there is
a display, and runs headless with the autopilot when it raises `NoDisplayError`."""

from __future__ import annotations

from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

from citydrive.cars import load_car
from citydrive.lesson.control import LessonControl
from citydrive.lesson.loop import LessonOutcome, run_lesson
from citydrive.viewer.display import (
    NO_DISPLAY,
    NoDisplayError,
    display_available,
    someone_watches,
)

KEYBOARD = "keyboard"
"""`device_profile` value that drives with the keyboard even when a wheel is connected."""

__all__ = ["KEYBOARD", "NoDisplayError", "pick_driver", "run_interactive_lesson"]


def pick_driver(
    device_profile: str | Path | None,
    control: LessonControl,
    max_gear: int,
    say: Callable[[str], None] | None = None,
) -> Any:
    """The joystick source (with the named profile, or one matched by device name), or the
    keyboard source when no device fits. `say` hears which one and why."""
    from citydrive.drivers.joystick import JoystickSource
    from citydrive.drivers.keyboard import KeyboardSource
    from citydrive.drivers.profile_files import find_profile

    say = say or (lambda line: None)
    if str(device_profile) == KEYBOARD:
        say("driving with the keyboard")
        return KeyboardSource(max_gear)
    profile = find_profile(device_profile) if device_profile is not None else None
    source = JoystickSource(profile, control=control, max_gear=max_gear)
    if source.connected:
        device = source.device
        say(f"driving with {device.name} (profile {device.profile.id})")
        if device_profile is None and "*" in device.profile.match:
            say(
                f"warning: no profile is made for {device.name}, so its axes and pedals are "
                "guessed; make one with `citydrive joystick calibrate`"
            )
        return source
    for problem in source.problems:
        say(f"device left out: {problem}")
    say("no wheel, pedals or gamepad found: driving with the keyboard")
    return KeyboardSource(max_gear)


def run_interactive_lesson(
    spec,
    out_dir: Path,
    device_profile: str | Path | None = None,
    progress: Callable[[str], None] | None = None,
    *,
    warn: Callable[[str], None] | None = None,
    extra_listeners: Sequence[Any] = (),
    speed: float | None = 1.0,
    camera: str = "chase",
    hold: bool | None = None,
) -> LessonOutcome:
    """Run `spec` in a window, driven by a person, in real time.

    Args:
        spec: the `LessonSpec`.
        out_dir: the lesson's folder (log, summary, violations, `pictures/`).
        device_profile: a profile id or YAML path for the wheel, 'keyboard', or None to
            match a connected device by name (the keyboard if there is none).
        progress: hears progress lines and which device drives.
        warn: hears each live warning as a line (the HUD shows them anyway).
        extra_listeners: more lesson listeners (a server, a test's script), told of each
            tick before the view.
        speed: real-time factor; None runs as fast as possible (for tests).
        camera: the camera the window starts with (`viewer.cameras.CAMERA_NAMES`).
        hold: show the start screen until the candidate presses Enter (or a wheel button),
            and the end screen until a key or the close button; False waits for neither;
            None holds where someone can see the window (`display.someone_watches`: not on
            SDL's dummy driver).

    Closing the window or Esc ends the lesson ("window closed"); P pauses and resumes; V
    switches camera; F1 shows the controls; unplugging the wheel pauses until it is back.

    Raises:
        NoDisplayError: there is no display to open a window on.
        DeviceProfileError: the named profile is missing or invalid.
    """
    from citydrive.viewer.listener import ViewerListener
    from citydrive.viewer.window import Window

    if not display_available():
        raise NoDisplayError(NO_DISPLAY)
    car = load_car(spec.car)
    control = LessonControl()
    window = Window(title=f"citydrive - {spec.name}")
    try:
        driver = pick_driver(device_profile, control, car.gear_count, progress)
        viewer = ViewerListener(
            Path(out_dir),
            window=window,
            consumers=[driver],
            camera=camera,
            hold=someone_watches() if hold is None else hold,
        )
        return run_lesson(
            spec,
            Path(out_dir),
            progress=progress,
            warn=warn,
            driver=driver,
            listeners=[*extra_listeners, viewer],
            control=control,
            speed=speed,
        )
    finally:
        window.close()
