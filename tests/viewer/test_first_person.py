"""The first-person camera with real pygame on the artificial city: the projection and its
near-plane clipping, and pixels where the geometry says: the road, its kerb and the grass,
a stop line, another vehicle as a solid body with its lamps (brake lights, indicators,
hazards), traffic lights lit by their link's state, a stop sign at the roadside, the sky
above the horizon, the rear-view mirror, the route's path on the road; vehicles and signs
drawn far to near; the driver's eye height and field of view from the car."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pygame
import pytest

from citydrive.physics.types import VehicleState
from citydrive.viewer import palette
from citydrive.viewer.first_person_camera import NEAR, FirstPersonCamera, clip_near
from citydrive.viewer.frame import ViewFrame
from citydrive.viewer.hud_layout import hud_layout
from citydrive.viewer.junction_signs import junction_signs
from citydrive.viewer.perspective_bodies import FACE_INKS, colour_index
from citydrive.viewer.perspective_roadside import LAMP_HEIGHTS, SIGN_HEIGHT
from citydrive.viewer.scene import SceneRenderer
from citydrive.viewer.sign_icons import RED
from citydrive.world.snapshot import NearbyVehicle

SIZE = (1280, 720)


@pytest.fixture(scope="module")
def renderer(recorded):
    return SceneRenderer.for_lesson(recorded.info)


def pixel(surface, point):
    return tuple(surface.get_at((round(point[0]), round(point[1]))))[:3]


def seat(geometry, lane: str, at: float) -> VehicleState:
    x, y, heading = geometry.lane_pose(lane, at)
    return VehicleState(x=x, y=y, heading=heading)


def draw(renderer, frame):
    surface = pygame.Surface(SIZE)
    camera = renderer.camera(SIZE, kind="first-person")
    renderer.draw(surface, frame, camera)
    return surface, camera


def snapshot_of(recorded, nearby=(), signals=None):
    snapshot = recorded.ticks[0].snapshot
    return replace(
        snapshot,
        nearby=tuple(nearby),
        signals=snapshot.signals if signals is None else signals,
        next_signal=None,
        next_stop=None,
    )


def test_the_projection_puts_the_horizon_and_the_ground_where_a_pinhole_would():
    camera = FirstPersonCamera(SIZE, eye_height=1.2, field_of_view=math.radians(90))
    camera.place(0.0, 0.0, 0.0)  # heading east
    x, y = camera.eye
    far = camera.to_screen(x + 1000.0, y, 1.2)
    assert far == pytest.approx((640.0, camera.horizon_y))
    ground = camera.to_screen(x + 10.0, y - 2.0, 0.0)  # 10 m ahead, 2 m to the right
    assert ground == pytest.approx((640.0 + 640.0 * 2.0 / 10.0, camera.horizon_y + 640.0 * 0.12))
    assert camera.to_screen(x - 5.0, y, 0.0) is None  # behind the eye


def test_clipping_keeps_the_part_of_a_polygon_in_front_of_the_near_plane():
    right = np.array([-1.0, 1.0, 1.0, -1.0])
    up = np.zeros(4)
    forward = np.array([-2.0, -2.0, 4.0, 4.0])
    kept = clip_near(right, up, forward)
    assert len(kept) == 4 and kept[:, 2].min() == pytest.approx(NEAR)
    assert not len(clip_near(right, up, -forward - 5.0))


def test_the_road_its_kerb_the_grass_and_a_stop_line_are_where_the_geometry_says(
    renderer, geometry, recorded
):
    lane = geometry.lane("J14_J11_0")  # ends at J11's traffic lights
    ego = seat(geometry, lane.id, lane.length - 30.0)
    surface, camera = draw(renderer, ViewFrame(0.0, ego, snapshot_of(recorded)))
    ahead = geometry.lane_pose(lane.id, lane.length - 15.0)
    nx, ny = math.sin(ahead.heading), -math.cos(ahead.heading)  # to the right
    assert pixel(surface, camera.to_screen(ahead.x, ahead.y)) == palette.ROAD_COLOURS["asphalt"]
    kerb = lane.width / 2 + 0.15
    kerb_point = camera.to_screen(ahead.x + kerb * nx, ahead.y + kerb * ny)
    assert pixel(surface, kerb_point) == palette.ROAD_COLOURS["kerb"]
    grass = camera.to_screen(ahead.x + 6.0 * nx, ahead.y + 6.0 * ny)
    assert pixel(surface, grass) == palette.BACKGROUND
    assert pixel(surface, (640, 20))[2] > pixel(surface, (640, 20))[0]  # sky above ...
    assert pixel(surface, (900, camera.horizon_y + 4)) == palette.BACKGROUND  # grass below
    # 14 m before the stop line (the line is 0.4 m deep: a few pixels from here)
    ego = seat(geometry, lane.id, lane.length - 14.0)
    surface, camera = draw(renderer, ViewFrame(0.0, ego, snapshot_of(recorded)))
    stop = geometry.lane_pose(lane.id, lane.length - 0.2)
    assert pixel(surface, camera.to_screen(stop.x, stop.y)) == palette.ROAD_COLOURS["stop_line"]


def test_another_vehicle_is_a_solid_body_with_its_lamps(renderer, geometry, recorded):
    lane = "J14_J11_0"
    ego = seat(geometry, lane, 100.0)
    x, y, heading = geometry.lane_pose(lane, 118.0)
    ahead = NearbyVehicle("bg-ahead", x, y, heading, 5.0, 4.5, 1.8, 8 | 2)  # brakes, left
    frame = ViewFrame(0.1, ego, snapshot_of(recorded, [ahead]))  # indicators lit at 0.1 s
    surface, camera = draw(renderer, frame)
    c, s = math.cos(heading), math.sin(heading)
    rear = (x - 2.26 * c, y - 2.26 * s)
    ink = FACE_INKS[colour_index(ahead.id) * 10]  # the body's rear face
    assert pixel(surface, camera.to_screen(*rear, 0.4)) == ink
    lamp_left = (rear[0] - 0.37 * 1.8 * s, rear[1] + 0.37 * 1.8 * c)
    lamp_right = (rear[0] + 0.37 * 1.8 * s, rear[1] - 0.37 * 1.8 * c)
    assert pixel(surface, camera.to_screen(*lamp_left, 0.7)) == palette.BRAKE_LIGHT
    assert pixel(surface, camera.to_screen(*lamp_right, 0.7)) == palette.BRAKE_LIGHT
    blinker = (rear[0] - 0.43 * 1.8 * s, rear[1] + 0.43 * 1.8 * c)
    assert pixel(surface, camera.to_screen(*blinker, 0.5)) == palette.INDICATOR_LIGHT
    hazards = replace(ahead, signals=4)  # both indicators blink together
    surface, camera = draw(renderer, replace(frame, snapshot=snapshot_of(recorded, [hazards])))
    other_blinker = (rear[0] + 0.43 * 1.8 * s, rear[1] - 0.43 * 1.8 * c)
    for side in (blinker, other_blinker):
        assert pixel(surface, camera.to_screen(*side, 0.5)) == palette.INDICATOR_LIGHT
    calm = replace(ahead, signals=0)
    surface, camera = draw(renderer, replace(frame, snapshot=snapshot_of(recorded, [calm])))
    assert pixel(surface, camera.to_screen(*lamp_left, 0.7)) == palette.TAIL_LIGHT
    assert pixel(surface, camera.to_screen(*blinker, 0.5)) != palette.INDICATOR_LIGHT
    # the cabin stands on the body: glass above the body's top
    assert pixel(surface, camera.to_screen(x - 1.3 * c, y - 1.3 * s, 1.2)) == (
        palette.VEHICLE_WINDSCREEN
    )


def test_a_vehicle_beside_the_driver_is_clipped_at_the_near_plane(renderer, geometry, recorded):
    ego = seat(geometry, "J14_J11_0", 100.0)
    c, s = math.cos(ego.heading), math.sin(ego.heading)
    # a truck in the lane to the right, from behind the eye to 6 m ahead of the car
    bx, by = ego.x + 2.0 * c + 2.6 * s, ego.y + 2.0 * s - 2.6 * c
    beside = NearbyVehicle("bg-beside", bx, by, ego.heading, 5.0, 8.0, 1.8, 0)
    surface, camera = draw(renderer, ViewFrame(0.0, ego, snapshot_of(recorded, [beside])))
    assert camera.to_screen(bx - 3.9 * c, by - 3.9 * s) is None  # its rear is behind the eye
    left_side = FACE_INKS[colour_index(beside.id) * 10 + 3]  # the side that faces the eye
    column = {pixel(surface, (1250, y)) for y in range(250, 450, 10)}
    assert left_side in column


def test_traffic_lights_are_lit_by_their_links_state(renderer, geometry, recorded):
    lane = geometry.lane("J14_J11_0")
    head = next(h for h in renderer.signals.heads if h.from_lane == lane.id)
    links = max(h.link_index for h in renderer.signals.heads if h.tls_id == head.tls_id) + 1
    ego = seat(geometry, lane.id, lane.length - 40.0)
    for state, lit in (("r", "red"), ("G", "green"), ("y", "amber")):
        signals = {head.tls_id: state * links}
        surface, camera = draw(renderer, ViewFrame(0.0, ego, snapshot_of(recorded, (), signals)))
        for name, height in LAMP_HEIGHTS.items():
            colour = pixel(surface, camera.to_screen(head.x, head.y, height))
            if name == lit:
                assert colour == palette.SIGNAL_COLOURS[lit], (state, name)
            else:
                assert colour != palette.SIGNAL_COLOURS[name], (state, name)


def test_a_stop_sign_stands_at_the_roadside(renderer, geometry, recorded):
    sign = next(s for s in junction_signs(geometry) if s.kind == "stop")
    lane = geometry.start_lane(sign.edge_id)
    ego = seat(geometry, lane, geometry.lane(lane).length - 22.0)
    surface, camera = draw(renderer, ViewFrame(0.0, ego, snapshot_of(recorded)))
    x, y = camera.to_screen(sign.x, sign.y, SIGN_HEIGHT)
    assert pixel(surface, (x, y + 3)) == RED
    assert pixel(surface, camera.to_screen(sign.x, sign.y, 1.0)) == palette.POST


def test_the_mirror_shows_the_vehicle_behind(renderer, geometry, recorded):
    lane = "J14_J11_0"
    ego = seat(geometry, lane, 100.0)
    x, y, heading = geometry.lane_pose(lane, 88.0)
    behind = NearbyVehicle("bg-behind", x, y, heading, 5.0, 4.5, 1.8, 0)
    mirror = hud_layout(SIZE, "first-person").mirror
    empty, _ = draw(renderer, ViewFrame(0.0, ego, snapshot_of(recorded)))
    surface, _ = draw(renderer, ViewFrame(0.0, ego, snapshot_of(recorded, [behind])))
    front = FACE_INKS[colour_index(behind.id) * 10 + 1]
    seen = {
        pixel(surface, (mx, my))
        for mx in range(mirror.left, mirror.right, 2)
        for my in range(mirror.top, mirror.bottom, 2)
    }
    assert front in seen
    assert front not in {
        pixel(empty, (mx, my))
        for mx in range(mirror.left, mirror.right, 2)
        for my in range(mirror.top, mirror.bottom, 2)
    }


@pytest.mark.parametrize("near_first", [True, False])
def test_a_nearer_vehicle_is_drawn_over_a_farther_one(renderer, geometry, recorded, near_first):
    """Far to near, whatever order the snapshot lists them in: a car 15 m ahead covers the
    lorry 30 m ahead in the same lane, whose rear still shows above the car's roof."""
    lane = "J14_J11_0"
    ego = seat(geometry, lane, 100.0)
    near = NearbyVehicle("bg-near", *geometry.lane_pose(lane, 115.0), 5.0, 4.5, 1.8, 0)
    far = NearbyVehicle("bg-lorry", *geometry.lane_pose(lane, 130.0), 5.0, 12.0, 2.5, 0)
    assert colour_index(near.id) != colour_index(far.id)
    cars = [near, far] if near_first else [far, near]
    surface, camera = draw(renderer, ViewFrame(0.0, ego, snapshot_of(recorded, cars)))
    c, s = math.cos(near.heading), math.sin(near.heading)
    near_rear = (near.x - 2.26 * c, near.y - 2.26 * s)
    far_rear = (far.x - 6.01 * c, far.y - 6.01 * s)
    near_ink, far_ink = (FACE_INKS[colour_index(v.id) * 10] for v in (near, far))
    # the top of the car's rear, just under its body's top: where the lorry's rear is too
    assert pixel(surface, camera.to_screen(*near_rear, 0.85)) == near_ink
    assert pixel(surface, camera.to_screen(*far_rear, 2.6)) == far_ink


