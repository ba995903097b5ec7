from __future__ import annotations

import tomllib
from pathlib import Path
from typing import Any

import pytest

from ueta_sumo.config import CONFIG_DIR, SCALES, config_from_dict, config_to_dict, load_config
from ueta_sumo.errors import ConfigError

TINY = Path(__file__).parent / "data" / "tiny.toml"


def tiny_doc() -> dict[str, Any]:
    return tomllib.loads(TINY.read_text())


@pytest.mark.parametrize("scale", SCALES)
def test_every_scale_loads_and_keeps_the_ordering(scale: str) -> None:
    config = load_config(scale)
    assert config.name == scale
    assert (CONFIG_DIR / f"{scale}.toml").exists()


def test_scales_grow_in_network_riders_and_demand() -> None:
    small, main, large = (load_config(s) for s in SCALES)
    assert small.network.grid_x < main.network.grid_x < large.network.grid_x
    assert small.riders.count < main.riders.count < large.riders.count
    assert small.orders.orders_per_hour_peak < main.orders.orders_per_hour_peak < large.orders.orders_per_hour_peak


def test_round_trip_through_plain_data() -> None:
    config = load_config(TINY)
    assert config_from_dict(config_to_dict(config)) == config


def test_unknown_scale_names_the_choices() -> None:
    with pytest.raises(ConfigError, match="expected one of small, main, large"):
        load_config("huge")


@pytest.mark.parametrize(
    ("section", "key", "value", "field"),
    [
        ("network", "grid_x", 1, "network.grid_x"),
        ("network", "lanes", 0, "network.lanes"),
        ("network", "speed_mps", -3.0, "network.speed_mps"),
        ("network", "tls_type", "blinking", "network.tls_type"),
        ("profile", "offpeak_fraction", 1.5, "profile.offpeak_fraction"),
        ("profile", "peak_width_s", 0, "profile.peak_width_s"),
        ("traffic", "vehicles_per_hour_peak", 0, "traffic.vehicles_per_hour_peak"),
        ("orders", "prep_time_s", [300, 100], "orders.prep_time_s"),
        ("orders", "sla_s", 100, "orders.sla_s"),
        ("orders", "restaurants", 0, "orders.restaurants"),
        ("riders", "capacity", 0, "riders.capacity"),
        ("riders", "count", "five", "riders.count"),
        ("traces", "interval_s", 1, "traces.interval_s"),
        (None, "horizon_s", 10, "horizon_s"),
        ("profile", "peak_center_s", 10_000, "profile.peak_center_s"),
        # beyond any city: each of these made SUMO, randomTrips or the order generator run for ever
        ("traffic", "vehicles_per_hour_peak", 1e12, "traffic.vehicles_per_hour_peak"),
        ("traffic", "vehicles_per_hour_peak", 1e-9, "traffic.vehicles_per_hour_peak"),
        ("traffic", "min_distance_m", 1e9, "traffic.min_distance_m"),
        ("traffic", "min_distance_m", 5_000.0, "traffic.min_distance_m"),  # longer than the 3x3 grid's diagonal
        ("orders", "orders_per_hour_peak", 1e12, "orders.orders_per_hour_peak"),
        ("orders", "orders_per_hour_peak", 1e-9, "orders.orders_per_hour_peak"),
        ("orders", "layout_seed", -5, "orders.layout_seed"),
        ("orders", "load", 5, "orders.load"),  # above the riders' capacity 2
        ("riders", "count", 10**12, "riders.count"),
        ("riders", "capacity", 99999999999999999999, "riders.capacity"),
        ("conditions", "surges_per_day", 1e6, "conditions.surges_per_day"),
        ("conditions", "surge_vehicles_per_hour", 1e9, "conditions.surge_vehicles_per_hour"),
    ],
)
def test_out_of_range_values_name_file_and_field(
    tmp_path: Path, section: str | None, key: str, value: object, field: str
) -> None:
    doc = tiny_doc()
    (doc.setdefault(section, {}) if section else doc)[key] = value
    path = tmp_path / "bad.toml"
    import tomli_w

    path.write_text(tomli_w.dumps(doc))
    with pytest.raises(ConfigError) as info:
        load_config(path)
    assert info.value.field == field
    assert str(path) in str(info.value)
    assert "expected" in str(info.value)


def test_unknown_and_missing_fields_are_errors() -> None:
    doc = tiny_doc()
    doc["riders"]["colour"] = "red"
    with pytest.raises(ConfigError, match=r"riders\.colour"):
        config_from_dict(doc)
    doc = tiny_doc()
    del doc["orders"]["restaurants"]
    with pytest.raises(ConfigError, match=r"orders\.restaurants.*required"):
        config_from_dict(doc)


def test_malformed_and_missing_files(tmp_path: Path) -> None:
    bad = tmp_path / "bad.toml"
    bad.write_text("name = [unclosed\n")
    with pytest.raises(ConfigError, match="valid TOML"):
        load_config(bad)
    with pytest.raises(ConfigError, match="existing TOML file"):
        load_config(tmp_path / "absent.toml")


def test_profile_peaks_at_its_centre() -> None:
    profile = load_config("main").profile
    assert profile.multiplier(profile.peak_center_s) == pytest.approx(1.0)
    assert profile.multiplier(0.0) < profile.multiplier(profile.peak_center_s / 2) < 1.0
    assert profile.multiplier(0.0) >= profile.offpeak_fraction


@pytest.mark.parametrize(
    ("content", "expected"), [(b'name = "x\xff"\n', "a UTF-8 text file"), (None, "found a folder")]
)
def test_a_scale_file_that_is_not_utf8_text_is_one_line(tmp_path: Path, content: bytes | None, expected: str) -> None:
    path = tmp_path / "x.toml"
    if content is None:
        path.mkdir()  # a folder named like a scale file
    else:
        path.write_bytes(content)
    with pytest.raises(ConfigError, match=expected) as info:
        load_config(path)
    assert str(path) in str(info.value)
