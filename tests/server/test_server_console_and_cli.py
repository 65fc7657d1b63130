"""The instructor console's pure rendering and input, and `citydrive watch`, `client` and the
`--serve` options against a live lesson."""

from __future__ import annotations

import argparse
import io
import threading
import time

from server_helpers import (
    RawClient,
    Recorder,
    free_port,
    run_with,
    serve,
    short_lesson,
    streaming_clients,
    wait_until,
)

from citydrive.cli import server_commands
from citydrive.cli.main import main
from citydrive.lesson.log import read_log
from citydrive.rules.base import LessonFacts
from citydrive.rules.speeding import SpeedingRule
from citydrive.server.console import (
    ConsoleInput,
    ConsoleView,
    event_lines,
    parse_input,
    run_console,
    server_line,
    speeding_rule,
    status_line,
)
from citydrive.server.protocol import end_message, error_message, parse_paper_line, pause_message
from citydrive.server.stream import StreamClient
from citydrive.units import KMH, RPM


def _tick(t=12.3, speed=15.0, limit=13.889, gear=3, edge="J4_J1", **events):
    return {
        "type": "tick",
        "t": t,
        "snapshot": {
            "ego": {"speed": speed, "engine_speed": 2150.4 * RPM, "gear": gear},
            "speed_limit": limit,
            "edge_id": edge,
        },
        "violations": events.get("violations", []),
        "warnings": events.get("warnings", []),
        "messages": events.get("messages", []),
    }


LESSON = {
    "name": "First drive",
    "car": "civic",
    "engine": "ann",
    "seed": 1,
    "profile": "uk",
    "car_length": 4.5,
    "car_width": 1.8,
    "route": ["J4_J1"],
}
"""What the hello says of the lesson, as far as the console reads it."""


def test_status_line_shows_speed_limit_gear_and_road():
    line = status_line(_tick(), speeding_rule(LESSON))
    assert line == ("t=   12.3 s   54.0 km/h  limit  50 km/h  OVER  gear  3   2150 rpm  J4_J1")
    calm = status_line(_tick(speed=5.0, limit=None, gear=-1, edge=None), speeding_rule(LESSON))
    assert "limit   - km/h" in calm and "OVER" not in calm
    assert "gear  R" in calm and calm.endswith("off the road")


def test_over_the_limit_is_what_the_lessons_speeding_rule_tolerates():
    """OVER from more than the profile's speeding tolerance, max(3 km/h, 5 %) in both shipped
    profiles; before the hello names the lesson's profile, never."""
    for profile in ("uk", "tr"):
        rule = speeding_rule({**LESSON, "profile": profile})
        assert "OVER" not in status_line(_tick(speed=52.9 * KMH), rule)
        assert "OVER" in status_line(_tick(speed=53.1 * KMH), rule)
        assert "OVER" in status_line(_tick(speed=105.3 * KMH, limit=100 * KMH), rule)
        assert "OVER" not in status_line(_tick(speed=104.9 * KMH, limit=100 * KMH), rule)
    lenient = SpeedingRule(LessonFacts(4.5, 1.8), TOLERANCE_ABSOLUTE=5 * KMH)
    assert "OVER" not in status_line(_tick(speed=54.0 * KMH), lenient)
    view = ConsoleView()
    assert "OVER" not in view.lines_for(_tick(t=0.1))[0]
    assert view.lines_for({"type": "hello", "lesson": LESSON}) == [
        "lesson 'First drive': car civic, engine ann, seed 1"
    ]
    assert "OVER" in view.lines_for(_tick(t=1.1))[0]


