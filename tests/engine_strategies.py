"""Hypothesis strategies for the engines' property tests: any plausible state and controls."""

from __future__ import annotations

import math

from hypothesis import strategies as st

from citydrive.physics.types import Controls, VehicleState


def vehicle_states(shift_remaining=(0.0, 0.2)) -> st.SearchStrategy[VehicleState]:
    """States moving forwards or backwards in any gear, running or stalled; a gear change
    `shift_remaining` [s] from its end."""
    return st.builds(
        VehicleState,
        heading=st.floats(-math.pi, math.pi),
        speed=st.floats(-10.0, 55.0),
        lateral_speed=st.floats(-1.0, 1.0),
        yaw_rate=st.floats(-0.5, 0.5),
        acceleration=st.floats(-10.0, 5.0),
        engine_speed=st.floats(0.0, 800.0),
        gear=st.integers(-1, 5),
        shift_remaining=st.sampled_from(shift_remaining),
        engine_running=st.booleans(),
    )


CONTROLS = st.builds(
    Controls,
    steer=st.floats(-1.0, 1.0),
    throttle=st.floats(0.0, 1.0),
    brake=st.floats(0.0, 1.0),
    clutch=st.floats(0.0, 1.0),
    gear_request=st.one_of(st.none(), st.integers(-1, 5)),
)
"""Any pedals, steering and gear request."""
