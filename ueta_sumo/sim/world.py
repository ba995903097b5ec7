"""A World: one simulated day as the dispatcher sees it and as it really happens.

* The **planning** tables (what the kernel and the policies believe) are the
  historical average over *training* days — other seeds than the evaluated day —
  or, with a :class:`~ueta_sumo.sim.planning.Planner`, whatever it predicts at the
  time (a learned ETA model that sees the day's traces only up to now).
* The **truth** is the evaluated day's own SUMO traces: a rider entering edge ``e``
  at ``t`` takes a time drawn from that cell's distribution (lognormal with the
  cell's mean and std), then perturbed by the experiment's noise.

So the dispatcher never sees the future of the day it is judged on, as in reality.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, replace
from pathlib import Path

import pandas as pd

from ueta_sumo.dispatch.domain import Order, Rider
from ueta_sumo.errors import ScenarioError
from ueta_sumo.roadnet import RoadNetwork, load_network
from ueta_sumo.scenario.manifest import ORDERS, RIDERS, check_counts, load_scenario
from ueta_sumo.scenario.tables import read_day_tables
from ueta_sumo.sim.planning import Planner
from ueta_sumo.traffic.paths import EdgeGraph, SlotPaths
from ueta_sumo.traffic.travel_times import TravelTimes, travel_times_from_traces

EDGES = "traces/edges.parquet"


@dataclass(frozen=True)
class World:
    """Everything an episode needs about its day; built once, shared by every method."""

    name: str
    network: RoadNetwork
    orders: tuple[Order, ...]
    riders: tuple[Rider, ...]
    planning: SlotPaths  # the historical average of the training days (also the fall-back)
    truth: TravelTimes
    horizon_s: float
    planner: Planner | None = None  # a time-dependent belief (a learned ETA model); None: ``planning``
    folder: Path | None = None  # the scenario folder (the live world runs its SUMO day from it)
    service_s: float = 60.0  # a rider's time at each stop, pickup or drop-off (the scale's orders.service_s)

    def paths_at(self, t_s: float) -> SlotPaths:
        """The tables the dispatcher believes at time ``t_s``."""
        return self.planning if self.planner is None else self.planner.paths_at(t_s)


def shortened(world: World, horizon_s: float) -> World:
    """``world`` cut to ``horizon_s`` (0: its own): only the orders placed before it (the runtime setting)."""
    horizon = min(horizon_s or world.horizon_s, world.horizon_s)
    if horizon >= world.horizon_s:
        return world
    return replace(world, horizon_s=horizon, orders=tuple(o for o in world.orders if o.t_placed_s < horizon))


def with_leg_overhead(paths: SlotPaths, overhead_s: float) -> SlotPaths:
    """``paths`` with every leg ``overhead_s`` longer (a leg from a location to itself stays 0).

    A leg's time is the shortest path to its stop's edge plus that edge's own τ; the overhead goes on
    the latter only, after the paths were found, so it counts once a leg and changes no route. What it
    stands for: the time a rider loses to a stop that traffic does not — braking into it, pulling out.
    """
    if not overhead_s:
        return paths
    return replace(paths, tt=replace(paths.tt, mean_s=paths.tt.mean_s + overhead_s))


class OverheadPlanner:
    """A planner whose every table has the leg overhead of :func:`with_leg_overhead`. The inner planner's
    tables change once a slot (it caches them), so the last one shifted is kept: shifted once, not at
    every decision."""

    def __init__(self, inner: Planner, overhead_s: float) -> None:
        self.inner, self.overhead_s = inner, overhead_s
        self._last: tuple[SlotPaths, SlotPaths] | None = None  # the inner tables, and them shifted

    def paths_at(self, t_s: float) -> SlotPaths:
        paths = self.inner.paths_at(t_s)
        if self._last is None or self._last[0] is not paths:
            self._last = (paths, with_leg_overhead(paths, self.overhead_s))
        return self._last[1]


def planning_with_leg_overhead(world: World, overhead_s: float) -> World:
    """``world`` whose dispatcher plans every leg ``overhead_s`` longer (its truth unchanged)."""
    if not overhead_s:
        return world
    planner = None if world.planner is None else OverheadPlanner(world.planner, overhead_s)
    return replace(world, planning=with_leg_overhead(world.planning, overhead_s), planner=planner)


def with_fleet(world: World, fraction: float) -> World:
    """``world`` with only its first ``ceil(fraction × riders)`` riders at work (the tight fleet)."""
    if fraction >= 1.0:
        return world
    return replace(world, riders=world.riders[: max(1, math.ceil(fraction * len(world.riders)))])


def orders_from_table(frame: pd.DataFrame, network: RoadNetwork) -> tuple[Order, ...]:
    index = network.edge_index()
    return tuple(
        Order(
            str(r["order_id"]),
            index[r["pickup_edge"]],
            index[r["dropoff_edge"]],
            float(r["t_placed_s"]),
            float(r["t_ready_s"]),
            float(r["deadline_s"]),
            int(r["load"]),
        )
        for r in frame.to_dict("records")
    )


def riders_from_table(frame: pd.DataFrame, network: RoadNetwork) -> tuple[Rider, ...]:
    index = network.edge_index()
    return tuple(
        Rider(
            str(r["rider_id"]),
            index[r["start_edge"]],
            int(r["capacity"]),
            float(r["shift_start_s"]),
            float(r["shift_end_s"]),
        )
        for r in frame.to_dict("records")
    )


def _edges_table(folder: Path) -> pd.DataFrame:
    path = folder / EDGES
    if not path.exists():
        raise ScenarioError(f"{path}: no traces; run `ueta simulate {folder}` first")
    try:
        return pd.read_parquet(path)
    except Exception as exc:  # pyarrow raises several kinds for a truncated or foreign file
        raise ScenarioError(
            f"{path}: unreadable traces ({type(exc).__name__}); run `ueta simulate --force {folder}`"
        ) from None


def load_world(day: Path, training_days: Sequence[Path]) -> World:
    """The world of scenario folder ``day``, planning on the traces of ``training_days``.

    Raises:
        ScenarioError: a folder without traces, a training day on another network, or
            ``day`` among its own training days.
    """
    scenario = load_scenario(day)
    if any(t.resolve() == day.resolve() for t in training_days):
        raise ScenarioError(f"{day}: the evaluated day may not be one of its own training days")
    network = load_network(scenario.network_path)
    training = []
    for folder in training_days:
        other = load_scenario(folder)
        if other.manifest.network_sha256 != scenario.manifest.network_sha256:
            raise ScenarioError(f"{folder}: field 'network': expected the network of {day}")
        training.append(_edges_table(folder))
    orders, riders = read_day_tables(day / ORDERS, day / RIDERS, network, scenario.config.horizon_s)
    check_counts(scenario, len(orders), len(riders))
    truth = travel_times_from_traces([_edges_table(day)], network)
    planning_tt = travel_times_from_traces(training, network) if training else TravelTimes.free_flow(network)
    return World(
        name=day.name,
        network=network,
        orders=orders_from_table(orders, network),
        riders=riders_from_table(riders, network),
        planning=SlotPaths.build(EdgeGraph.from_network(network), planning_tt),
        truth=truth,
        horizon_s=scenario.config.horizon_s,
        folder=day,
        service_s=scenario.config.orders.service_s,
    )
