"""Entry point of the `citydrive` command: one subcommand per job."""

from __future__ import annotations

import argparse
import sys

from citydrive.cli import (
    accel_command,
    ann_command,
    batch_command,
    cars_command,
    history_command,
    joystick_command,
    lesson_command,
    report_command,
    server_commands,
    view_command,
)
from citydrive.world.errors import CityError


def build_parser() -> argparse.ArgumentParser:
    """The argument parser with every subcommand."""
    parser = argparse.ArgumentParser(
        prog="citydrive", description="A driving trainer in a SUMO traffic city."
    )
    commands = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    for module in (
        cars_command,
        accel_command,
        lesson_command,
        batch_command,
        ann_command,
        report_command,
        history_command,
        joystick_command,
        server_commands,
        view_command,
    ):
        module.register(commands)
    return parser


def main(argv: list[str] | None = None) -> int:
    """Run the command line; returns the exit status."""
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return args.run(args)
    except (ValueError, OSError, CityError) as error:
        print(f"citydrive: error: {error}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
