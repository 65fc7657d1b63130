"""`SumoProcess`: the one owner of this process's SUMO simulation (libsumo).

It builds the whole SUMO command line in one method (`command_line`), starts and closes the
simulation, and turns libsumo's errors into `CityError`. libsumo runs one simulation per
process, so a second `start` while one runs is refused; start, close, start again works.
"""

from __future__ import annotations

import shutil
import tempfile
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import TypeVar

from citydrive.city._libsumo import LIBSUMO_ERRORS, libsumo
from citydrive.city._sumo_home import sumo_binary
from citydrive.world.errors import CityError

STEP_LENGTH = 0.1
"""Simulation step of a lesson [s] (the paper's dt)."""

ERROR_LOG_LINES = 5
"""Lines of SUMO's error log quoted in a `CityError`."""

_T = TypeVar("_T")


class SumoProcess:
    """One SUMO simulation through libsumo, with the options a driving lesson needs.

    Args:
        net_path: the `.net.xml` to load.
        seed: SUMO's random seed; the same seed and inputs give the same simulation.
        route_files: route or trip files to load (background traffic).
        step_length: simulation step [s].
        extra_args: further SUMO options; an option given here replaces the lesson default
            of the same name.
    """

    def __init__(
        self,
        net_path: str | Path,
        seed: int,
        route_files: Sequence[str | Path] = (),
        step_length: float = STEP_LENGTH,
        extra_args: Sequence[str] = (),
    ):
        self.net_path = Path(net_path)
        self.seed = int(seed)
        self.route_files = tuple(Path(p) for p in route_files)
        self.step_length = float(step_length)
        self.extra_args = tuple(str(a) for a in extra_args)
        self._log_dir: Path | None = None
        self._running = False

    @property
    def error_log_path(self) -> Path | None:
        """SUMO's warnings and errors of the running simulation, None when not running."""
        return None if self._log_dir is None else self._log_dir / "sumo-messages.log"

    def lesson_options(self, error_log: Path | None = None) -> dict[str, str]:
        """SUMO's options for a lesson, by name (see docs reference/sumo.md):
        collisions are reported (never teleported away), a standing car is never teleported,
        and warnings go to the error log rather than the console; errors still show."""
        options = {
            "--net-file": str(self.net_path),
            "--step-length": f"{self.step_length:g}",
            "--begin": "0",
            "--seed": str(self.seed),
            "--collision.action": "warn",
            "--collision.check-junctions": "true",
            "--collision.mingap-factor": "0",
            "--time-to-teleport": "-1",
            "--no-step-log": "true",
            "--no-warnings": "true",
        }
        if self.route_files:
            options["--route-files"] = ",".join(str(p) for p in self.route_files)
        if error_log is not None:
            options["--error-log"] = str(error_log)
        return options

    def command_line(self, error_log: Path | None = None) -> list[str]:
        """The whole SUMO command line: the lesson options, then `extra_args`."""
        given = {a.split("=", 1)[0] for a in self.extra_args if a.startswith("-")}
        command = [str(sumo_binary())]
        for name, value in self.lesson_options(error_log).items():
            if name not in given:
                command += [name, value]
        return command + list(self.extra_args)

    @property
    def running(self) -> bool:
        """True between `start` and `close`."""
        return self._running

    def start(self) -> None:
        """Start the simulation (time 0, nothing stepped yet)."""
        if self._running:
            raise CityError("this SUMO simulation is already running")
        if libsumo.isLoaded():
            raise CityError(
                "another SUMO simulation is already running in this process; libsumo runs one "
                "simulation per process, so close it first (or use a second process)"
            )
        if not self.net_path.is_file():
            raise CityError(f"network file not found: {self.net_path}")
        for route_file in self.route_files:
            if not route_file.is_file():
                raise CityError(f"route file not found: {route_file}")
        self._log_dir = Path(tempfile.mkdtemp(prefix="citydrive-sumo-"))
        command = self.command_line(self.error_log_path)
        try:
            libsumo.start(command)
        except LIBSUMO_ERRORS as error:
            message = self._describe(error, "starting SUMO")
            self._close_quietly()
            raise CityError(f"{message}\n  command line: {' '.join(command)}") from error
        self._running = True

    def close(self) -> None:
        """Close the simulation; safe to call when it is not running."""
        if not self._running and self._log_dir is None:
            return
        self._running = False
        try:
            if libsumo.isLoaded():
                libsumo.close()
        except LIBSUMO_ERRORS as error:
            raise CityError(self._describe(error, "closing SUMO")) from error
        finally:
            self._remove_log_dir()

    def step(self, until: float = 0.0) -> None:
        """Advance one step, or up to time `until` [s] when it is later than now."""
        try:
            libsumo.simulationStep(until)
        except LIBSUMO_ERRORS as error:
            raise self.error(error, "stepping the simulation") from error

    def call(self, doing: str, function: Callable[..., _T], *args: object) -> _T:
        """Run one libsumo function, turning its errors into `CityError`."""
        try:
            return function(*args)
        except LIBSUMO_ERRORS as error:
            raise self.error(error, doing) from error

    def error(self, error: BaseException, doing: str) -> CityError:
        """A `CityError` for a libsumo error raised while `doing` something."""
        return CityError(self._describe(error, doing))

    def _describe(self, error: BaseException, doing: str) -> str:
        message = f"SUMO failed while {doing}: {error}"
        if not libsumo.isLoaded() and self._running:
            message += " (the simulation is no longer running)"
        log_tail = self.error_log_tail()
        if log_tail:
            message += "\n  SUMO's log ends with:\n    " + "\n    ".join(log_tail)
        return message

    def error_log_tail(self, lines: int = ERROR_LOG_LINES) -> list[str]:
        """The last lines SUMO wrote to its error log (warnings and errors)."""
        path = self.error_log_path
        if path is None or not path.is_file():
            return []
        try:
            text = path.read_text(encoding="utf-8", errors="replace")
        except OSError:
            return []
        return [line for line in text.splitlines() if line.strip()][-lines:]

    def _close_quietly(self) -> None:
        try:
            if libsumo.isLoaded():
                libsumo.close()
        except LIBSUMO_ERRORS:
            pass
        self._running = False
        self._remove_log_dir()

    def _remove_log_dir(self) -> None:
        if self._log_dir is not None:
            shutil.rmtree(self._log_dir, ignore_errors=True)
            self._log_dir = None

    def __enter__(self) -> SumoProcess:
        self.start()
        return self

    def __exit__(self, *exc_info: object) -> None:
        self.close()
