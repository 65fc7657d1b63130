"""The wire format of the physics server: what a tick looks like on each stream, the lines
the server answers with, and what a client's lines mean. Pure functions, no sockets.

Two streams, chosen by the client's first line (see `parse_greeting` and PROTOCOL.md):

- the paper's: one line a tick, ``speed|rpm|y|x`` (`paper_line`);
- JSON lines: one object a line carrying ``"v": 1`` and a ``"type"`` (`json_tick` and the
  ``*_message`` functions); `citydrive.server.schema` holds its JSON Schema.

Control lines from the server (hello, ack, error, pause, end) are JSON objects on both
streams, so a line that starts with ``{`` is never a paper tick.
"""

from __future__ import annotations

import json
import unicodedata
from dataclasses import dataclass
from typing import Any

from citydrive.lesson.drills import DRILLS
from citydrive.units import KMH_PER_M_S

VERSION = 2
"""Version of the JSON stream; every JSON line carries it as ``"v"``. Version 2: a tick is
the lesson's record of a tick (`TickReport.to_record`)."""
MAX_LINE = 4096
"""Longest line a client may send, without its newline [bytes]."""
PAPER, JSON = "paper", "json"
FORMATS = (PAPER, JSON)
COMMANDS = ("pause", "resume", "end", "note", "message", "drill")
"""What a client may ask with ``{"cmd": ...}``; note and message need a ``"text"``, drill a
``"kind"`` (one of `DRILLS`)."""

PAPER_DECIMALS = {"speed": 2, "rpm": 0, "y": 2, "x": 2}
"""Fixed decimals of each field of a paper line."""


class LineError(ValueError):
    """A client line the server cannot accept; the message is the error sent back."""


@dataclass(frozen=True)
class ClientCommand:
    """What one client line asks: a message, a note, pause, resume, end or a drill."""

    cmd: str
    text: str | None = None
    kind: str | None = None
    """The drill asked for (`DRILLS`)."""


@dataclass(frozen=True)
class Greeting:
    """What a client's first line says.

    `format` is None after a bare ``TOKEN`` line: the next line chooses. `first_line` is
    set when the line was not a greeting at all and must be handled as an ordinary line.
    """

    format: str | None
    token: str | None = None
    hello: bool = False
    """True for a JSON hello: the server answers with a hello line, whatever the format."""
    first_line: bytes | None = None


def _round(value: float, decimals: int) -> float:
    # + 0.0 turns -0.0 into 0.0, so a car at rest never shows "-0.00".
    return round(value, decimals) + 0.0


def paper_line(state: Any, origin: tuple[float, float]) -> str:
    """The paper's line for one tick: ``speed|rpm|y|x`` with a newline.

    speed is the ego's longitudinal speed [km/h] (negative reversing), rpm the engine speed
    [rpm], y and x the distance advanced along SUMO's north (y) and east (x) axes since the
    lesson start: the car centre's position minus the start pose `origin` (x0, y0) [m]. The
    paper puts y before x; decimals are fixed (`PAPER_DECIMALS`).
    """
    x0, y0 = origin
    d = PAPER_DECIMALS
    return (
        f"{_round(state.speed * KMH_PER_M_S, d['speed']):.{d['speed']}f}|"
        f"{_round(state.rpm, d['rpm']):.{d['rpm']}f}|"
        f"{_round(state.y - y0, d['y']):.{d['y']}f}|"
        f"{_round(state.x - x0, d['x']):.{d['x']}f}\n"
    )


def parse_paper_line(line: str) -> tuple[float, float, float, float]:
    """(speed [km/h], rpm, y [m], x [m]) from a paper line; raises ValueError otherwise."""
    fields = line.strip().split("|")
    if len(fields) != 4:
        raise ValueError(f"a paper line has 4 fields separated by '|', got {line!r}")
    speed, rpm, y, x = (float(field) for field in fields)
    return speed, rpm, y, x


def json_tick(tick: Any) -> dict[str, Any]:
    """The whole tick as the JSON stream carries it: the lesson's one record of a tick
    (`TickReport.to_record`: the snapshot and controls exactly as the rules saw them, SI
    units), with the line's version and type."""
    return {"v": VERSION, "type": "tick", **tick.to_record()}


def hello_message(fmt: str, peer: str, lesson: dict[str, Any] | None, queue_lines: int) -> dict:
    """The server's hello: the chosen format, the lesson (None before it starts)."""
    return {
        "v": VERSION,
        "type": "hello",
        "server": "citydrive",
        "format": fmt,
        "peer": peer,
        "lesson": lesson,
        "max_line": MAX_LINE,
        "queue_lines": queue_lines,
    }


def ack_message(cmd: str, t: float | None) -> dict:
    """A command or message was accepted; `t` is the last tick sent [s] (None before any)."""
    return {"v": VERSION, "type": "ack", "cmd": cmd, "t": t}


def error_message(error: str, fatal: bool = False) -> dict:
    """A line was refused; `fatal` when the server closes the connection after it."""
    return {"v": VERSION, "type": "error", "error": error, "fatal": fatal}


