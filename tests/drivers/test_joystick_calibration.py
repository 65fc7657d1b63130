"""`citydrive joystick calibrate` and `list`: the calibration logic from a list of events, and
the whole loop on a virtual wheel through pygame, whose profile then drives the wheel."""

from __future__ import annotations

import argparse
import os

os.environ["SDL_VIDEODRIVER"] = "dummy"
os.environ["SDL_AUDIODRIVER"] = "dummy"

import pygame
import pytest

from citydrive.cli import joystick_command
from citydrive.cli.interactive import pick_driver
from citydrive.drivers.calibration import (
    SETTLE_TIME,
    SKIP_AFTER,
    Calibration,
    CalibrationEvent,
    write_profile,
)
from citydrive.drivers.device_profile import BUTTON_ACTIONS
from citydrive.drivers.joystick import InputPump, JoystickSource, open_input, run_calibration
from citydrive.drivers.profile_files import (
    devices_folder,
    find_profile,
    load_profile,
    match_profile,
    parse_profile,
    user_devices_folder,
)
from citydrive.drivers.virtual_joystick import VirtualJoystick, VirtualJoystickError
from citydrive.lesson.control import LessonControl
from citydrive.physics.types import VehicleState


def axis(index: int, value: float, t: float) -> CalibrationEvent:
    return CalibrationEvent("axis", index, value, t)


def sweep(calibration: Calibration, index: int, values: list[float], t: float) -> float:
    """Feed an axis through `values`, then let it settle; returns the time after."""
    for value in values:
        t += 0.05
        calibration.feed(axis(index, value, t))
        calibration.tick(t)
    t += SETTLE_TIME + 0.05
    calibration.tick(t)
    return t


def test_calibration_from_events_finds_axes_ends_and_buttons():
    calibration = Calibration("Shed-built wheel", axes=4, now=0.0, rotation_deg=270.0)
    assert calibration.step == "steering"
    # left lock first, as asked, on an axis that reads +1 at the left lock (inverted)
    t = sweep(calibration, 3, [0.5, 1.0, 0.0, -1.0, -0.5, 0.02], 0.0)
    assert calibration.step == "throttle"
    # throttle rests at +1 (after SDL's first 0) and reads -1 pressed
    t = sweep(calibration, 1, [1.0, 0.0, -1.0, 0.0, 1.0], t)
    # the brake on its own axis, resting at -1
    t = sweep(calibration, 0, [-1.0, 1.0, -1.0], t)
    assert calibration.step == "clutch"
    calibration.feed(CalibrationEvent("button", 7, 1.0, t))  # no clutch pedal: skip
    for number, action in enumerate(BUTTON_ACTIONS[:-2]):
        assert calibration.step == action
        calibration.feed(CalibrationEvent("button", number, 1.0, t))
    calibration.feed(CalibrationEvent("hat", 0, 1.0, t, "up"))  # horn on the hat
    calibration.tick(t + SKIP_AFTER + 1)  # no pause button: skipped after a while
    assert calibration.done
    assert calibration.skipped == ["clutch", "pause"]
    document = calibration.document()
    profile = parse_profile(document, "calibrated")
    assert profile.steering.axis == 3 and profile.steering.invert is True
    assert profile.steering.rotation_deg == 270.0
    assert profile.throttle.axis == 1 and profile.throttle.invert is True
    assert profile.brake.axis == 0 and profile.brake.invert is False
    assert profile.clutch is None
    assert profile.buttons["gear_up"].button == 0 and profile.buttons["horn"].hat == 0
    assert "pause" not in profile.buttons
    assert profile.matches("Shed-built wheel")


def test_a_pedal_pair_on_one_axis_becomes_combined_pedals():
    calibration = Calibration("Old wheel", axes=2, now=0.0)
    t = sweep(calibration, 0, [-0.5, -1.0, 1.0, 0.0], 0.0)
    t = sweep(calibration, 1, [-1.0, 0.0], t)  # throttle pushes the axis to -1
    t = sweep(calibration, 1, [1.0, 0.0], t)  # brake to +1
    profile = parse_profile(calibration.document(), "old")
    assert profile.combined.axis == 1
    assert (profile.combined.throttle_at, profile.combined.brake_at) == (-1.0, 1.0)


