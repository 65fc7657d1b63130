"""The automatic gearbox's clutch: how far it is engaged, from the engine's speed and the
driveline's. Works on floats or arrays (see `mathops`)."""

from __future__ import annotations

from citydrive.physics.params import CarParams

ENGINE_CLOSING_START = 1.1
"""Engine speed at which an automatic's clutch starts to close, per idle speed [-]."""
DRIVELINE_CLOSING_START = 1.2
"""Driveline speed (the road speed through the gear, at the clutch) at which it starts to
close whatever the engine does, per idle speed [-]."""
CLOSING_BAND = 60.0
"""Speed above its start over which the clutch goes from open to fully engaged [rad/s]."""


def automatic_engagement(p: CarParams, engine_speed, driveline_speed, xp):
    """Engagement of an automatic's clutch, 0 (open) to 1 (closed) [-].

    It closes over `CLOSING_BAND` from `ENGINE_CLOSING_START` x idle in `engine_speed`
    [rad/s] or from `DRIVELINE_CLOSING_START` x idle in `driveline_speed` [rad/s, either
    sign], whichever has it further closed.
    """
    idle = p.idle_speed
    from_engine = (engine_speed - ENGINE_CLOSING_START * idle) / CLOSING_BAND
    from_wheels = (xp.absolute(driveline_speed) - DRIVELINE_CLOSING_START * idle) / CLOSING_BAND
    return xp.clip(xp.maximum(from_engine, from_wheels), 0.0, 1.0)
