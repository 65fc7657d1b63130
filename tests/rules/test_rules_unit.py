"""Rules from hand-built snapshots: the edge cases an examiner cares about."""

from __future__ import annotations

import dataclasses
import math

import pytest
from rule_snapshots import drive, entry, foe, in_junction, leader, leaving, snap, stop, vehicle

from citydrive.physics import Controls
from citydrive.rules.base import LessonFacts
from citydrive.rules.collision import CollisionRule
from citydrive.rules.control import HarshBrakingRule, HesitationRule, RouteRule, StallRule
from citydrive.rules.following import FollowingDistanceRule
from citydrive.rules.junctions import JunctionStopRule, StopSignRule, YieldRule
from citydrive.rules.lane_rules import LaneKeepingRule, OffRoadRule, WrongWayRule
from citydrive.rules.places import PlaceNames
from citydrive.rules.signalling import IndicatorRule
from citydrive.rules.signals import AmberRule, RedLightRule
from citydrive.rules.speeding import SpeedingRule
from citydrive.world.snapshot import NearbyVehicle

NAMES = PlaceNames({"E": "Elm Street"}, {"J7": "the junction of Elm Street and Oak Lane"})
FACTS = LessonFacts(car_length=4.4, car_width=1.7, route_edges=("E", "F"), places=NAMES)
TICKS = [round(0.1 * i, 1) for i in range(1, 301)]


def test_red_light_counts_once_the_rear_is_over_the_line():
    rule = RedLightRule(FACTS)
    approach = [snap(t, 5.0, next_stop=stop(5.0 - 5.0 * (t - 0.9), "r")) for t in TICKS[:10]]
    crossing = [in_junction(1.1, 5.0, junction_entry=entry("r"), odometer=100.0)]
    inside = [in_junction(1.1 + 0.1 * i, 5.0, odometer=100.0 + 0.5 * i) for i in range(1, 12)]
    found = drive(rule, approach + crossing + inside)
    assert len(found) == 1
    assert found[0].t_start == pytest.approx(1.1) and found[0].context["junction"] == "J7"
    assert (
        found[0].message
        == "You crossed the stop line at the junction of Elm Street and Oak Lane on red."
    )


def test_red_light_front_over_the_line_but_rear_not_is_no_violation():
    rule = RedLightRule(FACTS)
    creep = [in_junction(1.0, 0.5, junction_entry=entry("r"), odometer=100.0)]
    creep += [in_junction(1.0 + 0.1 * i, 0.0, odometer=101.5) for i in range(1, 50)]
    assert drive(rule, creep) == []


def test_green_and_amber_are_not_red():
    for state in ("G", "y"):
        rule = RedLightRule(FACTS)
        ticks = [in_junction(1.0, 5.0, junction_entry=entry(state), odometer=0.0)]
        ticks += [in_junction(1.0 + 0.1 * i, 5.0, odometer=0.5 * i) for i in range(1, 20)]
        assert drive(rule, ticks) == []


def test_amber_dilemma_zone():
    # 13.9 m/s (50 km/h) needs 0.5 s x v + v^2 / 5.6 = 41.4 m to stop comfortably.
    def crossing(distance_at_onset: float):
        rule = AmberRule(FACTS)
        ticks = [snap(1.0, 13.9, next_stop=stop(distance_at_onset, "y"))]
        ticks += [in_junction(2.0, 13.9, junction_entry=entry("y"))]
        return drive(rule, ticks)

    assert crossing(30.0) == []  # in the dilemma zone: going on is right
    minor = crossing(60.0)
    assert [v.severity for v in minor] == ["minor"] and minor[0].threshold == pytest.approx(
        41.4, abs=0.2
    )
    assert [v.severity for v in crossing(100.0)] == ["serious"]  # could easily have stopped


def test_stop_sign_needs_a_full_stop_in_the_zone():
    def passage(slowest: float):
        rule = StopSignRule(FACTS)
        ticks = [
            snap(0.1 * i, max(slowest, 3.0 - 0.1 * i), next_stop=stop(4.0 - 0.1 * i, "s", tls=None))
            for i in range(30)
        ]
        ticks += [in_junction(3.1, 1.0, junction_entry=entry("s", tls=None))]
        return drive(rule, ticks)

    assert passage(0.0) == []
    rolled = passage(1.2)
    assert len(rolled) == 1 and rolled[0].measured == pytest.approx(1.2)
    assert "stop sign of the junction of Elm Street and Oak Lane" in rolled[0].message