def test_events_and_server_lines():
    tick = _tick(
        violations=[{"severity": "serious", "rule": "speeding", "message": "62 km/h in a 50"}],
        warnings=[{"severity": "minor", "message": "slow down"}],
        messages=[{"note": True, "source": "client:127.0.0.1:9", "text": "late braking"}],
    )
    assert event_lines(tick) == [
        "t=   12.3 s  VIOLATION SERIOUS   speeding: 62 km/h in a 50",
        "t=   12.3 s  warning   MINOR     slow down",
        "t=   12.3 s  note      client:127.0.0.1:9: late braking",
    ]
    assert server_line(pause_message(3.0, ("client:a",))) == "paused by client:a"
    assert server_line(pause_message(3.0, ())) == "lesson goes on"
    assert server_line(error_message("wrong token", fatal=True)) == (
        "server: wrong token (disconnected)"
    )
    assert server_line(end_message("time is up", 20.0, True, 200, 3)) == (
        "lesson over: time is up, 3 lines dropped"
    )
    verdict = {"assessed": True, "passed": False, "reason": "2 serious faults", "counts": {}}
    assert server_line(end_message("reached the end", 90.0, True, 9, 0, verdict, "/l/1")) == (
        "lesson over: reached the end\n"
        "verdict: failed, 2 serious faults\n"
        "report in /l/1 (on the server)"
    )
    assert server_line({"type": "ack", "cmd": "message", "t": 1.0}) is None


def test_console_view_prints_a_status_line_once_a_second():
    view = ConsoleView(every=1.0)
    shown = [bool(view.lines_for(_tick(t=round(0.1 * i, 1)))) for i in range(1, 25)]
    assert [i + 1 for i, s in enumerate(shown) if s] == [1, 11, 21]


def test_typed_lines():
    assert parse_input("  Check your mirrors \n") == ConsoleInput("message", "Check your mirrors")
    assert parse_input("/pause") == ConsoleInput("pause")
    assert parse_input("/RESUME") == ConsoleInput("resume")
    assert parse_input("/end") == ConsoleInput("end")
    assert parse_input("/note hesitant at J4") == ConsoleInput("note", "hesitant at J4")
    assert parse_input("/note") == ConsoleInput(local="unknown")
    assert parse_input("/quit") == ConsoleInput(local="quit")
    assert parse_input("/help") == ConsoleInput(local="help")
    assert parse_input("   ") is None


def test_the_console_follows_a_lesson_and_sends_what_is_typed(tmp_path):
    server, control = serve()
    host, port = server.address
    client = StreamClient(host, port)
    client.connect()
    typed = io.StringIO("Use your mirrors\n/note drifts left\n/bogus\n")
    printed = io.StringIO()
    done: list[int] = []
    console = threading.Thread(
        target=lambda: done.append(run_console(client, typed, printed)), daemon=True
    )
    console.start()
    wait_until(lambda: server.stats()["messages"] == 2, 5.0, "the typed lines")
    _, log = run_with(short_lesson(5.0), tmp_path, server, control)
    console.join(5.0)
    assert done == [0]
    out = printed.getvalue().splitlines()
    assert out[0].startswith("type a line")
    assert any(line.startswith("lesson 'First drive") for line in out)
    statuses = [line for line in out if "km/h  limit" in line]
    assert len(statuses) == 5
    assert any("message   client:127.0.0.1:" in line for line in out)
    assert any("note      client:127.0.0.1:" in line for line in out)
    assert out[-3].startswith("lesson over: lesson time of 5 s is up")
    assert (
        out[-2]
        == "verdict: incomplete, not assessed, the lesson did not reach the end of its route"
    )
    assert out[-1] == f"report in {tmp_path} (on the server)"
    events = [e["type"] for tick in log.ticks for e in tick["events"]]
    assert events.count("message") == 1 and events.count("note") == 1


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="citydrive")
    commands = parser.add_subparsers(dest="command", required=True)
    server_commands.register(commands)
    run = commands.add_parser("run")
    server_commands.add_serve_arguments(run)
    return parser


