"""Re-optimisation (the ``reopt`` method): never breaks a constraint, never raises the planned cost."""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from tests.hand_graphs import random_table
from ueta_sumo.dispatch.domain import Order, Route, StopKind
from ueta_sumo.dispatch.kernel import fast_candidates, route_costs
from ueta_sumo.dispatch.params import KernelParams
from ueta_sumo.dispatch.reopt import ReoptConfig, reoptimise
from ueta_sumo.dispatch.route_sim import precedence_ok, route_cost, simulate_route
from ueta_sumo.dispatch.workload import Workload, random_workload
from ueta_sumo.errors import ConfigError
from ueta_sumo.roadnet import RoadNetwork
from ueta_sumo.traffic.paths import EdgeGraph, SlotPaths

UNBOUNDED = ReoptConfig(max_evaluations=10**9)  # only max_passes and convergence end the search


@pytest.fixture(scope="module")
def paths(grid3: RoadNetwork) -> SlotPaths:
    return SlotPaths.build(EdgeGraph.from_network(grid3), random_table(grid3, np.random.default_rng(11)))


def assigned(w: Workload, rng: np.random.Generator, paths: SlotPaths) -> tuple[list[Route], dict[str, Order]]:
    """The workload's routes with its pending orders inserted at random feasible positions (a poor plan)."""
    routes = list(w.routes)
    for order in w.orders:
        found = fast_candidates(routes, [order], paths, KernelParams(top_k=0))
        if len(found):
            k = int(rng.integers(len(found)))
            r = int(found.rider[k])
            routes[r] = routes[r].insert(order, int(found.i[k]), int(found.j[k]))
    known = {o.order_id: o for o in w.orders}
    for route in routes:  # the workload's own planned orders, rebuilt from their stops
        for s in route.stops:
            if s.kind == StopKind.PICKUP and s.order_id not in known:
                drop = next(d for d in route.stops if d.order_id == s.order_id and d.kind == StopKind.DROPOFF)
                known[s.order_id] = Order(s.order_id, s.location, drop.location, s.t_placed_s, s.ready_s,
                                          drop.deadline_s, s.load)  # fmt: skip
    return routes, known


def total(routes: Sequence[Route], paths: SlotPaths, params: KernelParams) -> float:
    return math.fsum(route_cost(simulate_route(r, paths, params), params) for r in routes if r.stops)


@settings(max_examples=60, deadline=None)
@given(seed=st.integers(0, 2**32 - 1), beta=st.sampled_from([0.0, 0.5]), neighbours=st.sampled_from([0, 2]))
def test_reopt_keeps_every_constraint_and_never_raises_the_cost(
    seed: int, beta: float, neighbours: int, paths: SlotPaths
) -> None:
    rng = np.random.default_rng(seed)
    w = random_workload(paths.tt.n_edges, int(rng.integers(1, 5)), int(rng.integers(1, 5)), 4, rng, t_now_s=120.0)
    routes, orders = assigned(w, rng, paths)
    params = KernelParams(beta=beta, service_s=30.0)
    config = ReoptConfig(max_evaluations=10**9, neighbours=neighbours)
    result = reoptimise(routes, orders, paths, params, config)
    # the plan's cost never rises; the result's figures are the reference's
    assert result.cost_after_s <= result.cost_before_s + 1e-6
    assert result.cost_after_s == pytest.approx(total(result.routes, paths, params), rel=1e-9, abs=1e-6)
    assert result.cost_before_s == pytest.approx(total(routes, paths, params), rel=1e-9, abs=1e-6)
    for before, after in zip(routes, result.routes, strict=True):
        # each rider stays where it is, with what it carries; on-board orders stay on board
        assert (after.location, after.t_start_s, after.onboard, after.capacity) == (
            before.location, before.t_start_s, before.onboard, before.capacity)  # fmt: skip
        onboard = {s.order_id for s in before.stops if s.kind == StopKind.DROPOFF} - {
            s.order_id for s in before.stops if s.kind == StopKind.PICKUP
        }
        assert onboard <= {s.order_id for s in after.stops}
        assert precedence_ok(after)
        if after != before:  # a route the search changed is feasible (the others are as they were)
            plan = simulate_route(after, paths, params)
            assert max(plan.load_after, default=0) <= after.capacity and min(plan.load_after, default=0) >= 0
            assert not after.stops or plan.arrival_s[-1] <= after.shift_end_s + 1e-9
    # the same stops are planned, each once
    stops = sorted((s.order_id, s.kind) for r in routes for s in r.stops)
    assert sorted((s.order_id, s.kind) for r in result.routes for s in r.stops) == stops