def pause_message(t: float, paused_by: tuple[str, ...]) -> dict:
    """Who holds the lesson at lesson time `t` [s]; empty when it goes on again."""
    return {"v": VERSION, "type": "pause", "t": t, "paused_by": list(paused_by)}


def end_message(
    reason: str,
    t: float | None,
    completed: bool | None,
    sent: int,
    dropped: int,
    verdict: dict[str, Any] | None = None,
    lesson_dir: str | None = None,
) -> dict:
    """The last line: why the stream ends, what this client got and missed [lines], the
    lesson's verdict (its `violations.json` mapping; None if the lesson was not judged) and
    the server's folder of the lesson, where its report is (None if not known)."""
    return {
        "v": VERSION,
        "type": "end",
        "reason": reason,
        "t": t,
        "completed": completed,
        "sent": sent,
        "dropped": dropped,
        "verdict": verdict,
        "lesson_dir": lesson_dir,
    }


def encode(message: dict[str, Any]) -> bytes:
    """One JSON line (compact, UTF-8, newline-terminated)."""
    return (json.dumps(message, separators=(",", ":"), allow_nan=False) + "\n").encode()


def decode_text(raw: bytes) -> str:
    """A client line as text: valid UTF-8 without control characters (tab allowed), at most
    `MAX_LINE` bytes, trailing CR and surrounding blanks removed."""
    if len(raw) > MAX_LINE:
        raise LineError(f"line too long: over {MAX_LINE} bytes")
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError:
        raise LineError("not UTF-8 text") from None
    text = text.rstrip("\r").strip()
    if any(unicodedata.category(c) == "Cc" and c != "\t" for c in text):
        raise LineError("control characters in a text line")
    return text


def parse_client_line(raw: bytes) -> ClientCommand | None:
    """What a client line (without its newline) asks; None for a blank line.

    A plain text line is a message to the candidate; a line starting with ``{`` must be a
    JSON command (`COMMANDS`). Raises `LineError` for anything else.
    """
    text = decode_text(raw)
    if not text:
        return None
    if not text.startswith("{"):
        if text.upper().startswith("TOKEN "):
            raise LineError("a token is only read as the first line")
        return ClientCommand("message", text)
    try:
        document = json.loads(text)
    except (ValueError, RecursionError):  # not JSON, or nested too deep
        raise LineError("not a JSON object") from None
    if not isinstance(document, dict) or "cmd" not in document:
        raise LineError('expected a command: {"cmd": "pause|resume|end|note|message|drill", ...}')
    cmd = document["cmd"]
    if cmd not in COMMANDS:
        raise LineError(f"unknown command {cmd!r}; expected one of {', '.join(COMMANDS)}")
    if cmd in ("note", "message"):
        body = document.get("text")
        if not isinstance(body, str) or not body.strip():
            raise LineError(f'"{cmd}" needs a non-empty "text"')
        if any(unicodedata.category(c) == "Cc" and c != "\t" for c in body):
            raise LineError("control characters in a text")
        return ClientCommand(cmd, body.strip())
    if cmd == "drill":
        kind = document.get("kind")
        if kind not in DRILLS:
            raise LineError(f'"drill" needs a "kind": one of {", ".join(DRILLS)}')
        return ClientCommand(cmd, kind=kind)
    return ClientCommand(cmd)


def parse_greeting(raw: bytes) -> Greeting:
    """What a client's first line selects.

    ``PAPER`` or a blank line: the paper stream; ``JSON``: the JSON stream;
    ``TOKEN <token>``: the token, the next line chooses; a JSON hello
    ``{"hello": {"format": "json"|"paper", "version": 1, "token": "..."}}``. Any other line
    selects the paper stream and is then handled as an ordinary line (a message, a
    command, or an error). Raises `LineError` for a hello of another version or format.
    """
    try:
        text = decode_text(raw)
    except LineError:
        return Greeting(PAPER, first_line=raw)
    word = text.upper()
    if word in ("", PAPER.upper()):
        return Greeting(PAPER)
    if word == JSON.upper():
        return Greeting(JSON)
    if word.startswith("TOKEN "):
        return Greeting(None, token=text[len("TOKEN ") :].strip())
    if text.startswith("{"):
        try:
            document = json.loads(text)
        except (ValueError, RecursionError):  # not JSON, or nested too deep
            document = None
        if isinstance(document, dict) and "hello" in document:
            return _hello_greeting(document["hello"])
    return Greeting(PAPER, first_line=raw)


def _hello_greeting(hello: Any) -> Greeting:
    if not isinstance(hello, dict):
        raise LineError('"hello" must be an object')
    version = hello.get("version", VERSION)
    if version != VERSION:
        raise LineError(f"unsupported protocol version {version!r}; this server speaks {VERSION}")
    fmt = hello.get("format", JSON)
    if fmt not in FORMATS:
        raise LineError(f"unknown format {fmt!r}; expected one of {', '.join(FORMATS)}")
    token = hello.get("token")
    if token is not None and not isinstance(token, str):
        raise LineError('"token" must be a string')
    return Greeting(fmt, token=token, hello=True)
