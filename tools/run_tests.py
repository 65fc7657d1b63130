"""Set up and run the tests: `python3 tools/run_tests.py [--fresh] [PYTEST ARGS...]`.

Creates `.venv` (anew with `--fresh`), installs citydrive with its test extra, runs
`ruff check`, `ruff format --check` and then pytest. No tests collected is a failure, not a pass.
"""

from __future__ import annotations

import subprocess
import sys

from bootstrap import ROOT, ensure_environment

PYTEST_NO_TESTS = 5
"""pytest's exit code when it collected no test."""


def main(argv: list[str]) -> int:
    fresh = "--fresh" in argv
    pytest_args = [a for a in argv if a != "--fresh"]
    python = ensure_environment(ROOT / ".venv", extras="test", fresh=fresh)
    lint = subprocess.run([str(python), "-m", "ruff", "check", str(ROOT)], cwd=ROOT)
    if lint.returncode != 0:
        return lint.returncode
    layout = subprocess.run([str(python), "-m", "ruff", "format", "--check", str(ROOT)], cwd=ROOT)
    if layout.returncode != 0:
        return layout.returncode
    tests = subprocess.run([str(python), "-m", "pytest", *pytest_args], cwd=ROOT)
    if tests.returncode == PYTEST_NO_TESTS:
        print("run_tests: pytest collected no tests", file=sys.stderr)
        return 1
    return tests.returncode


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
