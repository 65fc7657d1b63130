"""Each rule's thresholds pinned from both sides with hand-built snapshots: just inside and just
outside, so a small change of a threshold makes a test fail. These are the cases that gave
false faults on networks other than the artificial city."""

from __future__ import annotations

import dataclasses
import math

import pytest
from rule_snapshots import drive, entry, foe, in_junction, leader, snap, stop, vehicle

from citydrive.physics import Controls
from citydrive.rules.base import LessonFacts
from citydrive.rules.collision import CollisionRule
from citydrive.rules.control import HesitationRule
from citydrive.rules.junctions import YieldRule
from citydrive.rules.lane_rules import LaneKeepingRule, OffRoadRule
from citydrive.rules.places import PlaceNames
from citydrive.rules.signalling import IndicatorRule
from citydrive.rules.signals import RedLightRule
from citydrive.rules.speeding import SpeedingRule
from citydrive.world.snapshot import JunctionExit

NAMES = PlaceNames({"E": "Elm Street"}, {"J7": "the junction of Elm Street and Oak Lane"})
FACTS = LessonFacts(car_length=4.4, car_width=1.7, route_edges=("E", "F"), places=NAMES)
KMH = 1 / 3.6


def ticks(n: int, start: float = 0.1) -> list[float]:
    return [round(start + 0.1 * i, 1) for i in range(n)]


# --- off road --------------------------------------------------------------------------


def off_road(beyond: float, seconds: float = 1.0) -> list:
    """Driving at 8 m/s with a corner `beyond` [m] past the edge for `seconds`, then on."""
    n = round(seconds / 0.1)
    away = [snap(t, 8.0, off_road_distance=beyond) for t in ticks(n)]
    back = [snap(t, 8.0, off_road_distance=0.0) for t in ticks(20, start=0.1 * (n + 1))]
    return drive(OffRoadRule(FACTS), away + back)


def test_off_road_fires_just_beyond_the_margin_with_the_worst_distance():
    assert off_road(0.45) == []
    found = off_road(0.55)
    assert len(found) == 1 and found[0].measured == pytest.approx(0.55)
    assert found[0].threshold == pytest.approx(0.5)
    assert found[0].message == "You drove 0.6 m beyond the edge of the road for 8 m."
    assert "on the road" not in found[0].message


def test_off_road_needs_the_margin_for_a_moment():
    def clipped(until: float) -> list:
        """A corner 2 m beyond the edge from t = 0.1 s to `until` [s], then on the road."""
        away = [snap(t, 8.0, off_road_distance=2.0) for t in (0.1, until)]
        back = [snap(round(until + 0.1 * i, 2), 8.0, off_road_distance=0.0) for i in range(1, 20)]
        return drive(OffRoadRule(FACTS), away + back)

    assert clipped(0.38) == []  # a corner clipped the kerb in a turn (0.28 s)
    assert len(clipped(0.42)) == 1  # 0.32 s


def test_off_road_worst_distance_of_the_episode():
    rule = OffRoadRule(FACTS)
    beyond = [0.6, 1.2, 3.1, 2.0, 0.8]
    away = [snap(t, 8.0, off_road_distance=b) for t, b in zip(ticks(5), beyond, strict=True)]
    back = [snap(t, 8.0, off_road_distance=0.0) for t in ticks(20, start=0.6)]
    found = drive(rule, away + back)
    assert [v.measured for v in found] == [pytest.approx(3.1)]
    assert found[0].message.startswith("You drove 3.1 m beyond the edge of the road")


def test_no_lane_from_sumo_is_not_off_road_on_the_drivable_area():
    # A car pointing across a lane in a tight turn: SUMO gives no lane, the footprint is on
    # the road.
    across = [
        snap(t, 4.0, lane_id=None, edge_id=None, lateral_offset=None, off_road_distance=0.0)
        for t in ticks(30)
    ]
    assert drive(OffRoadRule(FACTS), across) == []
    unmeasured = [snap(t, 4.0, lane_id=None, edge_id=None) for t in ticks(30)]
    assert drive(OffRoadRule(FACTS), unmeasured) == []


