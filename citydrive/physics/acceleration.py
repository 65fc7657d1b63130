"""The magazine acceleration test: full throttle from rest, times to 50/100/130 km/h."""

from __future__ import annotations

from dataclasses import dataclass

from citydrive.cars.spec import RPM_TO_RAD_PER_S
from citydrive.physics.paper import PAPER_UPSHIFT_RPM
from citydrive.physics.shifting import SHIFT_MARGIN_BELOW_REDLINE
from citydrive.physics.types import Controls, Engine, VehicleState
from citydrive.units import from_kmh

TARGET_SPEEDS_KMH = (50, 100, 130)
"""Speeds the test times [km/h]."""
TEST_STEP = 0.1
"""Control and engine step of the test [s]."""
TEST_TIMEOUT = 90.0
"""Give up when a target is not reached by then [s]."""
LAUNCH_CLUTCH_RELEASE = 0.8
"""Time over which the driver lets the clutch out at the start, at full throttle [s]."""
LAUNCH_REVS = 0.6
"""Engine speed the driver holds before letting the clutch out, per redline [-]."""


@dataclass(frozen=True)
class AccelerationResult:
    """Times to each target speed [s] (None if not reached) and the shift rule used."""

    times: dict[int, float | None]
    shift_rule: str
    trace: tuple[VehicleState, ...]


def upshift_engine_speeds(engine: Engine) -> list[float]:
    """Engine speed [rad/s] at which the test driver shifts up, by gear index (R, N, 1...)."""
    params = getattr(engine, "params", None)
    if params is not None and hasattr(params, "upshift_speeds"):
        return list(params.upshift_speeds)
    car = engine.car
    latest = SHIFT_MARGIN_BELOW_REDLINE * car.redline_speed
    shift = min(PAPER_UPSHIFT_RPM * RPM_TO_RAD_PER_S, latest)
    return [shift] * (car.gear_count + 2)


def driveline_speed(engine: Engine, state: VehicleState) -> float:
    """Engine speed [rad/s] the road speed gives in the engaged gear (the clutch may slip)."""
    car = engine.car
    ratios = (-car.reverse_ratio, 0.0, *car.gear_ratios)
    radius = getattr(getattr(engine, "params", None), "wheel_radius", car.paper_wheel_radius)
    return abs(state.speed * ratios[state.gear + 1] * car.differential_ratio) / radius


def shift_rule_text(engine: Engine) -> str:
    """The shift rule in words, for the test's output."""
    speeds = upshift_engine_speeds(engine)[2:-1]
    rpms = ", ".join(f"{s / RPM_TO_RAD_PER_S:.0f}" for s in speeds)
    if getattr(engine, "params", None) is not None:
        return f"upshift where the next gear gives more wheel force (at {rpms} rpm)"
    return (
        f"upshift at {PAPER_UPSHIFT_RPM:.0f} rpm or just below the redline if lower (here {rpms}"
        " rpm), instantly (no shift time in the paper)"
    )


def acceleration_run(engine: Engine) -> AccelerationResult:
    """Full throttle from rest with the engine's shift strategy.

    Launch: clutch in, first gear, revs held at `LAUNCH_REVS` x redline, then the clutch
    comes out over `LAUNCH_CLUTCH_RELEASE` at full throttle. Up-shifts at the rule of
    `upshift_engine_speeds`, lifting off while the gear changes.
    """
    car = engine.car
    shift_at = upshift_engine_speeds(engine)
    launch_speed = LAUNCH_REVS * car.redline_speed
    state = engine.initial_state(0.0, 0.0, 0.0)
    state = engine.step(state, Controls(clutch=1.0, gear_request=1), TEST_STEP)
    for _ in range(30):  # blip to launch revs with the clutch in (the paper's model has none)
        if state.speed != 0.0 or state.engine_speed == 0.0:
            break
        opening = 1.0 if state.engine_speed < launch_speed else 0.0
        state = engine.step(state, Controls(throttle=opening, clutch=1.0), TEST_STEP)

    times: dict[int, float | None] = dict.fromkeys(TARGET_SPEEDS_KMH)
    trace = [state]
    t = 0.0
    while t < TEST_TIMEOUT and times[TARGET_SPEEDS_KMH[-1]] is None:
        clutch = max(0.0, 1.0 - t / LAUNCH_CLUTCH_RELEASE)
        request = None
        shifting = state.shift_remaining > 0.0
        if (
            not shifting
            and 1 <= state.gear < car.gear_count
            and (driveline_speed(engine, state) >= shift_at[state.gear + 1])
        ):
            request = state.gear + 1
        throttle = 0.0 if shifting else 1.0
        previous = state
        state = engine.step(
            state, Controls(throttle=throttle, clutch=clutch, gear_request=request), TEST_STEP
        )
        t += TEST_STEP
        trace.append(state)
        for target in TARGET_SPEEDS_KMH:
            v_target = from_kmh(target)
            if times[target] is None and state.speed >= v_target > previous.speed:
                fraction = (v_target - previous.speed) / (state.speed - previous.speed)
                times[target] = t - TEST_STEP + fraction * TEST_STEP
    return AccelerationResult(times=times, shift_rule=shift_rule_text(engine), trace=tuple(trace))
