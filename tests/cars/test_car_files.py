"""The shipped car files: Table 1 as printed, a source for every added value, and clear
errors for every kind of bad file."""

from __future__ import annotations

import math
import shutil
from pathlib import Path

import pytest
import yaml

from citydrive.cars import CarFileError, car_names, cars_directory, load_car, load_cars
from citydrive.cars.loader import DRIVER_VIEW_DEFAULTS, SOURCED_FIELDS

# The paper's Table 1, row by row: gears 1-5, x_d, n, wheel [in], mass [kg], C_d, torque [Nm], rpm.
PAPER_TABLE_1 = {
    "megane": ([3.73, 2.0, 1.32, 0.97, 0.79], 3.87, 0.8, 14, 1075, 0.3, 137, 4000),
    "civic": ([3.46, 1.87, 1.24, 0.91, 0.76], 4.11, 0.8, 14, 1096, 0.3, 152, 4300),
    "focus": ([3.58, 1.93, 1.32, 0.95, 0.76], 3.82, 0.8, 14, 1140, 0.3, 145, 4000),
    "marea": ([3.91, 2.16, 1.48, 1.12, 0.89], 3.81, 0.8, 14, 1140, 0.3, 145, 4000),
    "astra": ([3.73, 2.14, 1.41, 1.12, 0.89], 3.74, 0.8, 15, 1062, 0.3, 150, 3600),
    "accent": ([3.61, 2.05, 1.37, 0.97, 0.78], 4.05, 0.75, 13, 946, 0.3, 136, 3000),
}


def test_the_six_cars_of_table_1_are_shipped():
    assert set(PAPER_TABLE_1) <= set(car_names())


@pytest.mark.parametrize("name", sorted(PAPER_TABLE_1))
def test_table_1_values_as_printed(name):
    car = load_car(name)
    gears, xd, n, wheel, mass, cd, torque, rpm = PAPER_TABLE_1[name]
    assert list(car.gear_ratios) == gears
    assert (car.differential_ratio, car.transmission_efficiency) == (xd, n)
    assert (car.wheel_size_in, car.mass, car.drag_coefficient) == (wheel, mass, cd)
    assert car.peak_torque == torque
    assert car.peak_torque_rpm == pytest.approx(rpm)


@pytest.mark.parametrize("name", car_names())
def test_every_added_value_names_its_source(name):
    document = yaml.safe_load((cars_directory() / f"{name}.yaml").read_text())
    car = load_car(name)
    sourced = [
        f"{section}.{key}"
        for section, block in document.items()
        if section not in ("model", "table1", "reference")
        for key in block
    ]
    assert len(sourced) == sum(len(fields) for fields in SOURCED_FIELDS.values())
    for key in sourced:
        assert car.sources[key].strip(), key


def test_civic_reference_times_are_the_magazine_values():
    civic = load_car("civic")
    assert civic.reference_times == {50: 3.4, 100: 10.3, 130: 17.4}
    assert "Table 2" in civic.sources["reference.times_s.0-100"]


def test_cars_without_a_published_time_say_so_with_null():
    megane = load_car("megane")
    assert megane.reference_times is None
    focus = load_car("focus")
    assert focus.reference_times == {50: None, 100: 11.2, 130: None}


def test_tyre_radius_comes_from_the_tyre_size():
    civic = load_car("civic")  # 185/65 R14
    assert civic.tyre_radius_unloaded == pytest.approx(14 * 0.0254 / 2 + 0.65 * 0.185)
    assert civic.paper_wheel_radius == pytest.approx(0.3556)


def test_adding_a_car_is_adding_a_file(tmp_path):
    shutil.copy(cars_directory() / "civic.yaml", tmp_path / "my-civic.yaml")
    assert car_names(tmp_path) == ["my-civic"]
    assert [c.name for c in load_cars(tmp_path)] == ["my-civic"]
    assert load_car(tmp_path / "my-civic.yaml").mass == 1096