def test_lane_keeping_rests_while_the_car_is_off_the_road():
    # Leaving the road to the right: 1.2 s more than 0.6 m off the lane centre, the snapshot
    # still naming the lane; past 0.5 m beyond the road's edge it is the off-road fault alone.
    def leaving_the_road(beyond_after_half_a_second: float) -> list:
        drift = [snap(t, 10.0, lateral_offset=-1.0, off_road_distance=0.0) for t in ticks(5)]
        drift += [
            snap(t, 10.0, lateral_offset=-2.0, off_road_distance=beyond_after_half_a_second)
            for t in ticks(7, start=0.6)
        ]
        gone = [
            snap(t, 10.0, lane_id=None, edge_id=None, lateral_offset=None, off_road_distance=2.0)
            for t in ticks(20, start=1.3)
        ]
        return drive(LaneKeepingRule(FACTS), drift + gone)

    assert [v.rule for v in leaving_the_road(0.5)] == ["lane_keeping"]
    assert leaving_the_road(0.51) == []


# --- speeding inside a junction ---------------------------------------------------------


def through_junction(kmh: float, junction_limit_kmh: float) -> list:
    """From a 50 road through a junction whose snapshot limit is `junction_limit_kmh`."""
    before = [snap(0.1, 45 * KMH)]
    inside = [
        in_junction(t, kmh * KMH, speed_limit=junction_limit_kmh * KMH) for t in ticks(25, 0.2)
    ]
    return drive(SpeedingRule(FACTS), before + inside)


def test_junction_limit_is_the_higher_of_the_roads_in_and_out():
    # into a 70 road: the limit in the junction is 70, the tolerance 5 % (3.5 km/h)
    assert through_junction(73.3, 70.0) == []
    found = through_junction(73.7, 70.0)
    assert len(found) == 1 and found[0].context["limit_kmh"] == pytest.approx(70.0)


def test_a_low_internal_lane_speed_is_no_limit():
    # SUMO's 10 km/h turn speed in the junction: the 50 of the road it came from holds
    assert through_junction(52.8, 10.0) == []
    found = through_junction(53.2, 10.0)
    assert len(found) == 1 and found[0].context["limit_kmh"] == pytest.approx(50.0)


# --- failure to yield --------------------------------------------------------------------


def yield_passage(
    deceleration: float,
    *,
    priority: bool = True,
    distance: float = 20.0,
    state: str = "m",
    braking_before: float = 0.0,
) -> list:
    """The car enters over a link in `state` at t = 1.0; a foe `distance` from its line
    (with or without `priority`) brakes at `braking_before` up to the entry, then at
    `deceleration`."""
    foes = (foe("foe", distance, priority),)
    speed, out = 14.0, []
    for i, t in enumerate(ticks(30)):
        decel = braking_before if t <= 1.0 else deceleration
        speed = max(speed - decel * 0.1, 0.0) if i else speed
        nearby = (vehicle("foe", 20.0, 0.5 * i, math.pi / 2, speed),)
        if t < 1.0:
            out.append(snap(t, 4.0, nearby=nearby, junction_foes=foes))
        else:
            first = t == 1.0
            out.append(
                in_junction(
                    t,
                    4.0,
                    junction_entry=entry(state, tls=None) if first else None,
                    nearby=nearby,
                    junction_foes=foes,
                )
            )
    return drive(YieldRule(FACTS), out)


def test_yield_foe_deceleration_threshold():
    assert yield_passage(2.9) == []
    found = yield_passage(3.1)
    assert len(found) == 1 and found[0].measured == pytest.approx(3.1)
    assert found[0].context["other_vehicle"] == "foe" and found[0].severity == "serious"
    assert [v.severity for v in yield_passage(6.1)] == ["dangerous"]
    assert [v.severity for v in yield_passage(5.9)] == ["serious"]


def test_yield_only_to_a_foe_with_priority_over_the_car():
    assert yield_passage(5.0, priority=False) == []  # it had to give way itself
    assert yield_passage(5.0, state="M") == []  # the car was on the major road
    assert len(yield_passage(5.0, state="=")) == 1  # right before left, foe from the right


def test_yield_foe_already_braking_before_the_entry_is_not_the_cars_doing():
    # e.g. slowing for a roundabout's own speed before the car crossed its line
    assert yield_passage(5.0, braking_before=3.5) == []
    assert len(yield_passage(5.0, braking_before=2.5)) == 1


def test_yield_foe_must_be_near_the_junction():
    assert len(yield_passage(5.0, distance=39.0)) == 1
    assert yield_passage(5.0, distance=41.0) == []
    assert yield_passage(5.0, distance=-1.0) == []  # already past its line: not for the car


# --- hesitation -------------------------------------------------------------------------


