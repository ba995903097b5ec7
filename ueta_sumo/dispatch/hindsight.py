"""The hindsight reference (``ueta bound``): the whole day routed at once, with perfect information.

Every order of the day is known from the start (it still cannot be collected before its
ready time), and the day's own travel-time tables — its τ_e(t) from SUMO, the truth the
replay draws from — replace the history the dispatchers plan on. One pickup-and-delivery
problem over all the day's orders and riders is solved with OR-Tools' routing solver
(:mod:`ueta_sumo.dispatch.ortools_plan`), its budget a number of solutions (work, not wall time:
the same day gives the same plan on any machine; :class:`HindsightConfig`). It starts from the best
(by the planned outcome) of: the kernel's cheapest insertion of the orders in ready-time
order; a yardstick-aware insertion (each order at the best of its few cheapest insertions
by the outcome return, or left out when that is worth less than its rejection); and that
plan improved by ``reopt``'s relocate search, to convergence. (At the overloaded main of
before, OR-Tools alone, from the cheapest insertion, did not improve it within a minute:
about 40 local-search moves a second on 1,500 nodes.)

The objective follows the outcome yardstick as far as a routing model can: each second an
order waits past its ready time for its pickup at the click-to-door price (the ride
itself is priced only through lateness and travel), an order left out at the price of its
delivery lost and its rejection. The yardstick refunds a late order whole, a step that a
soft bound cannot express; lateness is charged at the refund's price per minute plus the
per-minute price, for every minute late. That is steeper than the yardstick: the solver
would rather leave out an order than deliver it more than about 3 minutes late, where the
yardstick would deliver it over ten minutes late. The yardstick-aware start below prices exactly.
Riders' travel is a tie-break at a tenth of the price of a second of click-to-door.

The solver needs a static matrix: each arc is timed at when its node is expected to be
left (first from the orders' ready times, then from the previous solution's planned
visits, ``HindsightConfig.refine`` times); of the solutions, the one whose planned
outcome on the day's tables is best is kept.

It is a reference found by a heuristic, not a proven bound: the solver may miss better
plans, and the traversal draws around the tables are not known in advance. The tables
say so.
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from dataclasses import dataclass, replace

import numpy as np

from ueta_sumo.dispatch.domain import Order, Route, StopKind
from ueta_sumo.dispatch.kernel import fast_candidates
from ueta_sumo.dispatch.ortools_plan import (
    PdpProblem,
    RoutingObjective,
    SearchLimit,
    cheapest_insertions,
    pdp_problem,
    require_ortools,
    solve_pdp,
    transit_matrix,
)
from ueta_sumo.dispatch.outcome import MINUTE_S, OutcomeConfig
from ueta_sumo.dispatch.params import KernelParams
from ueta_sumo.dispatch.reopt import ReoptConfig, reoptimise
from ueta_sumo.dispatch.route_sim import simulate_route
from ueta_sumo.errors import ConfigError
from ueta_sumo.traffic.paths import SlotPaths

POINT = 30_000  # integer cost units per point of the outcome return (a second of click-to-door is 10 at 0.02/min)


@dataclass(frozen=True)
class HindsightConfig:
    """The solver's budget for one day: ``solutions`` per solve (OR-Tools' solution limit: work, so the same
    day gives the same plan on any machine, however busy), and a wall-clock guard over the day, split evenly
    over the first solve and its refinements, that should not bind (a solve it ends is counted,
    ``hindsight_cut``: where it is above 0, the reference depends on the machine)."""

    solutions: int = 100
    time_limit_s: float = 600.0
    refine: int = 1  # solves after the first, each with arcs timed at the previous solution's visits

    def __post_init__(self) -> None:
        if not 1 <= self.solutions <= 10**9:
            raise ConfigError("--solutions", "solutions", "an integer in [1, 1e9]", self.solutions)
        if not 0 < self.time_limit_s <= 86_400:
            raise ConfigError("--time-limit", "time_limit_s", "a time in (0, 86400] s", self.time_limit_s)
        if self.refine < 0:
            raise ConfigError("<hindsight>", "refine", "an integer >= 0", self.refine)

    @property
    def variant(self) -> str:
        """How the reference's result files are told apart: by the budget that decides the plan."""
        return f"{self.solutions}sol"


def outcome_objective(outcome: OutcomeConfig) -> RoutingObjective:
    """The outcome yardstick's prices in routing-cost units (see the module's docstring)."""
    late = round(POINT * (outcome.lateness_per_min + outcome.late_order) / MINUTE_S)
    return RoutingObjective(
        travel=1,
        delivery=0,
        late=late,
        shift=10 * max(1, late),  # past the shift (with its overtime) is not an option
        drop=round(POINT * (outcome.delivery + outcome.rejection)),
        pickup_wait=max(1, round(POINT * outcome.click_to_door_per_min / MINUTE_S)),
    )


def route_value(route: Route, paths: SlotPaths, params: KernelParams, outcome: OutcomeConfig) -> float:
    """The outcome return of the route's deliveries if every leg took its mean time on ``paths``."""
    plan = simulate_route(route, paths, params)
    return sum(
        outcome.delivered(arrive - stop.t_placed_s, max(0.0, arrive - stop.deadline_s))
        for stop, arrive in zip(route.stops, plan.arrival_s, strict=True)
        if stop.kind == StopKind.DROPOFF
    )


def planned_outcome(routes: Sequence[Route], orders: Sequence[Order], paths: SlotPaths, params: KernelParams,
                    outcome: OutcomeConfig) -> float:  # fmt: skip
    """The outcome return the plans would earn if every leg took its mean time on ``paths``."""
    served = sum(1 for route in routes for stop in route.stops if stop.kind == StopKind.DROPOFF)
    total = sum(route_value(route, paths, params, outcome) for route in routes)
    return total - outcome.rejection * (len(orders) - served)


