"""`citydrive joystick list|calibrate`: the wheels, pedals and gamepads connected, the profile
each one gets, and writing a profile for a device by moving its axes and pressing its buttons."""

from __future__ import annotations

import argparse
import json
import re
from pathlib import Path

from citydrive.drivers.calibration import DEFAULT_ROTATION_DEG, write_profile
from citydrive.drivers.profile_files import (
    match_profile,
    parse_profile,
    shipped_profiles,
    user_devices_folder,
)


def register(commands) -> None:
    """Add the `joystick` subcommand and its own subcommands."""
    joystick = commands.add_parser("joystick", help="list or calibrate wheels and gamepads")
    actions = joystick.add_subparsers(dest="action", required=True, metavar="ACTION")
    listing = actions.add_parser("list", help="connected devices and the profile each matches")
    listing.add_argument("--json", action="store_true")
    listing.add_argument("--profiles", action="store_true", help="also list the shipped profiles")
    listing.set_defaults(run=run_list)
    calibrate = actions.add_parser(
        "calibrate", help="write a device profile by moving each axis and pressing each button"
    )
    calibrate.add_argument("--index", type=int, default=0, help="device number (see `list`)")
    calibrate.add_argument(
        "--out", type=Path, help="profile file to write (YAML; default: your own devices folder)"
    )
    calibrate.add_argument(
        "--rotation-deg",
        type=float,
        help="the wheel's lock-to-lock rotation [deg]; default: the matched profile's, or 900",
    )
    calibrate.set_defaults(run=run_calibrate)


def run_list(args: argparse.Namespace) -> int:
    """Print the connected devices (and the shipped profiles with --profiles)."""
    from citydrive.drivers.joystick import list_devices

    devices = list_devices()
    profiles = shipped_profiles()
    if args.json:
        document = {"devices": [d.__dict__ for d in devices]}
        if args.profiles:
            document["profiles"] = [
                {"id": p.id, "name": p.name, "match": list(p.match), "priority": p.priority}
                for p in profiles.values()
            ]
        print(json.dumps(document, indent=2))
        return 0
    if not devices:
        print("no joystick, wheel or gamepad connected")
    for d in devices:
        print(
            f"{d.index}: {d.name}  guid {d.guid}  {d.axes} axes, {d.buttons} buttons, "
            f"{d.hats} hats  -> profile {d.profile or '(none)'}"
        )
    if args.profiles:
        print("shipped profiles (highest priority first):")
        for p in profiles.values():
            print(f"  {p.id:<24} {p.name:<36} matches {', '.join(p.match)}")
    return 0


def run_calibrate(args: argparse.Namespace) -> int:
    """Calibrate one device interactively and write its profile."""
    from citydrive.drivers.joystick import list_devices, run_calibration

    devices = {d.index: d for d in list_devices()}
    if args.index not in devices:
        raise ValueError(
            f"--index {args.index}: expected one of {sorted(devices)} (see `citydrive joystick "
            "list`)"
            if devices
            else "no joystick, wheel or gamepad connected"
        )
    device = devices[args.index]
    rotation = args.rotation_deg
    if rotation is None:
        matched = match_profile(device.name)
        generic = matched is None or "*" in matched.match
        rotation = DEFAULT_ROTATION_DEG if generic else matched.steering.rotation_deg
    print(f"calibrating {device.name} ({device.axes} axes, {device.buttons} buttons)")
    document = run_calibration(device.index, lambda line: print(line, flush=True), rotation)
    out = args.out or user_devices_folder() / f"{_slug(device.name)}.yaml"
    parse_profile(document, out)  # the written file must load
    out.parent.mkdir(parents=True, exist_ok=True)
    write_profile(document, out)
    found = "" if args.out else " (found from now on: this device is matched by its name)"
    print(f"profile written to {out}{found}; use it with `citydrive lesson run --device {out}`")
    return 0


def _slug(name: str) -> str:
    return re.sub(r"[^a-z0-9]+", "-", name.lower()).strip("-") or "device"
