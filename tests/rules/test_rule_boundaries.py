"""Each threshold pinned: just inside it no fault, just outside it a fault, so that moving
the threshold by 20 % fails a test (`tools/mutate_thresholds.py` checks it)."""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable
from typing import NamedTuple

import pytest
from rule_snapshots import drive, entry, foe, in_junction, leader, leaving, snap, stop, vehicle

from citydrive.physics import Controls
from citydrive.rules.base import LessonFacts
from citydrive.rules.collision import CollisionRule
from citydrive.rules.control import HarshBrakingRule, HesitationRule, RouteRule
from citydrive.rules.following import FollowingDistanceRule
from citydrive.rules.junctions import JunctionStopRule, StopSignRule, YieldRule
from citydrive.rules.lane_rules import LaneKeepingRule, OffRoadRule, WrongWayRule
from citydrive.rules.signalling import IndicatorRule
from citydrive.rules.signals import AmberRule
from citydrive.rules.speeding import SpeedingRule
from citydrive.world.snapshot import HAZARD_BIT, NearbyVehicle, WorldSnapshot

FACTS = LessonFacts(car_length=4.4, car_width=1.7, route_edges=("E", "F"))
KMH = 1 / 3.6


def _ticks(start: float, seconds: float) -> list[float]:
    return [round(start + 0.1 * k, 1) for k in range(round(seconds * 10))]


# --- harsh braking: 5 m/s² under 5 m/s, 4 between, 3.5 above 20 m/s --------------------


def _braking(speed_before: float, deceleration: float) -> list:
    """One tick braking at `deceleration` [m/s²] from `speed_before` [m/s]."""
    after = speed_before - 0.1 * deceleration
    return drive(HarshBrakingRule(FACTS), [snap(0.1, after, acceleration=-deceleration)])


@pytest.mark.parametrize(
    ("speed", "allowed"),
    [(2.5, 5.0), (4.5, 5.0), (5.5, 4.0), (12.0, 4.0), (18.5, 4.0), (21.5, 3.5), (30.0, 3.5)],
)
def test_harsh_braking_fires_just_over_the_banded_limit(speed, allowed):
    assert _braking(speed, allowed * 0.97) == []
    assert [v.rule for v in _braking(speed, allowed * 1.03)] == ["harsh_braking"]


def test_one_stop_is_one_harsh_braking_until_the_brake_eases_under_1_5():
    rule = HarshBrakingRule(FACTS)
    pattern = [(5.0, 5.5), (1.4, 5.0), (5.0, 4.5)]  # deceleration, speed
    eased = [snap(0.1 * (i + 1), v, acceleration=-a) for i, (a, v) in enumerate(pattern)]
    assert len(drive(rule, eased)) == 2
    pattern = [(5.0, 5.5), (1.6, 5.0), (5.0, 4.5)]
    held = [snap(0.1 * (i + 1), v, acceleration=-a) for i, (a, v) in enumerate(pattern)]
    assert len(drive(HarshBrakingRule(FACTS), held)) == 1


# --- following distance: under 1 s of headway, above 5 m/s, for 2 s ---------------------


def _following(speed: float, headway: float, seconds: float = 3.0) -> list:
    ticks = [snap(t, speed, leader=leader(speed * headway, speed)) for t in _ticks(0.1, seconds)]
    return drive(FollowingDistanceRule(FACTS), ticks)


def test_following_distance_fires_just_under_a_second_of_headway():
    assert _following(12.0, 1.03) == []
    assert [v.rule for v in _following(12.0, 0.97)] == ["following_distance"]


def test_following_distance_rests_below_5_m_s():
    assert _following(4.8, 0.5) == []
    assert [v.rule for v in _following(5.2, 0.5)] == ["following_distance"]


def test_following_distance_needs_two_seconds():
    assert _following(12.0, 0.8, seconds=1.8) == []
    assert [v.rule for v in _following(12.0, 0.8, seconds=2.3)] == ["following_distance"]