def value_insertions(routes: Sequence[Route], orders: Sequence[Order], paths: SlotPaths, params: KernelParams,
                     outcome: OutcomeConfig, tries: int = 4) -> list[Route]:  # fmt: skip
    """Insert the orders one by one, each at the best of its ``tries`` cheapest insertions by the yardstick,
    or not at all when even that is worth less than its rejection (it would make too many orders late)."""
    out = list(routes)
    values = [route_value(r, paths, params, outcome) for r in out]
    few = replace(params, top_k=tries)
    for order in orders:
        found = fast_candidates(out, [order], paths, few)
        best: tuple[float, int, Route] | None = None
        for row in range(len(found)):
            r = int(found.rider[row])
            new = out[r].insert(order, int(found.i[row]), int(found.j[row]))
            gain = route_value(new, paths, params, outcome) - values[r]
            if best is None or gain > best[0]:
                best = (gain, r, new)
        if best is not None and best[0] > -outcome.rejection:
            gain, r, out[r] = best
            values[r] += gain
    return out


def _node_times(problem: PdpProblem, paths: SlotPaths, routes: Sequence[Route] | None) -> np.ndarray:
    """When each node is expected to be left: from ready times, or from the planned visits of ``routes``."""
    service = problem.service_s
    t = np.array([route.t_start_s for route in problem.routes] + [0.0] * (len(problem.nodes) - problem.end))
    pickup_left: dict[str, float] = {}
    for k, node in enumerate(problem.nodes):
        stop = node.stop
        if stop is None:
            continue
        if stop.kind == StopKind.PICKUP:
            t[k] = pickup_left[stop.order_id] = stop.ready_s + service
        else:
            pickup = problem.nodes[k - 1]  # a pair's drop-off follows its pickup
            t[k] = pickup_left[stop.order_id] + paths.eta_one(pickup.location, node.location, t[k - 1])[0] + service
    if routes is None:
        return t
    # the planned visits replace these estimates; an order the plans leave out keeps its own
    node_of = {(n.stop.order_id, n.stop.kind): k for k, n in enumerate(problem.nodes) if n.stop is not None}
    for route in routes:
        plan = simulate_route(route, paths, KernelParams(service_s=service))
        for stop, left in zip(route.stops, plan.depart_s, strict=True):
            t[node_of[(stop.order_id, stop.kind)]] = left
    return t


@dataclass(frozen=True)
class HindsightPlan:
    routes: list[Route]
    planned_outcome: float  # on the day's tables, every leg at its mean
    solves: int
    wall_s: float
    source: int = 0  # which plan was kept: 0 cheapest insertion, 1 yardstick-aware, 2 relocated, 2 + k OR-Tools' k-th
    solutions: int = 0  # found by OR-Tools over the solves
    cut: int = 0  # solves the wall-clock guard ended before their solution limit


def solve_day(
    routes: Sequence[Route],
    orders: Sequence[Order],
    paths: SlotPaths,
    service_s: float,
    config: HindsightConfig,
    outcome: OutcomeConfig,
) -> HindsightPlan:
    """The day's plans for riders starting as ``routes`` (no stops yet), every order known, on ``paths``."""
    require_ortools()
    started = time.perf_counter()
    by_ready = sorted(orders, key=lambda o: (o.t_ready_s, o.order_id))
    params = KernelParams(beta=0.0, service_s=service_s)  # the tables are the truth: no risk to price
    problem = pdp_problem(routes, by_ready, {}, 0.0, service_s)
    loc = problem.locations()
    objective = outcome_objective(outcome)
    # the start: yardstick-aware insertion, then the relocate search of ``reopt`` on the day's tables
    # (to convergence, not cut by time); OR-Tools improves from there within the time limit
    starts = [cheapest_insertions(routes, by_ready, paths, params), value_insertions(routes, by_ready, paths, params,
                                                                                       outcome)]  # fmt: skip
    relocate = ReoptConfig(max_evaluations=10**9, max_passes=1000)  # to convergence: the day is planned once
    starts.append(list(reoptimise(starts[-1], {o.order_id: o for o in orders}, paths, params, relocate).routes))
    values = [planned_outcome(s, orders, paths, params, outcome) for s in starts]
    best_value = max(values)
    source = values.index(best_value)  # 0 cheapest insertion, 1 yardstick-aware, 2 relocated, 3+ OR-Tools
    best = current = starts[source]
    guard_ms = 1000.0 * config.time_limit_s / (1 + config.refine)
    limit = SearchLimit(solutions=config.solutions, time_cap_ms=guard_ms)
    timed_by: list[Route] | None = None
    solves = cut = 0
    found_count = [0]

    def count() -> None:
        found_count[0] += 1

    for _ in range(1 + config.refine):
        t_left = _node_times(problem, paths, timed_by)
        eta, _ = paths.eta(loc[:, None], loc[None, :], np.broadcast_to(t_left[:, None], (len(loc), len(loc))))
        before, solve_started = found_count[0], time.perf_counter()
        found = solve_pdp(problem, transit_matrix(problem, eta), objective, limit, current, on_solution=count)
        solves += 1
        guarded = 1e3 * (time.perf_counter() - solve_started) >= 0.95 * guard_ms
        cut += int(guarded and found_count[0] - before < config.solutions)  # the clock, not the limit, ended it
        if found is None:
            break
        value = planned_outcome(found, orders, paths, params, outcome)
        if value > best_value:
            best, best_value, source = found, value, 2 + solves
        current = timed_by = found
    return HindsightPlan(list(best), best_value, solves, time.perf_counter() - started, source, found_count[0], cut)
