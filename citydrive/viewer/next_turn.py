"""`RouteGuide`: the next turn of the lesson route ahead of the car, measured along the
route's own path (`RoutePath`), so a car passing an obstruction on the other side of the
road, or a little off its lane, is still where it is on the route. No pygame."""

from __future__ import annotations

from dataclasses import dataclass

from citydrive.world.route_path import RouteProgress

LOOKAHEAD = 2000.0
"""Turns farther than this are not announced [m]."""
TURNS = {"l": "left", "L": "slight left", "r": "right", "R": "slight right", "t": "U-turn"}
"""SUMO link direction -> what the driver is told; 's' is straight on."""


@dataclass(frozen=True)
class NextTurn:
    """The next thing to do on the route."""

    action: str
    """'left', 'slight left', 'right', 'slight right', 'U-turn' or 'end' (of the route)."""
    distance: float
    """From the car's front to the junction's stop line (or the route's end) [m]; 0 in it."""
    onto: str | None = None
    """The edge after the turn."""
    street: str = ""
    """The name of the street after the turn ('' where the network has none)."""

    @property
    def text(self) -> str:
        """E.g. 'Turn left in 120 m'."""
        far = "now" if self.distance < 5 else f"in {_rounded(self.distance)} m"
        if self.action == "end":
            return f"End of the route {far}"
        if self.action == "U-turn":
            return f"Make a U-turn {far}"
        if self.action.startswith("slight "):
            return f"Bear {self.action.removeprefix('slight ')} {far}"
        return f"Turn {self.action} {far}"


def _rounded(distance: float) -> int:
    step = 10 if distance < 300 else 50
    return int(round(distance / step) * step)


class RouteGuide:
    """Follows the car along a lesson's `RoutePath` and names its next turn.

    Args:
        geometry: the network (for street names).
        path: the route's path.
        car: the learner's `CarSpec` (where its front bumper is).
    """

    def __init__(self, geometry, path, car):
        self.geometry = geometry
        self.path = path
        self.progress = RouteProgress(path, car)
        self._streets: dict[str, str] = {}

    @property
    def along(self) -> float:
        """The car's front bumper along the route [m]."""
        return self.progress.front_along

    def street(self, edge_id: str | None) -> str:
        """The street name of an edge ('' for none, or for a junction)."""
        if not edge_id or edge_id.startswith(":") or not self.geometry.has_edge(edge_id):
            return ""
        name = self._streets.get(edge_id)
        if name is None:
            name = self._streets[edge_id] = self.geometry.net.getEdge(edge_id).getName() or ""
        return name

    def update(self, state) -> NextTurn | None:
        """The next turn with the car at `state` (a `VehicleState`); None when it is
        farther than `LOOKAHEAD`."""
        self.progress.update(state)
        front = self.along
        for turn in self.path.turns:
            if turn.direction not in TURNS or turn.at + turn.crossing < front:
                continue
            distance = turn.at - front
            if distance > LOOKAHEAD:
                return None
            onto = None if turn.link is None else self.geometry.lane(turn.link.to_lane).edge_id
            return NextTurn(TURNS[turn.direction], max(distance, 0.0), onto, self.street(onto))
        distance = self.path.length - front
        return None if distance > LOOKAHEAD else NextTurn("end", max(distance, 0.0))
