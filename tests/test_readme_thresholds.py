"""README.md's table of the rules' tunable thresholds is the one the declarations give
(`python -m citydrive.rules.threshold_table` prints it)."""

from __future__ import annotations

from pathlib import Path

from citydrive.rules.threshold_table import threshold_table

README = Path(__file__).resolve().parent.parent / "README.md"
START, END = "<!-- thresholds: start -->\n", "<!-- thresholds: end -->"


def test_the_readme_lists_every_tunable_threshold_with_its_default():
    text = README.read_text(encoding="utf-8")
    shown = text[text.index(START) + len(START) : text.index(END)]
    assert shown == threshold_table(), (
        "README.md's threshold table is out of step: put in the output of "
        "`python -m citydrive.rules.threshold_table`"
    )
