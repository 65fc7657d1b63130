"""The HUD's memory: which warning the banner shows and for how long, the instructor's
messages, and the next turn of the route from real snapshots."""

from __future__ import annotations

import itertools
import math
from types import SimpleNamespace

import pytest

from citydrive.lesson.control import InstructorMessage
from citydrive.physics.types import VehicleState
from citydrive.rules.book import WARNING_COOL_DOWN, Warning
from citydrive.rules.violation import SEVERITIES
from citydrive.viewer.hud_state import (
    BANNER_MIN_TIME,
    BANNER_TIME,
    MESSAGE_TIME,
    SEVERITY_RANK,
    BannerTracker,
    MessageTracker,
)
from citydrive.viewer.next_turn import NextTurn, RouteGuide
from citydrive.viewer.road_limit import RoadLimit
from citydrive.world.route_path import RoutePath, path_turn_radius


def warning(t: float, severity: str, rule: str = "speeding") -> Warning:
    return Warning(t, rule, severity, f"{rule} ({severity})")


def test_the_banner_follows_the_rules_severities_and_cool_down():
    assert tuple(sorted(SEVERITY_RANK, key=SEVERITY_RANK.get)) == SEVERITIES
    assert BANNER_TIME == WARNING_COOL_DOWN


def test_the_most_severe_warning_wins_and_fades_after_the_cool_down():
    tracker = BannerTracker()
    assert tracker.banner(0.0) is None
    tracker.update(10.0, [warning(10.0, "minor"), warning(10.0, "dangerous", "collision")])
    assert tracker.banner(10.0).severity == "dangerous"
    assert tracker.banner(10.0).alpha == 1.0
    tracker.update(10.5, [warning(10.5, "advice", "advice_red_ahead")])
    assert tracker.banner(10.5).rule == "collision"  # a milder one waits its turn
    assert 0.0 < tracker.banner(10.0 + BANNER_TIME - 0.5).alpha < 1.0
    assert tracker.banner(10.0 + BANNER_TIME) is None
    tracker.update(20.0, [warning(20.0, "dangerous", "collision")])
    tracker.update(20.0 + BANNER_MIN_TIME, [warning(21.5, "advice", "advice_red_ahead")])
    assert tracker.banner(21.6).rule == "advice_red_ahead"


def test_instructor_messages_show_for_a_while_and_notes_never():
    messages = MessageTracker()
    messages.update(1.0, [InstructorMessage("Mirror, signal, manoeuvre")])
    messages.update(2.0, [InstructorMessage("nervous at junctions", note=True)])
    assert [text for text, _ in messages.lines(2.0)] == ["Mirror, signal, manoeuvre"]
    messages.update(1.0 + MESSAGE_TIME, [])
    assert messages.lines(1.0 + MESSAGE_TIME) == []


def _guide(geometry, car, route):
    return RouteGuide(geometry, RoutePath(geometry, route, path_turn_radius(car), car), car)


def test_the_next_turn_of_the_route_and_its_distance(recorded, geometry):
    car = recorded.info.car
    guide = _guide(geometry, car, recorded.info.route)
    first = recorded.ticks[0]
    turn = guide.update(first.state)
    # signals-and-stops: straight over J14 and J11, then left at J6 onto J6_J5
    left = next(t for t in guide.path.turns if t.direction == "l")
    assert left.junction_id == "J6"
    assert turn == NextTurn(
        "left",
        pytest.approx(left.at - guide.along),
        "J6_J5",
        geometry.net.getEdge("J6_J5").getName(),
    )
    assert turn.street and turn.text.startswith("Turn left in ")
    distances = [guide.update(t.state).distance for t in recorded.ticks[:600]]
    assert all(b <= a + 1e-6 for a, b in itertools.pairwise(distances))


def test_passing_on_the_other_side_of_the_road_keeps_the_next_turn_of_the_route(recorded, geometry):
    car = recorded.info.car
    route = recorded.info.route
    on_lane, passing = _guide(geometry, car, route), _guide(geometry, car, route)
    lane = geometry.start_lane("J14_J11")
    x, y, heading = geometry.lane_pose(lane, geometry.lane(lane).length / 2)
    across = geometry.lane_width(lane)  # the lane the other way, beside it
    state = VehicleState(x=x, y=y, heading=heading)
    moved = VehicleState(
        x=x - across * math.sin(heading), y=y + across * math.cos(heading), heading=heading
    )
    own, other = on_lane.update(state), passing.update(moved)
    assert other.action == own.action == "left"
    assert other.distance == pytest.approx(own.distance, abs=2.0)
    assert other.distance > 300.0  # not "now"


def test_the_end_of_the_route_is_announced(recorded, geometry):
    car = recorded.info.car
    guide = _guide(geometry, car, ["J14_J11"])
    lane = geometry.start_lane("J14_J11")
    x, y, heading = geometry.lane_pose(lane, 0.0)
    rear_to_front = car.cg_to_rear_axle + car.length / 2
    start = VehicleState(x=x + car.cg_to_rear_axle * math.cos(heading), y=y, heading=heading)
    turn = guide.update(start)
    assert turn.action == "end"
    assert turn.distance == pytest.approx(guide.path.length - rear_to_front, abs=1.5)


def test_the_limit_shown_is_the_roads_never_a_junctions_internal_speed(recorded, geometry):
    limit = RoadLimit(geometry)
    inside = [t.snapshot for t in recorded.ticks if (t.snapshot.lane_id or "").startswith(":")]
    assert inside, "the lesson crosses junctions"
    shown = []
    for tick in recorded.ticks:
        shown.append(limit.update(tick.snapshot))
        lane = tick.snapshot.lane_id
        if lane and not lane.startswith(":"):
            assert shown[-1] == geometry.speed_limit(lane)
    # a turn whose internal lane is slower than both roads (SUMO's design speed)
    link = next(
        c
        for edge in geometry.passenger_edges
        for c in geometry.edge_connections(edge)
        if c.via_lane
        and geometry.speed_limit(c.via_lane)
        < min(geometry.speed_limit(c.from_lane), geometry.speed_limit(c.to_lane))
    )
    road = SimpleNamespace(lane_id=link.from_lane)
    turning = SimpleNamespace(lane_id=link.via_lane)
    after = SimpleNamespace(lane_id=link.to_lane)
    limit = RoadLimit(geometry)
    assert [limit.update(s) for s in (road, turning, after)] == [
        geometry.speed_limit(link.from_lane),
        geometry.speed_limit(link.from_lane),
        geometry.speed_limit(link.to_lane),
    ]


@pytest.mark.parametrize(
    ("turn", "text"),
    [
        (NextTurn("left", 123.0), "Turn left in 120 m"),
        (NextTurn("slight right", 640.0), "Bear right in 650 m"),
        (NextTurn("U-turn", 2.0), "Make a U-turn now"),
        (NextTurn("end", 48.0), "End of the route in 50 m"),
    ],
)
def test_the_next_turn_is_said_plainly_with_a_rounded_distance(turn, text):
    assert turn.text == text