# --- collision: not at fault when standing (under 0.1 m/s) ---------------------------------


def test_a_collision_is_the_cars_fault_from_0_1_m_s():
    def hit(speed: float) -> list:
        return drive(CollisionRule(FACTS), [snap(0.1, speed, collisions=("bg1",))])

    assert hit(0.09) == []
    assert [v.rule for v in hit(0.11)] == ["collision"]


# --- indicators: on for 1 s or 30 m before a turn --------------------------------------


def _turn_signalled_for(seconds: float, speed: float) -> list:
    """Right indicator on `seconds` before the stop line of a right turn at `speed`."""
    rule = IndicatorRule(FACTS)
    decided = []
    line = 5.0
    for t in _ticks(0.1, 6.0):
        on = t >= round(line - seconds, 1) - 1e-9
        controls = Controls(indicator="right" if on else "off")
        s = snap(t, speed, odometer=speed * t)
        if abs(t - line) < 1e-9:
            s = in_junction(t, speed, junction_entry=entry("M", direction="r"), odometer=speed * t)
        elif abs(t - (line + 0.5)) < 1e-9:
            s = snap(t, speed, lane_id="F_0", edge_id="F", junction_exit=leaving("r"))
        decided += [e.violation for e in rule.check(s, controls) if e.final]
    return decided


def test_an_indicator_must_be_on_a_second_before_a_turn():
    assert _turn_signalled_for(1.1, 8.0) == []
    assert [v.rule for v in _turn_signalled_for(0.9, 8.0)] == ["indicator"]


def test_or_thirty_metres_before_it():
    assert _turn_signalled_for(0.8, 40.0) == []  # 32 m
    assert [v.rule for v in _turn_signalled_for(0.7, 40.0)] == ["indicator"]  # 28 m


# --- hesitation: under 40 % of the allowed speed for 10 s --------------------------------


def _slow_for(seconds: float) -> list:
    moving = [snap(t, 10.0) for t in _ticks(0.1, 3.0)]
    slow = [snap(t, 1.0) for t in _ticks(3.1, seconds)]
    back = [snap(t, 10.0) for t in _ticks(3.1 + seconds, 3.0)]
    return drive(HesitationRule(FACTS), moving + slow + back)


def test_hesitation_needs_ten_seconds_too_slow():
    assert _slow_for(9.5) == []
    assert [v.rule for v in _slow_for(10.6)] == ["hesitation"]


# --- speeding bands: serious over 30 % above the limit, dangerous over 50 % ---------------


@pytest.mark.parametrize(
    ("peak_kmh", "severity"),
    [(64.0, "minor"), (66.5, "serious"), (74.0, "serious"), (76.5, "dangerous")],
)
def test_speeding_severity_bands_on_a_50_road(peak_kmh, severity):
    fast = [snap(t, peak_kmh * KMH) for t in _ticks(0.1, 3.0)]
    back = [snap(t, 45.0 * KMH) for t in _ticks(3.1, 2.0)]
    (found,) = drive(SpeedingRule(FACTS), fast + back)
    assert found.severity == severity


# --- lane keeping: off the lane centre by more than 0.6 m, above 3 m/s ---------------------


def _drifting(offset: float, speed: float = 10.0, heading: float = 0.0) -> list:
    drifted = [
        snap(t, speed, lateral_offset=offset, heading_error=heading) for t in _ticks(0.1, 3.0)
    ]
    centred = [snap(t, speed) for t in _ticks(3.1, 2.0)]
    return drive(LaneKeepingRule(FACTS), drifted + centred)


def test_lane_keeping_fires_just_beyond_0_6_m_off_centre():
    assert _drifting(0.57) == []
    assert [v.rule for v in _drifting(0.63)] == ["lane_keeping"]


