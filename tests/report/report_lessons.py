"""The lesson the report tests share: first-drive to the end of its route without traffic,
speeding by 20 km/h and no indicator on J1_J2 (one speeding window from about t = 56 s, one
missed right signal at J2 at about t = 86 s)."""

from __future__ import annotations

from citydrive.lesson.catalogue import find_lesson

KNOBS = ("speeding=20@edge=J1_J2", "no_indicator@edge=J1_J2")
EXPECTED_RULES = ["speeding", "indicator"]


def misbehaving_spec(duration: float | None = None):
    """first-drive with the two knobs, no traffic, for at most `duration` [s] (None: to the
    end of the route)."""
    # The reference engine, so the fault times the tests name stay put when the default
    # engine's weights are retrained.
    return find_lesson("first-drive").with_overrides(
        duration=duration, traffic_vph=0.0, misbehave=KNOBS, engine="physics"
    )
