"""The rules' tunable thresholds: each numeric constant declared once with a key that carries
its unit, and the conversions from those units to SI exact."""

from __future__ import annotations

import math

from citydrive.rules.registry import RULE_CLASSES
from citydrive.rules.thresholds import DEGREES, KM_PER_HOUR, METRES, PERCENT, Threshold
from citydrive.units import KMH, from_kmh, from_kmh_exact, from_percent


def _numeric_constants(rule) -> set[str]:
    """The rule's numeric UPPER_CASE constants, its own and those of the rules' bases."""
    return {
        name
        for klass in rule.__mro__
        if klass.__module__.startswith("citydrive.rules")
        for name, value in vars(klass).items()
        if name.isupper() and isinstance(value, int | float) and not isinstance(value, bool)
    }


def test_every_numeric_constant_of_a_rule_is_tunable_once_by_a_key_with_its_unit():
    for rule_id, rule in RULE_CLASSES.items():
        constants = [threshold.constant for threshold in rule.tunables]
        keys = [threshold.key for threshold in rule.tunables]
        assert sorted(constants) == sorted(_numeric_constants(rule)), rule_id
        assert len(set(keys)) == len(keys), rule_id
        for threshold in rule.tunables:
            assert threshold.key == f"{threshold.stem}_{threshold.unit.suffix}"
            assert threshold.key.islower() and threshold.description, threshold


def test_km_h_written_in_decimal_converts_to_exactly_the_m_s_meant():
    assert from_kmh(0.36) != 0.1, "why from_kmh_exact: dividing by 3.6 rounds twice"
    assert from_kmh_exact(0.36) == 0.1 and from_kmh_exact(10.8) == 3.0
    assert from_kmh_exact(3) == 3.0 * KMH and from_kmh_exact(72) == 20.0
    assert from_percent(5) == 0.05 and from_percent(30) == 0.3


def test_a_default_is_shown_by_the_shortest_value_that_gives_it_back_exactly():
    speed = Threshold("min_speed", KM_PER_HOUR, "MIN_SPEED", "")
    assert speed.shown(0.1) == 0.36 and speed.shown(3.0) == 10.8 and speed.shown(3 * KMH) == 3
    heading = Threshold("heading", DEGREES, "HEADING", "")
    assert heading.shown(math.radians(120.0)) == 120
    assert heading.to_si(heading.shown(0.5)) == 0.5, "0.5 rad has no short value in degrees"
    assert Threshold("share", PERCENT, "SHARE", "").shown(0.4) == 40
    assert Threshold("margin", METRES, "MARGIN", "").shown(0.25) == 0.25
