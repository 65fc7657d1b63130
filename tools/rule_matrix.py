"""The rule matrix: each misbehaviour demonstration against each rule, violation counts.

    python tools/rule_matrix.py

Prints a Markdown table for BENCHMARKS.md; the diagonal should be 1 and the rest 0. A last
row drives every shipped lesson carefully (no knob), which should give no violation.
"""

from __future__ import annotations

import json
import tempfile
from collections import Counter
from pathlib import Path

from citydrive.lesson.catalogue import find_lesson, lesson_files
from citydrive.lesson.demonstrations import DEMONSTRATIONS
from citydrive.lesson.loop import run_lesson
from citydrive.rules.registry import RULE_CLASSES


def counts(spec) -> Counter:
    """Violations per rule of one lesson."""
    with tempfile.TemporaryDirectory() as out:
        run_lesson(spec, Path(out))
        report = json.loads((Path(out) / "violations.json").read_text())
    return Counter(v["rule"] for v in report["violations"])


def main() -> None:
    rules = list(RULE_CLASSES)
    print("| scenario | " + " | ".join(rules) + " |")
    print("|---|" + "---|" * len(rules))
    for demo in DEMONSTRATIONS:
        found = counts(demo.lesson_spec())
        print(
            f"| `{demo.knob}` ({demo.lesson}) | " + " | ".join(str(found[r]) for r in rules) + " |"
        )
    careful = Counter()
    names = lesson_files()
    for name in names:
        careful += counts(find_lesson(name))
    row = " | ".join(str(careful[r]) for r in rules)
    print(f"| careful, all {len(names)} shipped lessons | {row} |")


if __name__ == "__main__":
    main()
