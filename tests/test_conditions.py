"""Day conditions: drawn per seed, recorded, applied in SUMO; the calm preset is the old days bit for bit."""

from __future__ import annotations

import dataclasses
import json
import subprocess
import tomllib
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
import pytest
import tomli_w

from tests.day_digest import day_digest, routes_digest
from ueta_sumo.config import CONDITION_PRESETS, ConditionsConfig, ScaleConfig, config_from_dict, load_config
from ueta_sumo.days import derive_seeds, make_scenario
from ueta_sumo.errors import ConfigError, ScenarioError
from ueta_sumo.roadnet import RoadNetwork
from ueta_sumo.scenario.conditions import INCIDENTS, DayConditions, Incident, draw_conditions, read_conditions
from ueta_sumo.scenario.generate import generate_orders, generate_riders
from ueta_sumo.sumo.network import default_network_path
from ueta_sumo.sumo.run import simulate_scenario
from ueta_sumo.sumo.sumocfg import SUMOCFG
from ueta_sumo.sumo.tools import binary, sumo_env

DATA = Path(__file__).parent / "data"
GRID3 = DATA / "grid3.net.xml"
REFERENCE = Path(__file__).resolve().parents[1] / "scenarios"


def varied(config: ScaleConfig, **overrides: Any) -> ScaleConfig:
    fields = {**CONDITION_PRESETS["varied"], **overrides}
    return dataclasses.replace(config, conditions=ConditionsConfig(preset="varied", **fields))


@pytest.mark.sumo
def test_the_calm_preset_makes_the_days_made_before_conditions_existed(
    tmp_path: Path, tiny_config: ScaleConfig
) -> None:
    assert tiny_config.conditions == ConditionsConfig()  # tiny.toml has no [conditions]: calm
    folder = make_scenario(tiny_config, GRID3, 0, tmp_path / "day")
    simulate_scenario(folder)
    recorded = json.loads((DATA / "calm_day_tiny.json").read_text())
    assert day_digest(folder) == {k: v for k, v in recorded.items() if not k.startswith("_")}
    assert not (folder / "conditions.add.xml").exists()
    assert read_conditions(folder, load_network_of(folder), tiny_config.horizon_s).calm


def load_network_of(folder: Path) -> RoadNetwork:
    from ueta_sumo.roadnet import load_network
    from ueta_sumo.scenario.manifest import load_scenario

    return load_network(load_scenario(folder).network_path)


@pytest.mark.sumo
def test_the_calm_small_scale_remakes_the_committed_reference_day() -> None:
    """scenarios/small was made before conditions existed; the small scale is calm and makes it again."""
    from ueta_sumo.roadnet import load_network

    config = load_config("small")
    assert config.conditions.preset == "calm"
    network = load_network(default_network_path("small"))
    streams = derive_seeds(0)
    assert draw_conditions(config, network, streams.conditions).calm
    orders = generate_orders(config, network, streams.orders)
    assert orders.to_csv(index=False) == (REFERENCE / "small" / "orders.csv").read_text()
    riders = generate_riders(config, network, streams.riders)
    assert riders.to_csv(index=False) == (REFERENCE / "small" / "riders.csv").read_text()


@pytest.mark.sumo
def test_the_calm_small_scale_remakes_the_committed_background(tmp_path: Path) -> None:
    from ueta_sumo.sumo.demand import generate_background

    config = load_config("small")
    trips_seed = derive_seeds(0).trips_seed
    generate_background(config, default_network_path("small"), tmp_path / "background.rou.xml", trips_seed)
    assert routes_digest(tmp_path / "background.rou.xml") == routes_digest(REFERENCE / "small" / "background.rou.xml")


