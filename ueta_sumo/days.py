"""Making a day: background demand (SUMO's tools), orders, riders and manifest in one scenario folder.

It stands above `scenario/` (what a day is: its tables, conditions and manifest) and `sumo/` (which
runs SUMO's tools on it), composing both; neither imports it.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ueta_sumo.config import ScaleConfig
from ueta_sumo.errors import ScenarioError
from ueta_sumo.fileio import atomic_dir, write_csv_atomic, write_text_atomic
from ueta_sumo.roadnet import load_network
from ueta_sumo.scenario.conditions import INCIDENTS, DayConditions, conditions_table, draw_conditions, incidents_frame
from ueta_sumo.scenario.generate import fleet_forecast, generate_orders, generate_riders
from ueta_sumo.scenario.manifest import (
    BACKGROUND,
    MANIFEST,
    ORDERS,
    RIDERS,
    Manifest,
    file_sha256,
    relative_network,
    write_manifest,
)
from ueta_sumo.sumo.conditions import CONDITIONS_ADDITIONAL, conditions_additional
from ueta_sumo.sumo.demand import generate_background
from ueta_sumo.sumo.sumocfg import write_sumocfg


@dataclass(frozen=True)
class DayStreams:
    """Independent streams from one seed: SUMO's seed, randomTrips' seed, then generators for the orders,
    the riders, the day's conditions and the fleet's forecast error. (Each is a SeedSequence child, which
    depends on its index only: the first four are those of the days made before conditions existed, and
    adding a stream leaves the others as they were.)"""

    sumo_seed: int
    trips_seed: int
    orders: np.random.Generator
    riders: np.random.Generator
    conditions: np.random.Generator
    forecast: np.random.Generator


def derive_seeds(seed: int) -> DayStreams:
    sumo_ss, trips_ss, orders_ss, riders_ss, conditions_ss, forecast_ss = np.random.SeedSequence(seed).spawn(6)
    generators = (np.random.default_rng(ss) for ss in (orders_ss, riders_ss, conditions_ss, forecast_ss))
    return DayStreams(int(sumo_ss.generate_state(1)[0] % (2**31 - 1)),
                      int(trips_ss.generate_state(1)[0] % (2**31 - 1)), *generators)  # fmt: skip


def make_scenario(
    config: ScaleConfig,
    network_path: Path,
    seed: int,
    out: Path,
    force: bool = False,
    conditions: DayConditions | None = None,
) -> Path:
    """Write a complete scenario folder ``out`` for one day (seed); atomically.

    The day's conditions are drawn from the seed unless given (``conditions``: a
    day made to order, e.g. a test's forced incident).

    Raises:
        ScenarioError: ``out`` already holds a scenario and ``force`` is false, or the
            network cannot be read.
    """
    if seed < 0:
        raise ScenarioError(f"--seed: expected an integer >= 0, got {seed}")
    if (out / MANIFEST).exists() and not force:
        raise ScenarioError(f"{out}: already holds a scenario; pass --force to replace it")
    if out.exists() and not (out / MANIFEST).exists() and any(out.iterdir()):
        raise ScenarioError(f"{out}: exists and is not a scenario folder; refusing to overwrite it")
    network = load_network(network_path)
    grid = config.network.grid_x * config.network.grid_y
    if len(network.node_ids) != grid:
        raise ScenarioError(
            f"{network_path}: expected the {config.network.grid_x}x{config.network.grid_y} grid of the scale config "
            f"(network.grid_x, network.grid_y), got {len(network.node_ids)} junctions; rebuild it with "
            f"`ueta network --scale ...` or give the matching --network"
        )
    streams = derive_seeds(seed)
    sumo_seed, trips_seed = streams.sumo_seed, streams.trips_seed
    drawn = draw_conditions(config, network, streams.conditions)
    day = drawn if conditions is None else conditions
    orders = generate_orders(config, network, streams.orders, day.orders_factor)
    forecast = fleet_forecast(config, day.orders_factor, streams.forecast)
    riders = generate_riders(config, network, streams.riders, forecast)
    with atomic_dir(out) as tmp:
        vehicles = generate_background(config, network_path, tmp / BACKGROUND, trips_seed, day.demand_factor)
        write_csv_atomic(tmp / ORDERS, orders)
        write_csv_atomic(tmp / RIDERS, riders)
        write_csv_atomic(tmp / INCIDENTS, incidents_frame(day))
        additional = conditions_additional(day, network)
        if additional is not None:
            write_text_atomic(tmp / CONDITIONS_ADDITIONAL, additional)
        manifest = Manifest(
            scale=config.name,
            seed=seed,
            horizon_s=config.horizon_s,
            network=relative_network(network_path, out),
            network_sha256=file_sha256(network_path),
            sumo_seed=sumo_seed,
            trips_seed=trips_seed,
            background_vehicles=vehicles,
            orders=len(orders),
            riders=len(riders),
        )
        extra = None if additional is None else tmp / CONDITIONS_ADDITIONAL
        write_sumocfg(tmp, network_path, config, sumo_seed, extra)
        fleet = {"schedule": config.riders.schedule, "forecast": round(forecast, 6)}
        write_manifest(tmp, manifest, config, conditions_table(day), fleet)  # written last: its presence means complete
    return out
