"""Clients' side of the server: `StreamClient` (a blocking connection that says hello, reads
decoded lines and sends messages and commands), `RemoteFeed` (the newest tick, kept by a
background reader, for a renderer that draws at its own frame rate), and `tick_report`,
which turns a decoded JSON tick back into the `TickReport` a renderer reads.
"""

from __future__ import annotations

import contextlib
import json
import socket
import threading
from collections import deque
from collections.abc import Iterator
from typing import Any

from citydrive.lesson.listeners import TickReport
from citydrive.server.protocol import JSON, MAX_LINE, PAPER, VERSION

MAX_SERVER_LINE = 1 << 20
"""Longest line accepted from the server [bytes]."""
CONNECT_TIMEOUT = 10.0
"""[s]"""


class StreamError(OSError):
    """The server refused the client or the stream broke."""


class StreamClient:
    """One connection to a citydrive server.

    Args:
        host, port: the server.
        token: the server's token, if it has one.
        fmt: "json" (decoded ticks) or "paper" (``speed|rpm|y|x`` lines).
        timeout: for connecting and the hello [s]; reading afterwards waits as long as the
            lesson lasts (a paused lesson sends nothing).

    ``with StreamClient(host, port) as client: for tick in client.ticks(): ...``
    """

    def __init__(
        self,
        host: str,
        port: int,
        token: str | None = None,
        fmt: str = JSON,
        timeout: float = CONNECT_TIMEOUT,
    ):
        if fmt not in (JSON, PAPER):
            raise ValueError(f"fmt: expected 'json' or 'paper', got {fmt!r}")
        self.host, self.port, self.token, self.format = host, port, token, fmt
        self.timeout = timeout
        self.hello: dict[str, Any] | None = None
        """The server's latest hello (again when the lesson starts)."""
        self.end: dict[str, Any] | None = None
        """The server's end line, once the stream is over."""
        self.others: deque[dict[str, Any]] = deque(maxlen=100)
        """Recent non-tick lines (acks, errors, pauses) seen by `ticks`."""
        self._socket: socket.socket | None = None
        self._reader: Any = None
        self._send_lock = threading.Lock()

    def connect(self) -> dict[str, Any]:
        """Connect and say hello; returns the server's hello. Raises `StreamError` if the
        server refuses (a wrong or missing token, an unsupported version)."""
        sock = socket.create_connection((self.host, self.port), timeout=self.timeout)
        self._socket = sock
        self._reader = sock.makefile("rb")
        hello: dict[str, Any] = {"format": self.format, "version": VERSION}
        if self.token is not None:
            hello["token"] = self.token
        self._send_line(json.dumps({"hello": hello}))
        message = self._read_json_control()
        if message.get("type") != "hello":
            self.close()
            raise StreamError(f"the server refused: {message.get('error', message)}")
        self.hello = message
        sock.settimeout(None)
        return message

    def __enter__(self) -> StreamClient:
        if self._socket is None:
            self.connect()
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def close(self) -> None:
        """Close the connection (safe to call twice, and from another thread)."""
        sock, self._socket = self._socket, None
        if sock is not None:
            with contextlib.suppress(OSError):  # already closed by the server
                sock.shutdown(socket.SHUT_RDWR)
            sock.close()

    # Reading

    def lines(self) -> Iterator[str]:
        """Every line from the server as text without its newline, until the stream ends."""
        reader = self._reader
        if reader is None:
            raise StreamError("not connected")
        while True:
            try:
                raw = reader.readline(MAX_SERVER_LINE)
            except (OSError, ValueError):  # closed under us
                return
            if not raw:
                return
            yield raw.decode("utf-8", errors="replace").rstrip("\r\n")

    def messages(self) -> Iterator[dict[str, Any]]:
        """Every JSON line decoded (ticks, hellos, acks, errors, pauses, end); paper data
        lines are skipped (read them with `lines`)."""
        for line in self.lines():
            if not line.startswith("{"):
                continue
            message = json.loads(line)
            kind = message.get("type")
            if kind == "hello":
                self.hello = message
            elif kind == "end":
                self.end = message
            yield message
            if kind == "end":
                return

    def ticks(self) -> Iterator[dict[str, Any]]:
        """The decoded JSON ticks; other lines go to `others`, `hello` and `end`."""
        for message in self.messages():
            if message.get("type") == "tick":
                yield message
            elif message.get("type") not in ("hello", "end"):
                self.others.append(message)

    def _read_json_control(self) -> dict[str, Any]:
        for line in self.lines():
            if line.startswith("{"):
                return json.loads(line)
        raise StreamError("the server closed the connection")

    # Writing

    def send_message(self, text: str) -> None:
        """A message to the candidate (shown in the HUD, kept in the lesson log)."""
        self.command("message", text)

    def send_note(self, text: str) -> None:
        """An instructor's note: kept in the lesson log, not shown to the candidate."""
        self.command("note", text)

    def pause(self) -> None:
        """Hold the lesson until this client resumes it (or disconnects)."""
        self.command("pause")

    def resume(self) -> None:
        """Lift this client's pause."""
        self.command("resume")

    def end_lesson(self) -> None:
        """End the lesson at its next tick."""
        self.command("end")

    def drill(self, kind: str) -> None:
        """Ask for a drill (`citydrive.lesson.drills.DRILLS`) at the next tick."""
        self.command("drill", kind=kind)

    def command(self, cmd: str, text: str | None = None, kind: str | None = None) -> None:
        """Send ``{"cmd": cmd[, "text": text][, "kind": kind]}``; the server answers with an
        ack or error."""
        document: dict[str, Any] = {"cmd": cmd}
        if text is not None:
            document["text"] = text
        if kind is not None:
            document["kind"] = kind
        self._send_line(json.dumps(document))

    def _send_line(self, line: str) -> None:
        data = (line + "\n").encode()
        if len(data) > MAX_LINE + 1:
            raise ValueError(f"line too long for the server: over {MAX_LINE} bytes")
        sock = self._socket
        if sock is None:
            raise StreamError("not connected")
        with self._send_lock:
            sock.sendall(data)


