"""What the rules know of a lesson beyond its snapshots (`rules.LessonFacts`), built the
same way for a lesson running live and for one re-scored from its log."""

from __future__ import annotations

from collections.abc import Sequence

from citydrive.cars.spec import CarSpec
from citydrive.lesson.place_names import place_names
from citydrive.rules import LessonFacts
from citydrive.world.geometry import RoadGeometry


def route_roads(geometry: RoadGeometry, route: Sequence[str]) -> tuple[str, ...]:
    """The route's edges and their opposite directions: driving on the wrong side of a route
    road is a wrong-way fault, not leaving the route."""
    roads = list(route)
    for edge in route:
        opposite = geometry.opposite_edge(edge)
        if opposite is not None and opposite not in roads:
            roads.append(opposite)
    return tuple(roads)


def lesson_facts(car: CarSpec, geometry: RoadGeometry, route: Sequence[str]) -> LessonFacts:
    """The car's size, the route's roads (both ways), those a broken-down car is passed on,
    and the names of places."""
    roads = route_roads(geometry, route)
    passable = frozenset(road for road in roads if geometry.passable(road))
    places = place_names(geometry, route)
    return LessonFacts(car.length, car.width, roads, passable, places)
