"""Profiles and verdicts: the UK and Turkish marking schemes."""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml

from citydrive.rules import judge, load_profile, verdict_title
from citydrive.rules.profile import ProfileFileError, profile_names
from citydrive.rules.registry import RULE_CLASSES
from citydrive.rules.violation import Violation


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
    document["rules"]["speeding"]["thresholds"] = {"NO_SUCH": 1.0}
    path = tmp_path / "mine.yaml"
    path.write_text(yaml.safe_dump(document))
    with pytest.raises(ProfileFileError, match=r"rules\.speeding\.thresholds\.NO_SUCH"):
        load_profile(path)
    document["rules"]["speeding"] = {"category": "use of speed", "severity": "awful"}
    path.write_text(yaml.safe_dump(document))
    with pytest.raises(ProfileFileError, match=r"rules\.speeding\.severity"):
        load_profile(path)


def test_profile_thresholds_reach_the_rule(tmp_path):
    document = yaml.safe_load(Path(_profile_path("uk")).read_text())
    document["rules"]["following_distance"]["thresholds"] = {"MIN_HEADWAY": 2.0}
    path = tmp_path / "strict.yaml"
    path.write_text(yaml.safe_dump(document))
    from citydrive.rules import LessonFacts, RuleBook

    book = RuleBook(load_profile(path), LessonFacts(4.4, 1.7))
    rule = next(r for r in book.rules if r.rule_id == "following_distance")
    assert rule.MIN_HEADWAY == 2.0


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
