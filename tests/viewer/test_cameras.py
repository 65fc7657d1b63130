"""The cameras on offscreen Surfaces with real pygame: the chase camera turns the map with
the car, puts it in the lower third and looks further ahead the faster it goes; roads,
traffic and signal colours land where the geometry says; the HUD keeps the road ahead
clear."""

from __future__ import annotations

from dataclasses import replace

import pygame
import pytest

from citydrive.physics.types import VehicleState
from citydrive.viewer import palette
from citydrive.viewer.chase_camera import LOOK_AHEAD_TIME, ChaseCamera
from citydrive.viewer.frame import ViewFrame
from citydrive.viewer.hud_layout import car_anchor, hud_layout
from citydrive.viewer.next_turn import NextTurn
from citydrive.viewer.scene import SceneRenderer
from citydrive.viewer.vehicles import body_colour
from citydrive.world.snapshot import NearbyVehicle

SIZE = (1280, 720)


@pytest.fixture(scope="module")
def renderer(recorded):
    return SceneRenderer.for_lesson(recorded.info)


def pixel(surface: pygame.Surface, point) -> tuple[int, int, int]:
    return tuple(surface.get_at((round(point[0]), round(point[1]))))[:3]


def on_lane(geometry, lane: str, at: float, speed: float = 0.0) -> VehicleState:
    x, y, heading = geometry.lane_pose(lane, at)
    return VehicleState(x=x, y=y, heading=heading, speed=speed)


def draw(renderer, frame, kind: str, camera=None):
    surface = pygame.Surface(SIZE)
    camera = camera or renderer.camera(SIZE, kind=kind)
    renderer.draw(surface, frame, camera)
    return surface, camera


def test_the_chase_camera_turns_with_the_car_and_puts_it_in_the_lower_third(renderer, geometry):
    lane = "J14_J11_0"
    ego = on_lane(geometry, lane, 100.0)
    surface, camera = draw(renderer, ViewFrame(0.0, ego), "chase")
    anchor = car_anchor(SIZE)
    assert anchor[1] > SIZE[1] * 2 / 3
    assert camera.to_screen(ego.x, ego.y) == pytest.approx(anchor)
    assert pixel(surface, anchor) == palette.EGO_BODY
    # the lane 25 m ahead is straight up the screen, on asphalt
    ahead = geometry.lane_pose(lane, 125.0)
    sx, sy = camera.to_screen(ahead.x, ahead.y)
    assert sx == pytest.approx(anchor[0], abs=2) and sy < anchor[1] - 100
    assert pixel(surface, (sx, sy)) == palette.ROAD_COLOURS["asphalt"]
    # grass well to the right of the road
    assert pixel(surface, (anchor[0] + 12 * camera.zoom, sy)) == palette.BACKGROUND


def test_the_chase_camera_looks_further_ahead_the_faster_the_car_goes(geometry):
    camera = ChaseCamera(SIZE)
    ego = on_lane(geometry, "J14_J11_0", 100.0)
    anchor_y = car_anchor(SIZE)[1]
    for k, speed_kmh in enumerate((0.0, 30.0, 50.0, 80.0)):
        speed = speed_kmh / 3.6
        camera.follow_frame(ViewFrame(10.0 * k, replace(ego, speed=speed)))  # afresh
        seen_ahead = anchor_y / camera.zoom
        assert seen_ahead >= min(LOOK_AHEAD_TIME * speed, 250.0) - 1e-6
    assert anchor_y / camera.zoom >= 4.0 * 50 / 3.6  # 50 km/h: over 4 s of road in view


def test_the_chase_camera_turns_smoothly_between_ticks():
    camera = ChaseCamera(SIZE)
    camera.follow_frame(ViewFrame(0.0, VehicleState(heading=0.0, speed=10.0)))
    headings = []
    for k in range(1, 61):  # the car swings by 0.5 rad at once; the camera follows in steps
        camera.follow_frame(ViewFrame(k / 60, VehicleState(heading=0.5, speed=10.0)))
        headings.append(camera.heading)
    steps = [b - a for a, b in zip([0.0, *headings], headings, strict=False)]
    assert all(0.0 < step < 0.05 for step in steps)
    assert headings[-1] == pytest.approx(0.5, abs=0.05)


def test_the_chase_camera_draws_traffic_and_signal_colours_where_they_are(renderer, geometry):
    heads = [h for h in renderer.signals.heads if h.tls_id == "J11"]
    head = next(h for h in heads if h.from_lane == "J14_J11_0")
    lane = geometry.lane(head.from_lane)
    ego = on_lane(geometry, lane.id, lane.length - 40.0)
    links = max(h.link_index for h in heads) + 1
    other = NearbyVehicle(
        "bg-chase", *geometry.lane_pose(lane.id, lane.length - 20.0), 0.0, 4.5, 1.8, 0
    )
    from test_render import replace_signals

    snapshot = replace(replace_signals(renderer, geometry, {"J11": "r" * links}), nearby=(other,))
    surface, camera = draw(renderer, ViewFrame(0.0, ego, snapshot), "chase")
    assert pixel(surface, camera.to_screen(other.x, other.y)) == body_colour(other.id)
    assert pixel(surface, camera.to_screen(head.x, head.y)) == palette.SIGNAL_COLOURS["red"]
    green = replace(snapshot, signals={"J11": "G" * links})
    surface, camera = draw(renderer, ViewFrame(0.0, ego, green), "chase", camera)
    assert pixel(surface, camera.to_screen(head.x, head.y)) == palette.SIGNAL_COLOURS["green"]


@pytest.mark.parametrize("size", [(1280, 720), (1920, 1080), (1024, 768), (800, 600)])
@pytest.mark.parametrize("kind", ["chase", "first-person"])
def test_the_hud_keeps_the_road_ahead_clear(size, kind):
    layout = hud_layout(size, kind)
    road = layout.road_ahead
    assert road.width >= size[0] // 2 and road.height >= 0.45 * size[1]
    for box in layout.boxes():
        assert not box.colliderect(road), box
        assert pygame.Rect((0, 0), size).contains(box), box


@pytest.mark.parametrize("kind", ["chase", "first-person"])
def test_the_hud_draws_nothing_over_the_road_ahead(renderer, recorded, monkeypatch, kind):
    # a frame with every part of the HUD showing: banner, messages, next turn, limit
    from citydrive.viewer.hud_state import Banner

    tick = recorded.ticks[300]
    frame = ViewFrame(
        tick.t,
        tick.state,
        tick.snapshot,
        tick.controls,
        banner=Banner("Red light ahead: slow down.", "advice", "advice_red_ahead", 1.0),
        messages=(("Check your mirrors", 1.0), ("Indicate left at the next junction", 1.0)),
        next_turn=NextTurn("left", 120.0, "J6_J5", "School Street"),
        title="Signals and stops",
        speed_limit=13.89,
        street="Market Street South",
    )
    with_hud, camera = draw(renderer, frame, kind)
    monkeypatch.setattr(renderer.hud, "draw", lambda *args: None)
    without, _ = draw(renderer, frame, kind, camera)
    layout = hud_layout(SIZE, kind)
    assert with_hud.get_at(layout.panel.center) != without.get_at(layout.panel.center)
    road = layout.road_ahead
    changed = [
        (x, y)
        for x in range(road.left, road.right, 4)
        for y in range(road.top, road.bottom, 4)
        if with_hud.get_at((x, y)) != without.get_at((x, y))
    ]
    assert not changed
