"""`AnnEngine`: the run-time surrogate of `PhysicsEngine`. Per 0.1 s step, a closed-form
one-substep estimate of the driveline and, on transient steps (clutch slipping, a gear
change ending, an automatic's clutch closing), one network evaluation correcting it replace
the reference's longitudinal substeps; gears, restarts, stalls, brakes and the planar motion
stay closed-form (see `features`, `estimate`, `kinematics`).
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Sequence

import numpy as np

from citydrive.ann.surrogate.features import (
    DESCRIPTOR_NAMES,
    FEATURE_NAMES,
    car_descriptors,
    step_end,
    step_start,
)
from citydrive.ann.surrogate.kinematics import move, turn, understeer_gradient
from citydrive.ann.surrogate.model import CarRangeWarning, SurrogateModel, shipped_model
from citydrive.ann.surrogate.onecar import OneCar
from citydrive.cars.spec import CarSpec
from citydrive.physics.derive import car_params, stacked_params
from citydrive.physics.mathops import ArrayMath
from citydrive.physics.params import CarParams
from citydrive.physics.reference import Gearbox
from citydrive.physics.types import (
    KEEP_GEAR,
    NEUTRAL,
    Controls,
    ControlsBatch,
    VehicleBatch,
    VehicleState,
)

STEP = 0.1
"""The step the network was trained for [s]; other steps must be whole multiples of it."""
RANGE_MARGIN = 0.05
"""A car descriptor may lie this share of the training range beyond it before a warning."""


class FoldedNetwork:
    """The model's network with the input scaling folded into the first layer, each logsig
    layer rewritten as tanh, and the per-engine constant inputs folded into the first layer's
    biases; `one` and `many` return the corrections (the compression undone).

    Args:
        model: the trained surrogate.
        constant_inputs: {input index: value} fixed for this engine.
    """

    def __init__(self, model: SurrogateModel, constant_inputs: dict[int, float]):
        layers = model.network.layers(model.weights)
        gain, offset = model.input_affine()
        matrices = [np.array(layer.weights) for layer in layers]
        biases = [np.array(layer.biases) for layer in layers]
        biases[0] = biases[0] + matrices[0] @ offset
        matrices[0] = matrices[0] * gain
        for index, value in constant_inputs.items():
            biases[0] = biases[0] + matrices[0][:, index] * value
        keep = [i for i in range(matrices[0].shape[1]) if i not in constant_inputs]
        matrices[0] = matrices[0][:, keep]
        # logsig(z) = 0.5 + 0.5 tanh(z / 2): halve each hidden layer's net input, and let the
        # layer above take tanh's output t through 0.5 W t + (b + 0.5 W 1)
        for index in range(len(matrices) - 1):
            matrices[index], biases[index] = 0.5 * matrices[index], 0.5 * biases[index]
            above = matrices[index + 1]
            biases[index + 1] = biases[index + 1] + 0.5 * above.sum(axis=1)
            matrices[index + 1] = 0.5 * above
        self.kept_inputs = tuple(keep)
        self.scale = model.output_scale.copy()
        self.matrices, self.biases = matrices, biases
        self.transposed = [m.T.copy() for m in matrices]
        self._hidden = list(zip(matrices[:-1], biases[:-1], strict=True))
        self._last, self._last_bias = matrices[-1], biases[-1]
        self._scale = [float(x) for x in self.scale]

    def one(self, inputs: Sequence[float]) -> tuple[float, float]:
        """Corrections for one input vector (the kept inputs), as Python floats."""
        dot, tanh = np.dot, np.tanh
        values = np.array(inputs)
        for matrix, bias in self._hidden:
            values = tanh(dot(matrix, values) + bias)
        first, second = (dot(self._last, values) + self._last_bias).tolist()
        return self._scale[0] * math.sinh(first), self._scale[1] * math.sinh(second)

    def many(self, inputs: np.ndarray) -> np.ndarray:
        """Corrections (samples, outputs) for (samples, kept inputs)."""
        values = inputs
        last = len(self.matrices) - 1
        for index, (matrix, bias) in enumerate(zip(self.transposed, self.biases, strict=True)):
            values = values @ matrix + bias
            if index != last:
                values = np.tanh(values)
        return self.scale * np.sinh(values)


class AnnEngine:
    """The surrogate engine: `PhysicsEngine`'s 0.1 s step as a closed-form one-substep
    estimate, corrected by one network evaluation on transient steps.

    Args:
        car: one car, or several for `step_batch` over a mixed fleet (one car per entry).
        gearbox: "manual" or "automatic".
        model: the trained surrogate; by default the one that ships with citydrive.

    Warns:
        CarRangeWarning: a car lies outside the cars the network was trained on.
    """

    name = "ann"

    def __init__(
        self,
        car: CarSpec | Sequence[CarSpec],
        gearbox: Gearbox = "manual",
        model: SurrogateModel | None = None,
    ):
        if gearbox not in ("manual", "automatic"):
            raise ValueError(f"gearbox: expected 'manual' or 'automatic', got {gearbox!r}")
        self.cars: tuple[CarSpec, ...] = (car,) if isinstance(car, CarSpec) else tuple(car)
        self.car = self.cars[0]
        self.gearbox = gearbox
        self.automatic = gearbox == "automatic"
        self.model = model if model is not None else shipped_model()
        single = [car_params(c) for c in self.cars]
        self.params = single[0] if len(single) == 1 else stacked_params(self.cars)
        self.range_problems = {
            c.name: car_range_problems(self.model, p)
            for c, p in zip(self.cars, single, strict=True)
        }
        for name, problems in self.range_problems.items():
            if problems:
                warnings.warn(
                    f"car {name!r} lies outside the cars the surrogate was trained on "
                    f"({'; '.join(problems)}); its results may be off: compare it with "
                    "`citydrive ann check` or retrain with `citydrive ann train`",
                    CarRangeWarning,
                    stacklevel=2,
                )
        automatic_index = FEATURE_NAMES.index("automatic")
        self.network = FoldedNetwork(self.model, {automatic_index: float(self.automatic)})
        self._kept = self.network.kept_inputs
        p = self.params
        self._understeer = understeer_gradient(p)
        if self._kept != tuple(range(len(FEATURE_NAMES) - 1)):
            raise AssertionError("OneCar passes every feature but the last, 'automatic'")
        self._one = (
            OneCar(p, self.automatic, self.network.one, self._understeer, STEP)
            if len(self.cars) == 1
            else None
        )

    def initial_state(self, x: float = 0.0, y: float = 0.0, heading: float = 0.0) -> VehicleState:
        """A car standing at (x, y) [m] facing `heading` [rad], idling in neutral."""
        return VehicleState(
            x=x, y=y, heading=heading, engine_speed=float(self.car.idle_speed), gear=NEUTRAL
        )

    def step(self, state: VehicleState, controls: Controls, dt: float) -> VehicleState:
        """The state `dt` [s] later."""
        if len(self.cars) != 1:
            raise ValueError("an AnnEngine built for several cars only steps batches")
        request = KEEP_GEAR if controls.gear_request is None else controls.gear_request
        for _ in range(_step_count(dt)):
            state = VehicleState(**self._one.advance(state, controls, request))
            request = KEEP_GEAR
        return state

    def step_batch(self, states: VehicleBatch, controls: ControlsBatch, dt: float) -> VehicleBatch:
        """The states of many cars `dt` [s] later."""
        request = controls.gear_request
        for _ in range(_step_count(dt)):
            states = VehicleBatch(**self._advance_batch(states, controls, request))
            request = np.full_like(request, KEEP_GEAR)
        return states

    def _outputs(self, start) -> tuple[np.ndarray, np.ndarray]:
        """drive_dv [m/s] and slip_change [rad/s] of a batch: the estimate, corrected by the
        network on the transient steps (only those are evaluated)."""
        drive_dv = np.array(start.estimate[0], dtype=float)
        slip_change = np.array(start.estimate[1], dtype=float)
        rows = np.nonzero(start.transient)[0]
        if rows.size:
            columns = [
                np.broadcast_to(np.asarray(start.features[i], dtype=float), drive_dv.shape)[rows]
                for i in self._kept
            ]
            corrections = self.network.many(np.stack(columns, axis=1))
            drive_dv[rows] += corrections[:, 0]
            unlocked = np.logical_not(np.broadcast_to(start.locks, drive_dv.shape)[rows])
            slip_change[rows] += np.where(unlocked, corrections[:, 1], 0.0)
        return drive_dv, slip_change

    def _advance_batch(self, s: VehicleBatch, u: ControlsBatch, request) -> dict:
        """The new batch's fields (the same model as `OneCar.advance`, on arrays)."""
        p, xp = self.params, ArrayMath
        start = step_start(p, s, u, request, self.automatic, STEP, xp)
        drive_dv, slip_change = self._outputs(start)
        speed, engine_speed, running, slip = step_end(start, drive_dv, slip_change, xp)
        steer_angle = u.steer * p.max_steer_angle
        yaw_rate, lateral_speed, turned = turn(p, speed, steer_angle, self._understeer, STEP, xp)
        # a locked driveline follows the speed the turn takes away (or gives)
        locked = (slip == 0.0) & (engine_speed > 0.0)
        follow = start.sign * (turned - speed) * start.driveline_factor
        engine_speed = xp.maximum(engine_speed + xp.where(locked, follow, 0.0), 0.0)
        speed = turned
        x, y, heading, travelled = move(
            s.x, s.y, s.heading, s.speed, speed, lateral_speed, yaw_rate, STEP, xp
        )
        return {
            "x": x,
            "y": y,
            "heading": heading,
            "speed": speed,
            "lateral_speed": lateral_speed,
            "yaw_rate": yaw_rate,
            "acceleration": (speed - s.speed) / STEP,
            "engine_speed": engine_speed,
            "gear": start.gear,
            "shift_remaining": start.shift_remaining,
            "engine_running": running,
            "road_wheel_angle": steer_angle,
            "odometer": s.odometer + travelled,
        }


def _step_count(dt: float) -> int:
    count = round(dt / STEP)
    if count < 1 or abs(count * STEP - dt) > 1e-9:
        raise ValueError(f"dt: the ANN engine steps {STEP} s or whole multiples, got {dt!r}")
    return count


def car_range_problems(model: SurrogateModel, p: CarParams) -> list[str]:
    """Descriptors of one car (see `car_descriptors`) outside the model's training range."""
    values = car_descriptors(p, STEP)
    problems = []
    known = dict(
        zip(
            model.descriptor_names,
            zip(model.descriptor_min, model.descriptor_max, strict=True),
            strict=True,
        )
    )
    for name, value in zip(DESCRIPTOR_NAMES, values, strict=True):
        if name not in known:
            continue
        low, high = known[name]
        margin = RANGE_MARGIN * (high - low)
        if not low - margin <= value <= high + margin:
            problems.append(f"{name} {value:.4g} outside {low:.4g}..{high:.4g}")
    return problems
