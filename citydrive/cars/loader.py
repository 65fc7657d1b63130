"""Load and validate car files (`cars/<name>.yaml`) into `CarSpec`.

A car file has the paper's Table 1 values under `table1` (plain numbers, as printed) and every
added value as ``{value: ..., source: "..."}``, so each figure says where it comes from. Any
missing key, unknown key, wrong type or physically impossible value raises `CarFileError`
naming the file, the key and what was expected.
"""

from __future__ import annotations

import math
import os
import re
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from citydrive.cars.spec import INCH, RPM_TO_RAD_PER_S, CarSpec
from citydrive.files import FileValueError, read_yaml
from citydrive.resources import data_folder
from citydrive.units import KMH

TYRE_SIZE_PATTERN = re.compile(r"^(?P<width>\d{3})/(?P<aspect>\d{2}) ?R(?P<rim>\d{2})$")
"""ISO metric tyre size such as ``185/65 R14``."""

REFERENCE_SPEEDS_KMH = (50, 100, 130)
"""Speeds of the acceleration times a car file may give [km/h]."""


class CarFileError(FileValueError):
    """A car file is missing, unreadable or holds a value that cannot be right."""


@dataclass(frozen=True)
class _Number:
    """A numeric field: bounds (exclusive low, inclusive high) in file units."""

    low: float
    high: float
    unit: str = ""
    integer: bool = False

    def describe(self) -> str:
        kind = "a whole number" if self.integer else "a number"
        unit = f" [{self.unit}]" if self.unit else ""
        return f"{kind}{unit} > {self.low:g} and <= {self.high:g}"

    def accepts(self, value: Any) -> bool:
        if isinstance(value, bool) or not isinstance(value, int | float):
            return False
        if self.integer and not float(value).is_integer():
            return False
        return math.isfinite(value) and self.low < value <= self.high


@dataclass(frozen=True)
class _Choice:
    """A text field with a fixed set of values, or matching a pattern."""

    options: tuple[str, ...] = ()
    pattern: re.Pattern[str] | None = None

    def describe(self) -> str:
        if self.options:
            return "one of " + ", ".join(repr(o) for o in self.options)
        return f"text like '185/65 R14' (pattern {self.pattern.pattern})"

    def accepts(self, value: Any) -> bool:
        if not isinstance(value, str):
            return False
        if self.options:
            return value in self.options
        return bool(self.pattern and self.pattern.match(value))


TABLE1_FIELDS: dict[str, _Number] = {
    "differential_ratio": _Number(1.0, 8.0),
    "transmission_efficiency": _Number(0.0, 1.0),
    "wheel_size_in": _Number(10.0, 22.0, "in"),
    "mass_kg": _Number(300.0, 5000.0, "kg"),
    "drag_coefficient": _Number(0.1, 1.2),
    "peak_torque_nm": _Number(20.0, 2000.0, "N m"),
    "peak_torque_rpm": _Number(500.0, 12000.0, "rpm"),
}
"""Table 1 values other than the gear ratios, with their plausible ranges."""

SOURCED_FIELDS: dict[str, dict[str, _Number | _Choice]] = {
    "engine": {
        "peak_power_kw": _Number(5.0, 1500.0, "kW"),
        "peak_power_rpm": _Number(500.0, 12000.0, "rpm"),
        "idle_rpm": _Number(300.0, 2000.0, "rpm"),
        "redline_rpm": _Number(1000.0, 15000.0, "rpm"),
    },
    "driveline": {
        "reverse_ratio": _Number(1.0, 6.0),
        "drive_axle": _Choice(options=("front", "rear")),
    },
    "tyres": {
        "size": _Choice(pattern=TYRE_SIZE_PATTERN),
        "grip": _Number(0.3, 2.0),
        "cornering_stiffness_front_n_per_rad": _Number(1e3, 1e6, "N/rad"),
        "cornering_stiffness_rear_n_per_rad": _Number(1e3, 1e6, "N/rad"),
    },
    "body": {
        "frontal_area_m2": _Number(0.5, 10.0, "m^2"),
        "length_m": _Number(1.5, 20.0, "m"),
        "width_m": _Number(1.0, 3.0, "m"),
        "wheelbase_m": _Number(1.0, 10.0, "m"),
        "cg_height_m": _Number(0.1, 2.0, "m"),
        "front_axle_load_fraction": _Number(0.05, 0.95),
    },
    "steering": {
        "ratio": _Number(5.0, 40.0),
        "max_road_wheel_angle_deg": _Number(10.0, 60.0, "deg"),
    },
    "brakes": {
        "max_force_n": _Number(1e3, 2e5, "N"),
    },
}
"""Added values, grouped by section; each is written as ``{value: ..., source: ...}``."""

