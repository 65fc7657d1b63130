"""Every fault of a headless lesson has a picture for the report, of the moment of its
worst measure, with its banner; a fault still open when the lesson ends has one too."""

from __future__ import annotations

import json

from citydrive.cli.main import main
from citydrive.lesson.log import read_log

KNOBS = ["--misbehave", "speeding=20@edge=J1_J2", "--misbehave", "no_indicator@edge=J1_J2"]
RUN = ["lesson", "run", "first-drive", "--headless", "--engine", "physics", "--no-history"]


def _pictures(out) -> list[dict]:
    return json.loads((out / "pictures" / "index.json").read_text())


def test_each_fault_has_a_picture_of_its_worst_moment(tmp_path):
    out = tmp_path / "lesson"
    assert main([*RUN, *KNOBS, "--out", str(out)]) == 0
    violations = json.loads((out / "violations.json").read_text())["violations"]
    pictures = _pictures(out)
    assert [(p["rule"], p["t_start"]) for p in pictures] == [
        (v["rule"], v["t_start"]) for v in violations
    ]
    for picture in pictures:
        assert (out / "pictures" / picture["file"]).stat().st_size > 10_000
    speeding = next(v for v in violations if v["rule"] == "speeding")
    shot = next(p for p in pictures if p["rule"] == "speeding")
    ticks = [t for t in read_log(out).ticks if speeding["t_start"] <= t["t"] <= speeding["t_end"]]
    excess = {round(t["t"], 1): t["speed"] - t["limit"] for t in ticks}
    pictured = excess[round(shot["t"], 1)]
    assert pictured >= max(excess.values()) - 0.01, "the moment the most over the limit"
    assert shot["t"] < speeding["t_end"] - 1.0, "not the end of the episode"
    report = json.loads((out / "report.json").read_text())
    assert all(v.get("picture") for v in report["violations"]), "the report shows each one"
    html = (out / "report.html").read_text()
    for v in report["violations"]:
        assert 'class="spot"' in html and f'alt="the spot of fault {v["number"]}"' in html


def test_a_fault_open_when_the_lesson_ends_is_pictured(tmp_path):
    out = tmp_path / "lesson"
    assert main([*RUN, *KNOBS[:2], "--duration", "70", "--out", str(out)]) == 0
    violations = json.loads((out / "violations.json").read_text())["violations"]
    assert [v["rule"] for v in violations] == ["speeding"]
    assert violations[0]["t_end"] >= 69.9, "still open at the end"
    assert [p["rule"] for p in _pictures(out)] == ["speeding"]


def test_the_end_screen_says_a_lesson_cut_short_is_not_assessed(tmp_path):
    from citydrive.lesson.catalogue import find_lesson
    from citydrive.lesson.loop import run_lesson
    from citydrive.viewer.listener import ViewerListener
    from citydrive.viewer.window import Window

    class Recording(ViewerListener):
        def __init__(self, *args, **kwargs):
            super().__init__(*args, **kwargs)
            self.ends = []

        def draw(self, frame):
            super().draw(frame)
            if frame.ended:
                self.ends.append(frame.ended)

    window = Window((640, 480))
    viewer = Recording(tmp_path, window=window)
    spec = find_lesson("first-drive").with_overrides(duration=3.0, engine="physics")
    try:
        run_lesson(spec, tmp_path, listeners=[viewer])
    finally:
        window.close()
    assert viewer.ends and viewer.ends[-1].verdict == "Incomplete, not assessed"
    assert "is up before the end of the route" in viewer.ends[-1].reason
    assert viewer.ends[-1].report == str(tmp_path)