def test_speeding_that_dips_under_the_limit_for_one_tick_is_one_episode():
    rule = SpeedingRule(FACTS)
    limit = 50 / 3.6
    speeds = [limit + 5.0] * 30 + [limit - 0.5] + [limit + 5.0] * 30 + [limit - 1.0] * 20
    found = drive(rule, [snap(0.1 * (i + 1), v) for i, v in enumerate(speeds)])
    assert len(found) == 1
    assert found[0].measured == pytest.approx(5.0, abs=1e-6)
    assert found[0].t_start == pytest.approx(0.1) and found[0].t_end == pytest.approx(6.2)


def test_speeding_bands_and_junction_limits():
    limit = 50 / 3.6
    for excess, severity in ((0.2, "minor"), (0.4, "serious"), (0.6, "dangerous")):
        found = drive(
            SpeedingRule(FACTS), [snap(0.1 * (i + 1), limit * (1 + excess)) for i in range(30)]
        )
        assert [v.severity for v in found] == [severity]
    # Inside a junction the lane's speed is a turn speed, not a limit: the road's limit holds.
    ticks = [snap(0.1, 13.0)] + [in_junction(0.1 * i, 13.0, speed_limit=6.0) for i in range(2, 30)]
    assert drive(SpeedingRule(FACTS), ticks) == []


def test_collision_once_per_vehicle_and_not_when_standing():
    rule = CollisionRule(FACTS)
    moving = [snap(1.0 + 0.1 * i, 5.0, collisions=("bg1",)) for i in range(10)]
    later = [snap(20.0, 5.0, x=50.0, collisions=("bg1", "bg2"))]
    found = drive(rule, moving + later)
    assert [(v.context["other_vehicle"], v.t_start) for v in found] == [
        ("bg1", 1.0),
        ("bg1", 20.0),
        ("bg2", 20.0),
    ]
    standing = CollisionRule(FACTS)
    assert drive(standing, [snap(1.0 + 0.1 * i, 0.0, collisions=("bg3",)) for i in range(10)]) == []


def test_wrong_way_but_not_reversing():
    against = [snap(0.1 * (i + 1), 8.0, heading_error=math.pi) for i in range(40)]
    found = drive(WrongWayRule(FACTS), against)
    assert len(found) == 1 and found[0].severity == "serious"
    # Facing against the lane while reversing means moving with the lane: no fault.
    reversing = [snap(0.1 * (i + 1), -2.0, heading_error=math.pi) for i in range(40)]
    assert drive(WrongWayRule(FACTS), reversing) == []


def test_passing_a_broken_down_car_on_the_other_side_is_not_wrong_way():
    """The car (heading east, x = 8 t) on the opposite lane passes a car standing 3.2 m to its
    right at x = 30: no fault with the hazard lights on, a fault without them."""

    def passing(signals: int) -> list:
        standing = NearbyVehicle("bd1", 30.0, -3.2, 0.0, 0.0, 4.5, 1.8, signals)
        return [
            snap(0.1 * (i + 1), 8.0, x=0.8 * (i + 1), heading_error=math.pi, nearby=(standing,))
            for i in range(60)
        ]

    one_lane_each_way = dataclasses.replace(FACTS, passable_roads=frozenset({"E"}))
    assert drive(WrongWayRule(one_lane_each_way), passing(signals=4)) == []  # hazard lights
    assert len(drive(WrongWayRule(one_lane_each_way), passing(signals=0))) == 1
    # on a wider road the car is passed in the learner's own second lane, not against traffic
    assert len(drive(WrongWayRule(FACTS), passing(signals=4))) == 1


def test_following_distance_needs_a_close_leader_for_long():
    close = [snap(0.1 * (i + 1), 15.0, leader=leader(10.0, 15.0)) for i in range(40)]
    found = drive(FollowingDistanceRule(FACTS), close)
    assert len(found) == 1 and found[0].context["other_vehicle"] == "car1"
    brief = [
        snap(0.1 * (i + 1), 15.0, leader=leader(10.0, 15.0) if i < 15 else None) for i in range(40)
    ]
    assert drive(FollowingDistanceRule(FACTS), brief) == []
    # No leader (a vehicle behind when driving the wrong way is not reported as one).
    assert drive(FollowingDistanceRule(FACTS), [snap(0.1 * (i + 1), 15.0) for i in range(40)]) == []


def test_off_road_and_lane_keeping():
    off = [
        snap(0.1 * (i + 1), 8.0, lane_id=None, edge_id=None, off_road_distance=2.0)
        for i in range(20)
    ]
    back = [snap(2.1 + 0.1 * i, 8.0, off_road_distance=0.0) for i in range(20)]
    found = drive(OffRoadRule(FACTS), off + back)
    assert len(found) == 1 and found[0].rule == "off_road"
    drifting = [snap(0.1 * (i + 1), 10.0, lateral_offset=0.9) for i in range(30)]
    assert [v.rule for v in drive(LaneKeepingRule(FACTS), drifting)] == ["lane_keeping"]
    signalled = drive(LaneKeepingRule(FACTS), drifting, Controls(indicator="left"))
    assert signalled == []