def test_lane_keeping_rests_below_3_m_s():
    assert _drifting(1.0, speed=2.8) == []
    assert [v.rule for v in _drifting(1.0, speed=3.2)] == ["lane_keeping"]


def test_lane_keeping_fires_on_a_heading_over_0_5_rad_to_the_lane():
    assert _drifting(0.0, heading=0.47) == []
    assert [v.rule for v in _drifting(0.0, heading=0.53)] == ["lane_keeping"]


# --- stopping in a junction: standing 2 s with the way clear --------------------------------


def _standing_in_junction(seconds: float, speed: float = 0.0, gap: float | None = None) -> list:
    """`seconds` at `speed` in a junction (a standing leader `gap` m ahead), then out."""
    ahead = None if gap is None else leader(gap, 0.0)
    inside = [in_junction(t, speed, leader=ahead) for t in _ticks(0.1, seconds)]
    out = [snap(t, 5.0) for t in _ticks(0.1 + seconds, 1.0)]
    return drive(JunctionStopRule(FACTS), inside + out)


def test_stopping_in_a_junction_counts_after_two_seconds():
    assert _standing_in_junction(1.85) == []
    assert [v.rule for v in _standing_in_junction(2.3)] == ["stop_in_junction"]


def test_creeping_in_a_junction_under_0_5_m_s_is_standing():
    assert [v.rule for v in _standing_in_junction(3.0, speed=0.45)] == ["stop_in_junction"]
    assert _standing_in_junction(3.0, speed=0.55) == []


# --- leaving the route: 2 s off it ---------------------------------------------------------


def test_leaving_the_route_counts_after_two_seconds_off_it():
    def off_for(seconds: float) -> list:
        rule = RouteRule(FACTS)
        ticks = [snap(t, 8.0) for t in _ticks(0.1, 1.0)]
        ticks += [snap(t, 8.0, edge_id="X", lane_id="X_0") for t in _ticks(1.1, seconds)]
        ticks += [snap(t, 8.0) for t in _ticks(1.1 + seconds, 1.0)]
        decided = []
        for s in ticks:
            decided += [e.violation for e in rule.check(s, None) if e.final]
        return decided

    assert off_for(1.85) == []
    assert [v.rule for v in off_for(2.3)] == ["off_route"]


# --- wrong way: facing against the lane (over 120 degrees) for a second --------------------


def _against(heading_deg: float, seconds: float = 2.0) -> list:
    ahead = [snap(t, 8.0) for t in _ticks(0.1, 1.0)]
    wrong = [snap(t, 8.0, heading_error=math.radians(heading_deg)) for t in _ticks(1.1, seconds)]
    back = [snap(t, 8.0) for t in _ticks(1.1 + seconds, 2.0)]
    return drive(WrongWayRule(FACTS), ahead + wrong + back)


def test_wrong_way_needs_a_heading_over_120_degrees_for_a_second():
    assert _against(175.0, seconds=0.95) == []
    assert [v.rule for v in _against(175.0, seconds=1.3)] == ["wrong_way"]
    assert _against(115.0) == []
    assert [v.rule for v in _against(125.0)] == ["wrong_way"]


# --- window timings: open after ENTER_AFTER, close after EXIT_AFTER clear, cool down 3 s ------

DT = 0.01
"""Tick of the window tests [s]: fine enough that no threshold falls between two ticks."""


class Window(NamedTuple):
    """A continuous fault: its snapshots with and without the fault, and the times the rule
    book gives it [s]."""

    rule: type
    fault: Callable[[float], WorldSnapshot]
    clear: Callable[[float], WorldSnapshot]
    enter_after: float
    exit_after: float