def test_citydrive_client_prints_raw_lines(tmp_path, capsys):
    server, control = serve()
    port = server.address[1]
    args = _parser().parse_args(
        ["client", "--connect", f"127.0.0.1:{port}", "--message", "Hello from the client"]
    )
    status: list[int] = []
    runner = threading.Thread(target=lambda: status.append(args.run(args)), daemon=True)
    runner.start()
    wait_until(lambda: streaming_clients(server, "paper") == 1, 5.0, "the client")
    wait_until(lambda: server.stats()["messages"] == 1, 5.0, "its message")
    recorder = Recorder()
    run_with(short_lesson(3.0), tmp_path, server, control, recorder)
    runner.join(5.0)
    assert status == [0]
    captured = capsys.readouterr()
    lines = captured.out.splitlines()
    assert len(lines) == 30
    assert all(len(parse_paper_line(line)) == 4 for line in lines)
    assert '"type":"end"' in captured.err and '"type":"hello"' in captured.err
    assert recorder.ticks[0].messages[0].text == "Hello from the client"


def test_citydrive_client_json_with_a_count(tmp_path, capsys):
    server, control = serve()
    port = server.address[1]
    args = _parser().parse_args(["client", "--connect", f"127.0.0.1:{port}", "--json"])
    args.count = 7
    status: list[int] = []
    runner = threading.Thread(target=lambda: status.append(args.run(args)), daemon=True)
    runner.start()
    wait_until(lambda: streaming_clients(server, "json") == 1, 5.0, "the client")
    run_with(short_lesson(3.0), tmp_path, server, control)
    runner.join(5.0)
    assert status == [0]
    lines = capsys.readouterr().out.splitlines()
    assert len(lines) == 7 and all(line.startswith('{"v":2,"type":"tick"') for line in lines)


def test_serve_options_start_a_server(capsys):
    parser = _parser()
    plain = parser.parse_args(["run"])
    assert server_commands.start_serving(plain, None) is None
    assert server_commands.lesson_speed(plain) is None
    served = parser.parse_args(["run", "--serve", "127.0.0.1:0", "--speed", "5"])
    server = server_commands.start_serving(served, control=None)
    try:
        assert server is not None and server.running and server.address[1] > 0
        assert server_commands.lesson_speed(served) == 5.0
        assert f"127.0.0.1:{server.address[1]}" in capsys.readouterr().out
    finally:
        server.stop()
    refused = parser.parse_args(["run", "--serve", "0.0.0.0:0"])
    refused.token = None
    try:
        server_commands.start_serving(refused, None)
    except ValueError as error:
        assert "token" in str(error)
    else:
        raise AssertionError("served off loopback without a token")


def _connect_when_listening(port: int, first: bytes) -> RawClient:
    deadline = time.monotonic() + 30.0
    while True:
        try:
            return RawClient(port, first)
        except ConnectionRefusedError:
            if time.monotonic() > deadline:
                raise
            time.sleep(0.05)


def test_lesson_run_serve_takes_messages_and_an_end_from_a_client(tmp_path, capsys):
    port = free_port()
    out = tmp_path / "served"
    command = ["lesson", "run", "first-drive", "--headless", "--no-history"]
    command += ["--serve", f"127.0.0.1:{port}", "--speed", "10", "--out", str(out)]
    result = {}
    lesson = threading.Thread(target=lambda: result.setdefault("code", main(command)))
    lesson.start()
    client = _connect_when_listening(port, b"JSON\n")
    client.wait_for("tick", timeout=30.0)
    client.send(b'{"cmd": "message", "text": "Mirrors before you signal"}\n')
    client.wait_for("ack")
    client.send(b'{"cmd": "end"}\n')
    lesson.join(60.0)
    assert not lesson.is_alive(), "the lesson did not end when the client asked"
    assert result["code"] == 1, "a lesson ended early is not a completed lesson"
    ended = client.wait_for("end")
    client.close()
    log = read_log(out / "lesson.jsonl")
    events = [e for tick in log.ticks for e in tick["events"]] + log.end.get("events", [])
    messages = [e["text"] for e in events if e["type"] == "message"]
    assert messages == ["Mirrors before you signal"]
    assert "ended by client" in ended["reason"]
    assert f"serving the lesson on 127.0.0.1:{port}" in capsys.readouterr().out