DRIVER_VIEW_FIELDS: dict[str, _Number] = {
    "eye_height_m": _Number(0.5, 4.0, "m"),
    "fov_deg": _Number(30.0, 120.0, "deg"),
}
"""The optional `driver_view` section: the driver's eye above the road and the first-person
camera's horizontal field of view, each ``{value: ..., source: ...}``."""
DRIVER_VIEW_DEFAULTS = {"eye_height_m": 1.2, "fov_deg": 70.0}
"""What a car file without them gets: a saloon's eye height, a monitor's usual field of
view."""

TOP_LEVEL_KEYS = ("model", "table1", *SOURCED_FIELDS, "reference")
OPTIONAL_TOP_LEVEL_KEYS = ("driver_view",)


def cars_directory() -> Path:
    """The folder of the shipped car files (`cars/` of the repository)."""
    return data_folder("cars")


def user_cars_directory() -> Path:
    """The user's own car files: $XDG_CONFIG_HOME/citydrive/cars, else
    ~/.config/citydrive/cars. A car there is found by name like a shipped one (a shipped
    car of the same name comes first)."""
    base = os.environ.get("XDG_CONFIG_HOME") or str(Path.home() / ".config")
    return Path(base) / "citydrive" / "cars"


def user_car_names() -> list[str]:
    """Names of the user's own car files, sorted (none if the folder does not exist)."""
    return car_names(user_cars_directory()) if user_cars_directory().is_dir() else []


def car_names(directory: Path | None = None) -> list[str]:
    """Names of the car files in `directory` (default: the shipped cars), sorted."""
    folder = directory or cars_directory()
    return sorted(p.stem for p in folder.glob("*.yaml"))


def load_car(name_or_path: str | Path, directory: Path | None = None) -> CarSpec:
    """Load one car by name (``civic``) from `directory` (default: the shipped cars, then
    the user's own, `user_cars_directory`), or from a path to a YAML file.

    Raises:
        CarFileError: the file is missing or any value in it is invalid.
    """
    path = Path(name_or_path)
    if path.suffix not in (".yaml", ".yml"):
        path = (directory or cars_directory()) / f"{name_or_path}.yaml"
        own = user_cars_directory() / f"{name_or_path}.yaml"
        if not path.exists() and directory is None and own.exists():
            path = own
        if not path.exists():
            names = car_names(directory) + ([] if directory else user_car_names())
            known = ", ".join(names) or "none"
            raise CarFileError(
                path,
                None,
                f"an existing car file (known cars: {known}; your own go in "
                f"{user_cars_directory()})",
            )
    return parse_car(read_yaml(path, CarFileError, "car file"), path)


def load_cars(directory: Path | None = None) -> list[CarSpec]:
    """Load every car file of `directory` (default: the shipped cars), sorted by name.

    Raises:
        CarFileError: the folder holds no car file.
    """
    folder = directory or cars_directory()
    names = car_names(folder)
    if not names:
        raise CarFileError(folder, None, "a folder with car files (*.yaml)")
    return [load_car(folder / f"{name}.yaml") for name in names]


