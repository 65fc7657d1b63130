"""Live streams from real headless lessons on the artificial city: the paper's lines match the
lesson log tick for tick, JSON lines validate against the schema, and `StreamClient` with
`tick_report` gives back what the in-process listeners got."""

from __future__ import annotations

import json
import threading

import pytest
from server_helpers import (
    RawClient,
    Recorder,
    busy_lesson,
    run_with,
    serve,
    short_lesson,
    streaming_clients,
    wait_until,
)

from citydrive.lesson.control import InstructorMessage
from citydrive.server.origin import start_pose
from citydrive.server.protocol import PAPER_DECIMALS, parse_paper_line
from citydrive.server.remote import find_network, lesson_info
from citydrive.server.schema import validate
from citydrive.server.session import GREETING_WAIT
from citydrive.server.stream import RemoteFeed, StreamClient, tick_report

PACED = 20.0
"""Real-time factor of the lessons whose every tick a client must get: 200 ticks a second,
which a loaded machine still reads without dropping (unpaced, a lesson outruns its clients
and the server rightly drops their oldest lines)."""


def _tolerance(decimals: int, log_rounding: float) -> float:
    """Half the line's last digit, plus the log's own rounding."""
    return 0.5 * 10.0**-decimals + log_rounding + 1e-9


def test_paper_lines_match_the_lesson_log_tick_for_tick(tmp_path):
    server, control = serve()
    port = server.address[1]
    named = RawClient(port, b"PAPER\n")
    silent = RawClient(port)  # the paper's client: never writes, gets the paper stream
    json_hello = RawClient(port, b'{"hello": {"format": "paper", "version": 2}}\n')
    wait_until(
        lambda: streaming_clients(server, "paper") == 3, GREETING_WAIT + 3.0, "paper clients"
    )
    recorder = Recorder()
    outcome, log = run_with(short_lesson(30.0), tmp_path, server, control, recorder, PACED)
    for client in (named, silent, json_hello):
        client.closed.wait(5.0)
    assert outcome.timed_out and len(log.ticks) == 300
    origin = json_hello.json_lines("hello")[-1]["lesson"]["origin"]
    x0, y0 = origin["x"], origin["y"]
    assert (x0, y0) == pytest.approx(start_pose(recorder.info)[:2], abs=5e-4)
    d = PAPER_DECIMALS
    for client in (named, silent, json_hello):
        lines = client.paper_lines()
        assert len(lines) == len(log.ticks)
        for line, tick in zip(lines, log.ticks, strict=True):
            speed, rpm, y, x = parse_paper_line(line)
            assert abs(speed - tick["speed"] * 3.6) <= _tolerance(d["speed"], 0.00005 * 3.6)
            assert abs(rpm - tick["rpm"]) <= _tolerance(d["rpm"], 0.05)
            assert abs(y - (tick["y"] - y0)) <= _tolerance(d["y"], 0.001)
            assert abs(x - (tick["x"] - x0)) <= _tolerance(d["x"], 0.001)
            assert line.count(".") == 3  # y and x, speed: fixed decimals; rpm none
        end = client.json_lines("end")[-1]
        assert end["dropped"] == 0 and end["completed"] is False
        assert end["reason"] == outcome.reason
    moved = [parse_paper_line(line) for line in named.paper_lines()]
    assert moved[0][2:] == (0.0, 0.0), "the first tick starts at the start pose"
    assert max(abs(y) + abs(x) for _, _, y, x in moved) > 20.0
    assert named.json_lines() == [named.json_lines("end")[0]], "no hello for a bare PAPER"
    assert not server.running


def test_json_lines_validate_and_carry_the_whole_tick(tmp_path):
    server, control = serve()
    client = RawClient(server.address[1], b"JSON\n")
    first_hello = client.wait_for("hello")
    assert first_hello["lesson"] is None and first_hello["format"] == "json"
    spec = busy_lesson()
    recorder = Recorder()
    outcome, log = run_with(spec, tmp_path, server, control, recorder, PACED)
    client.closed.wait(5.0)
    messages = client.json_lines()
    for message in messages:
        assert validate(message) == [], message
        assert message["v"] == 2
    hellos = client.json_lines("hello")
    assert len(hellos) == 2 and hellos[1]["lesson"]["name"] == spec.name
    assert hellos[1]["lesson"]["profile"] == spec.profile
    assert hellos[1]["lesson"]["route"] == list(recorder.info.route)
    ticks = client.json_lines("tick")
    assert [m["t"] for m in ticks] == [tick["t"] for tick in log.ticks]
    for message, tick in zip(ticks, log.ticks, strict=True):
        ego = message["snapshot"]["ego"]
        assert (round(ego["x"], 3), round(ego["y"], 3)) == (tick["x"], tick["y"])
        assert round(ego["speed"], 4) == tick["speed"] and ego["gear"] == tick["gear"]
        assert message["snapshot"]["lane_id"] == tick["lane"]
        assert message["controls"]["indicator"] == tick["indicator"]
        logged = [e for e in tick["events"] if e["type"] == "violation"]
        assert [v["rule"] for v in message["violations"]] == [v["rule"] for v in logged]
    assert any(m["violations"] for m in ticks), "the speeding knob should be judged"
    assert any(m["warnings"] for m in ticks)
    snapshots = [m["snapshot"] for m in ticks]
    assert any(s["nearby"] for s in snapshots) and any(s["signals"] for s in snapshots)
    assert messages[-1]["type"] == "end" and messages[-1]["reason"] == outcome.reason


