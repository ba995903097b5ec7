"""A day's fleet and its stops: riders scheduled to the day's forecast, the scale's service time in every world."""

from __future__ import annotations

import dataclasses
import tomllib
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from tests.test_conditions import GRID3, varied
from ueta_sumo.config import RidersConfig, ScaleConfig, config_from_dict, config_to_dict
from ueta_sumo.days import make_scenario
from ueta_sumo.env.dispatch_env import EnvConfig
from ueta_sumo.errors import ConfigError
from ueta_sumo.experiments.runner import play_episode
from ueta_sumo.scenario.conditions import DayConditions
from ueta_sumo.scenario.generate import fleet_forecast, fleet_size
from ueta_sumo.scenario.manifest import load_scenario
from ueta_sumo.sim.simulator import OrderStatus


def scheduled(config: ScaleConfig, count: int = 20, sigma: float = 0.1) -> ScaleConfig:
    riders = dataclasses.replace(config.riders, count=count, schedule="forecast", forecast_sigma=sigma)
    return dataclasses.replace(config, riders=riders)


def test_a_fixed_schedule_ignores_the_forecast(tiny_config: ScaleConfig) -> None:
    rng = np.random.default_rng(0)
    assert fleet_forecast(tiny_config, 1.4, rng) == 1.0
    assert fleet_size(tiny_config, 1.0) == tiny_config.riders.count


def test_the_forecast_follows_the_days_demand_and_errs_by_sigma(tiny_config: ScaleConfig) -> None:
    exact = scheduled(tiny_config, sigma=0.0)
    assert fleet_forecast(exact, 1.3, np.random.default_rng(0)) == pytest.approx(1.3)
    noisy = scheduled(tiny_config, sigma=0.1)
    rng = np.random.default_rng(1)
    errors = np.array([fleet_forecast(noisy, 1.0, rng) for _ in range(4000)])
    assert errors.mean() == pytest.approx(1.0, abs=0.01)  # mean 1: no bias in the fleet
    assert np.log(errors).std() == pytest.approx(0.1, abs=0.01)
    assert fleet_size(noisy, 0.0001) == 1  # never an empty fleet


@pytest.mark.parametrize(("field", "value"), [("schedule", "weekly"), ("forecast_sigma", -0.1),
                                              ("forecast_sigma", 2.0)])  # fmt: skip
def test_a_bad_schedule_names_its_field(field: str, value: object) -> None:
    with pytest.raises(ConfigError, match=field):
        RidersConfig(count=3, **{field: value})  # type: ignore[arg-type]


def test_a_bad_service_time_names_its_field(tiny_config: ScaleConfig) -> None:
    data = config_to_dict(tiny_config)
    data["orders"]["service_s"] = -5
    with pytest.raises(ConfigError, match=r"orders\.service_s"):
        config_from_dict(data)


@pytest.mark.sumo
def test_a_scheduled_day_has_the_riders_of_its_forecast_and_records_it(
    tmp_path: Path, tiny_config: ScaleConfig
) -> None:
    config = scheduled(varied(tiny_config, demand_sigma=0.5), count=20)
    made = {}
    for seed in range(4):
        folder = make_scenario(config, GRID3, seed, tmp_path / f"day{seed}")
        doc = tomllib.loads((folder / "scenario.toml").read_text())
        riders = pd.read_csv(folder / "riders.csv")
        assert doc["fleet"]["schedule"] == "forecast"
        assert len(riders) == fleet_size(config, doc["fleet"]["forecast"]) == doc["scenario"]["riders"]
        assert load_scenario(folder).fleet_forecast == doc["fleet"]["forecast"]
        made[seed] = (len(riders), doc["conditions"]["demand_factor"])
    assert len({n for n, _ in made.values()}) > 1  # the days' fleets differ, with their demand
    # the busiest day of the four has at least as many riders as the quietest
    by_demand = sorted(made.values(), key=lambda nd: nd[1])
    assert by_demand[-1][0] >= by_demand[0][0]
    # the same seed, the same fleet; a fixed schedule keeps the configured count
    again = make_scenario(config, GRID3, 0, tmp_path / "again")
    assert pd.read_csv(again / "riders.csv").equals(pd.read_csv(tmp_path / "day0" / "riders.csv"))
    fixed = make_scenario(varied(tiny_config, demand_sigma=0.5), GRID3, 0, tmp_path / "fixed")
    assert len(pd.read_csv(fixed / "riders.csv")) == tiny_config.riders.count


@pytest.mark.sumo
def test_a_forced_day_schedules_to_its_own_demand(tmp_path: Path, tiny_config: ScaleConfig) -> None:
    config = scheduled(tiny_config, count=10, sigma=0.0)
    busy = make_scenario(config, GRID3, 0, tmp_path / "busy", conditions=DayConditions(demand_factor=1.5))
    assert len(pd.read_csv(busy / "riders.csv")) == 15


@pytest.mark.sumo
def test_every_stop_lasts_the_days_service_time(tiny_world) -> None:  # type: ignore[no-untyped-def]
    """The replay holds a rider at each stop for the world's service time: a longer one delays deliveries."""
    delivered = {}
    for service in (30.0, 240.0):
        world = dataclasses.replace(tiny_world, service_s=service)
        env, _ = play_episode(world, EnvConfig(), "greedy", 0)
        assert env is not None and env.sim is not None
        records = [(o, r) for o, r in zip(world.orders, env.sim.records, strict=True)
                   if r.status == OrderStatus.DELIVERED]  # fmt: skip
        assert records
        for order, record in records:
            # the pickup's stop (from the ready time at the earliest) came first, then the drive to the door
            assert record.t_delivered_s >= max(record.t_picked_up_s, order.t_ready_s) + service - 1e-6
        delivered[service] = np.mean([r.t_delivered_s - o.t_placed_s for o, r in records])
    assert delivered[240.0] > delivered[30.0]
