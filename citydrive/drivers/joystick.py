"""`JoystickSource`: a wheel, pedals or a gamepad on pygame's joystick API, mapped by a device
profile; hot-plug aware. Also `InputPump` (pygame events for lessons without a window), the
device list and the calibration loop behind `citydrive joystick`."""

from __future__ import annotations

import os
import sys
import time
from collections.abc import Callable, Iterable
from dataclasses import dataclass
from typing import Any

os.environ.setdefault("PYGAME_HIDE_SUPPORT_PROMPT", "1")
# SDL drops joystick input while its window is not focused; a wheel must keep working when the
# instructor clicks into another window (and under the dummy driver no window ever has focus)
os.environ.setdefault("SDL_JOYSTICK_ALLOW_BACKGROUND_EVENTS", "1")
import pygame

from citydrive.drivers.calibration import Calibration, CalibrationEvent
from citydrive.drivers.device_controls import (
    FirstMoveGate,
    GearSelector,
    IndicatorStalk,
    apply_action,
    combined_travel,
    pedal_travel,
    steer_from_angle,
    wheel_angle_deg,
)
from citydrive.drivers.device_profile import (
    ButtonRef,
    DeviceProfile,
    DeviceProfileError,
    PedalInput,
    check_against_device,
)
from citydrive.drivers.profile_files import known_profiles, match_profile
from citydrive.physics.types import Controls, VehicleState
from citydrive.world.snapshot import WorldSnapshot

WHEEL_PARTY = "wheel"
"""Who holds the lesson while the wheel is unplugged (`LessonControl.pause`)."""
USER_PARTY = "user"
"""Who holds the lesson after the pause button (the same party as the window's P key)."""
HAT_VECTORS = {"left": (-1, 0), "right": (1, 0), "up": (0, 1), "down": (0, -1)}


