"""`NetworkEngine`: the network computes every 0.1 s step of the car's longitudinal motion.

Per step (`step`): closed-form discrete rules first (gear request and shift timing, restart,
the phase of the step: clutch locked, open or slipping), then one network evaluation for
the step's phase: the step's mean acceleration, and where the clutch is not locked the
engine speed change (the open and slipping phases' two nets are evaluated as one, their
hidden layers side by side). Then discrete rules again: a locked clutch that would have to
pass more than its capacity for the network's acceleration slips instead (the slipping net
is evaluated), standstill hold, clutch lock, stall. The planar motion (yaw rate, side slip,
the speed the turn takes) is closed-form (`kinematics`): a steady-state single-track model
with no driveline in it.

With `ablate=True` every network's output is replaced by its training mean (the ablation
of `citydrive ann check`).
"""

from __future__ import annotations

import warnings
from collections.abc import Sequence

import numpy as np

from citydrive.ann.surrogate.kinematics import move, turn, understeer_gradient
from citydrive.ann.surrogate.step import (
    CONSTANT_NAMES,
    LOCKED,
    OPEN,
    SLIPPING,
    STEP,
    VARYING_NAMES,
    clutch_holds,
    phase_of,
    step_end,
    step_start,
)
from citydrive.ann.surrogate.step_model import (
    CarRangeWarning,
    PhaseNet,
    StepModel,
    shipped_step_model,
)
from citydrive.ann.surrogate.step_onecar import StepOneCar
from citydrive.ann.surrogate.tables import FleetTables, OneCarTables
from citydrive.cars.spec import CarSpec
from citydrive.physics.mathops import ArrayMath
from citydrive.physics.reference import Gearbox
from citydrive.physics.types import (
    KEEP_GEAR,
    NEUTRAL,
    Controls,
    ControlsBatch,
    VehicleBatch,
    VehicleState,
)

RANGE_MARGIN = 0.05
"""A car constant may lie this share of the training range beyond it before a warning."""
VARYING = len(VARYING_NAMES)


class FoldedNets:
    """Networks evaluated side by side as one: the input scaling folded into the weights,
    the car-and-gear constant inputs folded into per-gear biases, and the hidden layers
    side by side (logsig as 1 / (1 + exp(-z)): numpy's exp is about three times quicker
    than its tanh on a batch).

    Args:
        nets: the networks (same inputs).
        constants: (cars, gear index, `CONSTANT_NAMES`) of the engine's cars.
        ablate: return each net's training mean instead.
    """

    def __init__(self, nets: Sequence[PhaseNet], constants: np.ndarray, ablate: bool = False):
        rows, hidden_biases, out_biases, outs = [], [], [], []
        for net in nets:
            layers = net.network.layers(net.weights)
            if len(layers) != 2:
                raise ValueError("the network engine's nets have one hidden layer")
            gain, offset = net.input_affine()
            w, b = layers[0].weights * gain, layers[0].biases + layers[0].weights @ offset
            direct = net.network.direct_weights(net.weights)[0]
            d, c = direct * gain, layers[1].biases[0] + direct @ offset
            # the hidden layer's input, negated: logsig(z) = 1 / (1 + exp(-z))
            hidden_biases.append(-(b + constants @ w[:, VARYING:].T))
            out_biases.append(c + constants @ d[VARYING:])
            rows.append((-w[:, :VARYING], d[:VARYING]))
            outs.append(layers[1].weights[0])
        self.count = len(nets)
        self.matrix = np.vstack([m for m, _ in rows] + [np.stack([d for _, d in rows])])
        """(hidden units + nets, varying inputs): the hidden layers' weights (negated), then
        the direct connections."""
        self.hidden_bias = np.concatenate(hidden_biases, axis=-1)
        """(cars, gear index, hidden units), negated."""
        self.output_bias = np.stack(out_biases, axis=-1)
        """(cars, gear index, nets)."""
        self.hidden = sum(len(v) for v in outs)
        self.output_weights = np.zeros((self.hidden, self.count))
        start = 0
        for index, v in enumerate(outs):
            self.output_weights[start : start + len(v), index] = v
            start += len(v)
        self.means = np.array([net.output_mean for net in nets])
        self.ablate = ablate
        self._first_car = {
            index - 1: (self.hidden_bias[0, index], self.output_bias[0, index])
            for index in range(self.hidden_bias.shape[1])
        }

    def one(self, inputs: Sequence[float], gear: int) -> np.ndarray:
        """The nets' outputs for one car's varying inputs in gear `gear`."""
        if self.ablate:
            return self.means
        hidden_bias, output_bias = self._first_car[gear]
        z = self.matrix @ np.array(inputs)
        with np.errstate(over="ignore"):  # exp(+large) is inf: the unit is off, 1 / inf is 0
            logsig = 1.0 / (1.0 + np.exp(z[: self.hidden] + hidden_bias))
        return z[self.hidden :] + output_bias + logsig @ self.output_weights

    def many(self, inputs: np.ndarray, cars: np.ndarray, gear: np.ndarray) -> np.ndarray:
        """(samples, nets) for (samples, varying inputs) of the batch rows `cars`."""
        if self.ablate:
            return np.broadcast_to(self.means, (len(cars), self.count))
        z = inputs @ self.matrix.T
        hidden = z[:, : self.hidden]
        hidden += self.hidden_bias[cars, gear + 1]
        with np.errstate(over="ignore"):
            np.exp(hidden, out=hidden)
        hidden += 1.0
        np.reciprocal(hidden, out=hidden)
        return z[:, self.hidden :] + self.output_bias[cars, gear + 1] + hidden @ self.output_weights


