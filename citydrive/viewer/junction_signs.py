"""The signs at the junctions, read from the network's link states (`world.link_states`, the
one vocabulary of what a stop line asks): a stop sign where the links stop first, a give-way
sign where they give way, a crossroads sign where no road has priority (right before left)
and a priority-road sign on a road with priority over a road that gives way. An approach
with traffic lights gets a traffic-signals-ahead sign some way before its lights instead
(the lights themselves say who goes). No pygame."""

from __future__ import annotations

import math
from dataclasses import dataclass

from citydrive.world import link_states

SIGN_SIDE = 1.2
"""A sign stands this far right of the road's edge [m]."""
SIGN_BACK = 1.5
"""... and this far before the stop line [m]."""
SIGNALS_BACK = 50.0
"""A traffic-signals-ahead sign stands this far before the stop line, or half way along a
shorter road [m]."""
STOP_LINE_KINDS = ("stop", "give_way", "crossroads", "priority")
"""The signs at a stop line that say who goes first."""
SIGN_KINDS = (*STOP_LINE_KINDS, "signals")


@dataclass(frozen=True)
class Sign:
    """One sign at the right of a road's approach to a junction."""

    kind: str
    """One of `SIGN_KINDS`."""
    edge_id: str
    """The road it stands on."""
    junction_id: str
    x: float
    """[m]"""
    y: float
    """[m]"""
    heading: float
    """The road's direction at the sign: the sign faces the traffic coming this way [rad]."""


def approach_kind(states: set[str], junction_yields: bool) -> str | None:
    """The sign of an approach whose links have `states` (a signal's links excluded); None
    for no sign. A road with a major link ('M') has priority, even where its turns across
    the oncoming lanes give way; `junction_yields`: another approach has no major link."""
    if states & link_states.STOP_SIGN:
        return "stop"
    if "=" in states:
        return "crossroads"
    if "M" in states:
        return "priority" if junction_yields else None
    if states & link_states.GIVE_WAY:
        return "give_way"
    return None


def junction_signs(geometry) -> list[Sign]:
    """Every sign of the network, at most one per car approach to a junction."""
    signs = []
    for node in geometry.net.getNodes():
        approaches = {}
        for edge in node.getIncoming():
            if edge.isSpecial() or not edge.allows("passenger"):
                continue
            links = geometry.edge_connections(edge.getID())
            if not links:
                continue
            if any(link.tls_id for link in links):
                signs.append(_placed(geometry, "signals", edge.getID(), node.getID()))
                continue
            approaches[edge.getID()] = {link.state for link in links if link.passenger}
        yields = any("M" not in states for states in approaches.values())
        for edge_id, states in approaches.items():
            kind = approach_kind(states, yields)
            if kind is not None:
                signs.append(_placed(geometry, kind, edge_id, node.getID()))
    return signs


def _placed(geometry, kind: str, edge_id: str, junction_id: str) -> Sign:
    lane = geometry.edge_lanes(edge_id)[0]
    info = geometry.lane(lane)
    back = SIGNALS_BACK if kind == "signals" else SIGN_BACK
    x, y, heading = geometry.lane_pose(lane, max(info.length - back, 0.5 * info.length))
    side = info.width / 2 + SIGN_SIDE
    return Sign(
        kind,
        edge_id,
        junction_id,
        x + side * math.sin(heading),
        y - side * math.cos(heading),
        heading,
    )
