"""The wire format without sockets: paper lines, client lines, greetings, the schema and its
validator, the start pose, and what the server refuses to start with."""

from __future__ import annotations

from types import SimpleNamespace

import pytest

from citydrive.cli.server_commands import lesson_speed, parse_address
from citydrive.server.listener import ServerListener, is_loopback
from citydrive.server.origin import START_OFFSET, start_pose
from citydrive.server.protocol import (
    JSON,
    MAX_LINE,
    PAPER,
    ClientCommand,
    LineError,
    ack_message,
    end_message,
    error_message,
    hello_message,
    paper_line,
    parse_client_line,
    parse_greeting,
    parse_paper_line,
    pause_message,
)
from citydrive.server.schema import MESSAGE_TYPES, SCHEMA, validate


def test_paper_line_is_speed_rpm_then_y_before_x():
    state = SimpleNamespace(speed=10.0, rpm=2345.6, x=103.456, y=48.0)
    assert paper_line(state, (100.0, 50.0)) == "36.00|2346|-2.00|3.46\n"
    assert parse_paper_line("36.00|2346|-2.00|3.46\n") == (36.0, 2346.0, -2.0, 3.46)


def test_paper_line_never_shows_negative_zero():
    state = SimpleNamespace(speed=-0.0001, rpm=0.0, x=-0.001, y=-0.004)
    assert paper_line(state, (0.0, 0.0)) == "0.00|0|0.00|0.00\n"


def test_parse_paper_line_refuses_other_lines():
    with pytest.raises(ValueError):
        parse_paper_line('{"v":1}')
    with pytest.raises(ValueError):
        parse_paper_line("1|2|3")


@pytest.mark.parametrize(
    ("raw", "expected"),
    [
        (b"Check your mirrors\r", ClientCommand("message", "Check your mirrors")),
        (b'{"cmd": "pause"}', ClientCommand("pause")),
        (b'{"cmd": "resume"}', ClientCommand("resume")),
        (b'{"cmd": "end"}', ClientCommand("end")),
        (b'{"cmd": "note", "text": " late braking "}', ClientCommand("note", "late braking")),
        (b'{"cmd": "message", "text": "Turn left"}', ClientCommand("message", "Turn left")),
        ("Sağa dön".encode(), ClientCommand("message", "Sağa dön")),
        (b"   ", None),
    ],
)
def test_client_lines(raw, expected):
    assert parse_client_line(raw) == expected


@pytest.mark.parametrize(
    "raw",
    [
        b"\xff\xfe garbage",
        b"bell \x07 here",
        b"{not json",
        b'{"cmd": 1}',
        b'{"cmd": "fly"}',
        b'{"cmd": "note"}',
        b'{"cmd": "message", "text": "  "}',
        b'{"text": "no cmd"}',
        b"TOKEN secret",
        b"x" * (MAX_LINE + 1),
        b"{" + b"[" * 4000,
        b'{"cmd": ' + b"[" * 4000,
    ],
)
def test_bad_client_lines_are_refused(raw):
    with pytest.raises(LineError):
        parse_client_line(raw)


def test_greetings():
    assert parse_greeting(b"PAPER").format == PAPER
    assert parse_greeting(b"").format == PAPER
    assert parse_greeting(b"json\r").format == JSON
    token = parse_greeting(b"TOKEN s3cret")
    assert token.format is None and token.token == "s3cret"
    hello = parse_greeting(b'{"hello": {"format": "json", "version": 2, "token": "t"}}')
    assert (hello.format, hello.token, hello.hello) == (JSON, "t", True)
    assert parse_greeting(b'{"hello": {"format": "paper"}}').format == PAPER
    other = parse_greeting(b"Good morning")
    assert other.format == PAPER and other.first_line == b"Good morning"
    garbage = parse_greeting(b"\xff\xff")
    assert garbage.format == PAPER and garbage.first_line == b"\xff\xff"
    deep = parse_greeting(b'{"hello": ' + b"[" * 4000)
    assert deep.format == PAPER and deep.first_line is not None
    command = parse_greeting(b'{"cmd": "pause"}')
    assert command.format == PAPER and command.first_line == b'{"cmd": "pause"}'
    with pytest.raises(LineError, match="version"):
        parse_greeting(b'{"hello": {"version": 1}}')
    with pytest.raises(LineError, match="format"):
        parse_greeting(b'{"hello": {"format": "xml"}}')