def open_input() -> None:
    """Initialise pygame's display (events need it) and joystick modules, nothing else.
    Without a display SDL's dummy video driver serves: devices need no window."""
    if not pygame.display.get_init():
        headless = not (os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY"))
        if headless and sys.platform not in ("win32", "darwin"):
            os.environ.setdefault("SDL_VIDEODRIVER", "dummy")
        pygame.display.init()
    if not pygame.joystick.get_init():
        pygame.joystick.init()


@dataclass(frozen=True)
class DeviceInfo:
    """A joystick as `citydrive joystick list` shows it."""

    index: int
    instance_id: int
    name: str
    guid: str
    axes: int
    buttons: int
    hats: int
    profile: str | None
    """The id of the profile that matches its name, None if none does."""


def list_devices() -> list[DeviceInfo]:
    """The joysticks connected now."""
    open_input()
    pygame.event.pump()
    found = []
    for index in range(pygame.joystick.get_count()):
        stick = pygame.joystick.Joystick(index)
        matched = match_profile(stick.get_name())
        found.append(
            DeviceInfo(
                index,
                stick.get_instance_id(),
                stick.get_name(),
                stick.get_guid(),
                stick.get_numaxes(),
                stick.get_numbuttons(),
                stick.get_numhats(),
                matched.id if matched else None,
            )
        )
    return found


class _Device:
    """One opened joystick and what is known of it."""

    def __init__(self, stick: Any, profile: DeviceProfile | None):
        self.stick = stick
        self.instance_id = stick.get_instance_id()
        self.name = stick.get_name()
        self.guid = stick.get_guid()
        self.profile = profile
        self.gate = FirstMoveGate()
        for axis in range(stick.get_numaxes()):
            self.gate.moved(axis, stick.get_axis(axis))
        self.hats = {h: stick.get_hat(h) for h in range(stick.get_numhats())}

    def held(self, ref: ButtonRef) -> bool:
        """Whether a button (or hat direction) is held now."""
        if ref.button is not None:
            return bool(self.stick.get_button(ref.button))
        return _hat_has(self.stick.get_hat(ref.hat), ref.direction)

    def pedal(self, spec: PedalInput | None) -> float:
        """Travel of a pedal [0, 1]; an axis that has not moved yet is at rest."""
        if spec is None:
            return 0.0
        if spec.button is not None:
            return 1.0 if self.held(spec.button) else 0.0
        reading = self.stick.get_axis(spec.axis)
        return pedal_travel(spec, reading) if self.gate.moved(spec.axis, reading) else 0.0


def _hat_has(value: tuple[int, int], direction: str | None) -> bool:
    dx, dy = HAT_VECTORS.get(direction or "", (0, 0))
    return (dx != 0 and value[0] == dx) or (dy != 0 and value[1] == dy)


class JoystickSource:
    """Controls from a joystick (wheel, pedals, gamepad).

    Devices are opened as they appear (`JOYDEVICEADDED`) and kept by instance id. The source
    drives with one device: the one `profile` is for (the first device) or, without a profile,
    the device whose name matches the highest-priority shipped profile. If it is unplugged the
    lesson is paused by "wheel" and resumes when the same device (or one of its profile) is
    plugged back in.

    Args:
        profile: the profile to use, None to pick one by device name.
        control: the lesson's `LessonControl`, for pausing (unplug, pause button).
        max_gear: the car's highest gear.
        profiles: candidate profiles by id (the shipped ones by default).
    """

    name = "joystick"

    def __init__(
        self,
        profile: DeviceProfile | None = None,
        control: Any = None,
        max_gear: int = 5,
        profiles: dict[str, DeviceProfile] | None = None,
    ):
        open_input()
        self.control = control
        self.fixed_profile = profile
        self.profiles = profiles or known_profiles()
        self.gears = GearSelector(max_gear)
        self.stalk = IndicatorStalk(profile.self_cancel if profile else True)
        self.horn = False
        """True while the horn button is held."""
        self.wheel_angle_deg = 0.0
        """The wheel's angle at the last tick, + left [deg]."""
        self._devices: dict[int, _Device] = {}
        self._active: int | None = None
        self._lost: _Device | None = None
        self._shifter_gear: int | None = None
        self.problems: list[str] = []
        """Devices left out because their profile does not fit them, one line each."""
        for index in range(pygame.joystick.get_count()):
            self._open(index, choose=False)
        self._choose()
        if profile is not None and self._devices and self._active is None and self.problems:
            raise DeviceProfileError(profile.source or profile.id, None, self.problems[0])

    @property
    def device(self) -> _Device | None:
        """The device driving now, None while there is none."""
        return None if self._active is None else self._devices.get(self._active)

    @property
    def connected(self) -> bool:
        """True while a device drives."""
        return self.device is not None

    def handle_event(self, event: Any) -> None:
        """Take one pygame event (called by the view or an `InputPump` once per event)."""
        if event.type == pygame.JOYDEVICEADDED:
            self._open(event.device_index)
        elif event.type == pygame.JOYDEVICEREMOVED:
            self._close(event.instance_id)
        elif getattr(event, "instance_id", None) == self._active and self._active is not None:
            if event.type == pygame.JOYBUTTONDOWN:
                self._pressed(lambda ref: ref.button == event.button)
            elif event.type == pygame.JOYBUTTONUP:
                self._released(lambda ref: ref.button == event.button)
            elif event.type == pygame.JOYHATMOTION:
                self._hat_moved(event.hat, event.value)

    def next_controls(
        self, t: float, state: VehicleState, snapshot: WorldSnapshot | None
    ) -> Controls:
        """The device's controls now (at rest while no device drives)."""
        device = self.device
        if device is None or device.profile is None:
            return Controls(indicator=self.stalk.update(0.0), gear_request=None)
        profile = device.profile
        self.wheel_angle_deg = wheel_angle_deg(
            profile.steering, device.stick.get_axis(profile.steering.axis)
        )
        steer = steer_from_angle(profile.steering, self.wheel_angle_deg)
        if profile.combined is not None:
            reading = device.stick.get_axis(profile.combined.axis)
            moved = device.gate.moved(profile.combined.axis, reading)
            throttle, brake = combined_travel(profile.combined, reading) if moved else (0.0, 0.0)
        else:
            throttle, brake = device.pedal(profile.throttle), device.pedal(profile.brake)
        horn = profile.buttons.get("horn")
        self.horn = horn is not None and device.held(horn)
        return Controls(
            steer=steer,
            throttle=throttle,
            brake=brake,
            clutch=device.pedal(profile.clutch),
            gear_request=self.gears.request(state.gear),
            indicator=self.stalk.update(steer),
        )

    # --- devices -----------------------------------------------------------------------

    def _profile_for(self, name: str) -> DeviceProfile | None:
        return self.fixed_profile or match_profile(name, self.profiles)

    def _open(self, index: int, choose: bool = True) -> None:
        stick = pygame.joystick.Joystick(index)
        if stick.get_instance_id() in self._devices:
            return
        profile = self._profile_for(stick.get_name())
        if profile is not None:
            try:
                check_against_device(
                    profile, stick.get_numaxes(), stick.get_numbuttons(), stick.get_numhats()
                )
            except DeviceProfileError as error:
                self.problems.append(f"{stick.get_name()}: {error}")
                profile = None
        device = _Device(stick, profile)
        self._devices[device.instance_id] = device
        if choose:
            self._choose()

    def _choose(self) -> None:
        """Pick the device to drive with while there is none."""
        if self._active is not None:
            return
        candidates = [d for d in self._devices.values() if d.profile is not None]
        if self._lost is not None:
            lost = self._lost
            candidates = [d for d in candidates if d.guid == lost.guid or d.profile is lost.profile]
        if not candidates:
            return
        chosen = min(
            candidates,
            key=lambda d: (not d.profile.matches(d.name), -d.profile.priority, d.instance_id),
        )
        self._active = chosen.instance_id
        self.stalk.self_cancel = chosen.profile.self_cancel
        if self._lost is not None:
            self._lost = None
            if self.control is not None:
                self.control.resume(WHEEL_PARTY)

    def _close(self, instance_id: int) -> None:
        device = self._devices.pop(instance_id, None)
        if device is None:
            return
        if instance_id == self._active:
            self._active, self._lost = None, device
            self._shifter_gear = None
            if self.control is not None:
                self.control.pause(WHEEL_PARTY)

    # --- buttons -----------------------------------------------------------------------

    def _pressed(self, hit: Callable[[ButtonRef], bool]) -> None:
        profile = self.device.profile
        for action, ref in profile.buttons.items():
            if hit(ref):
                self._act(action)
        for gear, ref in profile.shifter.items():
            if hit(ref):
                self._shifter_gear = gear
                self.gears.select(gear)

    def _released(self, hit: Callable[[ButtonRef], bool]) -> None:
        for gear, ref in self.device.profile.shifter.items():
            if hit(ref) and self._shifter_gear == gear:
                self._shifter_gear = None
                self.gears.select(0)

    def _hat_moved(self, hat: int, value: tuple[int, int]) -> None:
        device = self.device
        before = device.hats.get(hat, (0, 0))
        device.hats[hat] = value
        for direction in HAT_VECTORS:
            now, then = _hat_has(value, direction), _hat_has(before, direction)
            if now != then:
                hit = _hat_matcher(hat, direction)
                (self._pressed if now else self._released)(hit)

    def _act(self, action: str) -> None:
        if apply_action(action, self.gears, self.stalk) or self.control is None:
            return
        if action == "pause":
            if USER_PARTY in self.control.paused_by:
                self.control.resume(USER_PARTY)
            else:
                self.control.pause(USER_PARTY)


def _hat_matcher(hat: int, direction: str) -> Callable[[ButtonRef], bool]:
    return lambda ref: ref.hat == hat and ref.direction == direction


class InputPump:
    """A lesson listener that takes pygame's events once a tick, and while the lesson is
    paused, and hands each to the input sources: for lessons with a device and no window (the
    view does the same when there is one)."""

    def __init__(self, consumers: Iterable[Any]):
        open_input()
        self.consumers = list(consumers)

    def pump(self) -> None:
        """Hand every pending event to every consumer."""
        for event in pygame.event.get():
            for consumer in self.consumers:
                consumer.handle_event(event)

    def lesson_started(self, info: Any) -> None:
        """Take the events of the devices already plugged in."""
        self.pump()

    def lesson_tick(self, tick: Any) -> None:
        """Take the events since the last tick."""
        self.pump()

    def lesson_paused(self, t: float, paused_by: tuple[str, ...]) -> None:
        """Take events while paused (a wheel plugged back in resumes the lesson)."""
        self.pump()

    def lesson_ended(self, outcome: Any) -> None:
        """Nothing to do."""


def run_calibration(
    index: int,
    say: Callable[[str], None],
    rotation_deg: float = 900.0,
    clock: Callable[[], float] = time.monotonic,
    poll: float = 0.01,
) -> dict:
    """Calibrate joystick `index` interactively: prompts go to `say`; the wheel turns
    `rotation_deg` [deg] lock to lock. Returns the profile document (see `Calibration`)."""
    open_input()
    pygame.event.pump()
    stick = pygame.joystick.Joystick(index)
    calibration = Calibration(stick.get_name(), stick.get_numaxes(), clock(), rotation_deg)
    for axis in range(stick.get_numaxes()):
        calibration.feed(CalibrationEvent("axis", axis, stick.get_axis(axis), clock()))
    prompt = None
    while not calibration.done:
        if calibration.prompt != prompt:
            prompt = calibration.prompt
            say(prompt)
        for event in pygame.event.get():
            converted = _calibration_event(event, stick.get_instance_id(), clock())
            if converted is not None:
                calibration.feed(converted)
        calibration.tick(clock())
        time.sleep(poll)
    return calibration.document()


def _calibration_event(event: Any, instance_id: int, now: float) -> CalibrationEvent | None:
    if getattr(event, "instance_id", None) != instance_id:
        return None
    if event.type == pygame.JOYAXISMOTION:
        return CalibrationEvent("axis", event.axis, event.value, now)
    if event.type == pygame.JOYBUTTONDOWN:
        return CalibrationEvent("button", event.button, 1.0, now)
    if event.type == pygame.JOYHATMOTION and event.value != (0, 0):
        direction = next(d for d in HAT_VECTORS if _hat_has(event.value, d))
        return CalibrationEvent("hat", event.hat, 1.0, now, direction)
    return None
