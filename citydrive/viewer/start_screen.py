"""`StartScreen`: what the start screen shows before a candidate's first tick: the lesson,
the car, its gearbox, the controls of whatever drives (the keyboard or a wheel's profile)
and the live wheel and pedal check of the wheel's axes."""

from __future__ import annotations

from typing import Any

from citydrive.viewer.axis_check import AxisCheck
from citydrive.viewer.controls_help import device_help, keyboard_help
from citydrive.viewer.screen_cards import StartCard, lesson_gearbox, lesson_name

START_PARTY = "start"
"""Who holds the lesson while the start screen shows (`LessonControl.pause`)."""


def driving_device(consumers) -> Any:
    """The wheel (an opened device with `stick` and `profile`) of the first input source
    driving with one; None when the keyboard drives."""
    for consumer in consumers:
        device = getattr(consumer, "device", None)
        if device is not None:
            return device
    return None


def controls_lines(consumers) -> tuple[tuple[str, str], ...]:
    """The controls help for what drives: its wheel's profile, else the keyboard."""
    device = driving_device(consumers)
    if device is not None and device.profile is not None:
        return tuple(device_help(device.profile))
    return tuple(keyboard_help())


class StartScreen:
    """The start screen of one lesson.

    Args:
        info: the lesson's `LessonInfo`.
        consumers: the input sources (the wheel's axes are read from the one that has a
            device).
        waiting: True in a view that only watches (it waits for the candidate).
    """

    def __init__(self, info, consumers=(), waiting: bool = False):
        self.info = info
        self.consumers = list(consumers)
        self.waiting = waiting
        self._checks: dict[int, AxisCheck] = {}

    def card(self) -> StartCard:
        """The start screen now, the axes read afresh."""
        device = driving_device(self.consumers)
        axes: tuple = ()
        driver = "" if self.waiting else "keyboard"
        if device is not None:
            driver = device.name
            check = self._checks.setdefault(device.instance_id, AxisCheck(device.profile))
            stick = device.stick
            axes = tuple(check.rows([stick.get_axis(a) for a in range(stick.get_numaxes())]))
        car = self.info.car
        return StartCard(
            lesson=lesson_name(self.info.spec),
            car=getattr(car, "model", "") or getattr(car, "name", ""),
            gearbox=lesson_gearbox(self.info.spec),
            driver=driver,
            controls=() if self.waiting else controls_lines(self.consumers),
            axes=axes,
            waiting=self.waiting,
        )
