"""Profiles and verdicts: the UK and Turkish marking schemes."""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import pytest
import yaml
from rule_snapshots import snap

from citydrive.physics import Controls
from citydrive.rules import LessonFacts, RuleBook, judge, load_profile, verdict_title
from citydrive.rules.lane_rules import OffRoadRule
from citydrive.rules.profile import ProfileFileError, profile_names
from citydrive.rules.registry import RULE_CLASSES
from citydrive.rules.violation import Violation
from citydrive.units import KMH


def faults(rule: str, severity: str, count: int) -> list[Violation]:
    return [Violation(rule, severity, i, i, 0.0, 0.0, "E", "E_0", None, None) for i in range(count)]


def test_shipped_profiles_cover_every_rule():
    assert {"tr", "uk"} <= set(profile_names())
    for name in profile_names():
        assert set(load_profile(name).rules) == set(RULE_CLASSES)


def test_uk_pass_with_15_driving_faults_and_none_serious():
    uk = load_profile("uk")
    assert judge(faults("indicator", "minor", 15), uk, completed=True).passed
    assert not judge(faults("indicator", "minor", 16), uk, completed=True).passed
    assert not judge(faults("red_light", "serious", 1), uk, completed=True).passed
    verdict = judge(
        faults("collision", "dangerous", 1) + faults("indicator", "minor", 2), uk, completed=True
    )
    assert not verdict.passed and "dangerous" in verdict.reason
    assert judge(faults("off_route", "advice", 3), uk, completed=True).passed


def test_tr_marks_end_the_exam_at_1_2_5():
    tr = load_profile("tr")
    assert not judge(faults("red_light", "serious", 1), tr, completed=True).passed  # red
    assert judge(faults("indicator", "minor", 1), tr, completed=True).passed  # one yellow
    assert not judge(faults("indicator", "minor", 2), tr, completed=True).passed
    assert judge(faults("stall", "minor", 4), tr, completed=True).passed  # blue
    verdict = judge(faults("stall", "minor", 5), tr, completed=True)
    assert not verdict.passed and verdict.counts["blue"] == 5


def test_bad_profile_names_the_key(tmp_path):
    document = yaml.safe_load(Path(_profile_path("uk")).read_text())
    document["rules"]["speeding"] = {"category": "use of speed", "severity": "awful"}
    path = tmp_path / "mine.yaml"
    path.write_text(yaml.safe_dump(document))
    with pytest.raises(ProfileFileError, match=r"rules\.speeding\.severity"):
        load_profile(path)


def test_shipped_profiles_show_every_threshold_at_exactly_its_class_default():
    """Every tunable threshold of every rule is written in each shipped profile, by its key,
    and sets the rule's constant to exactly its class default (no shipped profile differs
    from one today), so a lesson judges as it did with the constants alone."""
    for name in profile_names():
        written = yaml.safe_load(Path(_profile_path(name)).read_text())["rules"]
        profile = load_profile(name)
        book = RuleBook(profile, LessonFacts(4.4, 1.7))
        for rule in book.rules:
            tunables = type(rule).tunables
            keys = [threshold.key for threshold in tunables]
            assert list(written[rule.rule_id].get("thresholds", {})) == keys, (name, rule)
            for threshold in tunables:
                default = getattr(type(rule), threshold.constant)
                given = profile.rules[rule.rule_id].thresholds[threshold.constant]
                assert given == default and type(given) is float, (name, threshold.key)
                assert getattr(rule, threshold.constant) == default, (name, threshold.key)


def _refusal(tmp_path, rule: str, thresholds: object) -> str:
    """The message loading the UK profile with `thresholds` for `rule` is refused with."""
    document = yaml.safe_load(Path(_profile_path("uk")).read_text())
    document["rules"][rule]["thresholds"] = thresholds
    path = tmp_path / "mine.yaml"
    path.write_text(yaml.safe_dump(document))
    with pytest.raises(ProfileFileError) as refused:
        load_profile(path)
    message = str(refused.value)
    assert message.startswith(f"{path}: key 'rules.{rule}.thresholds"), message
    return message


OFF_ROAD_KEYS = "margin_m, back_on_m, enter_after_s, exit_after_s, cool_down_s"


def test_an_old_constant_name_is_refused_naming_the_key_that_replaces_it(tmp_path):
    message = _refusal(tmp_path, "off_road", {"MARGIN": 0.5})
    assert "'rules.off_road.thresholds.MARGIN': expected margin_m [m]" in message
    assert "the key that replaces MARGIN" in message
    assert f"the keys of off_road: {OFF_ROAD_KEYS}" in message
    message = _refusal(tmp_path, "speeding", {"TOLERANCE_ABSOLUTE": 0.8})
    assert "expected tolerance_kmh [km/h], the key that replaces TOLERANCE_ABSOLUTE" in message


