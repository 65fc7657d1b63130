"""The instructor console (`citydrive watch`): plain lines on stdout, typed lines from stdin,
so it works in any terminal and in tmux.

It prints a status line once every `every` seconds of lesson time (speed, limit, over it by
more than the lesson's speeding rule tolerates, gear, rpm, road), every warning, violation
and message as it comes, and what the server says.
A typed line goes to the candidate; ``/pause``, ``/resume``, ``/end``, ``/note TEXT``,
``/amber``, ``/breakdown`` and ``/priority`` (drills), ``/help`` and ``/quit`` are commands. The
rendering functions are pure.
"""

from __future__ import annotations

import sys
import threading
from dataclasses import dataclass
from typing import Any, TextIO

from citydrive.lesson.drills import DRILLS
from citydrive.rules import verdict_title
from citydrive.rules.base import LessonFacts
from citydrive.rules.profile import load_profile
from citydrive.rules.speeding import SpeedingRule
from citydrive.units import KMH_PER_M_S, RPM

HELP = (
    "type a line and press Enter to send it to the candidate; "
    "/note TEXT (log only), /pause, /resume, /end (end the lesson), "
    "/amber (the next light turns amber 3 s before you reach it), "
    "/breakdown (a broken-down car ahead), "
    "/priority (a car with priority at the next junction where you give way), /quit, /help"
)


@dataclass(frozen=True)
class ConsoleInput:
    """What a typed line asks: a server command, or `local` ("quit", "help", "unknown")."""

    cmd: str | None = None
    text: str | None = None
    local: str | None = None
    kind: str | None = None
    """The drill of a drill command."""


def parse_input(line: str) -> ConsoleInput | None:
    """A typed line as a command; None for a blank line."""
    text = line.strip()
    if not text:
        return None
    if not text.startswith("/"):
        return ConsoleInput("message", text)
    word, _, rest = text[1:].partition(" ")
    word = word.lower()
    if word in ("pause", "resume", "end"):
        return ConsoleInput(word)
    if word in DRILLS:
        return ConsoleInput("drill", kind=word)
    if word in ("note", "msg", "message") and rest.strip():
        return ConsoleInput("note" if word == "note" else "message", rest.strip())
    if word in ("quit", "exit", "q"):
        return ConsoleInput(local="quit")
    if word in ("help", "?"):
        return ConsoleInput(local="help")
    return ConsoleInput(local="unknown")


def _kmh(value: float | None) -> str:
    return "  -" if value is None else f"{value * KMH_PER_M_S:3.0f}"


def speeding_rule(lesson: dict[str, Any]) -> SpeedingRule:
    """The lesson's speeding rule as the server runs it, from the hello's `lesson`: under
    its profile, for its car."""
    setting = load_profile(lesson["profile"]).rules["speeding"]
    facts = LessonFacts(lesson["car_length"], lesson["car_width"], tuple(lesson["route"]))
    return SpeedingRule(facts, setting.severity, **setting.thresholds)


def status_line(tick: dict[str, Any], speeding: SpeedingRule | None = None) -> str:
    """One line about the car now: time, speed, limit, gear, rpm and road; OVER when over the
    limit by more than `speeding` tolerates (None: the lesson's rule is not known yet)."""
    snapshot = tick["snapshot"]
    ego = snapshot["ego"]
    speed, limit = ego["speed"], snapshot["speed_limit"]
    over = (
        limit is not None
        and speeding is not None
        and abs(speed) - limit > speeding.tolerance(limit)
    )
    gear = {-1: "R", 0: "N"}.get(ego["gear"], str(ego["gear"]))
    road = snapshot["edge_id"] or "off the road"
    rpm = ego["engine_speed"] / RPM
    return (
        f"t={tick['t']:7.1f} s  {speed * KMH_PER_M_S:5.1f} km/h  limit {_kmh(limit)} km/h"
        f"{'  OVER' if over else '      '}  gear {gear:>2}  {rpm:5.0f} rpm  {road}"
    )


