"""Set pieces: how a lesson writes them, what a bad one says, and, on real SUMO, that the
careful autopilot handles each (waits behind the stopped car, stops for the amber, gives way
to the car with priority) without a fault."""

from __future__ import annotations

import dataclasses
import itertools
import json
from pathlib import Path

import pytest
import yaml

from citydrive.cars import load_car
from citydrive.city import City
from citydrive.cli.main import main
from citydrive.lesson.catalogue import find_lesson, lesson_files
from citydrive.lesson.log import read_log
from citydrive.lesson.loop import run_lesson
from citydrive.lesson.spec import LessonFileError, load_lesson
from citydrive.world import CityError
from citydrive.world.set_pieces import (
    AmberOnApproach,
    PriorityCar,
    SetPieceError,
    SlowCar,
    StoppedCar,
    describe_set_piece,
    parse_set_piece,
    set_piece_document,
)

NET_FILE = Path(__file__).resolve().parents[2] / "networks/artificial-city/artificial-city.net.xml"
PIECES = [
    StoppedCar("J2_J5", 100.0, lane=0),
    AmberOnApproach("J11", time_to_line=3.5, amber_duration=4.0),
    AmberOnApproach("J10", time_to_line=2.0),
    PriorityCar("J5", ("J10_J5", "J5_J2"), trigger_distance=30.0, arrival_time=6.5),
    SlowCar("J2_J5", speed=30 / 3.6, ahead=20.0),
]


@pytest.mark.parametrize("piece", PIECES, ids=lambda p: p.kind)
def test_a_set_piece_reads_back_from_its_document(piece):
    assert parse_set_piece(set_piece_document(piece)) == piece


BAD = [
    ({"kind": "meteor"}, "kind", "one of stopped_car"),
    ({"kind": "stopped_car", "edge": "J2_J5"}, "position_m", "present"),
    ({"kind": "stopped_car", "edge": "J2_J5", "position_m": -3}, "position_m", "> 0"),
    ({"kind": "stopped_car", "edge": "J2_J5", "position_m": 9, "lane": True}, "lane", "lane"),
    ({"kind": "amber_on_approach", "junction": "J11", "time_s": 3}, "time_s", "no such key"),
    (
        {"kind": "priority_car", "junction": "J5", "route": "J10_J5",
         "trigger_distance_m": 30, "arrival_time_s": 6},
        "route",
        "two or more edge ids",
    ),
    ({"kind": "slow_car", "edge": "J1_J2", "speed_kmh": 0, "ahead_m": 20}, "speed_kmh", "> 0"),
    ({"kind": "slow_car", "edge": "J1_J2", "speed_kmh": 30}, "ahead_m", "present"),
]  # fmt: skip


@pytest.mark.parametrize(("mapping", "key", "expected"), BAD, ids=[b[1] for b in BAD])
def test_a_bad_set_piece_names_its_key(mapping, key, expected):
    with pytest.raises(SetPieceError) as caught:
        parse_set_piece(mapping)
    assert caught.value.key == key
    assert expected in str(caught.value)


def test_a_lesson_file_with_a_bad_set_piece_names_the_file_and_the_key(tmp_path):
    document = yaml.safe_load(lesson_files()["first-drive"].read_text())
    document["network"] = str(NET_FILE)
    document["set_pieces"] = [{"kind": "stopped_car", "edge": "J2_J5", "position_m": "far"}]
    path = tmp_path / "bad.yaml"
    path.write_text(yaml.safe_dump(document))
    with pytest.raises(LessonFileError) as caught:
        load_lesson(path)
    assert str(path) in str(caught.value)
    assert "key 'set_pieces[0].position_m'" in str(caught.value)


@pytest.mark.parametrize(
    ("piece", "says"),
    [
        (StoppedCar("J2_J99", 10.0), "J2_J99"),
        (StoppedCar("J2_J5", 5000.0), "beyond edge 'J2_J5'"),
        (AmberOnApproach("J5", 3.0), "no traffic light"),
        (PriorityCar("J5", ("J5_J2",), 30.0, 6.0), "does not lead into 'J5'"),
    ],
    ids=["no edge", "off the edge", "no signal", "wrong way in"],
)
def test_a_set_piece_that_does_not_fit_the_network_fails_at_start(piece, says):
    city = City(NET_FILE, 1, 0.0, load_car("civic"), ["J4_J1", "J1_J2"], set_pieces=(piece,))
    with pytest.raises(CityError) as caught, city:
        city.start()
    assert f"set piece {piece.kind}" in str(caught.value) and says in str(caught.value)
    assert not city.running


