"""In-between frames: a frame carried forward by dead reckoning, so the window can be drawn
at 60 FPS between the lesson's 10 Hz ticks. Each car goes on along its heading at its speed
(the learner's car also turns at its yaw rate) for the time since the tick."""

from __future__ import annotations

import math
from dataclasses import replace

from citydrive.viewer.frame import ViewFrame

MAX_AHEAD = 0.15
"""Never carry a frame further than this [s] (a tick and a half): when ticks stop coming (a
paused or stalled stream) the cars stop too, instead of running away."""


def frame_ahead(frame: ViewFrame, dt: float) -> ViewFrame:
    """`frame` as it would look `dt` [s] later, the world moving as it was moving."""
    dt = min(max(dt, 0.0), MAX_AHEAD)
    if dt == 0.0:
        return frame
    ego = frame.ego
    heading = ego.heading + 0.5 * ego.yaw_rate * dt  # mid-point heading over the interval
    moved = replace(
        ego,
        x=ego.x + (ego.speed * math.cos(heading) - ego.lateral_speed * math.sin(heading)) * dt,
        y=ego.y + (ego.speed * math.sin(heading) + ego.lateral_speed * math.cos(heading)) * dt,
        heading=ego.heading + ego.yaw_rate * dt,
    )
    snapshot = frame.snapshot
    if snapshot is not None:
        nearby = tuple(
            replace(
                other,
                x=other.x + other.speed * math.cos(other.heading) * dt,
                y=other.y + other.speed * math.sin(other.heading) * dt,
            )
            for other in snapshot.nearby
        )
        snapshot = replace(snapshot, nearby=nearby)
    along = None if frame.along is None else frame.along + ego.speed * dt
    return replace(frame, t=frame.t + dt, ego=moved, snapshot=snapshot, along=along)