@pytest.fixture
def wheel():
    open_input()
    pygame.event.get()
    try:
        device = VirtualJoystick("Garage Wheel Mk1", axes=4, buttons=16)
    except VirtualJoystickError as error:
        pytest.skip(f"no virtual joystick here: {error}")
    yield device
    device.detach()
    pygame.event.get()


class _Person:
    """Does what each prompt asks, on the virtual wheel: the prompts arrive from inside the
    calibration loop, and each action is pumped so pygame queues its events in order."""

    def __init__(self, device: VirtualJoystick):
        self.device = device
        self.prompts: list[str] = []

    def move(self, index: int, values: list[float]) -> None:
        for value in values:
            self.device.set_axis(index, value)
            pygame.event.pump()

    def press(self, button: int) -> None:
        self.device.set_button(button, True)
        pygame.event.pump()
        self.device.set_button(button, False)
        pygame.event.pump()

    def __call__(self, prompt: str) -> None:
        self.prompts.append(prompt)
        step = len(self.prompts) - 1
        if step == 0:
            self.move(0, [-0.5, -1.0, 0.0, 1.0, 0.0])  # left lock first, as asked
        elif step in (1, 2, 3):
            self.move(step, [1.0, 0.0, -1.0, 0.0, 1.0])  # throttle 1, brake 2, clutch 3
        elif step < 4 + len(BUTTON_ACTIONS):
            self.press(step)


def test_calibrating_a_virtual_wheel_writes_a_profile_that_drives_it(wheel, tmp_path):
    person = _Person(wheel)
    document = run_calibration(0, person, rotation_deg=220.0, poll=0.005)
    assert len(person.prompts) == 4 + len(BUTTON_ACTIONS)
    path = write_profile(document, tmp_path / "garage.yaml")
    profile = load_profile(path)
    assert path.read_text().startswith("# Written by `citydrive joystick calibrate`")
    assert (profile.throttle.axis, profile.brake.axis, profile.clutch.axis) == (1, 2, 3)
    assert profile.throttle.invert and profile.steering.invert is False
    assert [profile.buttons[a].button for a in BUTTON_ACTIONS] == list(range(4, 13))
    source = JoystickSource(profile)
    wheel.set_axis(0, -0.5)
    wheel.set_axis(1, -1.0)
    InputPump([source]).pump()
    controls = source.next_controls(0.0, VehicleState(), None)
    assert controls.steer == pytest.approx(0.5, abs=1e-3)
    assert controls.throttle == pytest.approx(1.0, abs=1e-3)


def test_joystick_list_shows_name_guid_axes_buttons_and_profile(wheel, capsys):
    parser = argparse.ArgumentParser()
    joystick_command.register(parser.add_subparsers(dest="command"))
    args = parser.parse_args(["joystick", "list", "--profiles"])
    assert args.run(args) == 0
    out = capsys.readouterr().out
    assert "Garage Wheel Mk1" in out and "4 axes, 16 buttons" in out
    assert "-> profile generic-wheel" in out and "guid " in out
    assert "logitech-g29" in out


def test_a_wheel_with_only_the_generic_profile_is_told_to_calibrate(wheel):
    heard: list[str] = []
    source = pick_driver(None, LessonControl(), 5, heard.append)
    assert isinstance(source, JoystickSource)
    assert any(
        "Garage Wheel Mk1" in line and "citydrive joystick calibrate" in line for line in heard
    )


def test_a_profile_in_the_user_folder_is_found_by_id_and_matched_by_name(
    wheel, tmp_path, monkeypatch
):
    monkeypatch.setenv("XDG_CONFIG_HOME", str(tmp_path))
    shipped = (devices_folder() / "generic-wheel.yaml").read_text()
    own = user_devices_folder()
    own.mkdir(parents=True)
    text = shipped.replace('match: ["*"]', 'match: ["*Garage Wheel*"]').replace(
        "priority: 0", "priority: 5"
    )
    (own / "garage-wheel.yaml").write_text(text)
    assert find_profile("garage-wheel").id == "garage-wheel"
    assert match_profile("Garage Wheel Mk1").id == "garage-wheel"
    heard: list[str] = []
    pick_driver(None, LessonControl(), 5, heard.append)
    assert any("profile garage-wheel" in line for line in heard)
    assert not any("calibrate" in line for line in heard)