WINDOWS = [
    Window(SpeedingRule, lambda t: snap(t, 60 * KMH), lambda t: snap(t, 45 * KMH), 1.0, 0.3),
    Window(
        FollowingDistanceRule,
        lambda t: snap(t, 12.0, leader=leader(6.0, 12.0)),
        lambda t: snap(t, 12.0, leader=leader(24.0, 12.0)),
        2.0,
        1.0,
    ),
    Window(HesitationRule, lambda t: snap(t, 1.0), lambda t: snap(t, 10.0), 10.0, 2.0),
    Window(
        LaneKeepingRule,
        lambda t: snap(t, 10.0, lateral_offset=1.0),
        lambda t: snap(t, 10.0),
        1.0,
        1.0,
    ),
    Window(
        OffRoadRule,
        lambda t: snap(t, 8.0, off_road_distance=1.0),
        lambda t: snap(t, 8.0, off_road_distance=0.0),
        0.3,
        1.0,
    ),
    Window(
        WrongWayRule,
        lambda t: snap(t, 8.0, heading_error=math.pi),
        lambda t: snap(t, 8.0),
        1.0,
        1.0,
    ),
]
WINDOW_IDS = [w.rule.rule_id for w in WINDOWS]


def _hold(rule, build, start: float, seconds: float, decided: list, controls=None) -> float:
    """Feed `build(t)` every `DT` from `start` to `start + seconds`; returns the last t."""
    t = start
    for k in range(round(seconds / DT) + 1):
        t = round(start + k * DT, 2)
        decided += [e.violation for e in rule.check(build(t), controls or Controls()) if e.final]
    return t


def _window_start(case: Window, decided: list):
    """The rule, clear for 1 s (moving off), then the fault for twice its time; and the last
    t."""
    rule = case.rule(FACTS)
    t = _hold(rule, case.clear, DT, 1.0, decided)
    return rule, _hold(rule, case.fault, t + DT, 2 * case.enter_after, decided)


def _held_for(case: Window, seconds: float) -> list:
    """The fault for `seconds` after a second clear, then clear for 5 s."""
    rule, decided = case.rule(FACTS), []
    t = _hold(rule, case.clear, DT, 1.0, decided)
    t = _hold(rule, case.fault, t + DT, seconds, decided)
    t = _hold(rule, case.clear, t + DT, 5.0, decided)
    return decided + [e.violation for e in rule.finish(case.clear(t))]


def _dip_ends_it(case: Window, seconds: float) -> bool:
    """The fault, clear for `seconds`, the fault for 1 s more, then clear: True when the
    fault's window ended where the dip began."""
    decided: list = []
    rule, t = _window_start(case, decided)
    dip = t + DT
    t = _hold(rule, case.clear, dip, seconds, decided)
    t = _hold(rule, case.fault, t + DT, 1.0, decided)
    t = _hold(rule, case.clear, t + DT, 5.0, decided)
    (first, *_) = decided + [e.violation for e in rule.finish(case.clear(t))]
    return first.t_end == pytest.approx(dip)


def _again_after(case: Window, gap: float) -> int:
    """The fault, clear until its window closes and `gap` s more, then the fault again a
    little over its time: the faults decided."""
    decided: list = []
    rule, t = _window_start(case, decided)
    for _ in range(1000):
        if decided:
            break
        t = _hold(rule, case.clear, t + DT, 0.0, decided)
    t = _hold(rule, case.clear, t + DT, gap - 2 * DT, decided)
    t = _hold(rule, case.fault, t + DT, case.enter_after + 0.15, decided)
    return len(decided + [e.violation for e in rule.finish(case.fault(t))])


@pytest.mark.parametrize("case", WINDOWS, ids=WINDOW_IDS)
def test_a_fault_window_opens_once_the_fault_held_its_time(case):
    assert _held_for(case, case.enter_after * 0.9) == []
    assert [v.rule for v in _held_for(case, case.enter_after * 1.1)] == [case.rule.rule_id]


@pytest.mark.parametrize("case", WINDOWS, ids=WINDOW_IDS)
def test_a_fault_window_closes_once_clear_for_its_time(case):
    assert not _dip_ends_it(case, case.exit_after * 0.9)
    assert _dip_ends_it(case, case.exit_after * 1.1)