@settings(max_examples=40, deadline=None)
@given(seed=st.integers(0, 2**32 - 1))
def test_compiled_route_costs_equal_the_definition(seed: int, paths: SlotPaths) -> None:
    rng = np.random.default_rng(seed)
    w = random_workload(paths.tt.n_edges, 4, 0, 6, rng, t_now_s=120.0)
    params = KernelParams(beta=0.7, service_s=45.0, late_weight=3.0)
    cost, last = route_costs(w.routes, paths, params)
    for r, route in enumerate(w.routes):
        plan = simulate_route(route, paths, params)
        assert cost[r] == pytest.approx(route_cost(plan, params), rel=1e-12, abs=1e-9)
        assert last[r] == (plan.arrival_s[-1] if route.stops else -np.inf)


def test_a_poorly_placed_order_moves_to_the_rider_next_to_it(grid3: RoadNetwork, paths: SlotPaths) -> None:
    """Hand-checked: an order given to a far rider while an idle one waits at its pickup is moved there."""
    pickup, dropoff = grid3.edge_index()["A0A1"], grid3.edge_index()["A1A2"]
    far = grid3.edge_index()["C2C1"]
    order = Order("o", pickup, dropoff, 0.0, 0.0, 900.0)
    near_rider = Route(pickup, 120.0, 0, 2, 1e9)
    far_rider = Route(far, 120.0, 0, 2, 1e9).insert(order, 1, 2)
    result = reoptimise([far_rider, near_rider], {"o": order}, paths, KernelParams(), UNBOUNDED)
    assert [m.to_rider for m in result.moves] == [1]
    assert not result.routes[0].stops and [s.order_id for s in result.routes[1].stops] == ["o", "o"]


def test_the_work_budget_cuts_the_search_the_same_way_every_time(paths: SlotPaths) -> None:
    rng = np.random.default_rng(3)
    w = random_workload(paths.tt.n_edges, 4, 4, 4, rng, t_now_s=120.0)
    routes, orders = assigned(w, rng, paths)
    free = reoptimise(routes, orders, paths, KernelParams(), UNBOUNDED)
    assert free.passes >= 2 and not free.cut_short  # the instance needs more than one pass
    budget = free.evaluations - 1  # one order short of what the search wanted
    cut = reoptimise(routes, orders, paths, KernelParams(), ReoptConfig(max_evaluations=budget))
    assert cut.cut_short and cut.passes < free.passes and cut.evaluations <= budget
    again = reoptimise(routes, orders, paths, KernelParams(), ReoptConfig(max_evaluations=budget))
    assert again == cut  # no clock in it: the same plans, moves and counts


@pytest.mark.parametrize(
    ("field", "value"), [("max_evaluations", 0), ("max_passes", 0), ("min_gain_s", -1.0), ("neighbours", -1)]
)
def test_bad_reopt_config_is_a_clear_error(field: str, value: float) -> None:
    with pytest.raises(ConfigError, match=f"field '{field}'"):
        ReoptConfig(**{field: value})


