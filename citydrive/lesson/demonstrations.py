"""One lesson per misbehaviour knob that shows its fault at a known place: the rule tests
and the rule matrix (`tools/rule_matrix.py`) both drive these. Faults that need another
road user (a collision, amber, giving way) bring it as a set piece."""

from __future__ import annotations

from dataclasses import replace
from typing import NamedTuple

from citydrive.lesson.catalogue import find_lesson
from citydrive.world.set_pieces import AmberOnApproach, PriorityCar, SetPiece, StoppedCar


class Demonstration(NamedTuple):
    """A lesson cut short with one knob, and the fault it must give."""

    lesson: str
    knob: str
    duration: float
    """[s]"""
    traffic_vph: float | None
    """Background traffic [veh/h]; None keeps the lesson's (a leader is needed to tailgate)."""
    rule: str
    place: str
    """The edge or junction of the fault."""
    set_pieces: tuple[SetPiece, ...] = ()
    """Traffic arranged for the fault: the car to hit, the amber, the car to give way to."""

    def lesson_spec(self):
        """The shipped lesson with this knob, duration, traffic and set pieces."""
        spec = find_lesson(self.lesson).with_overrides(
            duration=float(self.duration), misbehave=(self.knob,), traffic_vph=self.traffic_vph
        )
        return replace(spec, set_pieces=self.set_pieces) if self.set_pieces else spec


DEMONSTRATIONS = (
    Demonstration("first-drive", "speeding=20@edge=J1_J2", 120, 0, "speeding", "J1_J2"),
    Demonstration("signals-and-stops", "run_red@edge=J14_J11", 130, 0, "red_light", "J11"),
    Demonstration("signals-and-stops", "roll_stop@edge=J17_J14", 80, 0, "stop_sign", "J14"),
    Demonstration("first-drive", "no_indicator@edge=J1_J2", 130, 0, "indicator", "J2"),
    Demonstration("first-drive", "wrong_way@edge=J1_J2", 120, 0, "wrong_way", "J2_J1"),
    Demonstration("first-drive", "off_road@edge=J2_J5", 130, 0, "off_road", "J2_J5"),
    Demonstration("long-mixed", "tailgate@edge=J4_J5", 150, None, "following_distance", "J4_J5"),
    Demonstration("first-drive", "harsh_brake@t=40", 60, 0, "harsh_braking", "J4_J1"),
    Demonstration("first-drive", "stop_in_junction@edge=J2", 130, 0, "stop_in_junction", "J2"),
    Demonstration("first-drive", "drift@edge=J2_J5", 130, 0, "lane_keeping", "J2_J5"),
    Demonstration("first-drive", "hesitate@edge=J1_J2", 130, 0, "hesitation", "J1_J2"),
    Demonstration("signals-and-stops", "stall@edge=J17_J14", 80, 0, "stall", "J17_J14"),
    Demonstration("first-drive", "wrong_turn@edge=J1_J2", 130, 0, "off_route", "J2_J7"),
    Demonstration(
        "first-drive",
        "ignore_leader@edge=J2_J5",
        130,
        0,
        "collision",
        "J2_J5",
        (StoppedCar("J2_J5", 100.0),),
    ),
    Demonstration(
        "signals-and-stops",
        "run_amber@edge=J14_J11",
        130,
        0,
        "amber",
        "J11",
        # At 50 km/h a 3 s amber leaves no room between "could stop" and "crosses on amber";
        # the drill's 4 s amber does, as on faster roads.
        (AmberOnApproach("J11", time_to_line=3.5, amber_duration=4.0),),
    ),
    Demonstration(
        "signals-and-stops",
        "no_yield@edge=J6_J5",
        270,
        0,
        "failure_to_yield",
        "J5",
        (PriorityCar("J5", ("J10_J5", "J5_J2"), trigger_distance=15.0, arrival_time=5.0),),
    ),
)
