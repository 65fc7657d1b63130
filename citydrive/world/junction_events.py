"""`JunctionTracker`: turns the ego's lane from tick to tick into junction entry and exit events.

SUMO's internal lane inside a junction can be the wrong one (a left turn mapped onto the
straight lane when the route said straight), so the movement is decided when the car leaves
the junction, from the lane it came in on and the lane it left onto, and the link states are
the ones seen on the last tick before the stop line.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import NamedTuple

from citydrive.world.geometry import Connection, LaneInfo, RoadGeometry
from citydrive.world.snapshot import JunctionEntry, JunctionExit

OFF_ROAD_ENTRY_DISTANCE = 15.0
"""A car that leaves its lane this close to the stop line [m] and is then inside the
junction's outline has entered the junction off the lanes (cutting a corner)."""


class LinkSighting(NamedTuple):
    """A link leaving the ego's lane, as seen on one tick (a tuple: made every tick)."""

    to_lane: str
    via_lane: str | None
    state: str
    direction: str


@dataclass
class _Inside:
    entry: JunctionEntry
    from_lane: LaneInfo | None
    entered_at: float
    signal_states: Mapping[str, str]
    stop_line: tuple[float, float, float, float] | None
    """(x, y) of the stop line crossed and the unit direction of its lane there."""


class JunctionTracker:
    """Remembers where the ego was on the previous tick and reports junction events."""

    def __init__(self, geometry: RoadGeometry):
        self.geometry = geometry
        self._last_lane: LaneInfo | None = None
        self._last_remaining = float("inf")
        self._last_links: tuple[LinkSighting, ...] = ()
        self._last_choice: LinkSighting | None = None
        self._last_signals: Mapping[str, str] = {}
        self._inside: _Inside | None = None

    def update(
        self,
        t: float,
        lane: LaneInfo | None,
        lane_pos: float,
        front_x: float,
        front_y: float,
        links: tuple[LinkSighting, ...],
        choice: LinkSighting | None,
        signal_states: Mapping[str, str],
    ) -> tuple[JunctionEntry | None, JunctionExit | None]:
        """Feed one tick; returns the (entry, exit) events of this tick.

        Args:
            t: lesson time [s].
            lane: the ego's lane now, None off road.
            lane_pos: front bumper along it [m].
            front_x, front_y: the ego's front bumper [m].
            links: links leaving the lane now (normal lanes only).
            choice: the link the ego will most likely use.
            signal_states: states of the traffic lights near the ego now.
        """
        entry: JunctionEntry | None = None
        exit_: JunctionExit | None = None
        if lane is None:
            last = self._last_lane
            if (
                self._inside is None
                and last is not None
                and last.junction_id is not None
                and self._last_remaining < OFF_ROAD_ENTRY_DISTANCE
                and self.geometry.point_in_junction(last.junction_id, front_x, front_y)
            ):
                entry = self._enter(t, last.junction_id, None)
        elif lane.is_internal:
            if self._inside is None and lane.junction_id is not None:
                entry = self._enter(t, lane.junction_id, lane.id)
        else:
            last = self._last_lane
            if (
                self._inside is None
                and last is not None
                and last.edge_id != lane.edge_id
                and lane.edge_id != self.geometry.opposite_edge(last.edge_id)
                and last.junction_id is not None
                and self.geometry.edge_start_junction(lane.edge_id) == last.junction_id
                and self._last_remaining < OFF_ROAD_ENTRY_DISTANCE
                and lane_pos < OFF_ROAD_ENTRY_DISTANCE
            ):
                # crossed a junction with no internal lane in between (a very short one); a
                # move onto the opposite road is not a junction passage, mid-edge or where
                # SUMO maps a car swinging out of a turn onto the other side for a moment
                entry = self._enter(t, last.junction_id, None)
            if self._inside is not None:
                exit_ = self._leave(lane)
            self._last_lane = lane
            self._last_remaining = lane.length - lane_pos
            self._last_links = links
            self._last_choice = choice
        self._last_signals = signal_states
        return entry, exit_

    def _enter(self, t: float, junction_id: str, via_lane: str | None) -> JunctionEntry:
        last = self._last_lane
        from_lane = last if last is not None and last.junction_id == junction_id else None
        used: LinkSighting | None = None
        if from_lane is not None:
            used = next((k for k in self._last_links if via_lane and k.via_lane == via_lane), None)
            used = used or self._last_choice
        connection = (
            self.geometry.connection_between(from_lane.id, used.to_lane)
            if from_lane is not None and used is not None
            else None
        )
        entry = JunctionEntry(
            junction_id=junction_id,
            from_lane=from_lane.id if from_lane is not None else None,
            link_state=used.state if used is not None else None,
            direction=used.direction if used is not None else None,
            tls_id=connection.tls_id if connection is not None else None,
            via_lane=via_lane if via_lane else (used.via_lane if used is not None else None),
            tls_link_index=connection.tls_link_index if connection is not None else -1,
        )
        self._inside = _Inside(entry, from_lane, t, self._last_signals, _stop_line(from_lane))
        return entry

    @property
    def entry(self) -> JunctionEntry | None:
        """The entry into the junction the ego is in, None outside junctions."""
        return self._inside.entry if self._inside is not None else None

    @property
    def last_road_lane(self) -> LaneInfo | None:
        """The normal lane the ego was last on."""
        return self._last_lane

    def past_stop_line(self, front_x: float, front_y: float) -> float | None:
        """Inside a junction entered from a lane: how far the front bumper (`front_x`,
        `front_y` [m]) is beyond that lane's stop line, along the lane [m]; else None."""
        inside = self._inside
        if inside is None or inside.stop_line is None:
            return None
        x, y, ux, uy = inside.stop_line
        return (front_x - x) * ux + (front_y - y) * uy

    def _leave(self, lane: LaneInfo) -> JunctionExit:
        inside = self._inside
        assert inside is not None
        self._inside = None
        from_lane = inside.from_lane
        connection = (
            self.geometry.connection_between(from_lane.id, lane.id)
            if from_lane is not None
            else None
        )
        return JunctionExit(
            junction_id=inside.entry.junction_id,
            from_lane=from_lane.id if from_lane is not None else None,
            to_lane=lane.id,
            direction=connection.direction if connection is not None else None,
            link_state=self._state_before_entry(connection, inside),
            tls_id=connection.tls_id if connection is not None else None,
            entered_at=inside.entered_at,
        )

    def _state_before_entry(self, connection: Connection | None, inside: _Inside) -> str | None:
        """The link's state on the last tick before the entry: a signal's colour from the
        signal states seen then, otherwise the link's fixed state from the net."""
        if connection is None:
            return None
        if connection.tls_id is None:
            return connection.state
        states = inside.signal_states.get(connection.tls_id)
        if states is not None and 0 <= connection.tls_link_index < len(states):
            return states[connection.tls_link_index]
        if inside.entry.via_lane == connection.via_lane:
            return inside.entry.link_state
        return None


def _stop_line(lane: LaneInfo | None) -> tuple[float, float, float, float] | None:
    if lane is None or len(lane.shape) < 2:
        return None
    (x0, y0), (x1, y1) = lane.shape[-2], lane.shape[-1]
    length = math.hypot(x1 - x0, y1 - y0)
    if length <= 0.0:
        return None
    return (x1, y1, (x1 - x0) / length, (y1 - y0) / length)
