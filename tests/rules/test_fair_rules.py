"""Nothing is a fault that a fair examiner would not mark: slowness while the engine is
stalled (the stall is its own fault), or moving on without indicating after a stop in the
middle of the lane; moving off from the kerb still needs the indicator."""

from __future__ import annotations

from rule_snapshots import drive, snap

from citydrive.physics import Controls
from citydrive.rules.base import LessonFacts
from citydrive.rules.control import HesitationRule
from citydrive.rules.signalling import IndicatorRule

FACTS = LessonFacts(4.5, 1.7, frozenset({"E"}), frozenset())


def _ticks(start: float, seconds: float) -> list[float]:
    return [round(start + 0.1 * k, 1) for k in range(int(seconds * 10))]


def _crawl(engine_running: bool) -> list:
    """Moving off at 10 m/s, then 25 s at 1 m/s on a 50 km/h road."""
    moving = [snap(t, 10.0) for t in _ticks(0.1, 3.0)]
    slow = [snap(t, 1.0, engine_running=engine_running) for t in _ticks(3.1, 25.0)]
    return moving + slow


def test_hesitation_rests_while_the_engine_is_stalled():
    assert [v.rule for v in drive(HesitationRule(FACTS), _crawl(True))] == ["hesitation"]
    assert drive(HesitationRule(FACTS), _crawl(False)) == []


def _stop_and_go(offset: float, lane: str = "E_0", first_move: float = 10.0) -> list:
    """Drive, stand 5 s at `offset` [m] from the lane's centre, drive on unsignalled."""
    return (
        [snap(t, first_move, lane_id=lane) for t in _ticks(0.1, 3.0)]
        + [snap(t, 0.0, lane_id=lane, lateral_offset=offset) for t in _ticks(3.1, 5.0)]
        + [snap(t, 3.0, lane_id=lane, lateral_offset=offset) for t in _ticks(8.1, 2.0)]
    )


def _indicator_faults(snapshots: list) -> list[str]:
    return [v.message for v in drive(IndicatorRule(FACTS), snapshots, Controls())]


def test_moving_on_after_a_stop_in_the_lane_needs_no_indicator():
    assert _indicator_faults(_stop_and_go(0.0)) == []
    assert _indicator_faults(_stop_and_go(-0.4)) == []  # just inside the kerb offset
    assert _indicator_faults(_stop_and_go(-0.8, lane="E_1")) == []  # not the kerb lane


def test_moving_off_from_the_kerb_needs_the_indicator():
    assert _indicator_faults(_stop_and_go(-0.6)) == ["You moved off without indicating."]


def test_the_first_move_off_of_the_lesson_needs_the_indicator():
    standing = [snap(t, 0.0) for t in _ticks(0.1, 5.0)]
    going = [snap(t, 3.0) for t in _ticks(5.1, 2.0)]
    assert _indicator_faults(standing + going) == ["You moved off without indicating."]


def _book_faults(snapshots: list) -> list[str]:
    from citydrive.rules import RuleBook, load_profile

    book = RuleBook(load_profile("uk"), FACTS)
    for s in snapshots:
        book.check(s, Controls())
    return [v.rule for v in book.finish(snapshots[-1])]


def test_nothing_before_the_first_move_off_is_a_fault():
    """Standing at the start for a long time (preparing) is no hesitation and no fault; a
    stall is an attempt to move off and counts, before moving or after."""
    preparing = [snap(t, 0.0, off_road_distance=1.0) for t in _ticks(0.1, 30.0)]
    assert _book_faults(preparing) == []
    moving = [snap(t, 5.0, off_road_distance=1.0) for t in _ticks(30.1, 3.0)]
    # still off the road after moving off: that counts (and so does moving off unsignalled)
    assert sorted(_book_faults(preparing + moving)) == ["indicator", "off_road"]
    stalling = [snap(t, 0.0, engine_running=t < 1.0) for t in _ticks(0.1, 3.0)]
    assert _book_faults(stalling) == ["stall"]
    moved = [snap(t, 5.0) for t in _ticks(0.1, 2.0)]
    stalled = [snap(t, 0.0, engine_running=False) for t in _ticks(2.1, 2.0)]
    assert _book_faults(moved + stalled) == ["stall"]
