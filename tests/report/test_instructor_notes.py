"""The instructor's messages and notes of a lesson reach its report: in report.json, in
order with their times (also one sent after the last tick), and escaped in report.html."""

from __future__ import annotations

from citydrive.lesson.catalogue import find_lesson
from citydrive.lesson.control import InstructorMessage, LessonControl
from citydrive.lesson.loop import run_lesson
from citydrive.report import build_report, validate


class _Instructor:
    """Sends a note at 2 s and a message at 4 s, and one more just as the lesson ends."""

    def __init__(self, control: LessonControl):
        self.control = control

    def lesson_started(self, info):
        pass

    def lesson_paused(self, t, paused_by):
        pass

    def lesson_tick(self, tick):
        if tick.t == 2.0:
            self.control.send(InstructorMessage("late <b>mirror</b> check", "Mr Yilmaz", True))
        if tick.t == 4.0:
            self.control.send(InstructorMessage("Move off when it is safe", "Mr Yilmaz"))
        if tick.t == 5.0:
            self.control.send(InstructorMessage("Well done", "Mr Yilmaz"))
            self.control.end("ended by the instructor")

    def lesson_ended(self, outcome):
        pass


def test_notes_and_messages_are_in_the_report(tmp_path):
    control = LessonControl()
    spec = find_lesson("first-drive").with_overrides(traffic_vph=0.0, duration=30.0)
    run_lesson(spec, tmp_path, listeners=[_Instructor(control)], control=control)
    report = build_report(tmp_path)
    assert validate(report.document) == []
    entries = report.document["instructor"]
    assert [(e["t"], e["note"], e["text"]) for e in entries] == [
        (2.1, True, "late <b>mirror</b> check"),
        (4.1, False, "Move off when it is safe"),
        (5.0, False, "Well done"),
    ]
    assert {e["from"] for e in entries} == {"Mr Yilmaz"}
    html = report.html_path.read_text()
    assert "late &lt;b&gt;mirror&lt;/b&gt; check" in html and "<b>mirror</b>" not in html
    assert "<h2>The instructor's notes and messages</h2>" in html


def test_the_set_pieces_of_a_lesson_are_in_its_report(tmp_path):
    spec = find_lesson("junction-decisions").with_overrides(duration=5.0)
    run_lesson(spec, tmp_path)
    report = build_report(tmp_path)
    assert validate(report.document) == []
    kinds = [piece["kind"] for piece in report.document["lesson"]["set_pieces"]]
    assert kinds == ["amber_on_approach", "priority_car"]
    html = report.html_path.read_text()
    assert "Arranged traffic" in html and "the light at J11 turns amber for 4 s" in html