@pytest.mark.sumo
def test_conditions_round_trip_through_the_day_folder(
    tmp_path: Path, tiny_config: ScaleConfig, grid3: RoadNetwork
) -> None:
    config = varied(tiny_config, incidents_per_hour=40.0, rain_probability=1.0, surges_per_day=2.0)
    folder = make_scenario(config, GRID3, 3, tmp_path / "day")
    drawn = draw_conditions(config, grid3, derive_seeds(3).conditions)
    assert drawn.rain and drawn.incidents and drawn.surges  # the test draws something to round-trip
    assert read_conditions(folder, grid3, config.horizon_s) == drawn
    doc = tomllib.loads((folder / "scenario.toml").read_text())
    assert doc["conditions"]["incidents"] == len(drawn.incidents)
    assert doc["conditions"]["label"] == "rain+incidents+surge"
    assert config_from_dict(doc["config"]) == config  # the preset and its values survive scenario.toml
    assert len(pd.read_csv(folder / INCIDENTS)) == len(drawn.incidents)


def test_the_same_seed_draws_the_same_day_and_probabilities_do_not_reshuffle(
    tiny_config: ScaleConfig, grid3: RoadNetwork
) -> None:
    config = varied(tiny_config, incidents_per_hour=30.0)
    a = draw_conditions(config, grid3, np.random.default_rng(11))
    assert a == draw_conditions(config, grid3, np.random.default_rng(11))
    no_rain = draw_conditions(varied(tiny_config, incidents_per_hour=30.0, rain_probability=0.0), grid3,
                              np.random.default_rng(11))  # fmt: skip
    assert no_rain.incidents == a.incidents and no_rain.demand_factor == a.demand_factor
    more = draw_conditions(varied(tiny_config, incidents_per_hour=60.0), grid3, np.random.default_rng(11))
    assert more.surges == a.surges and more.rain == a.rain  # more incidents, the same surges and weather


def test_incidents_are_on_distinct_edges_inside_the_horizon(tiny_config: ScaleConfig, grid3: RoadNetwork) -> None:
    config = varied(dataclasses.replace(tiny_config, horizon_s=3600.0), incidents_per_hour=10.0)
    for seed in range(20):
        day = draw_conditions(config, grid3, np.random.default_rng(seed))
        edges = [i.edge_id for i in day.incidents]
        assert len(edges) == len(set(edges))
        for i in day.incidents:
            assert 0 <= i.t_start_s < i.t_end_s <= config.horizon_s
            lo, hi = config.conditions.incident_speed_fraction
            assert lo <= i.severity <= hi


def _busiest_edge(traversals: pd.DataFrame, t0: float, t1: float) -> str:
    window = traversals[(traversals.t_enter_s >= t0) & (traversals.t_enter_s < t1)]
    return str(window.edge_id.value_counts().index[0])


def _mean_time(traversals: pd.DataFrame, edge: str, t0: float, t1: float) -> float:
    t = traversals[(traversals.edge_id == edge) & (traversals.t_enter_s >= t0) & (traversals.t_enter_s < t1)]
    assert len(t) >= 2, f"too few traversals of {edge} in [{t0}, {t1}) to compare"
    return float((t.t_exit_s - t.t_enter_s).mean())


@pytest.mark.sumo
def test_a_forced_incident_slows_its_edge_while_it_lasts_and_not_after(
    tmp_path: Path, tiny_config: ScaleConfig
) -> None:
    config = dataclasses.replace(tiny_config, horizon_s=720.0)
    calm = make_scenario(config, GRID3, 0, tmp_path / "calm")
    simulate_scenario(calm)
    before = pd.read_parquet(calm / "traces" / "traversals.parquet")
    edge = _busiest_edge(before, 120.0, 300.0)
    incident = DayConditions(incidents=(Incident(edge, 120.0, 300.0, "slowdown", 0.1),))
    hit = make_scenario(config, GRID3, 0, tmp_path / "incident", conditions=incident)
    simulate_scenario(hit)
    after = pd.read_parquet(hit / "traces" / "traversals.parquet")
    assert _mean_time(after, edge, 150.0, 280.0) > 3.0 * _mean_time(before, edge, 150.0, 280.0)
    # once the limit is back and the queue has gone, the edge is as fast as on the calm day
    assert _mean_time(after, edge, 480.0, 720.0) < 1.5 * _mean_time(before, edge, 480.0, 720.0)