def test_stream_client_decodes_a_live_stream_into_tick_reports(tmp_path):
    server, control = serve()
    host, port = server.address
    received: list[dict] = []
    client = StreamClient(host, port)
    hello = client.connect()
    assert hello["type"] == "hello" and hello["peer"].startswith("127.0.0.1:")
    reader = threading.Thread(target=lambda: received.extend(client.ticks()), daemon=True)
    reader.start()
    feed_client = StreamClient(host, port)
    feed_client.connect()
    feed = RemoteFeed(feed_client)
    client.send_message("Mirror, signal, manoeuvre")
    spec = busy_lesson()
    recorder = Recorder()
    run_with(spec, tmp_path, server, control, recorder, PACED)
    reader.join(5.0)
    wait_until(lambda: feed.ended, 5.0, "the feed to end")
    assert client.end is not None and client.end["dropped"] == 0
    assert len(received) == len(recorder.ticks)
    for message, original in zip(received, recorder.ticks, strict=True):
        report = tick_report(message)
        assert report.t == original.t
        assert report.snapshot == original.snapshot, "the very snapshot the rules saw"
        assert report.state == original.state and report.controls == original.controls
        assert report.warnings == original.warnings
        assert [v.to_dict() for v in report.violations] == [
            v.to_dict() for v in original.violations
        ]
        assert report.messages == original.messages
    shown = [m for tick in received for m in tick_report(tick).messages]
    assert [m.text for m in shown] == ["Mirror, signal, manoeuvre"]
    assert feed.latest().t == recorder.ticks[-1].t
    assert len(feed.take()) == len(recorder.ticks)
    assert feed.take() == []
    feed.close()
    client.close()


def test_each_tick_is_encoded_once_per_format(tmp_path, monkeypatch):
    import citydrive.server.hub as hub

    calls = {"json": 0, "paper": 0}
    real_json, real_paper = hub.json_tick, hub.paper_line

    def counting_json(tick):
        calls["json"] += 1
        return real_json(tick)

    def counting_paper(state, origin):
        calls["paper"] += 1
        return real_paper(state, origin)

    monkeypatch.setattr(hub, "json_tick", counting_json)
    monkeypatch.setattr(hub, "paper_line", counting_paper)
    server, control = serve()
    port = server.address[1]
    clients = [RawClient(port, b"JSON\n") for _ in range(4)]
    clients += [RawClient(port, b"PAPER\n") for _ in range(4)]
    wait_until(lambda: streaming_clients(server) == 8, 5.0, "eight clients")
    _, log = run_with(short_lesson(10.0), tmp_path, server, control)
    assert calls == {"json": len(log.ticks), "paper": len(log.ticks)}
    for client in clients:
        client.closed.wait(5.0)
        assert len(client.paper_lines() or client.json_lines("tick")) == len(log.ticks)
    stats = server.stats()
    assert stats["ticks"] == len(log.ticks) and stats["dropped"] == 0
    assert stats["connected_total"] == 8 and stats["clients"] == 0
    json.dumps(stats)  # plain data, ready for a report


def test_a_remote_view_gets_the_lesson_info_and_a_control(tmp_path):
    server, control = serve()
    host, port = server.address
    client = StreamClient(host, port)
    client.connect()
    feed = RemoteFeed(client)
    assert feed.wait_for_lesson(0.2) is None, "no lesson before it starts"
    recorder = Recorder()
    seen: dict = {}

    def at_one_second(tick):
        if tick.t == 1.0:
            hello = feed.wait_for_lesson(5.0)
            seen["info"] = lesson_info(hello, client)
            seen["info"].control.send(InstructorMessage("Indicate left", "viewer"))
            seen["info"].control.send(InstructorMessage("signalled late", "viewer", note=True))
            wait_until(lambda: server.stats()["messages"] == 2, 5.0, "the view's messages")

    recorder.on_tick = at_one_second
    _, log = run_with(short_lesson(3.0), tmp_path, server, control, recorder)
    info = seen["info"]
    assert info.route == recorder.info.route
    assert info.car.name == recorder.info.car.name
    assert info.geometry.start_lane(info.route[0]) == recorder.info.geometry.start_lane(
        info.route[0]
    )
    assert info.spec["network"] == str(recorder.info.spec.network)
    assert info.spec["car_length"] == recorder.info.car.length
    events = [(t["t"], e["type"], e["text"]) for t in log.ticks for e in t["events"]]
    assert events == [(1.1, "message", "Indicate left"), (1.1, "note", "signalled late")]
    wait_until(lambda: feed.ended, 5.0, "the feed to end")
    assert feed.latest().t == 3.0
    feed.close()


def test_find_network_falls_back_to_the_shipped_file_of_that_name(tmp_path):
    shipped = short_lesson().network
    assert find_network(str(shipped)) == shipped
    elsewhere = tmp_path / "not-here" / shipped.name
    assert find_network(str(elsewhere)).name == shipped.name
    with pytest.raises(FileNotFoundError):
        find_network(str(tmp_path / "nowhere.net.xml"))
