"""The joystick source on the real pygame path: SDL2's own virtual joysticks (attached with
ctypes in the SDL2 library pygame uses) are read by pygame like a plugged-in wheel."""

from __future__ import annotations

import os

os.environ["SDL_VIDEODRIVER"] = "dummy"
os.environ["SDL_AUDIODRIVER"] = "dummy"

import pygame
import pytest

from citydrive.drivers.joystick import InputPump, JoystickSource, open_input
from citydrive.drivers.profile_files import find_profile
from citydrive.drivers.virtual_joystick import VirtualJoystick, VirtualJoystickError
from citydrive.lesson.catalogue import find_lesson
from citydrive.lesson.control import LessonControl
from citydrive.lesson.log import read_log
from citydrive.lesson.loop import run_lesson
from citydrive.physics.types import VehicleState

G29_NAME = "Logitech G29 Driving Force Racing Wheel"
NEUTRAL_CAR = VehicleState(gear=0)


@pytest.fixture
def devices():
    """Virtual joysticks made by a test, all unplugged afterwards."""
    open_input()
    if pygame.get_sdl_version() < (2, 0, 14):
        pytest.skip("SDL older than 2.0.14 has no virtual joysticks")
    pygame.event.get()
    made: list[VirtualJoystick] = []

    def make(name: str = "citydrive paper wheel", axes: int = 3, buttons: int = 12, hats: int = 0):
        try:
            device = VirtualJoystick(name, axes=axes, buttons=buttons, hats=hats)
        except VirtualJoystickError as error:
            pytest.skip(f"no virtual joystick here: {error}")
        made.append(device)
        return device

    yield make
    for device in made:
        device.detach()
    pygame.event.get()


def pumped(source: JoystickSource) -> JoystickSource:
    InputPump([source]).pump()
    return source


def test_the_papers_wheel_at_55_deg_gives_steer_one_half(devices):
    wheel = devices()
    source = pumped(JoystickSource(find_profile("paper-wheel")))
    assert source.device.name == "citydrive paper wheel"
    wheel.set_axis(0, -0.5)  # a quarter of the travel from the centre toward the left lock
    pumped(source)
    controls = source.next_controls(0.0, NEUTRAL_CAR, None)
    assert source.wheel_angle_deg == pytest.approx(55.0, abs=0.01)
    assert controls.steer == pytest.approx(0.5, abs=1e-4)
    wheel.set_axis(0, 1.0)
    pumped(source)
    assert source.next_controls(0.1, NEUTRAL_CAR, None).steer == pytest.approx(-1.0, abs=1e-4)


def test_pedals_map_to_throttle_and_brake_and_rest_until_first_moved(devices):
    wheel = devices()
    source = pumped(JoystickSource(find_profile("paper-wheel")))
    # SDL reads the pedal axes as 0 (half travel) until they move: they must count as released
    first = source.next_controls(0.0, NEUTRAL_CAR, None)
    assert (first.throttle, first.brake) == (0.0, 0.0)
    wheel.set_axis(1, 1.0)
    wheel.set_axis(2, -1.0)
    pumped(source)
    pressed = source.next_controls(0.1, NEUTRAL_CAR, None)
    assert pressed.throttle == pytest.approx(1.0, abs=1e-3) and pressed.brake == 0.0
    wheel.set_axis(1, -1.0)
    wheel.set_axis(2, 0.0)
    pumped(source)
    braking = source.next_controls(0.2, NEUTRAL_CAR, None)
    assert braking.throttle == 0.0
    assert braking.brake == pytest.approx((0.5 - 0.02) / 0.98, abs=1e-3)  # half, past the dead zone


def test_gear_buttons_shift_sequentially_and_select_reverse_and_neutral(devices):
    wheel = devices()
    source = pumped(JoystickSource(find_profile("paper-wheel")))
    profile = source.device.profile

    def press(action: str) -> None:
        button = profile.buttons[action].button
        wheel.set_button(button, True)
        pumped(source)
        wheel.set_button(button, False)
        pumped(source)

    press("gear_up")
    assert source.next_controls(0.0, VehicleState(gear=0), None).gear_request == 1
    press("gear_up")
    press("gear_up")
    assert source.next_controls(0.1, VehicleState(gear=1), None).gear_request == 3
    assert source.next_controls(0.2, VehicleState(gear=3), None).gear_request is None
    press("gear_down")
    assert source.next_controls(0.3, VehicleState(gear=3), None).gear_request == 2
    press("reverse")
    assert source.next_controls(0.4, VehicleState(gear=2), None).gear_request == -1
    press("neutral")
    assert source.next_controls(0.5, VehicleState(gear=-1), None).gear_request == 0
    press("indicator_left")
    assert source.next_controls(0.6, NEUTRAL_CAR, None).indicator == "left"
    press("indicator_left")
    assert source.next_controls(0.7, NEUTRAL_CAR, None).indicator == "off"
    press("hazard")
    assert source.next_controls(0.8, NEUTRAL_CAR, None).indicator == "hazard"