def test_indicator_before_turns_and_lane_changes():
    def turn(indicator_from: float | None):
        rule = IndicatorRule(FACTS)
        decided = []
        for t in TICKS[:40]:
            controls = Controls(
                indicator="right" if indicator_from is not None and t >= indicator_from else "off"
            )
            s = snap(t, 8.0)
            if t == 3.0:
                s = in_junction(t, 6.0, junction_entry=entry("M", direction="r"))
            elif t == 3.5:
                s = snap(t, 6.0, lane_id="F_0", edge_id="F", junction_exit=leaving("r"))
            decided += [e.violation for e in rule.check(s, controls) if e.final]
        return decided

    assert turn(1.0) == []
    assert len(turn(2.5)) == 1  # only 0.5 s before the turn
    assert len(turn(None)) == 1
    rule = IndicatorRule(FACTS)
    change = [snap(0.1 * (i + 1), 10.0, lane_id="E_0" if i < 20 else "E_1") for i in range(30)]
    assert [v.message for v in drive(rule, change)] == [
        "You changed lanes to the left on Elm Street without indicating."
    ]


def test_failure_to_yield_when_a_priority_foe_brakes_hard():
    def passage(foe_deceleration: float):
        rule = YieldRule(FACTS)
        foes = (foe("foe", 20.0),)
        ticks = [snap(0.9, 4.0, nearby=(vehicle("foe", 20.0, 0.0, math.pi / 2, 12.0),))]
        ticks += [
            in_junction(
                1.0,
                4.0,
                junction_entry=entry("m"),
                nearby=(vehicle("foe", 20.0, 1.0, math.pi / 2, 12.0),),
                junction_foes=foes,
            )
        ]
        speed = 12.0
        for i in range(1, 10):
            speed = max(speed - foe_deceleration * 0.1, 0.0)
            ticks.append(
                in_junction(
                    1.0 + 0.1 * i,
                    4.0,
                    nearby=(vehicle("foe", 20.0, 1.0 + i, math.pi / 2, speed),),
                    junction_foes=foes,
                )
            )
        return drive(rule, ticks)

    assert passage(1.0) == []
    serious = passage(4.0)
    assert [v.severity for v in serious] == ["serious"] and serious[0].context[
        "other_vehicle"
    ] == "foe"
    assert [v.severity for v in passage(8.0)] == ["dangerous"]


def test_harsh_braking_once_per_stop_and_stalling():
    hard = [snap(0.1 * (i + 1), 12.0 - 0.6 * i, acceleration=-6.0) for i in range(10)]
    assert len(drive(HarshBrakingRule(FACTS), hard)) == 1
    gentle = [snap(0.1 * (i + 1), 12.0 - 0.3 * i, acceleration=-3.0) for i in range(10)]
    assert drive(HarshBrakingRule(FACTS), gentle) == []
    assert drive(HarshBrakingRule(FACTS), hard, Controls(indicator="hazard")) == []
    stall = [
        snap(0.1, 0.0),
        snap(0.2, 0.0, engine_running=False),
        snap(0.3, 0.0, engine_running=False),
    ]
    assert [v.rule for v in drive(StallRule(FACTS), stall)] == ["stall"]


def test_standing_in_a_junction_unless_blocked():
    standing = [in_junction(0.1 * (i + 1), 0.0) for i in range(40)]
    assert len(drive(JunctionStopRule(FACTS), standing)) == 1
    blocked = [in_junction(0.1 * (i + 1), 0.0, leader=leader(3.0, 0.0)) for i in range(40)]
    assert drive(JunctionStopRule(FACTS), blocked) == []


def test_hesitation_and_leaving_the_route():
    crawling = [snap(0.1 * (i + 1), 2.0) for i in range(150)]
    assert [v.rule for v in drive(HesitationRule(FACTS), crawling)] == ["hesitation"]
    queue = [snap(0.1 * (i + 1), 2.0, leader=leader(8.0, 2.0)) for i in range(150)]
    assert drive(HesitationRule(FACTS), queue) == []
    away = [snap(0.1 * (i + 1), 8.0, edge_id="G", lane_id="G_0") for i in range(30)]
    found = drive(RouteRule(FACTS), away)
    assert [(v.rule, v.severity) for v in found] == [("off_route", "advice")]
