"""Screenshot tests of the drawing core on offscreen Surfaces: the car is where it is, traffic
is oriented, lamps take their link's colour, the banner takes its severity's colour and fades,
and the road tiles are drawn once per zoom level."""

from __future__ import annotations

import math
from dataclasses import replace

import pygame
import pytest

from citydrive.physics.types import VehicleState
from citydrive.viewer import palette
from citydrive.viewer.frame import ViewFrame
from citydrive.viewer.hud_layout import hud_layout
from citydrive.viewer.hud_state import BANNER_FADE, BANNER_TIME, BannerTracker
from citydrive.viewer.scene import SceneRenderer
from citydrive.viewer.signals import lamp_colour
from citydrive.viewer.vehicles import body_colour
from citydrive.world.snapshot import NearbyVehicle

SIZE = (800, 600)


@pytest.fixture(scope="module")
def renderer(recorded):
    return SceneRenderer.for_lesson(recorded.info)


def pixel(surface: pygame.Surface, x: float, y: float) -> tuple[int, int, int]:
    return tuple(surface.get_at((round(x), round(y))))[:3]


def draw(renderer: SceneRenderer, frame: ViewFrame, zoom: float = 6.0):
    surface = pygame.Surface(SIZE)
    camera = renderer.camera(SIZE, zoom)
    renderer.draw(surface, frame, camera)
    return surface, camera


def tick_frame(tick) -> ViewFrame:
    return ViewFrame(tick.t, tick.state, tick.snapshot, tick.controls)


def test_the_ego_is_drawn_where_it_is(renderer, recorded):
    tick = recorded.ticks[300]
    surface, camera = draw(renderer, tick_frame(tick))
    x, y = camera.to_screen(tick.state.x, tick.state.y)
    assert pixel(surface, x, y) == palette.EGO_BODY
    # its rear half is body too, a car length ahead of it is not the car any more
    length = recorded.info.car.length
    c, s = math.cos(tick.state.heading), math.sin(tick.state.heading)
    behind = camera.to_screen(tick.state.x - 0.3 * length * c, tick.state.y - 0.3 * length * s)
    ahead = camera.to_screen(tick.state.x + 1.2 * length * c, tick.state.y + 1.2 * length * s)
    assert pixel(surface, *behind) == palette.EGO_BODY
    assert pixel(surface, *ahead) != palette.EGO_BODY


def test_traffic_is_drawn_as_oriented_rectangles(renderer, recorded):
    tick = recorded.ticks[300]
    ego = tick.state
    heading = 0.7
    other = NearbyVehicle("bg-test", ego.x + 20.0, ego.y + 10.0, heading, 8.0, 12.0, 2.5, 0)
    frame = replace(tick_frame(tick), snapshot=replace(tick.snapshot, nearby=(other,)))
    surface, camera = draw(renderer, frame, zoom=8.0)
    colour = body_colour(other.id)
    c, s = math.cos(heading), math.sin(heading)
    along_rear = camera.to_screen(other.x - 4.0 * c, other.y - 4.0 * s)
    across_inside = camera.to_screen(other.x - 1.0 * s, other.y + 1.0 * c)
    across_outside = camera.to_screen(other.x - 3.0 * s, other.y + 3.0 * c)
    assert pixel(surface, *camera.to_screen(other.x, other.y)) == colour
    assert pixel(surface, *along_rear) == colour  # 12 m long along its heading
    assert pixel(surface, *across_inside) == colour
    assert pixel(surface, *across_outside) != colour  # only 2.5 m wide


