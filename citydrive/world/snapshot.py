"""`WorldSnapshot`: what the city looks like around the learner's car after one tick.

Plain frozen data only (no libsumo objects and no libsumo import), so rules, logs and tests
can build and read snapshots without a simulation. Positions are SUMO coordinates (x east,
y north) [m]; headings are counter-clockwise from east [rad]; speeds [m/s].
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field

from citydrive.physics.types import VehicleState

LINK_DIRECTIONS = "slrLRtT"
"""SUMO link directions: `s` straight, `l`/`r` left/right, `L`/`R` partly left/right,
`t` turnaround (`T` for left-hand traffic)."""
HAZARD_BIT = 4
"""SUMO's signal bit of the hazard lights (VEH_SIGNAL_BLINKER_EMERGENCY)."""
STANDING_SPEED = 0.5
"""Below this a vehicle counts as standing [m/s]."""


@dataclass(frozen=True, slots=True)
class NextStop:
    """The stop line ahead: where the ego's current lane meets its junction."""

    distance: float
    """From the ego's front bumper to the stop line along the lane [m]."""
    junction_id: str
    link_state: str
    """Current state of the link the ego will use (a letter of `link_states.ALL`)."""
    tls_id: str | None
    """The traffic light controlling the link, None if there is none."""
    direction: str
    """Direction of the link (one of `LINK_DIRECTIONS`)."""
    lane_after: str
    """The lane the link leads into, beyond the junction."""
    via_lane: str | None
    """The internal lane across the junction."""


@dataclass(frozen=True, slots=True)
class NextSignal:
    """The next traffic light along the ego's route (possibly beyond several junctions)."""

    tls_id: str
    link_index: int
    """Index of the ego's link in the signal's state string."""
    distance: float
    """From the ego's front bumper to the signal's stop line along the route [m]."""
    state: str
    """Current state of the ego's link (`r`, `y`, `G`, `g`, ...)."""


@dataclass(frozen=True, slots=True)
class JunctionEntry:
    """The ego crossed a stop line into a junction this tick."""

    junction_id: str
    from_lane: str | None
    """The lane it came from, None if it arrived from off the road."""
    link_state: str | None
    """State of the link it most likely uses, as seen on the last tick before the stop line;
    None when it did not come from a lane with a link into this junction."""
    direction: str | None
    """Direction of that link."""
    tls_id: str | None
    via_lane: str | None
    """The internal lane of that link."""
    tls_link_index: int = -1
    """Index of that link in the signal's state string, -1 without a signal."""


@dataclass(frozen=True, slots=True)
class JunctionExit:
    """The ego left a junction onto a road this tick: the movement it actually made."""

    junction_id: str
    from_lane: str | None
    """The lane it entered from, None if it came from off the road."""
    to_lane: str
    """The lane it left onto."""
    direction: str | None
    """Direction of the link between the two edges, None if the net has no such movement
    (for example turning into a one-way street the wrong way)."""
    link_state: str | None
    """State of that link on the last tick before the ego entered, None if unknown."""
    tls_id: str | None
    entered_at: float
    """Lesson time of the entry [s]."""


@dataclass(frozen=True, slots=True)
class Leader:
    """The nearest vehicle ahead of the ego in the direction it physically drives."""

    vehicle_id: str
    gap: float
    """Front bumper of the ego to rear bumper of the leader [m]."""
    speed: float
    """[m/s]"""


@dataclass(frozen=True, slots=True)
class JunctionFoe:
    """A vehicle whose way across the junction ahead of (or under) the ego crosses or merges
    with the ego's way, as the net's junction logic says."""

    vehicle_id: str
    ego_yields: bool
    """True if the ego's link must give way to the foe's: the foe has priority."""
    foe_yields: bool
    """True if the foe's link must give way to the ego's."""
    foe_distance: float
    """From the foe's front bumper to its stop line at the junction [m]; negative inside."""
    link_state: str | None
    """Current state of the foe's link (a letter of `link_states.ALL`), None if unknown."""


@dataclass(frozen=True, slots=True)
class NearbyVehicle:
    """Another vehicle near the ego."""

    id: str
    x: float
    """East position of its centre [m]."""
    y: float
    """North position of its centre [m]."""
    heading: float
    """Counter-clockwise from east [rad]."""
    speed: float
    """[m/s]"""
    length: float
    """[m]"""
    width: float
    """[m]"""
    signals: int
    """SUMO signal bits: 0 right indicator, 1 left, 2 hazard, 3 brake light, ..."""

    @property
    def broken_down(self) -> bool:
        """Standing with its hazard lights on: an obstruction to pass, not a queue to join."""
        return self.speed < STANDING_SPEED and bool(self.signals & HAZARD_BIT)


@dataclass(frozen=True)
class WorldSnapshot:
    """Everything a rule may look at for one tick."""

    t: float
    """Lesson time at the end of the tick [s]."""
    ego: VehicleState
    """The learner's car as the engine computed it."""
    lane_id: str | None
    """The lane the ego's front bumper is on; None off the road."""
    edge_id: str | None
    """Its road: the edge, or the junction id on a lane inside a junction; None off road."""
    in_junction: bool
    """True on a lane inside a junction (past the stop line)."""
    lane_pos: float | None
    """Front bumper's distance from the start of the lane [m]; None off road."""
    lateral_offset: float | None
    """Front bumper's offset from the lane's centre line, + to the left [m]; None off road."""
    heading_error: float | None
    """Ego heading minus the lane's direction at `lane_pos`, in [-pi, pi] [rad]; near
    +-pi when driving the wrong way; None off road."""
    lane_width: float | None
    """[m]"""
    speed_limit: float | None
    """Speed limit of the current lane [m/s]."""
    next_stop: NextStop | None
    """The stop line at the end of the current lane; None inside a junction or off road."""
    next_signal: NextSignal | None
    """The next traffic light on the route, None if there is none ahead."""
    junction_entry: JunctionEntry | None
    """Set on the tick the ego entered a junction."""
    junction_exit: JunctionExit | None
    """Set on the tick the ego left a junction."""
    leader: Leader | None
    """Nearest vehicle ahead in the ego's physical direction of travel."""
    nearby: tuple[NearbyVehicle, ...]
    """Other vehicles within the context range (about 100 m) of the ego."""
    collisions: tuple[str, ...]
    """Ids of vehicles in contact with the ego this tick, sorted."""
    signals: Mapping[str, str] = field(default_factory=dict)
    """Traffic lights within about 150 m of the ego, and the one at its next stop line:
    id -> state string (one character per link, indexed by `NextSignal.link_index`)."""
    route_edges_ahead: tuple[str, ...] = ()
    """The ego's SUMO route from its current edge on."""
    off_road_distance: float | None = None
    """How far the farthest corner of the ego's footprint lies beyond the drivable area
    (car lanes and junctions) [m]: 0 when the car is wholly on it; None if not measured."""
    past_stop_line: float | None = None
    """Inside a junction entered from a lane: how far the front bumper is beyond that lane's
    stop line, along the lane's direction at the line [m]; None elsewhere."""
    junction_foes: tuple[JunctionFoe, ...] = ()
    """Vehicles on ways that cross or merge with the ego's at the junction it is in or
    approaches (near the stop line only)."""
    curvature_ahead: float | None = None
    """Tightest curvature of the ego's lanes from just behind it to about 60 m ahead
    [1/m]; None off road."""
    at_route_end: bool = False
    """True on the last edge of the lesson route."""

    @property
    def on_road(self) -> bool:
        """True when the ego's front bumper is on a lane."""
        return self.lane_id is not None