def test_a_vehicle_in_front_of_a_sign_hides_it_and_one_behind_it_does_not(
    renderer, geometry, recorded, monkeypatch
):
    sign = next(s for s in junction_signs(geometry) if s.kind == "stop")
    lane = geometry.start_lane(sign.edge_id)
    ego = seat(geometry, lane, geometry.lane(lane).length - 30.0)
    empty, camera = draw(renderer, ViewFrame(0.0, ego, snapshot_of(recorded)))
    face = camera.to_screen(sign.x, sign.y, SIGN_HEIGHT)
    face = (face[0], face[1] + 3)
    assert pixel(empty, face) == RED
    ex, ey = camera.eye

    def lorry_at(share):
        """A lorry on the line from the eye to the sign, `share` of the way there."""
        x, y = ex + share * (sign.x - ex), ey + share * (sign.y - ey)
        lorry = NearbyVehicle("bg-lorry", x, y, ego.heading, 0.0, 8.0, 2.5, 0)
        surface, _ = draw(renderer, ViewFrame(0.0, ego, snapshot_of(recorded, [lorry])))
        return pixel(surface, face)

    inks = {FACE_INKS[colour_index("bg-lorry") * 10 + k] for k in range(5)}
    assert lorry_at(0.5) in inks  # half way: it hides the sign
    assert lorry_at(1.6) == RED  # beyond the sign: the sign stands in front of it ...
    monkeypatch.setattr(renderer.perspective, "signs", [])
    assert lorry_at(1.6) in inks  # ... though it covers that spot