class RemoteFeed:
    """Reads a connected `StreamClient` in a background thread and keeps the newest tick,
    so a renderer can draw at its own rate: `latest()` each frame, `take()` for every tick
    (say, to keep every warning and message) since the last call, `wait_for_lesson()` for
    the hello that describes the lesson (see `remote.lesson_info`)."""

    def __init__(self, client: StreamClient, keep: int = 600):
        self.client = client
        self._lock = threading.Lock()
        self._latest: TickReport | None = None
        self._unread: deque[TickReport] = deque(maxlen=keep)
        self._lesson_known = threading.Event()
        self.paused_by: tuple[str, ...] = ()
        """Who holds the lesson, from the server's latest pause line (empty: it runs)."""
        if client.hello is not None and client.hello.get("lesson") is not None:
            self._lesson_known.set()
        self._thread = threading.Thread(target=self._read, name="citydrive-feed", daemon=True)
        self._thread.start()

    def _read(self) -> None:
        for message in self.client.messages():
            kind = message.get("type")
            if kind == "hello" and message.get("lesson") is not None:
                self._lesson_known.set()
            elif kind == "tick":
                report = tick_report(message)
                with self._lock:
                    self._latest = report
                    self._unread.append(report)
                    self.paused_by = ()
            elif kind != "end":
                if kind == "pause":
                    self.paused_by = tuple(message["paused_by"])
                self.client.others.append(message)
        self._lesson_known.set()  # the stream is over: nobody waits for ever

    def wait_for_lesson(self, timeout: float | None = None) -> dict[str, Any] | None:
        """The server's hello once it describes the lesson; None if the stream ended first
        or `timeout` [s] passed."""
        self._lesson_known.wait(timeout)
        hello = self.client.hello
        return hello if hello is not None and hello.get("lesson") is not None else None

    def latest(self) -> TickReport | None:
        """The newest tick, None before the first."""
        with self._lock:
            return self._latest

    def take(self) -> list[TickReport]:
        """The ticks that arrived since the last call, oldest first (at most `keep`)."""
        with self._lock:
            taken = list(self._unread)
            self._unread.clear()
            return taken

    @property
    def ended(self) -> bool:
        """True once the stream is over (the lesson ended or the connection broke)."""
        return not self._thread.is_alive()

    def close(self) -> None:
        """Close the connection and stop reading."""
        self.client.close()
        self._thread.join(2.0)


def tick_report(message: dict[str, Any]) -> TickReport:
    """A decoded JSON tick as the `TickReport` the in-process listeners got: the same
    snapshot, controls, warnings, violations and instructor messages, exactly."""
    return TickReport.from_record(message)
