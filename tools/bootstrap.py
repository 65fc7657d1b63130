"""Set-up shared by the fresh-machine commands: a virtual environment with the project in it.

Only the Python standard library is used here, so it runs on a machine with nothing but
Python 3.11.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import venv
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
"""The repository."""


def venv_python(env_dir: Path) -> Path:
    """The interpreter inside the virtual environment `env_dir`."""
    scripts = "Scripts" if os.name == "nt" else "bin"
    return env_dir / scripts / ("python.exe" if os.name == "nt" else "python")


def ensure_environment(env_dir: Path, extras: str = "", fresh: bool = False) -> Path:
    """Create `env_dir` (anew if `fresh`) and install the project with `extras` into it.

    Returns the environment's interpreter.
    """
    if fresh and env_dir.exists():
        shutil.rmtree(env_dir)
    if not venv_python(env_dir).exists():
        print(f"creating the virtual environment {env_dir}", flush=True)
        venv.create(env_dir, with_pip=True)
    python = venv_python(env_dir)
    target = f"{ROOT}[{extras}]" if extras else str(ROOT)
    print(f"installing {target} (editable: the checkout's files are used as they are)", flush=True)
    subprocess.run(
        [
            str(python),
            *("-m", "pip", "install", "--quiet", "--disable-pip-version-check"),
            *("--editable", target),
        ],
        check=True,
    )
    return python
