"""Argument types shared by the subcommands."""

from __future__ import annotations

import argparse
import math
from pathlib import Path

from citydrive.drivers.misbehaviour import parse_knob


def positive_int(text: str) -> int:
    """A whole number >= 1 (argparse `type=`)."""
    value = int(text)
    if value < 1:
        raise argparse.ArgumentTypeError(f"expected a whole number >= 1, got {text!r}")
    return value


def positive_number(unit: str):
    """An argparse `type=` for a finite number > 0, `unit` named in the error."""

    def parse(text: str) -> float:
        try:
            value = float(text)
        except ValueError:
            value = math.nan
        if not math.isfinite(value) or value <= 0.0:
            raise argparse.ArgumentTypeError(f"expected a number of {unit} > 0, got {text!r}")
        return value

    return parse


def driver_name(text: str) -> str:
    """'autopilot' or 'script:FILE' with an existing FILE (argparse `type=`)."""
    if text == "autopilot":
        return text
    if text.startswith("script:"):
        path = Path(text.removeprefix("script:"))
        if not path.is_file():
            raise argparse.ArgumentTypeError(f"script file {str(path)!r} does not exist")
        return f"script:{path.resolve()}"
    raise argparse.ArgumentTypeError(
        f"expected 'autopilot' or 'script:FILE', got {text!r} (a person drives with --device)"
    )


def misbehaviour_knob(text: str) -> str:
    """A misbehaviour knob NAME[=VALUE][@t=SECONDS|@edge=EDGE] (argparse `type=`)."""
    try:
        parse_knob(text)
    except ValueError as error:
        raise argparse.ArgumentTypeError(str(error)) from None
    return text