def test_a_device_is_matched_by_name_and_read_through_its_profile(devices):
    wheel = devices(G29_NAME, axes=4, buttons=25)
    other = devices("Microsoft X-Box 360 pad", axes=6, buttons=11, hats=1)
    source = pumped(JoystickSource())
    assert source.device.profile.id == "logitech-g29"  # the wheel wins over the pad
    wheel.set_axis(0, -0.1)  # 45 deg of the G29's 900
    for axis in (1, 2, 3):
        wheel.set_axis(axis, 1.0)  # Logitech pedals rest at +1
    pumped(source)
    resting = source.next_controls(0.0, NEUTRAL_CAR, None)
    assert source.wheel_angle_deg == pytest.approx(45.0, abs=0.05)
    assert (resting.throttle, resting.brake, resting.clutch) == (0.0, 0.0, 0.0)
    wheel.set_axis(2, -1.0)
    wheel.set_axis(1, -1.0)
    wheel.set_button(16, True)  # the shifter's fifth gear
    pumped(source)
    driving = source.next_controls(0.1, NEUTRAL_CAR, None)
    assert driving.throttle == pytest.approx(1.0, abs=1e-3)
    assert driving.clutch == pytest.approx(1.0, abs=1e-3)
    assert driving.gear_request == 5
    wheel.set_button(16, False)  # out of the shifter's gate: neutral
    pumped(source)
    assert source.next_controls(0.2, VehicleState(gear=5), None).gear_request == 0
    assert other.attached


def test_gamepad_hat_works_the_indicators(devices):
    pad = devices("Microsoft X-Box 360 pad", axes=6, buttons=11, hats=1)
    source = pumped(JoystickSource())
    assert source.device.profile.id == "gamepad"
    pad.set_hat(0, "left")
    pumped(source)
    pad.set_hat(0)
    pumped(source)
    assert source.next_controls(0.0, NEUTRAL_CAR, None).indicator == "left"
    pad.set_hat(0, "right")
    pumped(source)
    assert source.next_controls(0.1, NEUTRAL_CAR, None).indicator == "right"


def test_unplugging_the_wheel_pauses_the_lesson_and_plugging_it_back_resumes(devices):
    wheel = devices()
    control = LessonControl()
    source = pumped(JoystickSource(find_profile("paper-wheel"), control=control))
    first_id = source.device.instance_id
    wheel.detach()
    pumped(source)
    assert control.paused_by == ("wheel",) and not source.connected
    wheel.attach()
    pumped(source)
    assert not control.paused and source.connected
    assert source.device.instance_id != first_id  # a new instance, found again
    wheel.set_axis(0, -0.5)
    pumped(source)
    assert source.next_controls(0.0, NEUTRAL_CAR, None).steer == pytest.approx(0.5, abs=1e-4)


def test_the_pause_button_pauses_and_resumes_as_the_user(devices):
    wheel = devices()
    control = LessonControl()
    source = pumped(JoystickSource(find_profile("paper-wheel"), control=control))
    pause = source.device.profile.buttons["pause"].button
    for expected in (("user",), ()):
        wheel.set_button(pause, True)
        pumped(source)
        wheel.set_button(pause, False)
        pumped(source)
        assert control.paused_by == expected


class _Unplugger:
    """Unplugs the wheel at `at` [s] and plugs it back in after a few paused polls; steers
    the wheel to +55 deg once it is back."""

    def __init__(self, wheel: VirtualJoystick, at: float):
        self.wheel, self.at = wheel, at
        self.paused_by: set[tuple[str, ...]] = set()
        self.polls = 0

    def lesson_started(self, info):
        self.wheel.set_axis(1, -1.0)  # throttle released (moved off the first 0 reading)

    def lesson_tick(self, tick):
        if abs(tick.t - self.at) < 1e-6:
            self.wheel.detach()

    def lesson_paused(self, t, paused_by):
        self.paused_by.add(paused_by)
        self.polls += 1
        if self.polls == 5:
            self.wheel.attach()
            self.wheel.set_axis(0, -0.5)
            self.wheel.set_axis(1, -1.0)

    def lesson_ended(self, outcome):
        pass


def test_a_real_lesson_pauses_while_the_wheel_is_unplugged(devices, tmp_path):
    wheel = devices()
    control = LessonControl()
    source = JoystickSource(find_profile("paper-wheel"), control=control)
    unplugger = _Unplugger(wheel, at=2.0)
    spec = find_lesson("first-drive").with_overrides(duration=5.0)
    outcome = run_lesson(
        spec,
        tmp_path,
        driver=source,
        listeners=[unplugger, InputPump([source])],
        control=control,
        speed=None,
    )
    assert outcome.timed_out and outcome.simulated_seconds == pytest.approx(5.0)
    assert unplugger.paused_by == {("wheel",)} and unplugger.polls >= 5
    ticks = read_log(tmp_path).ticks
    assert len(ticks) == 50
    before = [t["steer"] for t in ticks if t["t"] <= 2.0]
    after = [t["steer"] for t in ticks if t["t"] > 2.2]
    assert all(s == 0.0 for s in before)
    assert after and all(s == pytest.approx(0.5, abs=1e-3) for s in after)