class NetworkEngine:
    """The engine whose networks compute every step (see the module's docstring).

    Args:
        car: one car for `step`, or a sequence for `step_batch` over a mixed fleet (one car
            per entry).
        gearbox: "manual" or "automatic".
        model: the trained networks; by default the ones that ship with citydrive.
        ablate: replace every network's output by its training mean.

    Warns:
        CarRangeWarning: a car's constant lies outside the cars the networks were trained on.
    """

    name = "ann"

    def __init__(
        self,
        car: CarSpec | Sequence[CarSpec],
        gearbox: Gearbox = "manual",
        model: StepModel | None = None,
        ablate: bool = False,
    ):
        if gearbox not in ("manual", "automatic"):
            raise ValueError(f"gearbox: expected 'manual' or 'automatic', got {gearbox!r}")
        single = isinstance(car, CarSpec)
        self.cars: tuple[CarSpec, ...] = (car,) if single else tuple(car)
        self.car = self.cars[0]
        self.gearbox = gearbox
        self.automatic = gearbox == "automatic"
        self.model = model if model is not None else shipped_step_model()
        self.tables = (
            OneCarTables(self.car, self.automatic)
            if single
            else FleetTables(self.cars, self.automatic)
        )
        self.params = self.tables.params
        constants = FleetTables(self.cars, self.automatic).constants
        self.range_problems = {
            c.name: range_problems(self.model, constants[i]) for i, c in enumerate(self.cars)
        }
        for name, problems in self.range_problems.items():
            if problems:
                warnings.warn(
                    f"car {name!r} lies outside the cars the network engine was trained on "
                    f"({'; '.join(problems)}); its results may be off: compare it with "
                    "`citydrive ann check` or retrain with `citydrive ann train`",
                    CarRangeWarning,
                    stacklevel=2,
                )
        nets = self.model.nets
        self.locked = FoldedNets([nets["locked_acceleration"]], constants, ablate)
        self.open = FoldedNets([nets["open_acceleration"], nets["open_engine"]], constants, ablate)
        self.slipping = FoldedNets(
            [nets["slipping_acceleration"], nets["slipping_engine"]], constants, ablate
        )
        self._understeer = understeer_gradient(self.params)
        self._one_car = (
            StepOneCar(
                self.tables,
                self.automatic,
                (self.locked, self.open, self.slipping),
                self._understeer,
            )
            if single
            else None
        )

    def initial_state(self, x: float = 0.0, y: float = 0.0, heading: float = 0.0) -> VehicleState:
        """A car standing at (x, y) [m] facing `heading` [rad], idling in neutral."""
        return VehicleState(
            x=x, y=y, heading=heading, engine_speed=float(self.car.idle_speed), gear=NEUTRAL
        )

    def step(self, state: VehicleState, controls: Controls, dt: float) -> VehicleState:
        """The state `dt` [s] later."""
        if self._one_car is None:
            raise ValueError("a NetworkEngine built for several cars only steps batches")
        request = KEEP_GEAR if controls.gear_request is None else controls.gear_request
        for _ in range(_step_count(dt)):
            state = VehicleState(**self._one_car.advance(state, controls, request))
            request = KEEP_GEAR
        return state

    def step_batch(self, states: VehicleBatch, controls: ControlsBatch, dt: float) -> VehicleBatch:
        """The states of many cars `dt` [s] later."""
        if self._one_car is not None:
            raise ValueError("a NetworkEngine built for one car steps it with `step`")
        request = controls.gear_request
        for _ in range(_step_count(dt)):
            states = VehicleBatch(**self._advance(states, controls, request))
            request = np.full_like(request, KEEP_GEAR)
        return states

    def _many(self, start) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Phases, accelerations per g and engine speed changes of a batch's step."""
        size = len(start.gear)
        phase = np.array(np.broadcast_to(phase_of(start, ArrayMath), (size,)))
        inputs = np.stack([np.broadcast_to(v, (size,)) for v in start.inputs], axis=1)
        acceleration, change = np.zeros(size), np.zeros(size)
        gear, cars = start.gear, np.arange(size)
        rows = np.nonzero(phase == LOCKED)[0]
        if rows.size:
            acceleration[rows] = self.locked.many(inputs[rows], cars[rows], gear[rows])[:, 0]
            holds = clutch_holds(start, acceleration, ArrayMath)
            phase[(phase == LOCKED) & ~holds] = SLIPPING
        for index, nets in ((OPEN, self.open), (SLIPPING, self.slipping)):
            rows = np.nonzero(phase == index)[0]
            if rows.size:
                out = nets.many(inputs[rows], cars[rows], gear[rows])
                acceleration[rows], change[rows] = out[:, 0], out[:, 1]
        return phase, acceleration, change

    def _advance(self, s, u, request) -> dict:
        """The new batch's fields (the same step as `StepOneCar.advance`, on arrays)."""
        p, xp = self.params, ArrayMath
        start = step_start(p, self.tables, s, u, request, self.automatic, xp)
        phase, acceleration, change = self._many(start)
        speed, engine_speed, running = step_end(p, start, phase, acceleration, change, xp)
        steer_angle = u.steer * p.max_steer_angle
        yaw_rate, lateral_speed, turned = turn(p, speed, steer_angle, self._understeer, STEP, xp)
        # a locked driveline follows the speed the turn takes away (or gives)
        locked = (xp.absolute(engine_speed - start.sign * speed * start.rho) < 1e-9) & (
            engine_speed > 0.0
        )
        follow = start.sign * (turned - speed) * start.rho
        engine_speed = xp.maximum(engine_speed + xp.where(locked, follow, 0.0), 0.0)
        x, y, heading, travelled = move(
            s.x, s.y, s.heading, s.speed, turned, lateral_speed, yaw_rate, STEP, xp
        )
        return {
            "x": x,
            "y": y,
            "heading": heading,
            "speed": turned,
            "lateral_speed": lateral_speed,
            "yaw_rate": yaw_rate,
            "acceleration": (turned - s.speed) / STEP,
            "engine_speed": engine_speed,
            "gear": start.gear,
            "shift_remaining": start.shift_remaining,
            "engine_running": running,
            "road_wheel_angle": steer_angle,
            "odometer": s.odometer + travelled,
        }


def _step_count(dt: float) -> int:
    if dt == STEP:
        return 1
    count = round(dt / STEP)
    if count < 1 or abs(count * STEP - dt) > 1e-9:
        raise ValueError(f"dt: the network engine steps {STEP} s or whole multiples, got {dt!r}")
    return count


def range_problems(model: StepModel, constants: np.ndarray) -> list[str]:
    """Car constants (`CONSTANT_NAMES`; one row per gear index) outside the training range,
    each naming the descriptor."""
    problems = []
    low, high = model.descriptor_min, model.descriptor_max
    margin = RANGE_MARGIN * (high - low)
    for index, name in enumerate(CONSTANT_NAMES):
        if name in ("gear", "automatic"):
            continue
        values = constants[:, index]
        worst = values[np.argmax(np.maximum(low[index] - values, values - high[index]))]
        if not low[index] - margin[index] <= worst <= high[index] + margin[index]:
            problems.append(f"{name} {worst:.4g} outside {low[index]:.4g}..{high[index]:.4g}")
    return problems
