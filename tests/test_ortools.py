"""The OR-Tools baseline: the model finds the known optimum of a hand-sized instance; a missing package is one line."""

from __future__ import annotations

import importlib
import itertools
import math
from collections.abc import Iterator

import pytest

from tests.hand_graphs import hand_sized_instance
from ueta_sumo.dispatch.domain import Order, Route, StopKind
from ueta_sumo.dispatch.params import KernelParams
from ueta_sumo.dispatch.route_sim import precedence_ok, simulate_route
from ueta_sumo.errors import UetaError
from ueta_sumo.roadnet import RoadNetwork
from ueta_sumo.traffic.paths import EdgeGraph, SlotPaths
from ueta_sumo.traffic.travel_times import TravelTimes

PARAMS = KernelParams(beta=0.0, service_s=60.0, late_weight=2.0)


def objective(routes: list[Route], paths: SlotPaths, now_s: float) -> float:
    """The model's objective, from the definition of a plan: travel and service, delivery times, Ψ·lateness."""
    total = 0.0
    for route in routes:
        if not route.stops:
            continue
        plan = simulate_route(route, paths, PARAMS)
        total += math.fsum(plan.leg_mu_s) + PARAMS.service_s * len(route.stops)
        for stop, arrive, late in zip(route.stops, plan.arrival_s, plan.lateness_s, strict=True):
            if stop.kind == StopKind.DROPOFF:
                total += (arrive - now_s) + PARAMS.late_weight * late
    return total


def sequences(orders: list[Order]) -> Iterator[tuple[object, ...]]:
    """Every order of the orders' stops with each pickup before its drop-off."""
    stops = [s for o in orders for s in (o.pickup_stop(), o.dropoff_stop())]
    for perm in itertools.permutations(stops):
        route = Route(0, 0.0, 0, 9, 1e9, perm)
        if precedence_ok(route):
            yield perm


def brute_force(riders: list[Route], orders: list[Order], paths: SlotPaths) -> float:
    best = math.inf
    for owner in itertools.product(range(len(riders)), repeat=len(orders)):
        per_rider = [[o for o, r in zip(orders, owner, strict=True) if r == k] for k in range(len(riders))]
        for plans in itertools.product(*(list(sequences(g)) for g in per_rider)):
            routes = [Route(r.location, r.t_start_s, r.onboard, r.capacity, r.shift_end_s, tuple(p))  # type: ignore[arg-type]
                      for r, p in zip(riders, plans, strict=True)]  # fmt: skip
            if all(max(simulate_route(rt, paths, PARAMS).load_after, default=0) <= rt.capacity for rt in routes):
                best = min(best, objective(routes, paths, 0.0))
    return best


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_the_model_finds_the_optimum_of_a_hand_sized_instance(grid3: RoadNetwork, seed: int) -> None:
    pytest.importorskip("ortools")
    from ueta_sumo.dispatch.ortools_plan import OrtoolsConfig, solve_epoch

    paths = SlotPaths.build(EdgeGraph.from_network(grid3), TravelTimes.free_flow(grid3))  # static: exact here
    orders, riders = hand_sized_instance(grid3, seed, ready_max_s=120, deadline_after_s=(100, 400), capacity=2)
    plan = solve_epoch(riders, orders, {o.order_id: o for o in orders}, paths, 0.0, PARAMS,
                       OrtoolsConfig(solution_limit=2000))  # fmt: skip
    assert plan is not None
    assert sorted(s.order_id for r in plan for s in r.stops) == sorted(o.order_id for o in orders for _ in (0, 1))
    optimum = brute_force(riders, orders, paths)
    # the model works in whole seconds: each of the ~12 terms may round by half a second
    assert objective(plan, paths, 0.0) == pytest.approx(optimum, abs=12.0)


def test_an_order_on_board_stays_with_its_rider(grid3: RoadNetwork) -> None:
    pytest.importorskip("ortools")
    from ueta_sumo.dispatch.ortools_plan import OrtoolsConfig, solve_epoch

    paths = SlotPaths.build(EdgeGraph.from_network(grid3), TravelTimes.free_flow(grid3))
    carried = Order("carried", 3, 20, 0.0, 0.0, 900.0)
    new = Order("new", 5, 7, 0.0, 0.0, 900.0)
    riders = [Route(0, 0.0, 1, 2, 1e5, (carried.dropoff_stop(),)), Route(20, 0.0, 0, 2, 1e5)]
    plan = solve_epoch(riders, [new], {"carried": carried, "new": new}, paths, 0.0, PARAMS, OrtoolsConfig())
    assert plan is not None
    assert "carried" in {s.order_id for s in plan[0].stops}  # rider 1 sits at its drop-off, yet may not take it


def test_a_missing_ortools_is_one_line_naming_the_extra(monkeypatch: pytest.MonkeyPatch) -> None:
    from ueta_sumo.policies.heuristics import make_policy

    real = importlib.import_module

    def without_ortools(name: str, *args: object) -> object:
        if name.startswith("ortools"):
            raise ImportError(name)
        return real(name, *args)  # type: ignore[arg-type]

    monkeypatch.setattr(importlib, "import_module", without_ortools)
    with pytest.raises(UetaError, match=r"needs the 'ortools' extra: pip install -e '\.\[ortools\]'"):
        make_policy("ortools", 0)


def test_the_epoch_search_is_limited_by_work_so_it_repeats_exactly(grid3: RoadNetwork) -> None:
    """OR-Tools stops after a number of solutions, not a wall time: the same epoch gives the same plans however
    busy the machine (the time cap is a guard); fewer solutions allowed never plan better."""
    pytest.importorskip("ortools")
    from ueta_sumo.dispatch.ortools_plan import OrtoolsConfig, solve_epoch

    paths = SlotPaths.build(EdgeGraph.from_network(grid3), TravelTimes.free_flow(grid3))
    orders, riders = hand_sized_instance(grid3, 3, ready_max_s=120, deadline_after_s=(100, 400), capacity=2)
    by_id = {o.order_id: o for o in orders}
    runs = [solve_epoch(riders, orders, by_id, paths, 0.0, PARAMS, OrtoolsConfig(solution_limit=n))
            for n in (1, 1, 400, 400)]  # fmt: skip
    assert all(r is not None for r in runs)
    assert runs[0] == runs[1] and runs[2] == runs[3]
    assert objective(runs[2], paths, 0.0) <= objective(runs[0], paths, 0.0)  # type: ignore[arg-type]
