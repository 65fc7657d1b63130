"""`RandomDrivers`: many randomised drivers at once, for the network engine's training data.

Each driver follows a target speed the way the lesson autopilot's pedal work does (gentle
or hard acceleration, planned braking, the clutch let out over a moment after moving off and
after every gear change, the clutch in before the car comes to rest), with its own style drawn
at random: shift engine speeds, launch and release times, throttle gain, braking, blips.
Some drive the acceleration test's pattern instead (revs held with the clutch in, clutch out
at full throttle, upshifts near the optimal engine speed without the clutch, throttle lifted
while the gear changes), with its parameters varied around the test's. Rare events cover the
rest of the envelope: coasting in neutral, the wrong gear after a shift, stalls, reversing.

All random draws come from the `numpy.random.Generator` handed in.
"""

from __future__ import annotations

import numpy as np

from citydrive.cars.spec import RPM_TO_RAD_PER_S
from citydrive.physics.acceleration import LAUNCH_CLUTCH_RELEASE, LAUNCH_REVS
from citydrive.physics.params import GRAVITY, CarParams
from citydrive.physics.types import KEEP_GEAR, NEUTRAL, REVERSE, ControlsBatch, VehicleBatch

DRIVE, CLUTCH_IN, PREREV, RELEASE, SHIFT, COAST = range(6)
"""Phases of a manual driver."""
ACCELERATION_TEST_SHARE = 0.3
"""Share of the drivers that drive the acceleration test's pattern [-]."""
NEUTRAL_COAST_RATE = 0.004
"""Chance per step that a driver in gear coasts in neutral for a while [-]."""
WRONG_GEAR_SHARE = 0.12
"""Share of downshifts and re-engagements into a random gear [-]."""
REVERSE_SHARE = 0.12
"""Share of stops followed by some reversing [-]."""
STANDING_SPEED = 0.3
"""Below this speed a stopping driver holds the brake [m/s]."""


def _uniform(rng: np.random.Generator, low, high, n: int) -> np.ndarray:
    return rng.uniform(low, high, n)