def test_control_lines_validate_against_the_schema():
    for message in (
        hello_message(JSON, "127.0.0.1:1", None, 256),
        hello_message(PAPER, "127.0.0.1:1", {"name": "x", "origin": {}}, 256),
        ack_message("pause", 1.5),
        ack_message("message", None),
        error_message("line too long", fatal=False),
        pause_message(3.2, ("client:127.0.0.1:5",)),
        end_message("lesson time of 20 s is up", 20.0, True, 200, 0),
        end_message(
            "reached the end of the route",
            90.0,
            True,
            900,
            0,
            {"assessed": True, "passed": True, "reason": "no faults", "counts": {"minor": 0}},
            "/lessons/one",
        ),
    ):
        assert validate(message) == [], message
    assert set(MESSAGE_TYPES) == {"tick", "hello", "ack", "error", "pause", "end"}
    assert SCHEMA["oneOf"] and SCHEMA["$defs"]["tick"]["properties"]["v"] == {"const": 2}


def test_the_validator_finds_faults():
    faults = validate({"v": 1, "type": "ack", "cmd": 5})
    assert any("$.v" in f for f in faults)
    assert any("$.cmd" in f for f in faults)
    assert any("missing key 't'" in f for f in faults)
    assert validate({"v": 1, "type": "nonsense"}) != []
    assert validate([1]) != []
    end = end_message("r", None, None, -1, 0)
    assert any("minimum" in f for f in validate(end))


def test_start_pose_is_where_the_city_puts_the_car():
    from citydrive.cars import load_car
    from citydrive.city.city import City
    from citydrive.lesson.catalogue import find_lesson
    from citydrive.world.geometry import RoadGeometry

    spec = find_lesson("first-drive")
    car = load_car(spec.car)
    geometry = RoadGeometry.load(spec.network)
    route = tuple(spec.route_edges)
    city = City(spec.network, spec.seed, 0.0, car, route, geometry=geometry)
    info = SimpleNamespace(geometry=geometry, car=car, route=route)
    assert start_pose(info) == pytest.approx(tuple(city.start_pose()), abs=1e-12)
    handed = SimpleNamespace(start_pose=(1.0, 2.0, 0.5))
    assert start_pose(handed) == (1.0, 2.0, 0.5)


def test_a_server_off_loopback_needs_a_token():
    assert is_loopback("127.0.0.1") and is_loopback("localhost") and is_loopback("::1")
    assert not is_loopback("0.0.0.0") and not is_loopback("192.168.1.4")
    with pytest.raises(ValueError, match="token"):
        ServerListener("0.0.0.0", 0)
    with pytest.raises(ValueError, match="token"):
        ServerListener("127.0.0.1", 0, token="with blank")
    ServerListener("0.0.0.0", 0, token="a-long-secret")  # not started: nothing is bound


def test_addresses_and_speed_options():
    assert parse_address("7000") == ("127.0.0.1", 7000)
    assert parse_address("localhost:7001") == ("localhost", 7001)
    assert parse_address("[::1]:7002") == ("::1", 7002)
    with pytest.raises(ValueError):
        parse_address("host:port")
    with pytest.raises(ValueError):
        parse_address("70000")
    assert lesson_speed(SimpleNamespace(serve=None, speed=None)) is None
    assert lesson_speed(SimpleNamespace(serve="0", speed=None)) == 1.0
    assert lesson_speed(SimpleNamespace(serve="0", speed=4.0)) == 4.0


def test_protocol_md_states_the_numbers_the_code_uses():
    from pathlib import Path

    import citydrive.server as package
    from citydrive.server.listener import MAX_CLIENTS, QUEUE_LINES
    from citydrive.server.session import CLOSE_GRACE, GREETING_WAIT, MAX_BAD_LINES

    text = (Path(package.__file__).parent / "PROTOCOL.md").read_text()
    assert f"longer than {MAX_LINE} bytes" in text
    assert f"bounded queue ({QUEUE_LINES} lines)" in text
    assert f"nothing for {GREETING_WAIT:g} s" in text
    assert MAX_BAD_LINES == 5 and "At the fifth refused line" in text
    assert f"within {CLOSE_GRACE:g} s" in text
    assert f"serves {MAX_CLIENTS} clients at once" in text
    assert f"rear bumper {START_OFFSET:g} m in" in text
    assert f'"v"` is {SCHEMA["$defs"]["tick"]["properties"]["v"]["const"]}' in text