@pytest.mark.parametrize("case", WINDOWS, ids=WINDOW_IDS)
def test_no_new_fault_window_within_three_seconds_of_the_last(case):
    assert _again_after(case, 2.7) == 1
    assert _again_after(case, 3.3) == 2


# --- off road: the episode ends back within 0.25 m of the edge of the road -------------------


def test_off_road_ends_once_back_within_a_quarter_metre_of_the_edge():
    (off_road,) = (w for w in WINDOWS if w.rule is OffRoadRule)

    def back_to(beyond: float) -> Window:
        return off_road._replace(clear=lambda t: snap(t, 8.0, off_road_distance=beyond))

    assert _dip_ends_it(back_to(0.22), 2.0)
    assert not _dip_ends_it(back_to(0.28), 2.0)


# --- lane keeping rests 1 s on a new lane, 3 s after indicating or after leaving the road --


def _drifting_after(lead: Callable, seconds: float, lane: str = "E_0", controls=None) -> list:
    """Centred on E_0 for 1 s, `lead(t)` for 1 s (with `controls`), then 0.9 m off the
    centre of `lane` for `seconds`, then centred: the lane-keeping faults."""
    rule, decided = LaneKeepingRule(FACTS), []
    t = _hold(rule, lambda t: snap(t, 10.0), DT, 1.0, decided)
    t = _hold(rule, lead, t + DT, 1.0, decided, controls)
    t = _hold(
        rule, lambda t: snap(t, 10.0, lane_id=lane, lateral_offset=0.9), t + DT, seconds, decided
    )
    t = _hold(rule, lambda t: snap(t, 10.0, lane_id=lane), t + DT, 3.0, decided)
    decided += [e.violation for e in rule.finish(snap(t, 10.0, lane_id=lane))]
    return [v.rule for v in decided]


def test_lane_keeping_rests_a_second_on_a_new_lane():
    # 1 s of rest, then 1 s off the centre
    def changed(seconds: float) -> list:
        return _drifting_after(lambda t: snap(t, 10.0), seconds, lane="E_1")

    assert changed(1.9) == []
    assert changed(2.1) == ["lane_keeping"]


def test_lane_keeping_rests_three_seconds_after_indicating():
    # 3 s of rest, then 1 s off the centre
    def indicated(seconds: float) -> list:
        left = Controls(indicator="left")
        return _drifting_after(lambda t: snap(t, 10.0), seconds, controls=left)

    assert indicated(3.8) == []
    assert indicated(4.2) == ["lane_keeping"]


def test_lane_keeping_rests_three_seconds_after_coming_back_onto_the_road():
    def back(seconds: float) -> list:
        return _drifting_after(
            lambda t: snap(t, 10.0, lane_id=None, edge_id=None, lateral_offset=None), seconds
        )

    assert back(3.8) == []
    assert back(4.2) == ["lane_keeping"]


# --- hesitation: traffic going the car's way up to 60 m ahead, 8 m aside, 45 degrees ---------


def _crawling_behind(traffic: NearbyVehicle) -> list:
    """Moving off, then 12 s at 1 m/s on a 50 road (the car at the origin, heading east) with
    `traffic` near: the hesitation faults."""
    moving = [snap(t, 10.0) for t in _ticks(0.1, 1.0)]
    slow = [snap(t, 1.0, nearby=(traffic,)) for t in _ticks(1.1, 12.0)]
    return [v.rule for v in drive(HesitationRule(FACTS), moving + slow)]


def test_hesitation_goes_with_traffic_up_to_60_m_ahead():
    # traffic at 2 m/s sets the pace: 1 m/s is half of it; the road's 13.9 m/s is far above
    assert _crawling_behind(vehicle("t1", 55.0, 0.0, 0.0, 2.0)) == []
    assert _crawling_behind(vehicle("t1", 65.0, 0.0, 0.0, 2.0)) == ["hesitation"]


