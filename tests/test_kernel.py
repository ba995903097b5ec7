"""The insertion kernel: fast equals reference, and both are right (hypothesis property tests)."""

from __future__ import annotations

import math
from dataclasses import fields

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from tests.hand_graphs import random_table
from ueta_sumo.dispatch.candidates import Candidates
from ueta_sumo.dispatch.domain import Order, Route
from ueta_sumo.dispatch.kernel import fast_candidates, insertion_candidates, nearest_rider_mask
from ueta_sumo.dispatch.params import KernelParams
from ueta_sumo.dispatch.reference import reference_candidates, reference_spread
from ueta_sumo.dispatch.route_sim import insertion_feasible, route_cost, route_utility, simulate_route
from ueta_sumo.dispatch.workload import Workload, random_workload
from ueta_sumo.errors import ConfigError, ScenarioError
from ueta_sumo.roadnet import RoadNetwork
from ueta_sumo.traffic.paths import EdgeGraph, SlotPaths

VALUES = [f.name for f in fields(Candidates) if f.name not in ("rider", "order", "i", "j")]


@pytest.fixture(scope="module")
def paths(grid3: RoadNetwork) -> SlotPaths:
    """Time-dependent tables on the 3x3 grid: 10 slots of 60 s, 1-3x free flow, so routes cross slots."""
    return SlotPaths.build(EdgeGraph.from_network(grid3), random_table(grid3, np.random.default_rng(7)))


def instance(seed: int, n_edges: int) -> Workload:
    rng = np.random.default_rng(seed)
    n_riders, n_orders, max_stops = int(rng.integers(1, 5)), int(rng.integers(1, 4)), int(rng.integers(0, 6))
    # shifts end within 15 min, so the shift constraint cuts some insertions in many instances
    return random_workload(
        n_edges, n_riders, n_orders, max_stops, rng, t_now_s=120.0, sla_s=900.0, max_shift_left_s=900.0
    )


def test_the_property_workloads_exercise_shift_ends(paths: SlotPaths) -> None:
    """Over the instances the property tests draw from, the shift end removes candidates in many of them."""
    cut = 0
    for seed in range(40):
        w = instance(seed, paths.tt.n_edges)
        params = KernelParams(top_k=0)
        endless = [Route(r.location, r.t_start_s, r.onboard, r.capacity, 1e9, r.stops) for r in w.routes]
        with_shift = len(fast_candidates(w.routes, w.orders, paths, params))
        without = len(fast_candidates(endless, w.orders, paths, params))
        assert with_shift <= without
        cut += with_shift < without
    assert cut >= 5


params_strategy = st.builds(
    KernelParams,
    beta=st.sampled_from([0.0, 0.5, 2.0]),
    service_s=st.sampled_from([0.0, 30.0]),
    late_weight=st.sampled_from([0.0, 2.0]),
    hard_deadlines=st.booleans(),
    top_k=st.just(0),
)


def assert_same(a: Candidates, b: Candidates) -> None:
    """Same insertions with the same values (to 1e-9); the order may differ only among exact ΔC ties."""
    a_, b_ = a.by_insertion(), b.by_insertion()
    assert a_.rows() == b_.rows()
    for name in VALUES:
        np.testing.assert_allclose(getattr(a_, name), getattr(b_, name), rtol=1e-9, atol=1e-9, err_msg=name)
    np.testing.assert_allclose(a.delta_cost, b.delta_cost, rtol=1e-9, atol=1e-9)  # both sorted by ΔC


@settings(max_examples=150, deadline=None)
@given(seed=st.integers(0, 2**32 - 1), params=params_strategy)
def test_fast_kernel_equals_reference(seed: int, params: KernelParams, paths: SlotPaths) -> None:
    w = instance(seed, paths.tt.n_edges)
    assert_same(
        reference_candidates(w.routes, w.orders, paths, params), fast_candidates(w.routes, w.orders, paths, params)
    )


