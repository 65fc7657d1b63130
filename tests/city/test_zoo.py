"""The network zoo: small networks build with the wheel's tools, load, give a 3 km route and
hold what their recipe promises; a built network is reused, and a failing tool says why."""

from __future__ import annotations

import re
import xml.etree.ElementTree as ET

import pytest

from citydrive.city.zoo import ZOO, Tool, ZooBuildError, ZooNetwork, build_network, build_zoo
from citydrive.world import CityError, RoadGeometry

CHECKED = ("grid-turnarounds", "roundabouts", "sidewalks-bikelanes", "short-edge-clusters")


@pytest.fixture(scope="module")
def zoo(tmp_path_factory):
    return build_zoo(tmp_path_factory.mktemp("zoo"), CHECKED)


def root(path):
    return ET.parse(path).getroot()


def test_the_networks_load_and_give_a_three_km_route(zoo):
    assert list(zoo) == list(CHECKED)
    for name, path in zoo.items():
        geometry = RoadGeometry.load(path)
        assert geometry.route_length(geometry.route_of_length(3000.0, 1)) >= 3000.0, name
        net = root(path)
        assert len([e for e in net.iter("edge") if e.get("function") is None]) < 400, name


def test_grid_turnarounds_keeps_u_turns(zoo):
    u_turns = [
        c
        for c in root(zoo["grid-turnarounds"]).iter("connection")
        if c.get("dir") == "t" and not c.get("from").startswith(":")
    ]
    assert len(u_turns) > 20


def test_roundabouts_are_real_roundabouts(zoo):
    net = root(zoo["roundabouts"])
    rings = net.findall("roundabout")
    assert len(rings) == 3
    assert all(len(ring.get("nodes").split()) == 8 for ring in rings)


def test_sidewalks_and_bike_lanes_beside_the_car_lanes(zoo):
    for edge in root(zoo["sidewalks-bikelanes"]).iter("edge"):
        if edge.get("function") is None:
            allowed = [lane.get("allow") for lane in edge.iter("lane")]
            assert allowed[:2] == ["pedestrian", "bicycle"], edge.get("id")
            assert len(allowed) == 3  # and a lane for cars


def test_short_edges_and_cluster_junctions(zoo):
    net = root(zoo["short-edge-clusters"])
    clusters = [j for j in net.iter("junction") if j.get("id").startswith("cluster")]
    assert len(clusters) >= 4
    internal = [e for e in net.iter("edge") if e.get("function") == "internal"]
    assert max(float(e.find("lane").get("length")) for e in internal) > 20.0
    roads = [e for e in net.iter("edge") if e.get("function") is None]
    assert any(float(e.find("lane").get("length")) < 25.0 for e in roads)


def test_a_built_network_is_reused(zoo):
    path = zoo["grid-turnarounds"]
    stamp = path.stat().st_mtime_ns
    again = build_network(next(r for r in ZOO if r.name == "grid-turnarounds"), path.parent)
    assert again == path and path.stat().st_mtime_ns == stamp


def test_a_failing_tool_names_its_command(tmp_path):
    broken = ZooNetwork("broken", "no junctions", (Tool("netgenerate --grid --grid.number 0"),))
    with pytest.raises(
        ZooBuildError, match=re.escape("netgenerate --grid --grid.number 0 --seed 1")
    ):
        build_network(broken, tmp_path)
    with pytest.raises(CityError, match="no zoo network"):
        build_zoo(tmp_path, ["no-such-network"])