def crawl(speed: float, seconds: float = 15.0, **fields) -> list:
    """Moving off at 8 m/s for a second, then `speed` [m/s] for `seconds` on a 50 road."""
    moving = [snap(t, 8.0) for t in ticks(10)]
    slow = [snap(t, speed, **fields) for t in ticks(round(seconds / 0.1), start=1.1)]
    return drive(HesitationRule(FACTS), moving + slow)


def test_hesitation_against_the_safe_speed_of_a_curve():
    # curvature 0.02 1/m: sqrt(2.0 / 0.02) = 10 m/s allowed, 40 % of it is 4.0 m/s
    assert crawl(4.05, curvature_ahead=0.02) == []
    assert len(crawl(3.95, curvature_ahead=0.02)) == 1
    # on the straight the limit (13.9 m/s) sets it: 4.05 m/s is far too slow
    assert len(crawl(4.05, curvature_ahead=0.0)) == 1


def test_hesitation_rests_behind_a_leader_within_a_few_seconds():
    # 4 s at 50 km/h is 55.6 m
    assert crawl(2.0, leader=leader(55.0, 2.0)) == []
    assert len(crawl(2.0, leader=leader(56.5, 2.0))) == 1


def test_hesitation_rests_near_a_stop_line():
    assert crawl(2.0, next_stop=stop(39.0, "M", tls=None)) == []
    assert len(crawl(2.0, next_stop=stop(41.0, "M", tls=None))) == 1


def test_hesitation_goes_with_slower_traffic_ahead():
    # traffic ahead at 5 m/s: 40 % of it is 2.0 m/s
    def traffic(speed):
        ahead = (vehicle("t1", 30.0, 0.0, 0.0, 5.0), vehicle("t2", 50.0, 3.2, 0.0, 5.0))
        return crawl(speed, nearby=ahead)

    assert traffic(2.1) == []
    assert len(traffic(1.9)) == 1
    oncoming = (vehicle("o1", 30.0, 3.2, math.pi, 5.0),)
    assert len(crawl(2.1, nearby=oncoming)) == 1  # oncoming traffic sets no pace


def test_no_hesitation_before_the_first_move_off():
    def start(peak: float) -> list:
        creep = [snap(t, peak if t < 1.0 else 0.0) for t in ticks(200)]
        return drive(HesitationRule(FACTS), creep)

    assert start(0.47) == []  # still getting ready: not yet moved off
    assert len(start(0.53)) == 1  # moved off, then stood on a free road


def test_no_hesitation_once_stopped_at_the_end_of_the_route():
    arriving = [snap(t, 8.0) for t in ticks(10)]
    arrived = [snap(t, 0.0, edge_id="F", lane_id="F_0", at_route_end=True) for t in ticks(200, 1.1)]
    assert drive(HesitationRule(FACTS), arriving + arrived) == []
    not_the_end = [snap(t, 0.0, edge_id="F", lane_id="F_0") for t in ticks(200, 1.1)]
    assert len(drive(HesitationRule(FACTS), arriving + not_the_end)) == 1


# --- collision --------------------------------------------------------------------------


def contacts(times: list[float], others: tuple[str, ...] = ("bg1",)) -> list:
    return drive(CollisionRule(FACTS), [snap(t, 5.0, collisions=others) for t in times])


def test_collision_after_a_separation_is_a_new_one():
    touching = [round(1.0 + 0.1 * i, 1) for i in range(6)]  # 1.0 .. 1.5 s
    assert len(contacts([*touching, 2.4])) == 1  # 0.9 s after the last contact: the same
    again = contacts([*touching, 2.5])  # 1.0 s after: a new contact
    assert [v.t_start for v in again] == [1.0, 2.5]
    # continuous contact for long is one collision
    assert len(contacts([round(1.0 + 0.1 * i, 1) for i in range(100)])) == 1


def test_collision_with_another_vehicle_during_a_contact_is_new():
    rule = CollisionRule(FACTS)
    touching = [snap(1.0, 5.0, collisions=("bg1",)), snap(1.1, 5.0, collisions=("bg1", "bg2"))]
    found = drive(rule, touching)
    assert [v.context["other_vehicle"] for v in found] == ["bg1", "bg2"]


# --- lane change hysteresis -------------------------------------------------------------