def test_hesitation_goes_with_traffic_up_to_8_m_to_the_side():
    assert _crawling_behind(vehicle("t1", 30.0, 7.5, 0.0, 2.0)) == []
    assert _crawling_behind(vehicle("t1", 30.0, -8.5, 0.0, 2.0)) == ["hesitation"]


def test_hesitation_goes_with_traffic_heading_within_45_degrees():
    assert _crawling_behind(vehicle("t1", 30.0, 0.0, math.radians(42.0), 2.0)) == []
    assert _crawling_behind(vehicle("t1", 30.0, 0.0, math.radians(-48.0), 2.0)) == ["hesitation"]


# --- moving off: after 3 s standing (under 0.5 m/s), from the kerb (0.5 m right of centre) ----


def _moving_off(standing: float, offset: float = -0.8, creep: float = 0.0) -> list:
    """Driving, `standing` s at `creep` m/s `offset` m from the centre of the right-most lane,
    then driving on unsignalled: the indicator faults."""
    ticks = [snap(t, 10.0) for t in _ticks(0.1, 3.0)]
    ticks += [snap(t, creep, lateral_offset=offset) for t in _ticks(3.1, standing)]
    ticks += [snap(t, 3.0, lateral_offset=offset) for t in _ticks(3.1 + standing, 2.0)]
    return [v.rule for v in drive(IndicatorRule(FACTS), ticks)]


def test_moving_off_from_the_kerb_after_three_seconds_standing():
    assert _moving_off(2.7) == []
    assert _moving_off(3.3) == ["indicator"]


def test_the_kerb_is_half_a_metre_right_of_the_lane_centre():
    assert _moving_off(5.0, offset=-0.45) == []
    assert _moving_off(5.0, offset=-0.55) == ["indicator"]


def test_creeping_under_0_5_m_s_at_the_kerb_is_standing():
    assert _moving_off(5.0, creep=0.45) == ["indicator"]
    assert _moving_off(5.0, creep=0.55) == []


# --- stop sign: a full stop (0.1 m/s) within 4 m of the line ----------------------------------


def _stop_sign(stop_at: float, slowest: float = 0.0) -> list:
    """Up to a stop sign at 2 m/s, 1 s at `slowest` m/s `stop_at` m before its line, then
    over it at 1.5 m/s: the stop-sign faults."""
    ticks, distance, k = [], 12.0, 0

    def at(speed: float) -> None:
        nonlocal k
        k += 1
        ticks.append(snap(round(0.1 * k, 1), speed, next_stop=stop(distance, "s", tls=None)))

    while distance > stop_at + 1e-9:
        at(2.0)
        distance = max(round(distance - 0.2, 2), stop_at)
    for _ in range(10):
        at(slowest)
    while distance > 0.0:
        at(1.5)
        distance = round(distance - 0.15, 2)
    ticks.append(in_junction(round(0.1 * (k + 1), 1), 1.5, junction_entry=entry("s", tls=None)))
    return [v.rule for v in drive(StopSignRule(FACTS), ticks)]


def test_the_full_stop_at_a_stop_sign_is_within_4_m_of_the_line():
    assert _stop_sign(3.5) == []
    assert _stop_sign(4.5) == ["stop_sign"]


def test_a_full_stop_is_under_0_1_m_s():
    assert _stop_sign(2.0, slowest=0.09) == []
    assert _stop_sign(2.0, slowest=0.11) == ["stop_sign"]


# --- failure to yield: foes watched for 3 s after the entry -------------------------------------