def _careful(tmp_path: Path, spec):
    run_lesson(spec, tmp_path)
    violations = json.loads((tmp_path / "violations.json").read_text())["violations"]
    return violations, read_log(tmp_path).ticks


def test_the_careful_autopilot_passes_a_broken_down_car_on_the_other_side(tmp_path):
    spec = find_lesson("first-drive").with_overrides(duration=130.0, traffic_vph=0.0)
    spec = dataclasses.replace(spec, set_pieces=(StoppedCar("J2_J5", 100.0),))
    violations, ticks = _careful(tmp_path, spec)
    assert violations == [], "passing a broken-down car is no wrong-way driving"
    over = [t for t in ticks if t["lane"] == "J5_J2_0"]
    assert over, "it moved over onto the other side of the road"
    assert max(t["speed"] for t in over) < 35 / 3.6, "and passed slowly"
    before = [t for t in ticks if t["t"] < over[0]["t"] and t["t"] > over[0]["t"] - 1.0]
    after = [t for t in ticks if over[-1]["t"] - 1.0 < t["t"] <= over[-1]["t"]]
    assert {t["indicator"] for t in before} == {"left"} and "right" in {
        t["indicator"] for t in after
    }
    assert ticks[-1]["edge"] not in ("J2_J5", "J5_J2") or ticks[-1]["lane_pos"] > 130.0


def test_the_careful_autopilot_handles_the_junction_decisions_lesson(tmp_path):
    spec = find_lesson("junction-decisions")
    assert [p.kind for p in spec.set_pieces] == ["amber_on_approach", "priority_car"]
    violations, ticks = _careful(tmp_path, spec)
    assert violations == []
    approach = [t for t in ticks if t["edge"] == "J14_J11" and t["stop"]]
    turns = [
        b for a, b in itertools.pairwise(approach) if (a["stop"][1], b["stop"][1]) == ("G", "y")
    ]
    assert turns, "the signal at J11 turned amber as the car came"
    onset = turns[-1]
    assert onset["stop"][0] == pytest.approx(3.5 * onset["speed"], abs=3.0)  # a tick late
    stood = [t for t in ticks if t["t"] > onset["t"] and t["edge"] == "J14_J11"]
    assert min(t["speed"] for t in stood) < 0.05, "it stopped for the amber"
    at_j5 = [t for t in ticks if t["edge"] == "J6_J5" and t["stop"] and t["stop"][0] < 5.0]
    assert min(t["speed"] for t in at_j5) < 0.05, "it waited for the car with priority"


def test_a_lesson_whose_set_piece_misses_the_network_is_refused_before_it_starts(tmp_path, capsys):
    document = yaml.safe_load(lesson_files()["first-drive"].read_text())
    document["network"] = str(NET_FILE)
    document["set_pieces"] = [{"kind": "amber_on_approach", "junction": "J4", "time_to_line_s": 3}]
    path = tmp_path / "no-signal.yaml"
    path.write_text(yaml.safe_dump(document))
    out = tmp_path / "out"
    assert main(["lesson", "run", str(path), "--headless", "--no-history", "--out", str(out)]) == 2
    said = capsys.readouterr().err
    assert str(path) in said and "key 'set_pieces[0]'" in said and "no traffic light" in said
    assert not (out / "lesson.jsonl").exists(), "no log is started for a lesson that cannot run"


def _lesson_file(tmp_path: Path, name: str, route: list[str], pieces: list[dict]) -> Path:
    document = yaml.safe_load(lesson_files()["first-drive"].read_text())
    document.update(network=str(NET_FILE), route={"edges": route}, set_pieces=pieces)
    path = tmp_path / f"{name}.yaml"
    path.write_text(yaml.safe_dump(document))
    return path


REFUSED = [
    (
        "a right turn that is always green",
        ["J5_J10", "J10_J11", "J11_J14"],
        {"kind": "amber_on_approach", "junction": "J11", "time_to_line_s": 3},
        "never turns the way from J10_J11 to J11_J14 from green to amber",
    ),
    (
        "a junction off the route",
        ["J4_J1", "J1_J2", "J2_J5"],
        {"kind": "amber_on_approach", "junction": "J11", "time_to_line_s": 3},
        "does not pass junction 'J11'",
    ),
    (
        "a priority car from too far",
        ["J6_J5", "J5_J10"],
        {"kind": "priority_car", "junction": "J5", "route": ["J10_J5", "J5_J2"],
         "trigger_distance_m": 30, "arrival_time_s": 60},
        "more than the 27.2 s edge 'J10_J5' takes",
    ),
    (
        "a slow car off the route",
        ["J4_J1", "J1_J2", "J2_J5"],
        {"kind": "slow_car", "edge": "J5_J4", "speed_kmh": 30, "ahead_m": 20},
        "edge 'J5_J4' is not on the route",
    ),
]  # fmt: skip