@pytest.mark.sumo
def test_rain_slows_every_driver(tmp_path: Path, tiny_config: ScaleConfig) -> None:
    dry = make_scenario(tiny_config, GRID3, 0, tmp_path / "dry")
    rain = make_scenario(tiny_config, GRID3, 0, tmp_path / "rain",
                         conditions=DayConditions(rain=True, speed_factor=0.5, headway_s=2.0))  # fmt: skip
    for folder in (dry, rain):
        simulate_scenario(folder)
    times = [pd.read_parquet(f / "traces" / "traversals.parquet") for f in (dry, rain)]
    dry_t, rain_t = ((t.t_exit_s - t.t_enter_s).mean() for t in times)
    assert rain_t > 1.3 * dry_t


@pytest.mark.sumo
def test_a_varied_day_opens_from_its_sumocfg(tmp_path: Path, tiny_config: ScaleConfig) -> None:
    config = varied(tiny_config, incidents_per_hour=40.0, rain_probability=1.0, surges_per_day=2.0)
    folder = make_scenario(config, GRID3, 3, tmp_path / "day")
    proc = subprocess.run([str(binary("sumo")), "-c", str(folder / SUMOCFG), "--end", "120",
                           "--duration-log.statistics", "true"], cwd="/", env=sumo_env(), capture_output=True,
                          text=True, check=False)  # fmt: skip
    assert proc.returncode == 0, proc.stderr
    assert "conditions.add.xml" in (folder / SUMOCFG).read_text()
    assert "device.rerouting.period" in (folder / SUMOCFG).read_text()


@pytest.mark.parametrize(
    ("key", "value", "field"),
    [
        ("preset", "stormy", "conditions.preset"),
        ("incidents_per_hour", -1.0, "conditions.incidents_per_hour"),
        ("incident_duration_s", [3600, 900], "conditions.incident_duration_s"),
        ("incident_speed_fraction", [0.0, 0.3], "conditions.incident_speed_fraction"),
        ("rain_probability", 1.5, "conditions.rain_probability"),
        ("demand_sigma", "high", "conditions.demand_sigma"),
        ("rerouting_period_s", 0.5, "conditions.rerouting_period_s"),
        ("hail", True, "conditions.hail"),
    ],
)
def test_a_bad_conditions_value_names_file_and_field(tmp_path: Path, key: str, value: object, field: str) -> None:
    doc = tomllib.loads((DATA / "tiny.toml").read_text())
    doc["conditions"] = {"preset": "varied", key: value}
    path = tmp_path / "bad.toml"
    path.write_text(tomli_w.dumps(doc))
    with pytest.raises(ConfigError) as info:
        load_config(path)
    assert info.value.field == field
    assert str(path) in str(info.value) and "expected" in str(info.value)


def test_a_preset_supplies_defaults_and_the_file_overrides_them() -> None:
    doc = tomllib.loads((DATA / "tiny.toml").read_text())
    doc["conditions"] = {"preset": "varied", "rain_probability": 0.0}
    conditions = config_from_dict(doc).conditions
    assert conditions.rain_probability == 0.0
    assert conditions.incidents_per_hour == CONDITION_PRESETS["varied"]["incidents_per_hour"]
    assert load_config("main").conditions.preset == "varied"


