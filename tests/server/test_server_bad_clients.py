"""Bad clients never change the lesson: garbage, a 1 MiB line, a client that never reads and
200 connects and disconnects leave the lesson log byte for byte as it is without them, and
leave nothing behind on the server."""

from __future__ import annotations

import os
import socket
import threading

from server_helpers import (
    LOOPBACK,
    RawClient,
    Recorder,
    StalledClient,
    run_with,
    serve,
    short_lesson,
    streaming_clients,
    wait_until,
)

from citydrive.lesson.loop import run_lesson
from citydrive.server.protocol import MAX_LINE
from citydrive.server.session import LINE_BURST, MAX_BAD_LINES

GARBAGE = b"\xff\xfe\x00\x9c garbage \x80\x81\n"
"""Not UTF-8 on any line."""


def _open_fds() -> int:
    return len(os.listdir("/proc/self/fd"))


def _connect_and_drop(port: int, rounds: int, errors: list) -> None:
    """Connect and go, `rounds` times: silent, mid-greeting, mid-stream, garbage."""
    try:
        for i in range(rounds):
            with socket.create_connection((LOOPBACK, port), timeout=5.0) as sock:
                kind = i % 4
                if kind == 1:
                    sock.sendall(b"JSON\n")
                elif kind == 2:
                    sock.sendall(b'{"hello": {"format": "paper"}}\n')
                    sock.recv(1024)
                elif kind == 3:
                    sock.sendall(GARBAGE)
    except OSError as error:  # reported by the test
        errors.append(error)


def _all_gone(server, connected: int, staying: int = 0) -> None:
    """Wait until the server has accepted `connected` clients in all and forgotten all but
    `staying`."""

    def gone() -> bool:
        stats = server.stats()
        return stats["connected_total"] == connected and stats["clients"] == staying

    wait_until(gone, 10.0, f"{connected} clients accepted and forgotten")


def test_bad_clients_leave_the_lesson_log_unchanged(tmp_path):
    spec = short_lesson(30.0)
    run_lesson(spec, tmp_path / "alone")

    server, control = serve(queue_lines=32)
    port = server.address[1]
    garbage = RawClient(port, GARBAGE * (MAX_BAD_LINES + 2))
    huge = RawClient(port, b"JSON\n" + b"x" * (1 << 20) + b"\n")
    fragments = RawClient(port, b"PAPER\n" + b"\x00" * 10_000)  # no newline at all
    stalled = StalledClient(port)
    wait_until(lambda: streaming_clients(server) >= 3, 5.0, "the bad clients")
    errors: list = []
    churn = threading.Thread(target=_connect_and_drop, args=(port, 200, errors), daemon=True)
    recorder = Recorder()

    def churn_during_the_lesson(tick):
        if tick.t == 0.1:
            churn.start()
        elif tick.t == 15.0:
            churn.join(30.0)
            _all_gone(server, 4 + 200, staying=3)  # huge, fragments, stalled

    recorder.on_tick = churn_during_the_lesson
    outcome, _ = run_with(spec, tmp_path / "served", server, control, recorder, speed=20.0)
    assert not errors
    assert outcome.timed_out
    alone = (tmp_path / "alone" / "lesson.jsonl").read_bytes()
    served = (tmp_path / "served" / "lesson.jsonl").read_bytes()
    assert served == alone
    for name in ("violations.json",):
        assert (tmp_path / "served" / name).read_bytes() == (tmp_path / "alone" / name).read_bytes()

    garbage.closed.wait(5.0)
    refusals = garbage.json_lines("error")
    assert len(refusals) == MAX_BAD_LINES and refusals[-1]["fatal"]
    assert not any(r["fatal"] for r in refusals[:-1])
    huge.closed.wait(5.0)
    too_long = [e for e in huge.json_lines("error") if "too long" in e["error"]]
    assert len(too_long) == 1 and not too_long[0]["fatal"]
    assert len(huge.json_lines("tick")) == 300, "one oversized line does not stop the stream"
    fragments.closed.wait(5.0)
    assert [e["error"] for e in fragments.json_lines("error")] == [
        f"line too long: over {MAX_LINE} bytes"
    ]
    stats = server.stats()
    assert stats["messages"] == 0 and stats["commands"] == 0
    assert stats["dropped"] > 0, "the stalled client should have lost lines"
    assert stats["connected_total"] == 4 + 200 and stats["clients"] == 0
    stalled.close()


def test_an_oversized_line_is_refused_and_the_next_one_heard():
    server, control = serve()
    client = RawClient(server.address[1], b"JSON\n")
    client.wait_for("hello")
    client.send(b"y" * (1 << 20) + b"\nPlease slow down\n")
    ack = client.wait_for("ack")
    assert ack["cmd"] == "message"
    assert [m.text for m in control.take_messages()] == ["Please slow down"]
    assert len(client.json_lines("error")) == 1
    server.stop()
    client.close()


def test_a_stalled_client_does_not_hold_up_the_lesson_or_its_end(tmp_path):
    server, control = serve(queue_lines=8)
    stalled = [StalledClient(server.address[1]) for _ in range(3)]
    wait_until(lambda: streaming_clients(server, "json") == 3, 5.0, "the stalled clients")
    watched: list[dict] = []

    def watch(tick):
        if tick.t in (20.0, 50.0):
            watched.append(server.stats())

    recorder = Recorder()
    recorder.on_tick = watch
    outcome, log = run_with(short_lesson(60.0), tmp_path, server, control, recorder)
    assert outcome.timed_out and len(log.ticks) == 600
    assert not server.running, "lesson_ended joined the server thread"
    queued = [c["queued"] for c in watched[-1]["per_client"]]
    assert all(q <= 8 for q in queued)
    dropped = [c["dropped"] for c in watched[-1]["per_client"]]
    assert all(d > 0 for d in dropped), dropped
    assert server.stats()["dropped"] >= sum(dropped)
    for client in stalled:
        client.close()


def test_connects_and_disconnects_leak_nothing():
    server, _ = serve()
    port = server.address[1]
    _connect_and_drop(port, 20, [])  # warm up: the first connections allocate lazily
    _all_gone(server, 20)
    fds, tasks = _open_fds(), server.stats()["tasks"]
    errors: list = []
    _connect_and_drop(port, 200, errors)
    assert not errors
    _all_gone(server, 220)
    assert server.stats()["tasks"] == tasks
    wait_until(lambda: _open_fds() == fds, 5.0, f"open fds back at {fds}")
    server.stop()
    assert not server.running


def test_a_flood_of_messages_is_cut_at_the_rate_limit():
    server, control = serve()
    flood = RawClient(server.address[1], b"JSON\n" + b"spam\n" * 1000)
    flood.closed.wait(5.0)
    accepted = control.take_messages()
    assert LINE_BURST <= len(accepted) <= LINE_BURST + 1
    refusals = flood.json_lines("error")
    assert len(refusals) == MAX_BAD_LINES and refusals[-1]["fatal"]
    assert "too many lines" in refusals[0]["error"]
    server.stop()