@pytest.mark.parametrize(("what", "route", "piece", "says"), REFUSED, ids=[r[0] for r in REFUSED])
def test_a_set_piece_the_learner_would_never_meet_is_refused(
    tmp_path, capsys, what, route, piece, says
):
    path = _lesson_file(tmp_path, "refused", route, [piece])
    out = tmp_path / "out"
    assert main(["lesson", "run", str(path), "--headless", "--no-history", "--out", str(out)]) == 2
    said = capsys.readouterr().err
    assert str(path) in said and "key 'set_pieces[0]'" in said and says in said
    assert not (out / "lesson.jsonl").exists()


def test_not_a_number_is_not_a_distance():
    with pytest.raises(SetPieceError, match="> 0"):
        parse_set_piece({"kind": "stopped_car", "edge": "J2_J5", "position_m": float("nan")})


def test_an_amber_piece_lets_the_signal_go_when_the_learner_is_held_up(tmp_path):
    """A broken-down car 18 m before J11, too near the junction to pass, holds the learner up
    inside the amber piece's range: the signal is let go and runs its plan again while the
    car waits."""
    spec = find_lesson("signals-and-stops").with_overrides(duration=200.0, traffic_vph=0.0)
    pieces = (StoppedCar("J14_J11", 560.0), AmberOnApproach("J11", time_to_line=3.0))
    violations, ticks = _careful(tmp_path, dataclasses.replace(spec, set_pieces=pieces))
    assert violations == []
    waiting = [t for t in ticks if t["edge"] == "J14_J11" and t["speed"] < 0.05 and t["t"] > 100]
    assert waiting and 20.0 < waiting[-1]["stop"][0] < 35.0, "it waits behind the car"
    seen = {t["stop"][1] for t in waiting}
    assert {"G", "y", "r"} <= seen, f"the signal runs its plan again, saw {seen}"


def test_a_second_piece_like_one_already_there_is_refused():
    route = ["J17_J14", "J14_J11", "J11_J6"]
    amber = AmberOnApproach("J11", time_to_line=3.0)
    city = City(NET_FILE, 2, 0.0, load_car("civic"), route, set_pieces=(amber,))
    with city:
        city.start()
        with pytest.raises(CityError, match="already there"):
            city.add_set_piece(AmberOnApproach("J11", time_to_line=2.0))
        assert city.add_set_piece(StoppedCar("J17_J14", 300.0)) == "set_piece_1_stopped_car"
        with pytest.raises(CityError, match="already there"):
            city.add_set_piece(StoppedCar("J17_J14", 305.0))
        assert city.add_set_piece(StoppedCar("J17_J14", 320.0)) is not None


def test_a_slow_car_pulls_in_ahead_and_the_careful_autopilot_follows_it(tmp_path):
    piece = SlowCar("J2_J5", speed=30 / 3.6, ahead=20.0)  # on a 50 km/h street
    said = "a car driving at 30 km/h pulls in 20 m ahead of the car on J2_J5"
    assert describe_set_piece(piece) == said
    spec = find_lesson("first-drive").with_overrides(duration=130.0, traffic_vph=0.0)
    violations, ticks = _careful(tmp_path, dataclasses.replace(spec, set_pieces=(piece,)))
    assert violations == []
    on_edge = [t for t in ticks if t["edge"] == "J2_J5"]
    assert on_edge[1]["leader_gap"] == pytest.approx(20.0, abs=2.0), "it pulls in 20 m ahead"
    following = [t for t in on_edge if t["lane_pos"] > 150.0]
    assert following and max(t["speed"] for t in following) < 32 / 3.6, "held to its speed"
    assert min(t["leader_gap"] / t["speed"] for t in following) > 1.5, "two seconds behind"


def test_tailgating_a_slow_car_is_one_following_distance_fault(tmp_path):
    spec = find_lesson("first-drive").with_overrides(
        duration=130.0, traffic_vph=0.0, misbehave=("tailgate@edge=J2_J5",)
    )
    pieces = (SlowCar("J2_J5", speed=30 / 3.6, ahead=20.0),)
    violations, _ = _careful(tmp_path, dataclasses.replace(spec, set_pieces=pieces))
    assert [(v["rule"], v["edge"]) for v in violations] == [("following_distance", "J2_J5")]