def test_signal_lamps_take_the_colour_of_their_links_state(renderer, geometry):
    heads = [h for h in renderer.signals.heads if h.tls_id == "J11"]
    assert heads
    for head in heads:  # each lamp stands at the stop line of its incoming lane
        stop = geometry.stop_line(head.from_lane)
        assert math.dist(stop, (head.x, head.y)) < geometry.lane_width(head.from_lane)
    links = max(h.link_index for h in heads) + 1
    head = heads[0]
    jx, jy = geometry.junction_position("J11")
    ego = VehicleState(x=jx + 30.0, y=jy)  # every lamp of J11 on screen, clear of the HUD
    base = ViewFrame(0.0, ego, replace_signals(renderer, geometry, {}))
    for states, colour in (("r" * links, "red"), ("G" * links, "green"), ("y" * links, "amber")):
        frame = replace(base, snapshot=replace(base.snapshot, signals={"J11": states}))
        surface, camera = draw(renderer, frame)
        for h in heads:
            assert pixel(surface, *camera.to_screen(h.x, h.y)) == palette.SIGNAL_COLOURS[colour]
    # one link green, the rest red: only that link's lamp is green
    mixed = "".join("G" if k == head.link_index else "r" for k in range(links))
    surface, camera = draw(
        renderer, replace(base, snapshot=replace_signals(renderer, geometry, {"J11": mixed}))
    )
    for h in heads:
        wanted = "green" if h.link_index == head.link_index else "red"
        assert pixel(surface, *camera.to_screen(h.x, h.y)) == palette.SIGNAL_COLOURS[wanted]


def replace_signals(renderer, geometry, signals):
    """A hand-built snapshot off the road with these signal states."""
    from citydrive.world.snapshot import WorldSnapshot

    return WorldSnapshot(
        t=0.0,
        ego=VehicleState(),
        lane_id=None,
        edge_id=None,
        in_junction=False,
        lane_pos=None,
        lateral_offset=None,
        heading_error=None,
        lane_width=None,
        speed_limit=None,
        next_stop=None,
        next_signal=None,
        junction_entry=None,
        junction_exit=None,
        leader=None,
        nearby=(),
        collisions=(),
        signals=signals,
    )


def test_blinking_signal_off_alternates():
    assert lamp_colour("o", 0.1) == palette.SIGNAL_COLOURS["amber"]
    assert lamp_colour("o", 0.6) == palette.SIGNAL_COLOURS["off"]
    assert lamp_colour(None, 0.0) == palette.SIGNAL_COLOURS["unknown"]


def test_the_banner_shows_after_a_violation_in_its_severity_colour_then_fades(renderer, recorded):
    tick = next(t for t in recorded.ticks if t.violations)
    assert tick.warnings, "a violation decided this tick warns at once"
    tracker = BannerTracker()
    tracker.update(tick.t, tick.warnings)
    severity = tick.warnings[0].severity
    corner = hud_layout(SIZE, "map").banner.move(4, 4).topleft

    def shown(at: float):
        frame = replace(tick_frame(tick), t=at, banner=tracker.banner(at))
        surface, _ = draw(renderer, frame)
        return pixel(surface, *corner)

    assert shown(tick.t) == palette.SEVERITY_COLOURS[severity]
    fading = shown(tick.t + BANNER_TIME - BANNER_FADE / 2)
    assert fading != palette.SEVERITY_COLOURS[severity]
    gone = shown(tick.t + BANNER_TIME + 0.1)
    assert gone != fading and gone != palette.SEVERITY_COLOURS[severity]


def test_roads_are_drawn_from_lane_shapes_and_widths(renderer, geometry):
    lane = geometry.lane("J14_J11_0")
    x, y, heading = geometry.lane_pose(lane.id, lane.length / 2)
    ego = VehicleState(x=x - 30.0 * math.cos(heading), y=y - 30.0 * math.sin(heading))
    surface, camera = draw(renderer, ViewFrame(0.0, ego))
    assert pixel(surface, *camera.to_screen(x, y)) == palette.ROAD_COLOURS["asphalt"]
    nx, ny = -math.sin(heading), math.cos(heading)
    beside = camera.to_screen(x - nx * (lane.width / 2 + 3.0), y - ny * (lane.width / 2 + 3.0))
    assert pixel(surface, *beside) == palette.BACKGROUND  # right of the road: grass


def test_road_tiles_are_rendered_once_per_zoom_level(recorded):
    renderer = SceneRenderer.for_lesson(recorded.info)
    frame = tick_frame(recorded.ticks[200])
    draw(renderer, frame)
    first = renderer.roads.tiles_rendered
    assert first > 0
    draw(renderer, frame)
    assert renderer.roads.tiles_rendered == first  # the second frame only blits
    draw(renderer, frame, zoom=12.0)
    assert renderer.roads.tiles_rendered > first