@pytest.mark.sumo
def test_bad_incidents_and_a_stale_sumo_file_are_one_line_errors(
    tmp_path: Path, tiny_config: ScaleConfig, grid3: RoadNetwork
) -> None:
    config = varied(tiny_config, incidents_per_hour=40.0)
    folder = make_scenario(config, GRID3, 3, tmp_path / "day")
    table = pd.read_csv(folder / INCIDENTS)
    table.loc[0, "severity"] = 0.5  # an edit the SUMO file does not have
    table.to_csv(folder / INCIDENTS, index=False)
    with pytest.raises(ScenarioError, match=r"conditions\.add\.xml: expected the SUMO file .* differs"):
        simulate_scenario(folder)
    for column, value, expected in (("edge_id", "nowhere", "expected edge ids"),
                                    ("severity", 1.7, r"field 'severity': expected a share"),
                                    ("t_end_s", -5, r"field 't_end_s': expected a time after")):  # fmt: skip
        bad = table.copy()
        bad[column] = bad[column].astype(object)
        bad.loc[0, column] = value
        bad.to_csv(folder / INCIDENTS, index=False)
        with pytest.raises(ScenarioError, match=expected) as info:
            read_conditions(folder, grid3, config.horizon_s)
        assert str(folder / INCIDENTS) in str(info.value)


@pytest.mark.sumo
def test_the_congestion_report_shows_each_days_conditions(tmp_path: Path) -> None:
    from ueta_sumo.cli import main

    doc = tomllib.loads((DATA / "tiny.toml").read_text())
    doc["conditions"] = {"preset": "varied", "incidents_per_hour": 40.0, "rain_probability": 0.5}
    scale = tmp_path / "tiny_varied.toml"
    scale.write_text(tomli_w.dumps(doc))
    out = tmp_path / "days"
    assert main(["simulate", "--scale", str(scale), "--seeds", "0-3", "--out", str(out), "--network", str(GRID3)]) == 0
    days = pd.read_csv(out / "days.csv")
    assert {"conditions", "demand_factor", "rain", "incidents", "surges"} <= set(days)
    assert (days.incidents > 0).any()  # the report has something to show
    for seed, label, count in zip(days.seed, days.conditions, days.incidents, strict=True):
        drawn = read_conditions(out / f"day_{seed:03d}", load_network_of(out / f"day_{seed:03d}"), 300)
        assert label == drawn.label and count == len(drawn.incidents)
    report = (out / "congestion.md").read_text()
    assert "| conditions | days |" in report and "preset `varied`" in report
    assert (out / "plots" / "peak_map.png").stat().st_size > 1000


@pytest.mark.sumo
def test_bad_recorded_conditions_are_one_line_errors(
    tmp_path: Path, tiny_config: ScaleConfig, grid3: RoadNetwork
) -> None:
    config = varied(tiny_config, incidents_per_hour=40.0, surges_per_day=2.0)
    folder = make_scenario(config, GRID3, 3, tmp_path / "day")
    manifest = folder / "scenario.toml"
    good = tomllib.loads(manifest.read_text())
    assert good["conditions"]["surges"], "the day needs a surge to break"
    for edit, expected in (
        (lambda c: c.update(rain="no"), r"field 'conditions.rain': expected true or false"),
        (lambda c: c.update(demand_factor="x"), r"field 'conditions.demand_factor': expected a number > 0"),
        (lambda c: c["surges"][0].update(t_start_s="soon"), r"field 'conditions.surges\[0\].t_start_s'"),
    ):
        doc = tomllib.loads(manifest.read_text())
        edit(doc["conditions"])
        manifest.write_text(tomli_w.dumps(doc))
        with pytest.raises(ScenarioError, match=expected):
            read_conditions(folder, grid3, config.horizon_s)
        manifest.write_text(tomli_w.dumps(good))
    table = pd.read_csv(folder / INCIDENTS)
    twice = pd.concat([table.iloc[:1], table.iloc[:1]])  # one edge, two signs at once
    twice.to_csv(folder / INCIDENTS, index=False)
    with pytest.raises(ScenarioError, match="one incident at a time per edge"):
        read_conditions(folder, grid3, config.horizon_s)
