"""Guidance and signs on the artificial city with real pygame: the route drawn ahead, lane
arrows from the connections, signs from the link states and the signals, street names from
the network, and every light the red-light advice could speak about seen (or pointed at)
before it fires, in every camera."""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from dataclasses import replace

import pygame
import pytest

from citydrive.physics.types import VehicleState
from citydrive.resources import data_folder
from citydrive.rules.book import COMFORT_DECELERATION, RED_AHEAD_MARGIN
from citydrive.viewer import palette
from citydrive.viewer.frame import ViewFrame
from citydrive.viewer.hud_layout import hud_layout
from citydrive.viewer.junction_signs import SIGNALS_BACK, approach_kind, junction_signs
from citydrive.viewer.lane_arrows import ARROW_BACK, ARROW_LENGTH
from citydrive.viewer.perspective_roadside import SIGN_HEIGHT
from citydrive.viewer.pointers import visible
from citydrive.viewer.scene import TARGET_HEIGHT, SceneRenderer
from citydrive.viewer.sign_icons import RED
from citydrive.viewer.street_labels import street_labels

SIZE = (1280, 720)


@pytest.fixture(scope="module")
def renderer(recorded):
    return SceneRenderer.for_lesson(recorded.info)


def pixel(surface, point):
    return tuple(surface.get_at((round(point[0]), round(point[1]))))[:3]


def draw(renderer, frame, kind="map", zoom=6.0):
    surface = pygame.Surface(SIZE)
    camera = renderer.camera(SIZE, zoom, kind)
    renderer.draw(surface, frame, camera)
    return surface, camera


def test_the_route_is_drawn_ahead_of_the_car(renderer):
    path = renderer.route_path
    along = 100.0
    x, y, heading = path.pose_at(along)
    frame = ViewFrame(0.0, VehicleState(x=x, y=y, heading=heading), along=along)
    for kind in ("map", "chase"):
        surface, camera = draw(renderer, frame, kind)
        ahead = path.pose_at(along + 40.0)
        assert pixel(surface, camera.to_screen(ahead.x, ahead.y)) == palette.ROUTE_LINE, kind
        behind = path.pose_at(along - 8.0)
        assert pixel(surface, camera.to_screen(behind.x, behind.y)) != palette.ROUTE_LINE


def test_lane_arrows_show_where_each_lane_leads(renderer, geometry):
    # J9_J10: the signalised crossing's approach with a lane for turning left only
    turning = geometry.lane("J9_J10_1")
    assert {c.direction for c in geometry.connections(turning.id)} == {"l"}
    arrow = geometry.lane_pose(turning.id, turning.length - ARROW_BACK - ARROW_LENGTH / 2)
    ego = VehicleState(x=arrow.x, y=arrow.y + 20.0)
    surface, camera = draw(renderer, ViewFrame(0.0, ego), zoom=16.0)
    # the shaft on the lane's centre line; left of it the arm; the right side bare
    assert pixel(surface, camera.to_screen(arrow.x, arrow.y)) == palette.ROAD_COLOURS["marking"]
    c, s = math.cos(arrow.heading), math.sin(arrow.heading)
    bend = geometry.lane_pose(turning.id, turning.length - ARROW_BACK - 2.2)
    left = camera.to_screen(bend.x - 0.6 * s, bend.y + 0.6 * c)
    right = camera.to_screen(bend.x + 0.6 * s, bend.y - 0.6 * c)
    assert pixel(surface, left) == palette.ROAD_COLOURS["marking"]
    assert pixel(surface, right) == palette.ROAD_COLOURS["asphalt"]


def test_signs_come_from_the_link_states(geometry):
    signs = junction_signs(geometry)
    kinds = {(s.kind, geometry.junction_type(s.junction_id)) for s in signs}
    assert ("stop", "allway_stop") in kinds
    assert ("crossroads", "right_before_left") in kinds
    assert ("give_way", "priority") in kinds and ("priority", "priority") in kinds
    signalled = {
        c.junction_id
        for e in geometry.passenger_edges
        for c in geometry.edge_connections(e)
        if c.tls_id
    }
    at_lights = {s.kind for s in signs if s.junction_id in signalled}
    assert at_lights <= {"priority", "signals"}
    # every approach with traffic lights has one traffic-signals-ahead sign, at the right of
    # the road before its lights; no other approach has one
    approaches = {
        e for e in geometry.passenger_edges if any(c.tls_id for c in geometry.edge_connections(e))
    }
    warned = [s for s in signs if s.kind == "signals"]
    assert len(warned) == len(approaches) > 0 and {s.edge_id for s in warned} == approaches
    for sign in warned:
        lane = geometry.edge_lanes(sign.edge_id)[0]
        stop = geometry.stop_line(lane)
        assert math.dist(stop, (sign.x, sign.y)) == pytest.approx(SIGNALS_BACK, abs=3.0)
        x, y, heading = geometry.lane_pose(lane, geometry.lane(lane).length - SIGNALS_BACK)
        right = (sign.x - x) * math.sin(heading) - (sign.y - y) * math.cos(heading)
        assert right > geometry.lane(lane).width / 2
    assert approach_kind({"s"}, True) == "stop"
    assert approach_kind({"M", "m"}, True) == "priority"  # left turns give way on a main road
    assert approach_kind({"M"}, False) is None
    assert approach_kind({"m"}, True) == "give_way"


