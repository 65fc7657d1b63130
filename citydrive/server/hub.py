"""`Hub`: the server thread's view of the lesson and its clients. It encodes each tick once
per format in use and hands the bytes to every client, turns client commands into
`LessonControl` calls, and keeps the counters. Only the server thread touches it.
"""

from __future__ import annotations

import hmac
from typing import Any

from citydrive.lesson.control import DrillRequest, InstructorMessage
from citydrive.server.protocol import (
    JSON,
    PAPER,
    ClientCommand,
    ack_message,
    encode,
    end_message,
    error_message,
    hello_message,
    json_tick,
    paper_line,
    pause_message,
)
from citydrive.server.session import ClientSession


class Hub:
    """Clients, the lesson they follow, and what happened to them.

    Args:
        token: the shared secret clients must present; None lets anyone in.
        control: the lesson's `LessonControl` if known before the lesson starts.
        queue_lines: per-client backlog while its socket is backed up [lines].
        send_buffer: kernel send buffer asked for each client socket [bytes]; 0 keeps the
            system's (a small one makes a stalled client drop lines instead of piling up
            seconds of old ticks in the kernel).
        write_buffer: the event loop's own buffer per client above which ticks queue [bytes].
        max_clients: connections served at once; one more is refused.
    """

    def __init__(
        self,
        token: str | None,
        control: Any,
        queue_lines: int,
        send_buffer: int,
        write_buffer: int,
        max_clients: int,
    ):
        self.token = token
        self.control = control
        self.queue_lines = queue_lines
        self.send_buffer = send_buffer
        self.write_buffer = write_buffer
        self.max_clients = max_clients
        self.sessions: set[ClientSession] = set()
        self.lesson: dict[str, Any] | None = None
        """What the hello says about the lesson; None until it starts."""
        self.origin: tuple[float, float] | None = None
        """Start position (x0, y0) [m] of the paper lines."""
        self.last_t: float | None = None
        self.ended: str | None = None
        self.connected_total = 0
        self.ticks = 0
        self.messages = 0
        self.commands = 0
        self.bad_lines = 0
        self.departed = 0
        self.departed_sent = 0
        self.departed_dropped = 0

    def token_ok(self, token: str) -> bool:
        """True if `token` is this server's (compared in constant time)."""
        if self.token is None:
            return True
        return hmac.compare_digest(token.encode(), self.token.encode())

    def add(self, session: ClientSession) -> None:
        self.sessions.add(session)
        self.connected_total += 1

    def remove(self, session: ClientSession) -> None:
        """Forget a closed client; a pause it held is lifted, so a lost connection never
        freezes the lesson."""
        if session not in self.sessions:
            return
        self.sessions.discard(session)
        self.departed += 1
        self.departed_sent += session.sent
        self.departed_dropped += session.dropped
        if session.holds_pause and self.control is not None and self.ended is None:
            self.control.resume(_who(session))

    def started(self, lesson: dict[str, Any], origin: tuple[float, float], control: Any) -> None:
        """The lesson began: clients that had a hello get one again, now with the lesson."""
        self.lesson = lesson
        self.origin = origin
        self.control = control if control is not None else self.control
        for session in list(self.sessions):
            if session.wants_hello:
                session.reply(hello_message(session.format, session.peer, lesson, self.queue_lines))

    def publish(self, tick: Any) -> None:
        """One tick to every streaming client, encoded at most once per format."""
        self.ticks += 1
        self.last_t = tick.t
        if self.origin is None:
            self.origin = (tick.state.x, tick.state.y)
        encoded: dict[str, bytes] = {}
        for session in list(self.sessions):
            fmt = session.format
            if fmt is None:
                continue
            data = encoded.get(fmt)
            if data is None:
                data = encoded[fmt] = self._encode(fmt, tick)
            session.send_tick(data)

    def _encode(self, fmt: str, tick: Any) -> bytes:
        if fmt == PAPER:
            assert self.origin is not None
            return paper_line(tick.state, self.origin).encode()
        assert fmt == JSON
        return encode(json_tick(tick))

    def paused(self, t: float, paused_by: tuple[str, ...]) -> None:
        """Tell every streaming client who holds the lesson now (empty: it goes on)."""
        message = pause_message(t, paused_by)
        for session in list(self.sessions):
            if session.format is not None:
                session.reply(message)

    def apply(self, session: ClientSession, command: ClientCommand) -> dict[str, Any]:
        """Carry out a client's command; returns the ack or error line for it."""
        if self.ended is not None:
            return error_message("the lesson has ended")
        control = self.control
        if control is None:
            return error_message("no lesson to send to yet")
        who = _who(session)
        cmd = command.cmd
        if cmd in ("message", "note"):
            control.send(InstructorMessage(command.text or "", source=who, note=cmd == "note"))
            self.messages += 1
        elif cmd == "pause":
            control.pause(who)
            session.holds_pause = True
        elif cmd == "resume":
            control.resume(who)
            session.holds_pause = False
        elif cmd == "end":
            control.end(f"ended by {who}")
        elif cmd == "drill":
            control.request_drill(DrillRequest(command.kind or "", source=who))
        self.commands += 1
        return ack_message(cmd, self.last_t)

    def end(
        self,
        reason: str,
        t: float | None,
        completed: bool | None,
        verdict: dict[str, Any] | None = None,
        lesson_dir: str | None = None,
    ) -> None:
        """The lesson is over: an end line to each client after what it has queued (its
        "sent" counts the lines before the queue), with the verdict and the lesson's folder
        when known, then close them."""
        if self.ended is None:
            self.ended = reason
        t = self.last_t if t is None else t
        for session in list(self.sessions):
            session.finish(
                end_message(
                    reason, t, completed, session.sent, session.dropped, verdict, lesson_dir
                )
            )

    def abort_all(self) -> None:
        """Drop every connection still open."""
        for session in list(self.sessions):
            session.abort()

    def stats(self) -> dict[str, Any]:
        """Counters of the server and of each connected client."""
        clients = [session.stats() for session in self.sessions]
        return {
            "clients": len(clients),
            "connected_total": self.connected_total,
            "ticks": self.ticks,
            "messages": self.messages,
            "commands": self.commands,
            "bad_lines": self.bad_lines,
            "sent": self.departed_sent + sum(c["sent"] for c in clients),
            "dropped": self.departed_dropped + sum(c["dropped"] for c in clients),
            "per_client": sorted(clients, key=lambda c: c["peer"]),
        }


def _who(session: ClientSession) -> str:
    return f"client:{session.peer}"