def swerve(offset_in_new_lane: float, back_after: float | None = None, controls=None) -> list:
    """From E_0 into E_1 with the front at `offset_in_new_lane` [m] from E_1's centre (lanes
    3.2 m wide), then back into E_0 `back_after` [s] later (never if None)."""
    out = [snap(t, 10.0, lane_id="E_0", lateral_offset=0.8) for t in ticks(10)]
    out += [snap(1.1, 10.0, lane_id="E_1", lateral_offset=-1.55)]  # just over the line
    out += [snap(t, 10.0, lane_id="E_1", lateral_offset=offset_in_new_lane) for t in ticks(5, 1.2)]
    if back_after is not None:
        out += [snap(t, 10.0, lane_id="E_1", lateral_offset=0.0) for t in ticks(5, 1.7)]
        later = round(1.2 + back_after, 1)
        out += [snap(t, 10.0, lane_id="E_0", lateral_offset=0.0) for t in ticks(20, later)]
    rule, decided = IndicatorRule(FACTS), []
    for s in out:
        c = controls(s.t) if controls else Controls()
        decided += [e.violation for e in rule.check(s, c) if e.final]
    return decided


def test_lane_change_counts_once_well_into_the_new_lane():
    # hysteresis 0.5 m: the front must be 0.5 m past the line (1.1 m from the centre)
    assert swerve(-1.13) == []
    found = swerve(-1.07)
    assert [v.message for v in found] == [
        "You changed lanes to the left on Elm Street without indicating."
    ]


def test_a_swerve_and_back_is_one_fault():
    assert len(swerve(-0.5, back_after=4.8)) == 1
    assert len(swerve(-0.5, back_after=5.2)) == 2  # back after long: a second change


def test_lane_change_judged_by_the_indicator_when_crossing_the_line():
    # indicating left for 2 s, switched off as the front crossed the line
    def left_until(t: float) -> Controls:
        return Controls(indicator="left" if t <= 1.1 else "off")

    assert swerve(-0.5, controls=left_until) == []


# --- red light ----------------------------------------------------------------------------


def red_passage(over: list[float], signals=None, exit_to: str | None = None) -> list:
    """Entering on red at t = 1.0, then the front `over` [m] beyond the line tick by tick."""
    on_red = dataclasses.replace(entry("r"), tls_link_index=0)
    out = [in_junction(1.0, 3.0, junction_entry=on_red, past_stop_line=over[0])]
    for i, beyond in enumerate(over[1:], start=1):
        out.append(
            in_junction(
                round(1.0 + 0.1 * i, 1),
                0.0 if beyond == over[i - 1] else 3.0,
                past_stop_line=beyond,
                signals=signals(i) if signals else {},
            )
        )
    if exit_to is not None:
        t = round(1.0 + 0.1 * len(over), 1)
        out.append(
            snap(
                t,
                -1.0,
                lane_id=exit_to,
                edge_id=exit_to.rsplit("_", 1)[0],
                junction_exit=JunctionExit("J7", "E_0", exit_to, None, "r", "J7", 1.0),
            )
        )
    return drive(RedLightRule(FACTS), out)


def test_red_light_standing_over_the_line():
    creep = [0.3, 0.8, 1.3, 1.9]
    assert red_passage(creep + [1.9] * 40) == []
    found = red_passage([0.3, 0.8, 1.3, 2.1] + [2.1] * 40)
    assert len(found) == 1 and found[0].t_start == pytest.approx(1.0)
    # the issue: standing 4 m over the line
    assert len(red_passage([0.5, 1.5, 2.5, 3.5, 4.0] + [4.0] * 40)) == 1


def test_red_light_crossed_junction_counts_even_if_short():
    assert len(red_passage([0.4, 0.9, 1.4], exit_to="F_0")) == 1
    assert red_passage([0.4, 0.9, 0.4, -0.3], exit_to="E_0") == []  # backed out onto its lane


def test_red_light_waiting_over_the_line_until_green_is_no_fault():
    def lights(i: int) -> dict:
        return {"J7": "r" if i < 10 else "G"}

    over = [0.3, 0.8, 1.3] + [1.3] * 20 + [1.3 + 0.5 * k for k in range(1, 20)]
    assert red_passage(over, signals=lights) == []
    assert len(red_passage(over, signals=lambda i: {"J7": "r"})) == 1


def test_entry_tls_link_index_is_read_from_the_signal_states():
    e = dataclasses.replace(entry("r"), tls_link_index=2)
    rule = RedLightRule(FACTS)
    out = [in_junction(1.0, 3.0, junction_entry=e, past_stop_line=0.5, signals={"J7": "rrr"})]
    out += [
        in_junction(1.1, 0.0, past_stop_line=1.0, signals={"J7": "rrG"}),
        in_junction(1.2, 3.0, past_stop_line=3.0, signals={"J7": "rrG"}),
    ]
    assert drive(rule, out) == []