@settings(max_examples=80, deadline=None)
@given(seed=st.integers(0, 2**32 - 1), params=params_strategy)
def test_every_candidate_is_feasible_and_its_delta_is_exact(seed: int, params: KernelParams, paths: SlotPaths) -> None:
    w = instance(seed, paths.tt.n_edges)
    found = fast_candidates(w.routes, w.orders, paths, params)
    for k, (r, o, i, j) in enumerate(found.rows()):
        route, order = w.routes[r], w.orders[o]
        before = simulate_route(route, paths, params)
        after_route = route.insert(order, i, j)
        after = simulate_route(after_route, paths, params)
        assert insertion_feasible(before, after_route, after, order.order_id, params)
        assert found.delta_cost[k] == pytest.approx(route_cost(after, params) - route_cost(before, params), abs=1e-9)
        assert found.delta_utility[k] == pytest.approx(
            route_utility(after_route, after) - route_utility(route, before), abs=1e-9
        )
        # capacity and ready times, checked on the plan itself
        assert max(after.load_after) <= route.capacity
        for stop, arrive, depart in zip(after_route.stops, after.arrival_s, after.depart_s, strict=True):
            assert depart >= max(arrive, stop.ready_s) + params.service_s - 1e-9


@settings(max_examples=80, deadline=None)
@given(seed=st.integers(0, 2**32 - 1), params=params_strategy, k=st.integers(1, 6))
def test_top_k_misses_nothing_better(seed: int, params: KernelParams, k: int, paths: SlotPaths) -> None:
    """Brute force over every (rider, order, i, j): the top-K are exactly the K cheapest feasible ones."""
    w = instance(seed, paths.tt.n_edges)
    everything = []
    for r, route in enumerate(w.routes):
        before = simulate_route(route, paths, params)
        for o, order in enumerate(w.orders):
            n = len(route.stops)
            for i in range(1, n + 2):
                for j in range(i + 1, n + 3):
                    new = route.insert(order, i, j)
                    plan = simulate_route(new, paths, params)
                    if insertion_feasible(before, new, plan, order.order_id, params):
                        everything.append((route_cost(plan, params) - route_cost(before, params), r, o, i, j))
    top = fast_candidates(w.routes, w.orders, paths, KernelParams(**{**params.__dict__, "top_k": k}))
    expected = sorted(everything)[:k]
    assert len(top) == len(expected)
    np.testing.assert_allclose(top.delta_cost, [e[0] for e in expected], atol=1e-9)
    # ties in ΔC may be ordered either way by float noise; the set of costs is what must match
    assert np.all(np.diff(top.delta_cost) >= 0)


def test_hand_checked_insertion(grid3: RoadNetwork) -> None:
    """An empty route and one order: only (1, 2), and ΔC is the two legs' μ + βσ."""
    paths = SlotPaths.build(EdgeGraph.from_network(grid3), random_table(grid3, np.random.default_rng(3), n_slots=1))
    route = Route(location=0, t_start_s=0.0, onboard=0, capacity=2, shift_end_s=1e6)
    order = Order("o", pickup=5, dropoff=11, t_placed_s=0.0, t_ready_s=0.0, deadline_s=1e5)
    params = KernelParams(beta=0.5, service_s=0.0, top_k=0)
    found = fast_candidates([route], [order], paths, params)
    assert found.rows() == [(0, 0, 1, 2)]
    m1, s1 = (float(x[0]) for x in paths.eta(np.array([0]), np.array([5]), np.array([0.0])))
    m2, s2 = (float(x[0]) for x in paths.eta(np.array([5]), np.array([11]), np.array([m1])))
    assert found.delta_cost[0] == pytest.approx(m1 + m2 + 0.5 * (s1 + s2))
    assert found.eta_mu_s[0] == pytest.approx(m1 + m2)
    assert found.eta_sigma_s[0] == pytest.approx(math.hypot(s1, s2))


def test_capacity_blocks_and_oversized_orders_are_rejected(paths: SlotPaths) -> None:
    full = Route(location=0, t_start_s=0.0, onboard=2, capacity=2, shift_end_s=1e6)
    order = Order("o", pickup=3, dropoff=4, t_placed_s=0.0, t_ready_s=0.0, deadline_s=900.0)
    assert len(fast_candidates([full], [order], paths, KernelParams(top_k=0))) == 0
    big = Order("big", pickup=3, dropoff=4, t_placed_s=0.0, t_ready_s=0.0, deadline_s=900.0, load=3)
    empty = Route(location=0, t_start_s=0.0, onboard=0, capacity=2, shift_end_s=1e6)
    assert len(fast_candidates([empty], [big], paths, KernelParams(top_k=0))) == 0


