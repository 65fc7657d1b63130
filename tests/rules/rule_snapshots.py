"""Hand-built snapshots for rule unit tests (plain data, no simulation)."""

from __future__ import annotations

from dataclasses import replace

from citydrive.physics import Controls, VehicleState
from citydrive.world.snapshot import (
    JunctionEntry,
    JunctionExit,
    JunctionFoe,
    Leader,
    NearbyVehicle,
    NextStop,
    WorldSnapshot,
)

FACTS_LENGTH = 4.4


def snap(t: float, speed: float = 10.0, **fields) -> WorldSnapshot:
    """A car on lane E_0 (limit 50 km/h) at time `t`, moving at `speed` [m/s]."""
    ego_fields = {
        k: fields.pop(k)
        for k in ("x", "y", "heading", "acceleration", "engine_running", "odometer")
        if k in fields
    }
    ego = VehicleState(speed=speed, odometer=ego_fields.pop("odometer", speed * t), **ego_fields)
    base = WorldSnapshot(
        t=t,
        ego=ego,
        lane_id="E_0",
        edge_id="E",
        in_junction=False,
        lane_pos=50.0,
        lateral_offset=0.0,
        heading_error=0.0,
        lane_width=3.2,
        speed_limit=50 / 3.6,
        next_stop=None,
        next_signal=None,
        junction_entry=None,
        junction_exit=None,
        leader=None,
        nearby=(),
        collisions=(),
    )
    return replace(base, **fields)


def in_junction(t: float, speed: float, junction: str = "J7", **fields) -> WorldSnapshot:
    return snap(
        t,
        speed,
        lane_id=f":{junction}_0_0",
        edge_id=junction,
        in_junction=True,
        next_stop=None,
        **fields,
    )


def stop(distance: float, state: str, junction: str = "J7", tls: str | None = "J7") -> NextStop:
    return NextStop(distance, junction, state, tls, "s", "F_0", f":{junction}_0_0")


def entry(
    state: str, junction: str = "J7", tls: str | None = "J7", direction: str = "s"
) -> JunctionEntry:
    return JunctionEntry(junction, "E_0", state, direction, tls, f":{junction}_0_0")


def leaving(direction: str, junction: str = "J7", entered_at: float = 0.0) -> JunctionExit:
    return JunctionExit(junction, "E_0", "F_0", direction, "M", None, entered_at)


def leader(gap: float, speed: float) -> Leader:
    return Leader("car1", gap, speed)


def vehicle(name: str, x: float, y: float, heading: float, speed: float) -> NearbyVehicle:
    return NearbyVehicle(name, x, y, heading, speed, 4.5, 1.8, 0)


def foe(name: str, distance: float, priority: bool = True, state: str = "M") -> JunctionFoe:
    """A vehicle on a way that crosses the ego's, `distance` [m] from its stop line; with
    `priority` the ego's link gives way to it."""
    return JunctionFoe(name, priority, not priority, distance, state)


def drive(rule, snapshots, controls=None) -> list:
    """Feed snapshots to `rule`; returns the final violations it decided (and closes it)."""
    controls = controls or Controls()
    decided = []
    for s in snapshots:
        decided += [e.violation for e in rule.check(s, controls) if e.final]
    decided += [e.violation for e in rule.finish(snapshots[-1])]
    return decided