def _foe_brakes_after(seconds: float) -> list:
    """The car enters over a minor road's link at t = 1.0; a foe with priority, 20 m from its
    line at 14 m/s, brakes at 5 m/s² from `seconds` after the entry: the yield faults."""
    foes, speed, ticks = (foe("foe", 20.0),), 14.0, []
    for t in _ticks(0.1, 6.0):
        if t > 1.0 + seconds + 1e-9:
            speed = max(speed - 0.5, 0.0)
        nearby = (vehicle("foe", 20.0, 0.0, math.pi / 2, speed),)
        if t < 1.0:
            ticks.append(snap(t, 4.0, nearby=nearby, junction_foes=foes))
        else:
            entered = entry("m", tls=None) if t == 1.0 else None
            ticks.append(
                in_junction(t, 4.0, junction_entry=entered, nearby=nearby, junction_foes=foes)
            )
    return [v.rule for v in drive(YieldRule(FACTS), ticks)]


def test_a_foe_braking_within_three_seconds_of_the_entry_had_to_give_way():
    assert _foe_brakes_after(2.7) == ["failure_to_yield"]
    assert _foe_brakes_after(3.3) == []


# --- amber: serious with twice the room needed to stop ------------------------------------------


def _amber(distance: float) -> list:
    """Amber comes on `distance` m before the line at 10 m/s; the car goes on over it."""
    ticks = [
        snap(1.0, 10.0, next_stop=stop(distance, "y")),
        in_junction(2.0, 10.0, junction_entry=entry("y")),
    ]
    return [v.severity for v in drive(AmberRule(FACTS), ticks)]


def test_amber_is_serious_with_twice_the_room_needed_to_stop():
    # 10 m/s needs 0.5 s x 10 m/s + (10 m/s)² / (2 x 2.8 m/s²) = 22.9 m; twice that is 45.7 m
    assert _amber(43.0) == ["minor"]
    assert _amber(48.5) == ["serious"]


# --- stopping in a junction: a leader within 10 m holds the car up ------------------------------


def test_a_leader_within_10_m_holds_the_car_up_in_a_junction():
    assert _standing_in_junction(3.0, gap=9.0) == []
    assert [v.rule for v in _standing_in_junction(3.0, gap=11.0)] == ["stop_in_junction"]


# --- wrong way: moving over 0.5 m/s; passing a broken-down car on a road with a lane each way --

PASSABLE = dataclasses.replace(FACTS, passable_roads=frozenset({"E"}))


def test_wrong_way_counts_from_0_5_m_s():
    def creeping(speed: float) -> list:
        ticks = [snap(t, speed, heading_error=math.pi) for t in _ticks(0.1, 3.0)]
        return [v.rule for v in drive(WrongWayRule(FACTS), ticks)]

    assert creeping(0.45) == []
    assert creeping(0.55) == ["wrong_way"]


def _passing(ahead: float, right: float = 3.2) -> list:
    """2 s against the lane at 8 m/s, a broken-down car (hazard lights on) `ahead` m ahead and
    `right` m to the right, centre to centre: the wrong-way faults."""
    standing = NearbyVehicle("bd1", ahead, -right, 0.0, 0.0, 4.5, 1.8, HAZARD_BIT)
    ticks = [snap(t, 8.0, heading_error=math.pi, nearby=(standing,)) for t in _ticks(0.1, 2.0)]
    return [v.rule for v in drive(WrongWayRule(PASSABLE), ticks)]


def test_passing_a_broken_down_car_starts_45_m_before_it():
    assert _passing(40.0) == []
    assert _passing(50.0) == ["wrong_way"]


def test_passing_a_broken_down_car_lasts_until_30_m_beyond_its_front():
    # centre to centre, its length (4.5 m) more: 34.5 m
    assert _passing(-30.0) == []
    assert _passing(-39.0) == ["wrong_way"]


def test_the_broken_down_car_stands_1_m_to_1_6_lane_widths_to_the_right():
    # lanes 3.2 m wide: from 1 m to 5.1 m to the right
    assert _passing(20.0, right=1.1) == []
    assert _passing(20.0, right=0.9) == ["wrong_way"]
    assert _passing(20.0, right=5.0) == []
    assert _passing(20.0, right=5.3) == ["wrong_way"]
