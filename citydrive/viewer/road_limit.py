"""`RoadLimit`: the speed limit the HUD shows: the limit of the road the car is on, and inside
a junction that of the road it came from; never the speed SUMO gives a lane inside a
junction (a turn's design speed, not a limit). No pygame."""

from __future__ import annotations


class RoadLimit:
    """Remembers the limit of the last normal lane the car was on."""

    def __init__(self, geometry):
        self.geometry = geometry
        self.limit: float | None = None
        """The limit to show [m/s]; None before the car has been on a road."""

    def update(self, snapshot) -> float | None:
        """The limit to show after `snapshot` [m/s]."""
        lane = None if snapshot is None else snapshot.lane_id
        if lane and not lane.startswith(":"):
            self.limit = self.geometry.speed_limit(lane)
        return self.limit
