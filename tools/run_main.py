"""Set up and run the main job: `python3 tools/run_main.py [CITYDRIVE ARGS...]`.

Creates `.venv`, installs citydrive and runs a headless lesson with the autopilot,
`citydrive lesson run --headless` (or the citydrive command line given).
"""

from __future__ import annotations

import subprocess
import sys

from bootstrap import ROOT, ensure_environment

DEFAULT_JOB = ["lesson", "run", "--headless"]


def main(argv: list[str]) -> int:
    python = ensure_environment(ROOT / ".venv")
    job = argv or DEFAULT_JOB
    # the caller's working directory: paths given on the command line mean what they say
    return subprocess.run([str(python), "-m", "citydrive.cli.main", *job]).returncode


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
