from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from ueta_sumo.config import ScaleConfig
from ueta_sumo.days import make_scenario
from ueta_sumo.errors import ScenarioError
from ueta_sumo.roadnet import RoadNetwork
from ueta_sumo.scenario.generate import arrival_times, generate_orders, restaurant_edges
from ueta_sumo.scenario.manifest import load_scenario
from ueta_sumo.scenario.tables import read_orders, read_riders

GRID3 = Path(__file__).parent / "data" / "grid3.net.xml"

pytestmark = pytest.mark.sumo  # scenarios run SUMO's randomTrips and duarouter


def test_scenario_folder_has_the_contract_files(fresh_scenario: Path, tiny_config: ScaleConfig) -> None:
    names = sorted(p.name for p in fresh_scenario.iterdir())
    assert names == ["background.rou.xml", "day.sumocfg", "incidents.csv", "orders.csv", "riders.csv", "scenario.toml"]
    scenario = load_scenario(fresh_scenario)
    assert scenario.config == tiny_config
    assert scenario.manifest.seed == 0
    assert scenario.network_path == GRID3.resolve()
    assert scenario.manifest.background_vehicles > 0


def test_same_seed_same_files_other_seed_other_orders(tmp_path: Path, tiny_config: ScaleConfig) -> None:
    a = make_scenario(tiny_config, GRID3, 5, tmp_path / "a")
    b = make_scenario(tiny_config, GRID3, 5, tmp_path / "b")
    c = make_scenario(tiny_config, GRID3, 6, tmp_path / "c")
    for name in ("orders.csv", "riders.csv"):
        assert (a / name).read_bytes() == (b / name).read_bytes(), name
    assert _routes(a) == _routes(b)  # the XML header differs: it records time and paths
    assert _routes(a) != _routes(c)
    assert (a / "orders.csv").read_bytes() != (c / "orders.csv").read_bytes()


def _routes(folder: Path) -> str:
    text = (folder / "background.rou.xml").read_text()
    return text[text.index("<routes") :]


def test_orders_round_trip_and_respect_the_contract(
    fresh_scenario: Path, grid3: RoadNetwork, tiny_config: ScaleConfig
) -> None:
    orders = read_orders(fresh_scenario / "orders.csv", grid3)
    assert len(orders) == load_scenario(fresh_scenario).manifest.orders
    lo, hi = tiny_config.orders.prep_time_s
    prep = orders.t_ready_s - orders.t_placed_s
    assert ((prep >= lo - 0.1) & (prep <= hi + 0.1)).all()
    np.testing.assert_allclose(orders.deadline_s - orders.t_placed_s, tiny_config.orders.sla_s, atol=0.1)
    assert set(orders.pickup_edge) <= set(restaurant_edges(tiny_config, grid3))
    assert (orders.pickup_edge != orders.dropoff_edge).all()
    assert orders.t_placed_s.is_monotonic_increasing
    riders = read_riders(fresh_scenario / "riders.csv", grid3)
    assert len(riders) == tiny_config.riders.count
    assert (riders.capacity == tiny_config.riders.capacity).all()


def test_arrivals_follow_the_profile(tiny_config: ScaleConfig) -> None:
    """Over many draws, the peak third of the day holds more orders than the first third."""
    rng = np.random.default_rng(1)
    times = np.concatenate([arrival_times(tiny_config, rng) for _ in range(400)])
    third = tiny_config.horizon_s / 3
    first = np.sum(times < third)
    middle = np.sum((times >= third) & (times < 2 * third))
    assert middle > 1.5 * first
    expected_peak_rate = tiny_config.orders.orders_per_hour_peak / 3600 * third * 400
    assert middle < expected_peak_rate  # thinning never exceeds the peak rate


def test_restaurants_are_the_same_every_day(tiny_config: ScaleConfig, grid3: RoadNetwork) -> None:
    day1 = generate_orders(tiny_config, grid3, np.random.default_rng(1))
    day2 = generate_orders(tiny_config, grid3, np.random.default_rng(2))
    shops = set(restaurant_edges(tiny_config, grid3))
    assert set(day1.pickup_edge) <= shops and set(day2.pickup_edge) <= shops
    assert len(shops) == tiny_config.orders.restaurants