def event_lines(tick: dict[str, Any]) -> list[str]:
    """The tick's violations, warnings and instructor messages, one line each."""
    t = tick["t"]
    lines = [
        f"t={t:7.1f} s  VIOLATION {v['severity'].upper():<9} {v['rule']}: {v['message']}"
        for v in tick["violations"]
    ]
    lines += [
        f"t={t:7.1f} s  warning   {w['severity'].upper():<9} {w['message']}"
        for w in tick["warnings"]
    ]
    lines += [
        f"t={t:7.1f} s  {'note' if m['note'] else 'message':<9} {m['source']}: {m['text']}"
        for m in tick["messages"]
    ]
    return lines


def server_line(message: dict[str, Any]) -> str | None:
    """How a non-tick line from the server is shown; None for those not shown."""
    kind = message.get("type")
    if kind == "hello":
        lesson = message.get("lesson")
        if lesson is None:
            return f"connected as {message['peer']}; waiting for the lesson to start"
        return (
            f"lesson '{lesson['name']}': car {lesson['car']}, engine {lesson['engine']}, "
            f"seed {lesson['seed']}"
        )
    if kind == "error":
        return f"server: {message['error']}" + (" (disconnected)" if message["fatal"] else "")
    if kind == "pause":
        who = message["paused_by"]
        return f"paused by {', '.join(who)}" if who else "lesson goes on"
    if kind == "end":
        dropped = f", {message['dropped']} lines dropped" if message["dropped"] else ""
        line = f"lesson over: {message['reason']}{dropped}"
        verdict = message.get("verdict")
        if verdict is not None:
            line += f"\nverdict: {verdict_title(verdict)}, {verdict['reason']}"
        if message.get("lesson_dir"):
            line += f"\nreport in {message['lesson_dir']} (on the server)"
        return line
    if kind == "ack" and message["cmd"] in ("pause", "resume", "end"):
        return f"server: {message['cmd']} accepted"
    return None


class ConsoleView:
    """Which lines to print for each message from the server (status every `every` [s])."""

    def __init__(self, every: float = 1.0):
        self.every = every
        self._next_status: float | None = None
        self._speeding: SpeedingRule | None = None
        """The lesson's speeding rule, once a hello describes the lesson."""

    def lines_for(self, message: dict[str, Any]) -> list[str]:
        """The lines to print for one decoded server message."""
        if message.get("type") == "hello" and message.get("lesson") is not None:
            self._speeding = speeding_rule(message["lesson"])
        if message.get("type") != "tick":
            shown = server_line(message)
            return [] if shown is None else [shown]
        lines = event_lines(message)
        t = message["t"]
        if self._next_status is None or t >= self._next_status - 1e-9:
            lines.insert(0, status_line(message, self._speeding))
            self._next_status = t + self.every
        return lines


def run_console(client: Any, stdin: TextIO = sys.stdin, stdout: TextIO = sys.stdout, every=1.0):
    """Follow a connected `StreamClient` until the stream ends or the user quits; typed
    lines are read on a background thread. Returns 0 when the lesson ended or the user
    quit, 1 when the connection broke."""
    view = ConsoleView(every)
    print(HELP, file=stdout, flush=True)
    if client.hello is not None:
        for line in view.lines_for(client.hello):
            print(line, file=stdout, flush=True)
    quit_asked = threading.Event()
    typing = threading.Thread(
        target=_read_input, args=(client, stdin, stdout, quit_asked), daemon=True
    )
    typing.start()
    for message in client.messages():
        for line in view.lines_for(message):
            print(line, file=stdout, flush=True)
    client.close()
    return 0 if client.end is not None or quit_asked.is_set() else 1


def _read_input(client: Any, stdin: TextIO, stdout: TextIO, quit_asked: threading.Event) -> None:
    for line in stdin:
        asked = parse_input(line)
        if asked is None:
            continue
        if asked.local == "quit":
            quit_asked.set()
            client.close()
            return
        if asked.local is not None:
            unknown = f"unknown command {line.strip()!r}; " if asked.local == "unknown" else ""
            print(unknown + HELP, file=stdout, flush=True)
            continue
        try:
            client.command(asked.cmd, asked.text, asked.kind)
        except (OSError, ValueError) as error:
            print(f"not sent: {error}", file=stdout, flush=True)