def test_the_property_workloads_exercise_moves(paths: SlotPaths) -> None:
    """The instances the property test draws from are not already optimal: many of them see moves."""
    moved = 0
    for seed in range(40):
        rng = np.random.default_rng(seed)
        w = random_workload(paths.tt.n_edges, int(rng.integers(1, 5)), int(rng.integers(1, 5)), 4, rng, t_now_s=120.0)
        routes, orders = assigned(w, rng, paths)
        result = reoptimise(routes, orders, paths, KernelParams(), UNBOUNDED)
        moved += bool(result.moves) and result.cost_after_s < result.cost_before_s
    assert moved >= 10


@pytest.mark.sumo
def test_an_episode_with_reopt_keeps_every_order_state(tiny_world) -> None:  # type: ignore[no-untyped-def]
    from ueta_sumo.env.dispatch_env import EnvConfig
    from ueta_sumo.experiments.runner import play_episode

    env, kpis = play_episode(tiny_world, EnvConfig(debug=True), "reopt", 0)  # invariants checked every step
    assert env.reopt_stats and kpis["orders"] > 0
    again = play_episode(tiny_world, EnvConfig(), "reopt", 0)[1]
    assert again["outcome_return"] == kpis["outcome_return"]  # deterministic within the budget


@pytest.mark.sumo
def test_replan_refuses_to_move_an_order_on_board(tiny_world) -> None:  # type: ignore[no-untyped-def]
    from dataclasses import replace

    from ueta_sumo.env.dispatch_env import DispatchEnv, EnvConfig
    from ueta_sumo.sim.simulator import OrderStatus

    env = DispatchEnv(tiny_world, EnvConfig(observe=False))
    env.reset(seed=0)
    sim = env.sim
    assert sim is not None
    done = False
    while not done and not any(r.status == OrderStatus.PICKED_UP for r in sim.records):
        done = env.step(0)[2]
    k = next(k for k, r in enumerate(sim.records) if r.status == OrderStatus.PICKED_UP)
    oid = tiny_world.orders[k].order_id
    routes = [sim.route(r) for r in range(len(sim.riders))]
    owner = sim.records[k].rider
    other = (owner + 1) % len(routes)
    drop = next(s for s in routes[owner].stops if s.order_id == oid)
    moved = list(routes)
    moved[owner] = replace(routes[owner], stops=tuple(s for s in routes[owner].stops if s.order_id != oid))
    moved[other] = replace(routes[other], stops=(*routes[other].stops, drop))
    with pytest.raises(ValueError, match="on board"):
        sim.replan(moved)
    dropped = list(routes)
    dropped[owner] = moved[owner]
    with pytest.raises(ValueError, match="must keep the planned orders"):
        sim.replan(dropped)
    assert sim.replan(routes) == []  # the same plan changes nothing


@pytest.mark.sumo
def test_replan_refuses_split_orders_half_plans_and_moved_riders(tiny_world) -> None:  # type: ignore[no-untyped-def]
    from dataclasses import replace

    from ueta_sumo.env.dispatch_env import DispatchEnv, EnvConfig

    env = DispatchEnv(tiny_world, EnvConfig(observe=False))
    env.reset(seed=0)
    sim = env.sim
    assert sim is not None and sim.pending()
    order = tiny_world.orders[sim.pending()[0]]
    routes = [sim.route(r) for r in range(len(sim.riders))]
    split = list(routes)
    split[0] = replace(routes[0], stops=(*routes[0].stops, order.pickup_stop()))
    split[1] = replace(routes[1], stops=(*routes[1].stops, order.dropoff_stop()))
    with pytest.raises(ValueError, match="pickup, then its drop-off, on one rider"):
        sim.replan(split)
    half = list(routes)
    half[0] = replace(routes[0], stops=(*routes[0].stops, order.pickup_stop()))
    with pytest.raises(ValueError, match="pickup, then its drop-off"):
        sim.replan(half)
    moved = list(routes)
    moved[0] = replace(routes[0], t_start_s=routes[0].t_start_s - 500.0)
    with pytest.raises(ValueError, match="start where and when the rider is"):
        sim.replan(moved)
    assert sim.pending()[0] == tiny_world.orders.index(order)  # nothing changed
