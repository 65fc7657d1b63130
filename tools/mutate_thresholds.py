#!/usr/bin/env python3
"""Do the rule tests pin the rules' thresholds? Moves each numeric threshold constant of
each rule (its class's UPPER_CASE numbers) by -20 % and +20 %, one at a time, and runs the
SUMO-free rule tests against it; a constant whose moves both leave every test passing is
not pinned.

Usage (from the repository root)::

    python tools/mutate_thresholds.py [--rules speeding,off_road] [--share 0.2]

Prints a Markdown table: rule, constant, value, whether -share and +share were caught, and
the count of constants pinned. Each run is a fresh interpreter (`pytest -m "not sumo"
tests/rules -x`), the constant set on the rule's class before the tests are collected; a
profile that sets the constant to its default (the shipped ones show every threshold at its
default) sets the moved value instead, so that rule books built from a profile see the move.
"""

from __future__ import annotations

import argparse
import subprocess
import sys

from citydrive.rules.registry import RULE_CLASSES

RUNNER = """
import sys, pytest
from citydrive.rules import profile
from citydrive.rules.registry import RULE_CLASSES
cls = RULE_CLASSES[{rule!r}]
default = getattr(cls, {name!r})
setattr(cls, {name!r}, {value!r})
parse = profile.parse_profile

def parse_moved(document, path):
    loaded = parse(document, path)
    setting = loaded.rules.get({rule!r})
    if setting is not None and setting.thresholds.get({name!r}) == default:
        setting.thresholds[{name!r}] = {value!r}
    return loaded

profile.parse_profile = parse_moved
sys.exit(pytest.main(["-q", "-x", "-p", "no:cacheprovider", "-m", "not sumo", "tests/rules"]))
"""


def constants(rule_id: str) -> dict[str, float]:
    """The numeric UPPER_CASE class constants the rule uses: its own and those it inherits
    from the rules' base classes."""
    cls = RULE_CLASSES[rule_id]
    found = {}
    for klass in cls.__mro__:
        if klass.__module__.startswith("citydrive.rules") and klass is not object:
            for name, value in vars(klass).items():
                if (
                    name.isupper()
                    and isinstance(value, int | float)
                    and not isinstance(value, bool)
                ):
                    found.setdefault(name, value)
    return found


def moved(value: float, factor: float) -> float:
    """`value` times `factor`; a whole number stays whole (and moves by at least one)."""
    if isinstance(value, float):
        return value * factor
    return (
        round(value * factor)
        if round(value * factor) != value
        else value + (1 if factor > 1 else -1)
    )


def caught(rule_id: str, name: str, value: float) -> bool:
    """True if some rule test fails with the constant set to `value`."""
    code = RUNNER.format(rule=rule_id, name=name, value=value)
    run = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    return run.returncode != 0


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--rules", help="comma-separated rule ids (default: all)")
    parser.add_argument("--share", type=float, default=0.2, help="how far to move each [-]")
    args = parser.parse_args(argv)
    rules = args.rules.split(",") if args.rules else sorted(RULE_CLASSES)
    print(f"| rule | constant | value | -{args.share:.0%} caught | +{args.share:.0%} caught |")
    print("|---|---|---|---|---|")
    pinned = total = 0
    for rule_id in rules:
        for name, value in sorted(constants(rule_id).items()):
            if value == 0:
                continue
            low = caught(rule_id, name, moved(value, 1 - args.share))
            high = caught(rule_id, name, moved(value, 1 + args.share))
            total += 1
            pinned += low or high
            marks = " | ".join("yes" if hit else "no" for hit in (low, high))
            print(f"| {rule_id} | {name} | {value:g} | {marks} |", flush=True)
    print(f"\n{pinned} of {total} constants pinned (a move of {args.share:.0%} fails a test)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