def test_an_arrival_just_before_the_horizon_is_not_rounded_onto_it(
    tiny_config: ScaleConfig, grid3: RoadNetwork, monkeypatch: pytest.MonkeyPatch
) -> None:
    """Times are rounded to 0.1 s; 7199.97 s must stay before a 7200 s horizon (the scenario check refuses it)."""
    import ueta_sumo.scenario.generate as generate

    horizon = tiny_config.horizon_s
    monkeypatch.setattr(generate, "arrival_times", lambda *_: np.array([1.04, horizon - 0.03]))
    orders = generate_orders(tiny_config, grid3, np.random.default_rng(0))
    assert orders.t_placed_s.tolist() == [1.0, pytest.approx(horizon - 0.1)]
    assert (orders.t_placed_s < horizon).all()


def test_existing_scenario_is_not_overwritten_without_force(fresh_scenario: Path, tiny_config: ScaleConfig) -> None:
    with pytest.raises(ScenarioError, match="pass --force"):
        make_scenario(tiny_config, GRID3, 1, fresh_scenario)
    make_scenario(tiny_config, GRID3, 1, fresh_scenario, force=True)
    assert load_scenario(fresh_scenario).manifest.seed == 1


def test_foreign_folder_is_never_overwritten(tmp_path: Path, tiny_config: ScaleConfig) -> None:
    (tmp_path / "mine").mkdir()
    (tmp_path / "mine" / "thesis.tex").write_text("precious")
    with pytest.raises(ScenarioError, match="not a scenario folder"):
        make_scenario(tiny_config, GRID3, 0, tmp_path / "mine", force=True)
    assert (tmp_path / "mine" / "thesis.tex").read_text() == "precious"


def test_failed_scenario_leaves_nothing_behind(tmp_path: Path, tiny_config: ScaleConfig) -> None:
    broken = tmp_path / "broken.net.xml"
    broken.write_text("<net>")
    with pytest.raises(ScenarioError):
        make_scenario(tiny_config, broken, 0, tmp_path / "day")
    assert not (tmp_path / "day").exists()
    assert [p.name for p in tmp_path.iterdir()] == ["broken.net.xml"]


def _rewrite(path: Path, column: str, value: object, row: int = 0) -> None:
    frame = pd.read_csv(path, dtype=str, keep_default_na=False)
    frame.loc[row, column] = value
    frame.to_csv(path, index=False)


@pytest.mark.parametrize(
    ("column", "value", "message"),
    [
        ("pickup_edge", "Z9Z9", "field 'pickup_edge': expected edge ids"),
        ("dropoff_edge", "nowhere", "field 'dropoff_edge': expected edge ids"),
        ("t_ready_s", "-5", "field 't_ready_s': expected a time >= t_placed_s"),
        ("deadline_s", "0", "field 'deadline_s': expected a time after t_ready_s"),
        ("load", "1.5", "field 'load': expected an integer"),
        ("t_placed_s", "soon", "field 't_placed_s': expected a finite float"),
        ("order_id", "", "field 'order_id': expected a value"),
    ],
)
def test_bad_orders_name_file_field_and_row(
    fresh_scenario: Path, grid3: RoadNetwork, column: str, value: object, message: str
) -> None:
    path = fresh_scenario / "orders.csv"
    _rewrite(path, column, value)
    with pytest.raises(ScenarioError, match=message) as info:
        read_orders(path, grid3)
    assert str(path) in str(info.value)
    assert "row 1" in str(info.value) or "edge ids" in str(info.value)


def test_pickup_equal_to_dropoff_is_rejected(fresh_scenario: Path, grid3: RoadNetwork) -> None:
    path = fresh_scenario / "orders.csv"
    frame = pd.read_csv(path)
    frame.loc[0, "dropoff_edge"] = frame.loc[0, "pickup_edge"]
    frame.to_csv(path, index=False)
    with pytest.raises(ScenarioError, match="an edge other than pickup_edge"):
        read_orders(path, grid3)


def test_missing_column_and_bad_riders(fresh_scenario: Path, grid3: RoadNetwork) -> None:
    path = fresh_scenario / "riders.csv"
    pd.read_csv(path).drop(columns="capacity").to_csv(path, index=False)
    with pytest.raises(ScenarioError, match="field 'capacity': expected a column"):
        read_riders(path, grid3)


def test_bad_manifest_is_reported(fresh_scenario: Path) -> None:
    manifest = fresh_scenario / "scenario.toml"
    manifest.write_text(manifest.read_text().replace("[scenario]", "[scenery]"))
    with pytest.raises(ScenarioError, match="field 'scenario'"):
        load_scenario(fresh_scenario)
    with pytest.raises(ScenarioError, match="expected a scenario folder"):
        load_scenario(fresh_scenario / "nowhere")
