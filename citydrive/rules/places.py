"""`PlaceNames`: how messages name roads, junctions and other road users — as a person
would (a street's name, "the junction of Elm Street and Oak Lane", "the car with priority"),
never by a network id. Built by the lesson from the network (`lesson.place_names`); the rules
only look names up."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field

VEHICLE_KINDS = {
    "priority_car": "the car with priority",
    "stopped_car": "the broken-down car",
    "slow_car": "the slow car ahead",
}
"""Set-piece kinds (the end of a set piece's vehicle id) and how they are called."""


@dataclass(frozen=True)
class PlaceNames:
    """Names of the network's roads and junctions in words; unknown ones get a neutral
    phrase."""

    roads: Mapping[str, str] = field(default_factory=dict)
    """Edge id -> e.g. 'Elm Street', 'the 3rd road of your route (heading north)'."""
    junctions: Mapping[str, str] = field(default_factory=dict)
    """Junction id -> e.g. 'the junction of Elm Street and Oak Lane'."""

    def road(self, edge_id: str | None) -> str:
        """The road's name, or 'this road'."""
        return self.roads.get(edge_id or "", "this road")

    def place(self, edge_id: str | None) -> str:
        """Where a car on `edge_id` is: its road, or the junction when it is an internal
        edge (`:J4_3`) or a junction's id; 'this road' if unknown."""
        edge_id = edge_id or ""
        if edge_id in self.roads:
            return self.roads[edge_id]
        junction = edge_id[1:].rsplit("_", 1)[0] if edge_id.startswith(":") else edge_id
        if junction in self.junctions:
            return self.junctions[junction]
        return "this road"

    def junction(self, junction_id: str | None) -> str:
        """The junction's name, or 'the junction'."""
        return self.junctions.get(junction_id or "", "the junction")

    @staticmethod
    def vehicle(vehicle_id: str | None) -> str:
        """A road user as the candidate saw it: a set piece by its part, any other as
        'another vehicle'."""
        for kind, words in VEHICLE_KINDS.items():
            if vehicle_id and vehicle_id.endswith(kind):
                return words
        return "another vehicle"
