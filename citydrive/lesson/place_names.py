"""The names of a network's roads and junctions for messages (`rules.PlaceNames`): a
street's own name where the network has one (SUMO's edge `name`); otherwise the road by its
place on the lesson's route and its compass heading, and a junction by the roads that meet
there."""

from __future__ import annotations

import math
from collections.abc import Sequence

from citydrive.rules.places import PlaceNames
from citydrive.world.geometry import RoadGeometry

COMPASS = ("east", "north-east", "north", "north-west", "west", "south-west", "south", "south-east")


def ordinal(n: int) -> str:
    """1 -> '1st', 2 -> '2nd', 11 -> '11th', 23 -> '23rd'."""
    suffix = "th" if 10 <= n % 100 <= 20 else {1: "st", 2: "nd", 3: "rd"}.get(n % 10, "th")
    return f"{n}{suffix}"


def heading_word(dx: float, dy: float) -> str:
    """The compass point nearest the direction (dx east, dy north)."""
    sector = round(math.atan2(dy, dx) / (math.pi / 4)) % 8
    return COMPASS[sector]


def place_names(geometry: RoadGeometry, route: Sequence[str]) -> PlaceNames:
    """Names for every normal road and junction of the network, for a lesson on `route`."""
    net = geometry.net
    on_route = {edge: k for k, edge in reversed(list(enumerate(route)))}
    roads: dict[str, str] = {}
    for edge in net.getEdges():
        edge_id = edge.getID()
        shape = edge.getShape()
        heading = heading_word(shape[-1][0] - shape[0][0], shape[-1][1] - shape[0][1])
        name = edge.getName()
        if name:
            roads[edge_id] = name
        elif edge_id in on_route:
            roads[edge_id] = f"the {ordinal(on_route[edge_id] + 1)} road of your route"
        else:
            roads[edge_id] = f"the road heading {heading}"
    junctions: dict[str, str] = {}
    for node in net.getNodes():
        names = sorted({e.getName() for e in (*node.getIncoming(), *node.getOutgoing())} - {""})
        if len(names) >= 2:
            junctions[node.getID()] = f"the junction of {', '.join(names[:-1])} and {names[-1]}"
        elif names:
            junctions[node.getID()] = f"the junction on {names[0]}"
    for k, edge_id in enumerate(route[:-1]):
        node = net.getEdge(edge_id).getToNode().getID()
        junctions.setdefault(
            node, f"the junction at the end of the {ordinal(k + 1)} road of your route"
        )
    return PlaceNames(roads, junctions)
