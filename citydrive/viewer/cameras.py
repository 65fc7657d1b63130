"""The view's cameras by name: 'chase' (heading up, behind the car), 'first-person' (the
driver's eye, in perspective) and 'map' (north up, for the instructor and the remote view)."""

from __future__ import annotations

CAMERA_NAMES = ("chase", "first-person", "map")
"""In the order the camera key (V) goes through them."""
CAMERA_KEY_NAME = "V"
"""The key that switches camera while driving."""


def next_camera(name: str) -> str:
    """The camera after `name` in `CAMERA_NAMES` (round)."""
    return CAMERA_NAMES[(CAMERA_NAMES.index(name) + 1) % len(CAMERA_NAMES)]


def check_camera(name: str) -> str:
    """`name` if it is a camera's name; raises ValueError naming the cameras otherwise."""
    if name not in CAMERA_NAMES:
        raise ValueError(f"unknown camera {name!r}: expected one of {', '.join(CAMERA_NAMES)}")
    return name
