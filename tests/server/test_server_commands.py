"""Client to server: messages and notes reach the lesson log and the listeners; pause,
resume and end steer the lesson; tokens keep strangers out."""

from __future__ import annotations

import threading

from server_helpers import (
    LOOPBACK,
    RawClient,
    Recorder,
    run_with,
    serve,
    short_lesson,
    streaming_clients,
    wait_until,
)

from citydrive.lesson.control import InstructorMessage, LessonControl
from citydrive.server.listener import ServerListener
from citydrive.server.stream import StreamClient, StreamError


def _events(log, kind):
    return [(tick["t"], e) for tick in log.ticks for e in tick["events"] if e["type"] == kind]


def test_messages_and_notes_reach_the_log_and_the_listeners(tmp_path):
    server, control = serve()
    port = server.address[1]
    paper = RawClient(port, b"Check your mirrors\n")  # a first line that is a message
    typed = RawClient(port, b"JSON\n")
    typed.wait_for("hello")
    typed.send(b'{"cmd": "note", "text": "late to brake at J4"}\n')
    typed.send(b'{"cmd": "message", "text": "Well done"}\n')
    wait_until(lambda: len(typed.json_lines("ack")) == 2 and paper.json_lines("ack"))
    peer = typed.json_lines("hello")[0]["peer"]
    recorder = Recorder()
    _, log = run_with(short_lesson(5.0), tmp_path, server, control, recorder)
    messages = _events(log, "message")
    notes = _events(log, "note")
    assert [e["text"] for _, e in messages] == ["Check your mirrors", "Well done"]
    assert [e["text"] for _, e in notes] == ["late to brake at J4"]
    assert {t for t, _ in messages + notes} == {0.1}, "queued before the start: the first tick"
    assert notes[0][1]["from"] == f"client:{peer}"
    assert messages[0][1]["from"].startswith("client:127.0.0.1:")
    heard = {m for tick in recorder.ticks for m in tick.messages}
    assert heard == {
        InstructorMessage("Check your mirrors", messages[0][1]["from"]),
        InstructorMessage("late to brake at J4", f"client:{peer}", note=True),
        InstructorMessage("Well done", f"client:{peer}"),
    }
    assert [a["cmd"] for a in typed.json_lines("ack")] == ["note", "message"]
    assert server.stats()["messages"] == 3
    for client in (paper, typed):
        client.close()


def test_pause_and_resume_from_a_client(tmp_path):
    server, control = serve()
    host, port = server.address
    instructor = StreamClient(host, port)
    instructor.connect()
    peer = instructor.hello["peer"]
    instructor.pause()
    recorder = Recorder()
    seen = []

    def follow():
        for message in instructor.messages():
            seen.append(message)
            if message["type"] == "pause" and message["paused_by"]:
                instructor.resume()

    reader = threading.Thread(target=follow, daemon=True)
    reader.start()
    outcome, log = run_with(short_lesson(5.0), tmp_path, server, control, recorder)
    reader.join(5.0)
    assert outcome.timed_out and len(log.ticks) == 50
    assert recorder.paused and {who for _, who in recorder.paused} == {(f"client:{peer}",)}
    pauses = [m["paused_by"] for m in seen if m["type"] == "pause"]
    assert pauses == [[f"client:{peer}"], []]
    assert [m["cmd"] for m in seen if m["type"] == "ack"] == ["pause", "resume"]
    instructor.close()


def test_a_lost_connection_lifts_its_pause(tmp_path):
    server, control = serve()
    quitter = RawClient(server.address[1], b'JSON\n{"cmd": "pause"}\n')
    quitter.wait_for("ack")
    assert control.paused_by == (f"client:{quitter.json_lines('hello')[0]['peer']}",)
    quitter.close()
    wait_until(lambda: not control.paused, 5.0, "the pause to be lifted")
    outcome, _ = run_with(short_lesson(3.0), tmp_path, server, control)
    assert outcome.timed_out


