"""SumoProcess (the SUMO command line, start and close) and reproducible background traffic."""

from __future__ import annotations

from pathlib import Path

import pytest

from citydrive.city import SumoProcess, TrafficSpec, traffic_file
from citydrive.city._libsumo import libsumo
from citydrive.city.city import bare_run
from citydrive.world import CityError

REPO_ROOT = Path(__file__).resolve().parents[2]
NET_FILE = REPO_ROOT / "networks" / "artificial-city" / "artificial-city.net.xml"


@pytest.fixture(autouse=True)
def no_simulation_left_running():
    yield
    if libsumo.isLoaded():
        libsumo.close()
        pytest.fail("a test left a SUMO simulation running")


def option(command: list[str], name: str) -> str:
    return command[command.index(name) + 1]


def test_command_line_has_the_lesson_options():
    process = SumoProcess(NET_FILE, seed=42, route_files=["a.rou.xml", "b.rou.xml"])
    command = process.command_line()
    assert Path(command[0]).name == "sumo" and Path(command[0]).is_file()
    assert option(command, "--net-file") == str(NET_FILE)
    assert option(command, "--step-length") == "0.1"
    assert option(command, "--seed") == "42"
    assert option(command, "--collision.action") == "warn"
    assert option(command, "--collision.check-junctions") == "true"
    assert option(command, "--collision.mingap-factor") == "0"
    assert option(command, "--time-to-teleport") == "-1"
    assert option(command, "--no-step-log") == "true"
    assert option(command, "--no-warnings") == "true"
    assert option(command, "--route-files") == "a.rou.xml,b.rou.xml"


def test_extra_arguments_replace_the_default_of_the_same_option():
    process = SumoProcess(NET_FILE, seed=1, extra_args=["--time-to-teleport", "300"])
    command = process.command_line()
    assert command.count("--time-to-teleport") == 1
    assert option(command, "--time-to-teleport") == "300"


def test_start_close_twice_in_one_process():
    for _ in range(2):
        with SumoProcess(NET_FILE, seed=1) as process:
            assert process.running and libsumo.isLoaded()
            process.step()
            assert libsumo.simulation.getTime() == pytest.approx(0.1)
            assert process.error_log_path is not None
        assert not process.running and not libsumo.isLoaded()
        process.close()  # closing again is harmless


def test_a_second_simulation_in_the_same_process_is_refused():
    with (
        SumoProcess(NET_FILE, seed=1),
        pytest.raises(CityError, match="one simulation per process"),
    ):
        SumoProcess(NET_FILE, seed=2).start()


def test_start_errors_become_city_errors(tmp_path):
    with pytest.raises(CityError, match="network file not found"):
        SumoProcess(tmp_path / "missing.net.xml", seed=1).start()
    with pytest.raises(CityError, match="--no-such-option") as error:
        SumoProcess(NET_FILE, seed=1, extra_args=["--no-such-option", "1"]).start()
    assert "starting SUMO" in str(error.value)
    assert not libsumo.isLoaded()


def test_libsumo_errors_are_wrapped_with_what_the_city_was_doing():
    with SumoProcess(NET_FILE, seed=1) as process:
        with pytest.raises(CityError, match="reading a speed: Vehicle 'nobody' is not known"):
            process.call("reading a speed", libsumo.vehicle.getSpeed, "nobody")
        libsumo.close()  # pulled from under the process
        with pytest.raises(CityError, match="no longer running"):
            process.step()


def test_traffic_is_reproducible_and_cached(tmp_path):
    spec = TrafficSpec(seed=3, vehicles_per_hour=1800, end=120)
    first = traffic_file(NET_FILE, spec, tmp_path / "one")
    second = traffic_file(NET_FILE, spec, tmp_path / "two")
    assert first is not None and second is not None
    assert first.read_bytes() == second.read_bytes()
    assert "generated on" not in first.read_text(encoding="utf-8")
    assert traffic_file(NET_FILE, spec, tmp_path / "one") == first  # cache hit
    text = first.read_text(encoding="utf-8")
    assert text.count("<trip ") == pytest.approx(120 * 1800 / 3600, abs=8)
    assert 'id="bg0"' in text and 'depart="2.00"' in text  # period 3600/1800 = 2 s
    other = traffic_file(NET_FILE, TrafficSpec(seed=4, vehicles_per_hour=1800, end=120), tmp_path)
    assert other is not None and other.read_bytes() != first.read_bytes()


def test_no_traffic_for_zero_density_and_bad_densities_refused(tmp_path):
    assert traffic_file(NET_FILE, TrafficSpec(seed=1, vehicles_per_hour=0), tmp_path) is None
    with pytest.raises(CityError, match=">= 0"):
        TrafficSpec(seed=1, vehicles_per_hour=-5)
    assert TrafficSpec(seed=1, vehicles_per_hour=7200).period == pytest.approx(0.5)
    spec = TrafficSpec(seed=1, vehicles_per_hour=600, fringe_factor=5)
    assert "--fringe-factor" in spec.random_trips_options()


def test_bare_run_steps_sumo_with_traffic_and_no_ego(tmp_path):
    result = bare_run(NET_FILE, seed=1, traffic_vph=3600, seconds=20.0, cache_dir=tmp_path)
    assert result.steps == 200
    assert result.mean_vehicles > 3
    assert 0 < result.median_step <= result.wall_time
    assert not libsumo.isLoaded()
