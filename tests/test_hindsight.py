"""The hindsight reference: the day model finds a hand-sized optimum; played, it is scored like every method."""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest

from tests.hand_graphs import hand_sized_instance
from ueta_sumo.dispatch.domain import Order, Route, StopKind
from ueta_sumo.dispatch.outcome import OutcomeConfig
from ueta_sumo.dispatch.params import KernelParams
from ueta_sumo.dispatch.route_sim import simulate_route
from ueta_sumo.env.dispatch_env import DispatchEnv, EnvConfig
from ueta_sumo.experiments.report import tables_markdown
from ueta_sumo.experiments.runner import run_episode
from ueta_sumo.experiments.spec import BOUND, select, with_bound
from ueta_sumo.roadnet import RoadNetwork
from ueta_sumo.sim.simulator import OrderStatus
from ueta_sumo.sim.world import World
from ueta_sumo.traffic.paths import EdgeGraph, SlotPaths
from ueta_sumo.traffic.travel_times import TravelTimes

SERVICE_S = 60.0


def day_cost(routes: list[Route], paths: SlotPaths) -> float:
    """The day model's objective from the definition of a plan: travel and service at weight 1, each
    second an order waits past its ready time at the pickup-wait price, lateness at the late price."""
    from ueta_sumo.dispatch.hindsight import outcome_objective

    w = outcome_objective(OutcomeConfig())
    total = 0.0
    for route in routes:
        if not route.stops:
            continue
        plan = simulate_route(route, paths, KernelParams(beta=0.0, service_s=SERVICE_S))
        total += w.travel * (math.fsum(plan.leg_mu_s) + SERVICE_S * len(route.stops))
        for stop, arrive, late in zip(route.stops, plan.arrival_s, plan.lateness_s, strict=True):
            if stop.kind == StopKind.PICKUP:
                total += w.pickup_wait * max(0.0, arrive - stop.ready_s)
            else:
                total += w.late * late
    return total


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_the_day_model_finds_the_optimum_of_a_hand_sized_instance(grid3: RoadNetwork, seed: int) -> None:
    """Capacity 1: every plan is a sequence of whole orders per rider, so brute force is small."""
    pytest.importorskip("ortools")
    from ueta_sumo.dispatch.hindsight import outcome_objective
    from ueta_sumo.dispatch.ortools_plan import SearchLimit, cheapest_insertions, pdp_problem, solve_pdp, transit_matrix

    paths = SlotPaths.build(EdgeGraph.from_network(grid3), TravelTimes.free_flow(grid3))  # static: exact here
    orders, riders = hand_sized_instance(grid3, seed, ready_max_s=300, deadline_after_s=(900, 1200), capacity=1)
    problem = pdp_problem(riders, orders, {}, 0.0, SERVICE_S)
    loc = problem.locations()
    eta, _ = paths.eta(loc[:, None], loc[None, :], np.zeros((len(loc), len(loc))))
    params = KernelParams(beta=0.0, service_s=SERVICE_S)
    limit = SearchLimit(solutions=2000, time_cap_ms=10_000)
    plan = solve_pdp(problem, transit_matrix(problem, eta), outcome_objective(OutcomeConfig()), limit,
                     cheapest_insertions(riders, orders, paths, params))  # fmt: skip
    assert plan is not None
    assert sorted(s.order_id for r in plan for s in r.stops) == sorted(o.order_id for o in orders for _ in (0, 1))
    best = math.inf
    for owner in itertools.product(range(len(riders)), repeat=len(orders)):
        groups = [[o for o, r in zip(orders, owner, strict=True) if r == k] for k in range(len(riders))]
        for sequences in itertools.product(*(list(itertools.permutations(g)) for g in groups)):
            routes = [Route(r.location, 0.0, 0, 1, 1e5, tuple(s for o in seq for s in (o.pickup_stop(),
                            o.dropoff_stop()))) for r, seq in zip(riders, sequences, strict=True)]  # fmt: skip
            best = min(best, day_cost(routes, paths))
    # the model works in whole seconds: ~9 arcs may round by half a second each (travel, weight 1) and
    # three pickups by a second each (the pickup-wait price); the deadlines are loose, no plan is late
    w = outcome_objective(OutcomeConfig())
    assert day_cost(plan, paths) == pytest.approx(best, abs=9 * 0.5 * w.travel + 3 * w.pickup_wait)


def test_every_order_is_known_at_the_start_and_draws_are_the_environments(tiny_world: World) -> None:
    from ueta_sumo.sim.hindsight import HindsightSimulator, episode_key_of
    from ueta_sumo.sim.realised import RealisedTimes
    from ueta_sumo.sim.simulator import SimParams

    sim = HindsightSimulator(tiny_world, RealisedTimes(tiny_world.truth), SimParams(), 0)
    assert len(sim.pending()) == len(tiny_world.orders)  # at t = 0, before any is placed
    env = DispatchEnv(tiny_world, EnvConfig())
    for seed in (0, 7):
        env.reset(seed=seed)
        assert env.sim is not None and env.sim.episode_key == episode_key_of(seed)  # the same common numbers


