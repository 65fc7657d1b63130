"""A served lesson seen from a client as if it ran in-process: `lesson_info` builds the
`LessonInfo` a renderer's `lesson_started` expects from the server's hello, and
`RemoteControl` gives it the `LessonControl` methods, carried out over the connection.

With `stream.tick_report` for each tick, the same renderer draws a local or a remote lesson.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from citydrive.cars import load_car
from citydrive.lesson.control import InstructorMessage
from citydrive.lesson.listeners import LessonInfo
from citydrive.resources import data_folder
from citydrive.world.geometry import RoadGeometry


class RemoteControl:
    """`LessonControl`'s requests, sent to the server by a connected `StreamClient`.

    The server names the requester after the connection (``client:<host>:<port>``), so the
    `who` and `reason` arguments are accepted for the same signature and not sent. The
    lesson's state (`paused`, `paused_by`, `end_reason`) comes back in pause and end lines.
    """

    def __init__(self, client: Any):
        self.client = client

    def pause(self, who: str = "user") -> None:
        self.client.pause()

    def resume(self, who: str = "user") -> None:
        self.client.resume()

    def end(self, reason: str = "ended by the user") -> None:
        self.client.end_lesson()

    def send(self, message: InstructorMessage) -> None:
        if message.note:
            self.client.send_note(message.text)
        else:
            self.client.send_message(message.text)


def find_network(path: str) -> Path:
    """The network file the server named: its own path if this machine has it, else the
    shipped network of the same file name."""
    given = Path(path)
    if given.is_file():
        return given
    for candidate in sorted(data_folder("networks").rglob(given.name)):
        return candidate
    raise FileNotFoundError(f"no network {given.name} here (the server has {path})")


def lesson_info(hello: dict[str, Any], client: Any = None) -> LessonInfo:
    """The `LessonInfo` of the lesson a server's hello describes (after the lesson started).

    `spec` is the hello's lesson mapping (name, car, engine, seed, network, route, origin),
    not a `LessonSpec`; `car` is loaded by name, `geometry` from the same network file;
    `control` is a `RemoteControl` over `client` (None without one).
    """
    lesson = hello.get("lesson")
    if lesson is None:
        raise ValueError("the hello has no lesson yet; wait for the hello sent at the start")
    geometry = RoadGeometry.load(find_network(lesson["network"]))
    return LessonInfo(
        spec=lesson,
        car=load_car(lesson["car"]),
        geometry=geometry,
        route=tuple(lesson["route"]),
        control=None if client is None else RemoteControl(client),
    )