def test_the_route_is_a_path_on_the_road_ahead(renderer, recorded):
    path = renderer.route_path
    along = 100.0
    x, y, heading = path.pose_at(along)
    frame = ViewFrame(0.0, VehicleState(x=x, y=y, heading=heading), snapshot_of(recorded))
    surface, camera = draw(renderer, replace(frame, along=along))
    ahead = path.pose_at(along + 20.0)
    assert pixel(surface, camera.to_screen(ahead.x, ahead.y)) == palette.ROUTE_ON_ROAD
    surface, camera = draw(renderer, frame)  # no route position: no path
    assert pixel(surface, camera.to_screen(ahead.x, ahead.y)) != palette.ROUTE_ON_ROAD


def test_the_eye_height_and_field_of_view_come_from_the_car(recorded):
    car = replace(recorded.info.car, eye_height=1.9, field_of_view=math.radians(90.0))
    renderer = SceneRenderer.for_lesson(replace(recorded.info, car=car))
    camera = renderer.camera(SIZE, kind="first-person")
    assert camera.eye_height == 1.9 and camera.field_of_view == pytest.approx(math.pi / 2)
    default = SceneRenderer.for_lesson(recorded.info).camera(SIZE, kind="first-person")
    assert default.eye_height == recorded.info.car.eye_height