def test_an_unknown_threshold_key_is_refused_with_the_rules_keys(tmp_path):
    message = _refusal(tmp_path, "off_road", {"margin": 0.5})
    assert message.endswith(
        f"key 'rules.off_road.thresholds.margin': expected a threshold key "
        f"(the keys of off_road: {OFF_ROAD_KEYS})"
    )
    message = _refusal(tmp_path, "stall", {"grace_s": 1.0})
    assert "'rules.stall.thresholds.grace_s'" in message and "the keys of stall: none" in message
    message = _refusal(tmp_path, "off_road", [0.5])
    assert "'rules.off_road.thresholds': expected a mapping of threshold keys to numbers" in message


@pytest.mark.parametrize(
    ("rule", "key", "value", "expected"),
    [
        ("off_road", "margin_m", "half", "a number >= 0 [m], got 'half'"),
        ("off_road", "margin_m", True, "a number >= 0 [m], got True"),
        ("off_road", "margin_m", None, "a number >= 0 [m]"),
        ("off_road", "margin_m", -0.5, "a number >= 0 [m], got -0.5"),
        ("off_road", "margin_m", float("inf"), "a number >= 0 [m], got inf"),
        ("speeding", "tolerance_kmh", -3, "a number >= 0 [km/h], got -3"),
        ("wrong_way", "heading_against_deg", 200, "a number >= 0 and <= 180 [°], got 200"),
        ("following_distance", "min_speed_kmh", 0, "a number > 0 [km/h], got 0"),
        ("amber", "deceleration_m_s2", 0.0, "a number > 0 [m/s²], got 0.0"),
    ],
)
def test_a_threshold_value_of_the_wrong_type_or_out_of_sense_is_refused(
    tmp_path, rule, key, value, expected
):
    message = _refusal(tmp_path, rule, {key: value})
    assert message.endswith(f"key 'rules.{rule}.thresholds.{key}': expected {expected}"), message


def _book_rule(tmp_path, rule_id: str, thresholds: dict) -> Any:
    """The rule `rule_id` of a rule book under the UK profile with `thresholds` for it."""
    document = yaml.safe_load(Path(_profile_path("uk")).read_text())
    document["rules"][rule_id]["thresholds"] = thresholds
    path = tmp_path / "mine.yaml"
    path.write_text(yaml.safe_dump(document))
    book = RuleBook(load_profile(path), LessonFacts(4.4, 1.7))
    return next(r for r in book.rules if r.rule_id == rule_id)


def test_profile_thresholds_reach_the_rule_in_si(tmp_path):
    assert _book_rule(tmp_path, "following_distance", {"min_headway_s": 2}).MIN_HEADWAY == 2.0
    wrong_way = _book_rule(tmp_path, "wrong_way", {"heading_against_deg": 90})
    assert math.isclose(wrong_way.HEADING_AGAINST, math.pi / 2, rel_tol=1e-15)
    hesitation = _book_rule(tmp_path, "hesitation", {"speed_share_pct": 25})
    assert hesitation.SPEED_SHARE == 0.25
    left_out = _book_rule(tmp_path, "off_road", {"margin_m": 0.8})
    assert (left_out.MARGIN, left_out.BACK_ON) == (0.8, OffRoadRule.BACK_ON)


def test_a_kmh_tolerance_reaches_the_speeding_rule_as_m_s(tmp_path):
    lenient = _book_rule(tmp_path, "speeding", {"tolerance_kmh": 5})
    assert math.isclose(lenient.TOLERANCE_ABSOLUTE, 5 / 3.6, rel_tol=1e-15)
    assert lenient.tolerance(50 * KMH) == lenient.TOLERANCE_ABSOLUTE  # 5 % of 50 is less
    standard = _book_rule(tmp_path, "speeding", {})

    def faults(rule) -> list[str]:
        ticks = [snap(0.1 * n, 54 * KMH) for n in range(1, 31)]
        events = [e for s in ticks for e in rule.check(s, Controls())]
        return [e.violation.rule for e in events + rule.finish(ticks[-1]) if e.final]

    assert faults(standard) == ["speeding"]  # 4 km/h over a 50: more than 3 km/h
    assert faults(lenient) == []


def _profile_path(name: str) -> str:
    from importlib import resources

    return str(resources.files("citydrive.rules") / "profiles" / f"{name}.yaml")


def test_a_lesson_that_did_not_reach_its_end_is_not_assessed_and_never_passed():
    for name in ("uk", "tr"):
        profile = load_profile(name)
        clean = judge([], profile, completed=False)
        assert not clean.assessed and not clean.passed
        assert clean.to_dict()["assessed"] is False
        assert verdict_title(clean.to_dict()) == "incomplete, not assessed"
        faulty = judge(faults("red_light", "serious", 1), profile, completed=False)
        assert not faulty.passed and "did not reach the end of its route" in faulty.reason
        assert (
            faulty.counts
            == judge(faults("red_light", "serious", 1), profile, completed=True).counts
        )
        assert verdict_title(judge([], profile, completed=True).to_dict()) == "passed"