def test_a_client_can_end_the_lesson(tmp_path):
    server, control = serve()
    ender = RawClient(server.address[1], b"JSON\n")
    ender.wait_for("hello")
    recorder = Recorder()

    def end_at_two_seconds(tick):
        if tick.t == 2.0:
            ender.send(b'{"cmd": "end"}\n')

    recorder.on_tick = end_at_two_seconds
    peer = ender.json_lines("hello")[0]["peer"]
    outcome, log = run_with(short_lesson(30.0), tmp_path, server, control, recorder, speed=20.0)
    assert not outcome.completed and outcome.reason == f"ended by client:{peer}"
    assert log.end["reason"] == outcome.reason
    assert 2.0 <= log.ticks[-1]["t"] < 10.0
    ender.closed.wait(5.0)
    assert ender.json_lines("end")[-1]["reason"] == outcome.reason


def test_a_token_keeps_strangers_out():
    control = LessonControl()
    server = ServerListener(LOOPBACK, 0, token="s3cret-token", control=control)
    port = server.start()[1]
    stranger = RawClient(port, b"PAPER\n")
    stranger.closed.wait(5.0)
    refusal = stranger.json_lines("error")[-1]
    assert refusal["fatal"] and "token" in refusal["error"]
    wrong = RawClient(port, b"TOKEN guess\nhello there\n")
    wrong.closed.wait(5.0)
    assert wrong.json_lines("error")[-1]["error"] == "wrong token"
    silent = RawClient(port)
    silent.closed.wait(5.0)
    assert silent.json_lines("error")[-1]["fatal"]
    by_line = RawClient(port, b"TOKEN s3cret-token\nJSON\nhello there\n")
    by_line.wait_for("ack")
    try:
        StreamClient(LOOPBACK, port, token="nope").connect()
    except StreamError as error:
        assert "wrong token" in str(error)
    else:
        raise AssertionError("a wrong token was let in")
    with StreamClient(LOOPBACK, port, token="s3cret-token") as member:
        member.send_note("seen from the back seat")
        wait_until(lambda: server.stats()["messages"] == 2)
    taken = control.take_messages()
    assert [m.text for m in taken] == ["hello there", "seen from the back seat"]
    assert all("TOKEN" not in m.text and "s3cret" not in m.text for m in taken)
    wait_until(lambda: streaming_clients(server) == 1)
    server.stop()
    by_line.closed.wait(5.0)
    assert by_line.json_lines("end")[-1]["reason"] == "the server stopped"


def test_commands_before_any_lesson_control_are_refused():
    server = ServerListener(LOOPBACK, 0)
    port = server.start()[1]
    early = RawClient(port, b"JSON\nanyone there?\n")
    error = early.wait_for("error")
    assert not error["fatal"] and "no lesson" in error["error"]
    server.stop()
    early.closed.wait(5.0)


def test_a_drill_asked_by_a_client_is_placed_and_its_outcome_comes_back(tmp_path):
    server, control = serve()
    client = RawClient(server.address[1], b"JSON\n")
    client.wait_for("hello")
    client.send(b'{"cmd": "drill", "kind": "amber"}\n')
    client.send(b'{"cmd": "drill", "kind": "volcano"}\n')
    wait_until(lambda: client.json_lines("ack") and client.json_lines("error"))
    assert "kind" in client.json_lines("error")[0]["error"]
    _, log = run_with(short_lesson(3.0), tmp_path, server, control)
    drills = [e for tick in log.ticks for e in tick["events"] if e["type"] == "drill"]
    assert [(d["kind"], d["placed"]) for d in drills] == [("amber", False)]
    assert drills[0]["from"].startswith("client:127.0.0.1:")
    notes = [m for tick in client.json_lines("tick") for m in tick["messages"] if m["note"]]
    assert notes and notes[0]["source"] == "citydrive" and "not placed" in notes[0]["text"]
    client.close()