def test_a_stop_sign_stands_beside_the_road_in_the_map_and_chase_views(renderer, geometry):
    sign = next(s for s in junction_signs(geometry) if s.kind == "stop")
    ego = VehicleState(
        x=sign.x - 25.0 * math.cos(sign.heading),
        y=sign.y - 25.0 * math.sin(sign.heading),
        heading=sign.heading,
    )
    for kind in ("map", "chase"):
        surface, camera = draw(renderer, ViewFrame(0.0, ego), kind)
        x, y = camera.to_screen(sign.x, sign.y)
        assert pixel(surface, (x, y + 3)) == RED, kind


def test_a_traffic_signals_sign_stands_before_the_lights_in_each_camera(renderer, geometry):
    sign = next(s for s in junction_signs(geometry) if s.kind == "signals")
    c, s = math.cos(sign.heading), math.sin(sign.heading)
    ego = VehicleState(x=sign.x - 20.0 * c, y=sign.y - 20.0 * s, heading=sign.heading)
    lamps = {palette.SIGNAL_COLOURS[name] for name in ("red", "amber", "green")}

    def around(surface, point, reach):
        x, y = round(point[0]), round(point[1])
        return {
            pixel(surface, (x + dx, y + dy))
            for dx in range(-reach, reach + 1)
            for dy in range(-reach, reach + 1)
        }

    surface, camera = draw(renderer, ViewFrame(0.0, ego), "map", zoom=16.0)
    seen = around(surface, camera.to_screen(sign.x, sign.y), 20)
    assert lamps <= seen and RED in seen
    surface, camera = draw(renderer, ViewFrame(0.0, ego), "chase")
    assert RED in around(surface, camera.to_screen(sign.x, sign.y), 8)
    surface, camera = draw(renderer, ViewFrame(0.0, ego), "first-person")
    seen = around(surface, camera.to_screen(sign.x, sign.y, SIGN_HEIGHT), 25)
    assert lamps <= seen and RED in seen
    # seen from the other side of the road: the sign's grey back, no lamps
    back = VehicleState(x=sign.x + 20.0 * c, y=sign.y + 20.0 * s, heading=sign.heading + math.pi)
    surface, camera = draw(renderer, ViewFrame(0.0, back), "first-person")
    assert not lamps & around(surface, camera.to_screen(sign.x, sign.y, SIGN_HEIGHT), 25)


def test_street_names_are_the_networks(renderer, geometry):
    edg = data_folder("networks") / "artificial-city" / "artificial-city.edg.xml"
    names = {e.get("name") for e in ET.parse(edg).getroot().iter("edge")} - {None}
    labels = street_labels(geometry)
    assert {label.name for label in labels} == names
    label = next(label for label in labels if label.name == "Elm Street")
    ego = VehicleState(x=label.x, y=label.y - 30.0)
    surface, camera = draw(renderer, ViewFrame(0.0, ego))
    x, y = camera.to_screen(label.x, label.y)
    around = {pixel(surface, (x + dx, y + dy)) for dx in range(-20, 21) for dy in (-6, 6)}
    assert palette.STREET_LABEL_PLATE in around


@pytest.mark.parametrize("kind", ["map", "chase", "first-person"])
def test_lights_and_signs_the_advice_could_speak_about_are_seen_or_pointed_at(
    renderer, recorded, kind
):
    keep_clear = hud_layout(SIZE, kind).boxes()
    checked = set()
    for tick in recorded.ticks:
        speed = tick.state.speed
        # the red-light advice fires this far from the stop line (rules.book)
        needed = max(RED_AHEAD_MARGIN * speed * speed / (2 * COMFORT_DECELERATION), 20.0)
        frame = ViewFrame(tick.t, tick.state, tick.snapshot, tick.controls)
        targets = [t for t in renderer.targets.targets(tick.snapshot) if t.distance <= needed]
        if not targets:
            continue
        _, camera = draw(renderer, frame, kind)
        pointed = renderer.pointers.pointed
        for target in targets:
            if kind == "first-person":
                point = camera.to_screen(target.x, target.y, TARGET_HEIGHT)
            else:
                point = camera.to_screen(target.x, target.y)
            assert visible(point, SIZE, keep_clear) or target in pointed, (tick.t, target)
            checked.add(target.kind)
    assert checked == {"signal", "stop"}
    # turned away from it, the light is pointed at from the screen's edge
    tick = next(
        t
        for t in recorded.ticks
        if t.snapshot.next_signal is not None and t.snapshot.next_signal.distance < 60
    )
    state = replace(tick.state, heading=tick.state.heading + math.pi)
    draw(renderer, ViewFrame(tick.t, state, tick.snapshot), kind, zoom=16.0)
    if kind != "map":
        assert [t.kind for t in renderer.pointers.pointed] == ["signal"]
