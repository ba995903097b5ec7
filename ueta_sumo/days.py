"""Making a day: background demand (SUMO's tools), orders, riders and manifest in one scenario folder.

It stands above `scenario/` (what a day is: its tables, conditions and manifest) and `sumo/` (which
runs SUMO's tools on it), composing both; neither imports it.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ueta_sumo.config import ScaleConfig
from ueta_sumo.errors import ScenarioError
from ueta_sumo.fileio import atomic_dir, write_csv_atomic, write_text_atomic
from ueta_sumo.roadnet import load_network
from ueta_sumo.scenario.conditions import INCIDENTS, DayConditions, conditions_table, draw_conditions, incidents_frame
from ueta_sumo.scenario.generate import generate_orders, generate_riders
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


def derive_seeds(seed: int) -> tuple[int, int, np.random.Generator, np.random.Generator, np.random.Generator]:
    """Independent streams from one seed: SUMO's seed, randomTrips' seed, orders, riders and the day's
    conditions. (The first four are those of the days made before conditions existed: SeedSequence
    children depend on their index only.)"""
    sumo_ss, trips_ss, orders_ss, riders_ss, conditions_ss = np.random.SeedSequence(seed).spawn(5)
    sumo_seed = int(sumo_ss.generate_state(1)[0] % (2**31 - 1))
    trips_seed = int(trips_ss.generate_state(1)[0] % (2**31 - 1))
    orders, riders, conditions = (np.random.default_rng(ss) for ss in (orders_ss, riders_ss, conditions_ss))
    return sumo_seed, trips_seed, orders, riders, conditions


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
    sumo_seed, trips_seed, orders_rng, riders_rng, conditions_rng = derive_seeds(seed)
    drawn = draw_conditions(config, network, conditions_rng)
    day = drawn if conditions is None else conditions
    orders = generate_orders(config, network, orders_rng, day.orders_factor)
    riders = generate_riders(config, network, riders_rng)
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
        write_manifest(tmp, manifest, config, conditions_table(day))  # written last: its presence means complete
    return out