def parse_car(document: Any, path: Path) -> CarSpec:
    """Validate a parsed car document and build its `CarSpec`."""
    reader = _Reader(path)
    top = reader.mapping(document, None, TOP_LEVEL_KEYS, optional=OPTIONAL_TOP_LEVEL_KEYS)
    model = top["model"]
    if not isinstance(model, str) or not model.strip():
        raise CarFileError(path, "model", "the make and model as text", model)

    table1 = reader.mapping(top["table1"], "table1", ("gear_ratios", *TABLE1_FIELDS), ())
    gears = reader.gear_ratios(table1["gear_ratios"])
    t1 = {k: reader.number(table1[k], f"table1.{k}", rule) for k, rule in TABLE1_FIELDS.items()}

    added: dict[str, Any] = {}
    sources: dict[str, str] = {}
    for section, fields in SOURCED_FIELDS.items():
        block = reader.mapping(top[section], section, tuple(fields), ())
        for key, rule in fields.items():
            value, source = reader.sourced(block[key], f"{section}.{key}", rule)
            added[f"{section}.{key}"] = value
            sources[f"{section}.{key}"] = source

    top_speed, times, reference_sources = reader.reference(top["reference"])
    sources.update(reference_sources)
    view = dict(DRIVER_VIEW_DEFAULTS)
    if "driver_view" in top:
        block = reader.mapping(top["driver_view"], "driver_view", (), tuple(DRIVER_VIEW_FIELDS))
        for key, value in block.items():
            view[key], source = reader.sourced(value, f"driver_view.{key}", DRIVER_VIEW_FIELDS[key])
            sources[f"driver_view.{key}"] = source

    car = CarSpec(
        name=path.stem,
        model=model.strip(),
        gear_ratios=gears,
        differential_ratio=t1["differential_ratio"],
        transmission_efficiency=t1["transmission_efficiency"],
        wheel_size_in=t1["wheel_size_in"],
        mass=t1["mass_kg"],
        drag_coefficient=t1["drag_coefficient"],
        peak_torque=t1["peak_torque_nm"],
        peak_torque_speed=t1["peak_torque_rpm"] * RPM_TO_RAD_PER_S,
        peak_power=added["engine.peak_power_kw"] * 1e3,
        peak_power_speed=added["engine.peak_power_rpm"] * RPM_TO_RAD_PER_S,
        idle_speed=added["engine.idle_rpm"] * RPM_TO_RAD_PER_S,
        redline_speed=added["engine.redline_rpm"] * RPM_TO_RAD_PER_S,
        reverse_ratio=added["driveline.reverse_ratio"],
        drive_axle=added["driveline.drive_axle"],
        tyre_size=added["tyres.size"],
        tyre_radius_unloaded=tyre_radius(added["tyres.size"]),
        tyre_grip=added["tyres.grip"],
        cornering_stiffness_front=added["tyres.cornering_stiffness_front_n_per_rad"],
        cornering_stiffness_rear=added["tyres.cornering_stiffness_rear_n_per_rad"],
        frontal_area=added["body.frontal_area_m2"],
        length=added["body.length_m"],
        width=added["body.width_m"],
        wheelbase=added["body.wheelbase_m"],
        cg_height=added["body.cg_height_m"],
        front_axle_load_fraction=added["body.front_axle_load_fraction"],
        steering_ratio=added["steering.ratio"],
        max_road_wheel_angle=math.radians(added["steering.max_road_wheel_angle_deg"]),
        max_brake_force=added["brakes.max_force_n"],
        top_speed_reference=None if top_speed is None else top_speed * KMH,
        reference_times=times,
        sources=sources,
        eye_height=view["eye_height_m"],
        field_of_view=math.radians(view["fov_deg"]),
    )
    for key, expected, ok in _consistency_checks(car):
        if not ok:
            raise CarFileError(path, key, expected)
    return car


def tyre_radius(size: str) -> float:
    """Unloaded radius of an ISO metric tyre such as ``185/65 R14`` [m]."""
    match = TYRE_SIZE_PATTERN.match(size)
    if match is None:
        raise ValueError(f"not a tyre size: {size!r}")
    sidewall = int(match["width"]) * int(match["aspect"]) / 100.0 * 1e-3
    return int(match["rim"]) * INCH / 2.0 + sidewall


