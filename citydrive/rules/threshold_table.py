"""The table of the rules' tunable thresholds that README.md shows (rule, key, unit,
default, what it sets); `python -m citydrive.rules.threshold_table` prints it."""

from __future__ import annotations

from citydrive.rules.registry import RULE_CLASSES
from citydrive.rules.thresholds import shown_text


def threshold_table() -> str:
    """A Markdown table of every rule's tunable thresholds, each default in its key's unit."""
    rows = ["| rule | key | unit | default | what it sets |", "|---|---|---|---|---|"]
    for rule_id, rule in RULE_CLASSES.items():
        for threshold in rule.tunables:
            default = shown_text(threshold.shown(getattr(rule, threshold.constant)))
            rows.append(
                f"| {rule_id} | `{threshold.key}` | {threshold.unit.label} | {default} | "
                f"{threshold.description} |"
            )
    return "\n".join(rows) + "\n"


if __name__ == "__main__":
    print(threshold_table(), end="")