def test_hard_deadline_rejects_a_late_order(paths: SlotPaths) -> None:
    route = Route(location=0, t_start_s=0.0, onboard=0, capacity=2, shift_end_s=1e6)
    late = Order("late", pickup=3, dropoff=20, t_placed_s=0.0, t_ready_s=0.0, deadline_s=1.0)
    assert len(fast_candidates([route], [late], paths, KernelParams(top_k=0, hard_deadlines=True))) == 0
    params = KernelParams(top_k=0, hard_deadlines=False, late_weight=2.0, beta=0.5)
    soft = fast_candidates([route], [late], paths, params)
    assert len(soft) == 1
    lateness = soft.eta_mu_s[0] - late.deadline_s
    assert lateness > 0
    # ΔC = Δμ + β Δσ + Ψ, with Ψ the lateness penalty
    expected = soft.delta_mu[0] + 0.5 * soft.delta_sigma[0] + 2.0 * lateness
    assert soft.delta_cost[0] == pytest.approx(expected)


@pytest.mark.parametrize(
    ("make", "message"),
    [
        (lambda: Order("o", 3, 3, 0.0, 0.0, 10.0), "field 'dropoff': expected an edge other than the pickup"),
        (lambda: Order("o", 3, 4, 0.0, 50.0, 20.0), "field 'deadline_s'"),
        (lambda: Order("o", 3, 4, 10.0, 5.0, 20.0), "field 't_ready_s'"),
        (lambda: Order("o", 3, 4, 0.0, 0.0, 20.0, load=0), "field 'load'"),
        (lambda: KernelParams(beta=-1.0), "field 'beta'"),
    ],
)
def test_bad_domain_input_is_a_clear_error(make: object, message: str) -> None:
    with pytest.raises((ScenarioError, ConfigError), match=message):
        make()  # type: ignore[operator]


def test_unknown_edge_is_a_clear_error(paths: SlotPaths) -> None:
    route = Route(location=0, t_start_s=0.0, onboard=0, capacity=2, shift_end_s=1e6)
    stray = Order("stray", pickup=3, dropoff=999, t_placed_s=0.0, t_ready_s=0.0, deadline_s=900.0)
    with pytest.raises(ScenarioError, match=r"order 'stray': field 'dropoff': expected an edge index < 24"):
        insertion_candidates([route], [stray], paths, KernelParams())


def test_insert_positions_are_checked() -> None:
    route = Route(location=0, t_start_s=0.0, onboard=0, capacity=2, shift_end_s=1e6)
    order = Order("o", 3, 4, 0.0, 0.0, 900.0)
    with pytest.raises(ValueError, match="1 <= i < j <= 2"):
        route.insert(order, 2, 3)


def test_pruning_keeps_the_nearest_riders(paths: SlotPaths) -> None:
    w = random_workload(paths.tt.n_edges, 6, 4, 3, np.random.default_rng(11), t_now_s=100.0, sla_s=900.0)
    mask = nearest_rider_mask(w.routes, w.orders, paths, 2)
    assert (mask.sum(axis=0) == 2).all()
    pruned = insertion_candidates(w.routes, w.orders, paths, KernelParams(top_k=0, nearest_riders=2))
    assert all(mask[r, o] for r, o, _, _ in pruned.rows())
    everyone = insertion_candidates(w.routes, w.orders, paths, KernelParams(top_k=0, nearest_riders=6))
    assert_same(everyone, fast_candidates(w.routes, w.orders, paths, KernelParams(top_k=0)))


@settings(max_examples=200, deadline=None)
@given(
    rows=st.lists(
        st.tuples(st.integers(0, 4), st.integers(0, 5), st.integers(1, 3), st.integers(0, 3)), min_size=1, max_size=60
    ),
    k=st.integers(0, 8),
    riders_per_order=st.integers(1, 3),
)
def test_spread_is_each_orders_best_insertion_for_its_best_riders(
    rows: list[tuple[int, int, int, int]], k: int, riders_per_order: int
) -> None:
    """Candidates.spread against its definition (reference_spread, over sorted tuples); ΔC drawn from few values
    so that ties (within a pair, across pairs) are common and the total order must break them."""
    cands = Candidates.from_columns({
        "rider": [r for r, _, _, _ in rows], "order": [o for _, o, _, _ in rows],
        "i": [i for _, _, i, _ in rows], "j": [i + 1 + d for _, _, i, d in rows],
        **{name: [float((r * 7 + o * 3 + i + d) % 4) for r, o, i, d in rows] for name in VALUES},
    })  # fmt: skip
    expected = reference_spread(cands, riders_per_order).rows()
    assert cands.spread(k, riders_per_order).rows() == (expected[:k] if k else expected)