def test_the_driver_view_is_read_with_defaults_when_absent(tmp_path):
    civic = load_car("civic")
    assert civic.eye_height == DRIVER_VIEW_DEFAULTS["eye_height_m"]
    assert civic.field_of_view == pytest.approx(math.radians(DRIVER_VIEW_DEFAULTS["fov_deg"]))
    view = {
        "eye_height_m": {"value": 1.5, "source": "a van's seat"},
        "fov_deg": {"value": 90, "source": "a wide screen"},
    }
    car = load_car(_write_modified(tmp_path, lambda d: d.update(driver_view=view)))
    assert car.eye_height == 1.5 and car.field_of_view == pytest.approx(math.pi / 2)
    assert car.sources["driver_view.fov_deg"] == "a wide screen"


def _write_modified(tmp_path: Path, change) -> Path:
    document = yaml.safe_load((cars_directory() / "civic.yaml").read_text())
    change(document)
    path = tmp_path / "bad.yaml"
    path.write_text(yaml.safe_dump(document))
    return path


BAD_FILES = [
    (
        "bad eye height",
        lambda d: d.update(driver_view={"eye_height_m": {"value": 12, "source": "x"}}),
        "driver_view.eye_height_m.value",
        "<= 4",
    ),
    (
        "field of view without source",
        lambda d: d.update(driver_view={"fov_deg": {"value": 70}}),
        "driver_view.fov_deg.source",
        "present",
    ),
    (
        "unknown driver view key",
        lambda d: d.update(driver_view={"seat_colour": {"value": 1, "source": "x"}}),
        "driver_view.seat_colour",
        "no such key",
    ),
    ("missing key", lambda d: d["table1"].pop("mass_kg"), "table1.mass_kg", "present"),
    (
        "unknown key",
        lambda d: d["body"].update(colour={"value": 1, "source": "x"}),
        "body.colour",
        "no such key",
    ),
    ("wrong type", lambda d: d["table1"].update(mass_kg="heavy"), "table1.mass_kg", "a number"),
    ("negative mass", lambda d: d["table1"].update(mass_kg=-1096), "table1.mass_kg", "> 300"),
    (
        "gears that rise",
        lambda d: d["table1"].update(gear_ratios=[3.46, 1.87, 1.95, 0.91, 0.76]),
        "table1.gear_ratios[2]",
        "fall from gear to gear",
    ),
    (
        "no source",
        lambda d: d["engine"]["idle_rpm"].pop("source"),
        "engine.idle_rpm.source",
        "present",
    ),
    (
        "empty source",
        lambda d: d["engine"]["idle_rpm"].update(source=" "),
        "engine.idle_rpm.source",
        "where the value comes from",
    ),
    (
        "bad tyre size",
        lambda d: d["tyres"]["size"].update(value="185-65-14"),
        "tyres.size.value",
        "185/65 R14",
    ),
    (
        "bad axle",
        lambda d: d["driveline"]["drive_axle"].update(value="middle"),
        "driveline.drive_axle.value",
        "'front'",
    ),
    (
        "idle above torque peak",
        lambda d: d["table1"].update(peak_torque_rpm=700),
        "engine.idle_rpm",
        "idle below",
    ),
    (
        "power below torque x speed",
        lambda d: d["engine"]["peak_power_kw"].update(value=40),
        "engine.peak_power_kw",
        "at least peak torque",
    ),
    (
        "bad reference key",
        lambda d: d["reference"]["times_s"].update({"0-60": None}),
        "reference.times_s.0-60",
        "no such key",
    ),
]


@pytest.mark.parametrize(
    ("what", "change", "key", "expected"), BAD_FILES, ids=[b[0] for b in BAD_FILES]
)
def test_bad_car_file_names_file_key_and_expectation(tmp_path, what, change, key, expected):
    path = _write_modified(tmp_path, change)
    with pytest.raises(CarFileError) as caught:
        load_car(path)
    message = str(caught.value)
    assert str(path) in message
    assert f"key '{key}'" in message
    assert expected in message


def test_unknown_car_lists_the_known_ones():
    with pytest.raises(CarFileError, match="known cars: accent, astra, civic"):
        load_car("trabant")


def test_broken_yaml_is_a_clear_error(tmp_path):
    path = tmp_path / "broken.yaml"
    path.write_text("model: [unclosed\n")
    with pytest.raises(CarFileError, match="valid YAML"):
        load_car(path)