class RandomDrivers:
    """One randomised driver per car of a batch.

    Args:
        params: the batch's stacked `CarParams`.
        automatic: True for automatic gearboxes (no clutch or gear work).
        rng: the only source of randomness.
    """

    def __init__(self, params: CarParams, automatic: bool, rng: np.random.Generator):
        n = len(params.mass)
        self.n, self.p, self.automatic, self.rng = n, params, automatic, rng
        u = lambda low, high: _uniform(rng, low, high, n)  # noqa: E731
        self.test_like = rng.uniform(size=n) < ACCELERATION_TEST_SHARE
        optimal = np.asarray(params.upshift_speeds)[:, 2:].min(axis=1)
        exact = rng.uniform(size=n) < 0.5
        self.test_shift_factor = np.where(exact, 1.0, u(0.9, 1.0))
        self.up_speed = np.where(
            self.test_like,
            optimal,
            np.minimum(u(2200, 6500) * RPM_TO_RAD_PER_S, 0.97 * params.redline_speed),
        )
        self.down_speed = u(900, 2200) * RPM_TO_RAD_PER_S
        self.launch_time = np.where(self.test_like & exact, LAUNCH_CLUTCH_RELEASE, u(0.15, 3.0))
        self.launch_throttle = np.where(
            self.test_like, np.where(exact, 1.0, u(0.4, 1.0)), u(0, 0.6)
        )
        revs = np.where(exact, LAUNCH_REVS, u(0.25, 0.9)) * params.redline_speed
        self.prerev_speed = np.where(self.test_like | (u(0, 1) < 0.15), revs, 0.0)
        self.release_time = np.where(self.test_like & exact, 0.0, u(0.0, 1.2))
        self.clutch_for_shift = ~self.test_like | (u(0, 1) < 0.3)
        self.shift_throttle = np.where(u(0, 1) < 0.3, u(0.0, 0.5), 0.0)
        self.rev_match = u(0.0, 0.4)
        self.max_acceleration = np.where(self.test_like, 50.0, u(0.8, 4.0))
        self.throttle_gain = u(0.2, 0.5)
        self.max_deceleration = u(1.5, 9.0)
        self.engine_braking = u(0.2, 0.8)
        self.clutch_in_below = u(1.5, 4.0)
        self.clutch_in_braking_below = u(3.0, 7.0)
        self.throttle_noise = np.where(u(0, 1) < 0.3, u(0.0, 0.06), 0.0)
        self.brake_per_pedal = (
            np.minimum(params.max_brake_force, params.grip * params.mass * GRAVITY) / params.mass
        )
        self.phase = np.full(n, CLUTCH_IN)
        self.since = np.zeros(n)
        self.until = np.zeros(n)
        self.duration = np.ones(n)
        self.launching = np.ones(n, dtype=bool)
        self.wanted_gear = np.ones(n, dtype=np.int64)
        self.target = np.zeros(n)
        self.next_target_at = u(0.5, 4.0)
        self.coast_clutch = np.zeros(n)
        self.end_speed = np.full(n, np.inf)

    def _new_targets(self, t: float, speed: np.ndarray) -> None:
        """Draw new target speeds where it is time."""
        due = t >= self.next_target_at
        if not due.any():
            return
        rng, n = self.rng, self.n
        band = rng.uniform(size=n)
        cruise = np.where(
            band < 0.6,
            rng.uniform(2.0, 20.0, n),
            np.where(band < 0.9, rng.uniform(20.0, 40.0, n), rng.uniform(40.0, 56.0, n)),
        )
        stop = rng.uniform(size=n) < 0.25
        standing = np.abs(speed) < STANDING_SPEED
        reverse = standing & (self.target <= 0.0) & (rng.uniform(size=n) < REVERSE_SHARE)
        drawn = np.where(stop, 0.0, np.where(reverse, -rng.uniform(1.0, 4.0, n), cruise))
        reversing = self.target < 0.0
        drawn = np.where(reversing, 0.0, drawn)  # a reversing driver stops first
        test_run = self.test_like & (self.target <= 0.0) & standing
        drawn = np.where(self.test_like, np.where(test_run, 60.0, 0.0), drawn)
        hold = np.where(self.test_like & (drawn > 0.0), rng.uniform(15.0, 60.0, n), 0.0)
        gap = np.where(reversing | (drawn < 0.0), rng.uniform(2.0, 8.0, n), rng.exponential(8.0, n))
        self.target = np.where(due, drawn, self.target)
        self.next_target_at = np.where(due, t + np.maximum(gap, hold) + 0.5, self.next_target_at)
        self.end_speed = np.where(due & test_run, rng.uniform(25.0, 58.0, n), self.end_speed)
        ended = self.test_like & (self.target > 0.0) & (speed > self.end_speed)
        self.target = np.where(ended, 0.0, self.target)
        self.next_target_at = np.where(ended, t + rng.uniform(8.0, 20.0, n), self.next_target_at)

    def _pedals(self, speed: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Throttle and brake that bring |speed| to |target|, PedalWork's law."""
        v, target = np.abs(speed), np.abs(self.target)
        wanted = np.clip(
            (target - v) / 0.7,
            -np.minimum(self.max_deceleration, self.brake_per_pedal),
            self.max_acceleration,
        )
        throttle = np.where(
            wanted > -0.15, np.clip(0.12 + self.throttle_gain * wanted + 0.012 * v, 0.0, 1.0), 0.0
        )
        throttle = np.clip(throttle + self.rng.normal(0.0, 1.0, self.n) * self.throttle_noise, 0, 1)
        brake = np.where(
            wanted < -self.engine_braking,
            np.clip((-wanted - self.engine_braking) / self.brake_per_pedal, 0.0, 1.0),
            0.0,
        )
        stopping = (target < STANDING_SPEED) & (v < 0.5)
        throttle = np.where(stopping, 0.0, throttle)
        brake = np.where(stopping, np.maximum(brake, 0.3), brake)
        return throttle, brake

    def controls(self, t: float, s: VehicleBatch) -> ControlsBatch:
        """Controls for the tick starting at `t` [s]."""
        self._new_targets(t, s.speed)
        throttle, brake = self._pedals(s.speed)
        if self.automatic:
            return self._automatic(t, s, throttle, brake)
        return self._manual(t, s, throttle, brake)

    def _automatic(self, t: float, s: VehicleBatch, throttle, brake) -> ControlsBatch:
        rng, n = self.rng, self.n
        standing = np.abs(s.speed) < 0.5
        wanted = np.where(self.target < 0.0, REVERSE, 1)
        coasting = self.phase == COAST
        start_coast = ~coasting & ~standing & (rng.uniform(size=n) < NEUTRAL_COAST_RATE)
        self.phase = np.where(start_coast, COAST, np.where(self.phase == COAST, COAST, DRIVE))
        self.until = np.where(start_coast, t + rng.uniform(1.0, 8.0, n), self.until)
        done = (self.phase == COAST) & (t >= self.until)
        self.phase = np.where(done, DRIVE, self.phase)
        in_coast = self.phase == COAST
        request = np.where(in_coast, NEUTRAL, np.where(standing | (s.gear < 1), wanted, KEEP_GEAR))
        request = np.where((wanted == 1) & (s.gear >= 1) & ~in_coast, KEEP_GEAR, request)
        throttle = np.where(in_coast, rng.uniform(0, 1, n) * (rng.uniform(size=n) < 0.2), throttle)
        test = self.test_like & standing & (self.target > 0.0)
        throttle = np.where(test, 1.0, throttle)
        return ControlsBatch(
            steer=np.zeros(n),
            throttle=throttle,
            brake=brake,
            clutch=np.zeros(n),
            gear_request=request.astype(np.int64),
        )

    def _gear_for(self, s: VehicleBatch) -> np.ndarray:
        """The forward gear that puts the engine between the driver's shift speeds."""
        ratios = np.asarray(self.p.overall_ratios)[:, 2:]
        engine = np.abs(s.speed)[:, None] * ratios / self.p.wheel_radius[:, None]
        middle = 0.5 * (self.up_speed + self.down_speed)[:, None]
        count = np.asarray(self.p.gear_count)
        valid = np.arange(ratios.shape[1])[None, :] < count[:, None]
        score = np.where(valid, np.abs(engine - middle), np.inf)
        gear = 1 + np.argmin(score, axis=1)
        wrong = self.rng.uniform(size=self.n) < WRONG_GEAR_SHARE
        random_gear = 1 + (self.rng.uniform(size=self.n) * count).astype(np.int64)
        return np.where(wrong, random_gear, gear)

    def _manual(self, t: float, s: VehicleBatch, throttle, brake) -> ControlsBatch:
        rng, n = self.rng, self.n
        v = np.abs(s.speed)
        phase = self.phase.copy()
        clutch = np.zeros(n)
        request = np.full(n, KEEP_GEAR, dtype=np.int64)
        reverse_wanted = self.target < 0.0
        first = np.where(reverse_wanted, REVERSE, 1)
        wants_to_go = np.abs(self.target) >= 1.0
        braking_low = (brake > 0.0) & (v < self.clutch_in_braking_below)

        # any phase: a stalled engine, or a stop coming, puts the clutch in
        to_clutch = ~s.engine_running | (((v < self.clutch_in_below) & ~wants_to_go) | braking_low)
        to_clutch &= phase != SHIFT
        phase = np.where(to_clutch & (phase != PREREV), CLUTCH_IN, phase)

        # clutch in: pick first (or reverse) when slow; move off when the target says so
        waiting = phase == CLUTCH_IN
        slow = v < 2.5
        need_first = waiting & slow & (s.gear != first)
        request = np.where(need_first, first, request)
        ready = waiting & wants_to_go & s.engine_running & ~braking_low & (s.shift_remaining <= 0)
        moving_off = ready & slow & (s.gear == first)
        rolling_on = ready & ~slow & (s.gear >= 1) & ~reverse_wanted
        prerev = moving_off & (self.prerev_speed > 0.0)
        phase = np.where(prerev, PREREV, phase)
        self.until = np.where(prerev, t + rng.uniform(0.5, 3.0, n), self.until)
        launch = moving_off & ~prerev
        revved = (phase == PREREV) & ((s.engine_speed >= self.prerev_speed) | (t >= self.until))
        start_release = launch | revved
        self.launching = np.where(start_release, True, self.launching)
        self.duration = np.where(start_release, self.launch_time, self.duration)
        self.since = np.where(start_release | rolling_on, t, self.since)
        phase = np.where(start_release, RELEASE, phase)
        self.wanted_gear = np.where(rolling_on, self._gear_for(s), self.wanted_gear)
        phase = np.where(rolling_on, SHIFT, phase)

        # in gear: shift up or down at the driver's engine speeds, or coast in neutral a while
        driving = phase == DRIVE
        engine = s.engine_speed
        top = s.gear >= np.asarray(self.p.gear_count)
        shift_speed = np.where(
            self.test_like,
            _driveline_speed(self.p, s) >= self.up_speed * self.test_shift_factor,
            engine > self.up_speed,
        )
        up = driving & shift_speed & ~top & (s.gear >= 1) & (brake == 0.0)
        down = driving & ~up & (engine < self.down_speed) & (s.gear > 1)
        coast = driving & ~up & ~down & (v > 3.0) & (rng.uniform(size=n) < NEUTRAL_COAST_RATE)
        down_gear = np.where(rng.uniform(size=n) < WRONG_GEAR_SHARE, self._gear_for(s), s.gear - 1)
        self.wanted_gear = np.where(up, s.gear + 1, np.where(down, down_gear, self.wanted_gear))
        phase = np.where(up | down, SHIFT, phase)
        self.since = np.where(up | down, t, self.since)
        phase = np.where(coast, COAST, phase)
        self.until = np.where(coast, t + rng.uniform(1.0, 8.0, n), self.until)
        self.coast_clutch = np.where(coast, (rng.uniform(size=n) < 0.5) * 1.0, self.coast_clutch)

        # coasting in neutral ends with a gear for the speed (or a wrong one)
        coasting = phase == COAST
        coast_over = coasting & (t >= self.until)
        self.wanted_gear = np.where(coast_over, self._gear_for(s), self.wanted_gear)
        phase = np.where(coast_over, SHIFT, phase)
        self.since = np.where(coast_over, t, self.since)
        coasting &= ~coast_over

        # a gear change: request it once, wait for it, then let the clutch out
        shifting = phase == SHIFT
        asked = shifting & (self.since == t)
        request = np.where(asked, self.wanted_gear, request)
        engaged = shifting & ~asked & (s.shift_remaining <= 0.0)
        phase = np.where(engaged, RELEASE, phase)
        self.since = np.where(engaged, t, self.since)
        self.duration = np.where(engaged, self.release_time, self.duration)
        self.launching = np.where(engaged, False, self.launching)
        shifting &= ~engaged

        releasing = phase == RELEASE
        share = np.clip((t - self.since) / np.maximum(self.duration, 1e-9), 0.0, 1.0)
        release_clutch = np.where(self.duration > 0.0, 1.0 - share, 0.0)
        behind = engine < v * np.abs(_ratio(self.p, s.gear)) / self.p.wheel_radius
        release_throttle = np.where(
            self.launching, np.maximum(throttle, self.launch_throttle), throttle
        )
        release_throttle = np.where(
            ~self.launching & behind, np.maximum(throttle, self.rev_match), release_throttle
        )
        finished = releasing & (release_clutch <= 0.0)
        phase = np.where(finished, DRIVE, phase)

        revving = phase == PREREV
        rev_throttle = np.where(engine < self.prerev_speed, 1.0, 0.0)
        coast_throttle = rng.uniform(0, 0.6, n) * (rng.uniform(size=n) < 0.1)

        clutch = np.select(
            [phase == CLUTCH_IN, revving, shifting, coasting, releasing],
            [
                1.0,
                1.0,
                np.where(self.clutch_for_shift, 1.0, 0.0),
                self.coast_clutch,
                release_clutch,
            ],
            0.0,
        )
        throttle = np.select(
            [phase == CLUTCH_IN, revving, shifting, coasting, releasing],
            [0.0, rev_throttle, self.shift_throttle, coast_throttle, release_throttle],
            throttle,
        )
        request = np.where(coasting & (s.gear != NEUTRAL), NEUTRAL, request)
        self.phase = phase
        return ControlsBatch(
            steer=np.zeros(n),
            throttle=np.clip(throttle, 0.0, 1.0),
            brake=brake,
            clutch=np.clip(clutch, 0.0, 1.0),
            gear_request=request.astype(np.int64),
        )


def _ratio(p: CarParams, gear: np.ndarray) -> np.ndarray:
    table = np.asarray(p.overall_ratios)
    return table[np.arange(len(gear)), gear + 1]


def _driveline_speed(p: CarParams, s: VehicleBatch) -> np.ndarray:
    """Engine speed the road speed gives in the engaged gear [rad/s]."""
    return np.abs(s.speed * _ratio(p, s.gear)) / p.wheel_radius