def _consistency_checks(car: CarSpec) -> Iterator[tuple[str, str, bool]]:
    """Relations between values that single-value ranges cannot catch."""
    yield (
        "engine.idle_rpm",
        "idle below the speed of peak torque",
        car.idle_speed < car.peak_torque_speed,
    )
    yield (
        "engine.redline_rpm",
        "a redline at or above the speed of peak power",
        car.redline_speed >= car.peak_power_speed,
    )
    yield (
        "engine.peak_power_rpm",
        "peak power at a higher engine speed than peak torque",
        car.peak_power_speed > car.peak_torque_speed,
    )
    power_at_torque_peak = car.peak_torque * car.peak_torque_speed
    power_limit = car.peak_torque * car.peak_power_speed
    yield (
        "engine.peak_power_kw",
        f"a peak power at least peak torque × its engine speed ({power_at_torque_peak / 1e3:.1f}"
        f" kW) and at most peak torque × the speed of peak power ({power_limit / 1e3:.1f} kW)",
        power_at_torque_peak <= car.peak_power <= power_limit,
    )
    yield (
        "body.wheelbase_m",
        "a wheelbase shorter than the car's length",
        car.wheelbase < car.length,
    )
    yield (
        "body.cg_height_m",
        "a centre of gravity lower than half the wheelbase",
        car.cg_height < car.wheelbase / 2.0,
    )


class _Reader:
    """Reads one car document, raising `CarFileError` with the file and key path."""

    def __init__(self, path: Path):
        self.path = path

    def fail(self, key: str | None, expected: str, got: Any = None) -> CarFileError:
        return CarFileError(self.path, key, expected, got)

    def mapping(
        self, value: Any, key: str | None, required: tuple[str, ...], optional: tuple[str, ...]
    ) -> dict[str, Any]:
        if not isinstance(value, dict):
            raise self.fail(key, "a mapping of keys to values", value)
        prefix = f"{key}." if key else ""
        for name in value:
            if name not in required and name not in optional:
                allowed = ", ".join((*required, *optional))
                raise self.fail(f"{prefix}{name}", f"no such key (allowed here: {allowed})")
        for name in required:
            if name not in value:
                raise self.fail(f"{prefix}{name}", "this key to be present")
        return value

    def number(self, value: Any, key: str, rule: _Number) -> float:
        if not rule.accepts(value):
            raise self.fail(key, rule.describe(), value)
        return float(value)

    def sourced(self, value: Any, key: str, rule: _Number | _Choice) -> tuple[Any, str]:
        block = self.mapping(value, key, ("value", "source"), ())
        source = block["source"]
        if not isinstance(source, str) or not source.strip():
            raise self.fail(f"{key}.source", "where the value comes from, as text", source)
        raw = block["value"]
        if not rule.accepts(raw):
            raise self.fail(f"{key}.value", rule.describe(), raw)
        return (float(raw) if isinstance(rule, _Number) else raw), source.strip()

    def gear_ratios(self, value: Any) -> tuple[float, ...]:
        key = "table1.gear_ratios"
        if not isinstance(value, list) or not 1 <= len(value) <= 10:
            raise self.fail(key, "a list of 1 to 10 forward gear ratios", value)
        rule = _Number(0.2, 8.0)
        ratios = tuple(self.number(r, f"{key}[{i}]", rule) for i, r in enumerate(value))
        for i in range(1, len(ratios)):
            if ratios[i] >= ratios[i - 1]:
                raise self.fail(
                    f"{key}[{i}]",
                    f"ratios that fall from gear to gear (gear {i + 1} below gear {i}: "
                    f"{ratios[i - 1]:g})",
                    ratios[i],
                )
        return ratios

    def reference(
        self, value: Any
    ) -> tuple[float | None, dict[int, float | None] | None, dict[str, str]]:
        block = self.mapping(value, "reference", ("top_speed_kmh", "times_s"), ())
        sources: dict[str, str] = {}
        top_speed = None
        if block["top_speed_kmh"] is not None:
            top_speed, src = self.sourced(
                block["top_speed_kmh"], "reference.top_speed_kmh", _Number(50.0, 500.0, "km/h")
            )
            sources["reference.top_speed_kmh"] = src
        times_block = block["times_s"]
        if times_block is None:
            return top_speed, None, sources
        names = tuple(f"0-{v}" for v in REFERENCE_SPEEDS_KMH)
        times_block = self.mapping(times_block, "reference.times_s", names, ())
        times: dict[int, float | None] = {}
        for speed_kmh, name in zip(REFERENCE_SPEEDS_KMH, names, strict=True):
            entry = times_block[name]
            if entry is None:
                times[speed_kmh] = None
                continue
            seconds, src = self.sourced(entry, f"reference.times_s.{name}", _Number(0.5, 120.0))
            times[speed_kmh] = seconds
            sources[f"reference.times_s.{name}"] = src
        return top_speed, times, sources