@pytest.mark.sumo
def test_the_reference_plays_in_the_replay_and_is_scored_like_a_method(tiny_world: World) -> None:
    pytest.importorskip("ortools")
    from ueta_sumo.dispatch.hindsight import HindsightConfig
    from ueta_sumo.sim.hindsight import HindsightSimulator, play_hindsight

    config = EnvConfig(hindsight=HindsightConfig(solutions=20))
    row = run_episode(tiny_world, config, "hindsight", seed=0)
    pareto = run_episode(tiny_world, EnvConfig(), "pareto", seed=0)
    assert set(pareto) <= set(row)  # every KPI column of a method
    assert row["orders"] == pareto["orders"] == len(tiny_world.orders)
    assert row["delivered"] + row["rejected"] + row["undelivered"] == row["orders"]
    assert math.isnan(row["reward"])  # no Algorithm 1 reward: nothing is inserted step by step

    seen: list[HindsightSimulator] = []
    original = HindsightSimulator.check_invariants

    def spy(self: HindsightSimulator) -> None:
        seen.append(self)
        original(self)

    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(HindsightSimulator, "check_invariants", spy)
        play_hindsight(tiny_world, config.sim, 0, config=HindsightConfig(solutions=20))
    sim = seen[-1]
    for order, record in zip(sim.world.orders, sim.records, strict=True):
        assert record.status in (OrderStatus.DELIVERED, OrderStatus.REJECTED)
        if record.status == OrderStatus.DELIVERED:
            assert record.t_picked_up_s is not None and record.t_delivered_s is not None
            # known from the start, but never collected before it is ready
            assert record.t_delivered_s >= order.t_ready_s + SERVICE_S - 1e-9
            assert record.t_delivered_s > record.t_picked_up_s


@pytest.mark.sumo
def test_the_references_budget_is_work_so_a_day_gives_one_plan(tiny_world: World) -> None:
    """Cut by solutions, not by the clock: two runs agree to the last number, the limit (not the guard)
    ended each solve, and a guard that does bind is counted."""
    pytest.importorskip("ortools")
    from ueta_sumo.dispatch.hindsight import HindsightConfig
    from ueta_sumo.sim.hindsight import play_hindsight

    config = HindsightConfig(solutions=15, time_limit_s=600.0)
    rows = [play_hindsight(tiny_world, EnvConfig().sim, 0, config=config) for _ in range(2)]
    timing = {"decision_ms_p50", "decision_ms_p99", "decision_ms_mean"}
    assert {k: v for k, v in rows[0].items() if k not in timing} == pytest.approx(
        {k: v for k, v in rows[1].items() if k not in timing}, nan_ok=True)  # fmt: skip
    assert rows[0]["hindsight_cut"] == 0
    solves = rows[0]["hindsight_solves"]  # the callback also sees each solve's start
    assert config.solutions * solves <= rows[0]["hindsight_solutions"] <= (config.solutions + 1) * solves
    guarded = play_hindsight(tiny_world, EnvConfig().sim, 0, config=HindsightConfig(solutions=10**9, time_limit_s=0.01))
    assert guarded["hindsight_cut"] == guarded["hindsight_solves"] >= 1


def test_the_reference_is_refused_in_the_live_world(tiny_world: World) -> None:
    from ueta_sumo.errors import ConfigError

    with pytest.raises(ConfigError, match="hindsight reference in the replay world only"):
        run_episode(tiny_world, EnvConfig(world="sumo"), "hindsight", seed=0)


def test_with_bound_adds_the_reference_to_table_one_with_a_gap_column() -> None:
    import pandas as pd

    groups = with_bound(select("final,routing,noise"))
    assert [("hindsight" in e.methods) for e in groups] == [True, True, False]
    assert "hindsight" not in {m for e in select("all") for m in e.methods}  # not in "all": it needs OR-Tools
    assert {s.name for s in BOUND.settings} == {"final", "tight"}
    rows = []
    for method, outcome, on_time in (("pareto", 10.0, 0.8), ("hindsight", 14.0, 0.9)):
        row = {"experiment": "final", "setting": "final", "scale": "tiny", "method": method, "n": 6}
        for metric in ("outcome_return", "on_time_rate"):
            row[f"{metric}_mean"], row[f"{metric}_std"] = (outcome if metric == "outcome_return" else on_time), 0.0
        rows.append(row)
    summary = pd.DataFrame(rows)
    from ueta_sumo.experiments.report import TABLE_COLUMNS

    for metric, _, _ in TABLE_COLUMNS:
        for stat in ("mean", "std"):
            if f"{metric}_{stat}" not in summary:
                summary[f"{metric}_{stat}"] = math.nan
    text = tables_markdown(summary, pd.DataFrame())
    assert "Gap to hindsight: outcome" in text and "not a proven bound" in text
    assert "| final | tiny | pareto |" in text and "+4.0 | +0.100 |" in text


def test_the_yardstick_aware_start_leaves_out_an_order_only_when_serving_it_costs_more(grid3: RoadNetwork) -> None:
    from ueta_sumo.dispatch.hindsight import planned_outcome, value_insertions
    from ueta_sumo.dispatch.ortools_plan import cheapest_insertions

    paths = SlotPaths.build(EdgeGraph.from_network(grid3), TravelTimes.free_flow(grid3))
    params = KernelParams(beta=0.0, service_s=SERVICE_S)
    orders, riders = hand_sized_instance(grid3, 0, ready_max_s=300, deadline_after_s=(900, 1200), capacity=2)
    loose = value_insertions(riders, orders, paths, params, OutcomeConfig())
    assert sum(len(r.stops) for r in loose) == 2 * len(orders)  # on time, each is worth serving
    hopeless = Order("late", orders[0].pickup, orders[0].dropoff, 0.0, 0.0, 1.0)  # due a second after it is ready
    harsh = OutcomeConfig(lateness_per_min=100.0)  # any lateness costs more than a rejection
    kept = cheapest_insertions(riders, [hopeless], paths, params)
    assert any(s.order_id == "late" for r in kept for s in r.stops)  # the kernel's insertion takes it
    assert not any(r.stops for r in value_insertions(riders, [hopeless], paths, params, harsh))
    assert planned_outcome(value_insertions(riders, [hopeless], paths, params, harsh), [hopeless], paths, params,
                           harsh) > planned_outcome(kept, [hopeless], paths, params, harsh)  # fmt: skip
