"""The rolling-horizon OR-Tools baseline (the ``ortools`` method): a pickup-and-delivery problem per epoch.

At every epoch the pending orders and the planned, not-yet-picked-up ones are routed
anew with OR-Tools' routing solver, under a time limit, on the dispatcher's own
planned travel times (the tables at the epoch's time, as a static matrix, the usual
rolling-horizon approximation):

* one vehicle per rider, starting where and when its plan starts, with what it carries;
  routes are open (they end at a dummy node reached at no cost);
* a pickup and its drop-off on the same vehicle, the pickup first; an order on board
  is a drop-off fixed to its rider; capacities as loads;
* service time at every stop; a pickup not before its ready time (waiting allowed);
  the last stop within the shift; deadlines soft, at ``late_weight`` per second late,
  the kernel's Ψ;
* a pending order may be left unplanned at 2 × ``drop_penalty_s`` (it stays pending, and
  is rejected if it waits too long); planned orders must stay planned (a promise).

The objective is the riders' travel and service time, plus every drop-off's time from
now (a click-to-door term: without it the solver piles orders on few riders, which is
cheapest in travel), plus Ψ per second late. ``ortools`` is an optional dependency (the ``ortools`` extra).
"""

from __future__ import annotations

import importlib
from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace
from typing import Any

import numpy as np

from ueta_sumo.dispatch.domain import Order, Route, Stop, StopKind
from ueta_sumo.dispatch.kernel import fast_candidates
from ueta_sumo.dispatch.params import KernelParams
from ueta_sumo.errors import ConfigError, UetaError
from ueta_sumo.traffic.paths import SlotPaths


def require_ortools() -> None:
    """Raise a one-line UetaError naming the extra when OR-Tools is not installed."""
    try:
        importlib.import_module("ortools.constraint_solver.pywrapcp")
    except ImportError:
        raise UetaError("the 'ortools' method needs the 'ortools' extra: pip install -e '.[ortools]'") from None


# what 200 ms of search (the time limit it replaces) found per epoch at main, day 0, on one core of a 2-core
# machine: 8 on average over 209 epochs (median 2, p90 16; scripts/benchmarks/reopt.py times the method)
EPOCH_SOLUTIONS = 8
DELIVERY_WEIGHT = 1  # per second from now until a drop-off (the riders' travel has weight 1 too)
SHIFT_PENALTY_PER_S = 100  # per second of a route past its rider's shift (against Ψ = 2 for lateness)


@dataclass(frozen=True)
class SearchLimit:
    """When OR-Tools' local search stops: after ``solutions`` solutions (work: the same plans on any machine),
    or at ``time_cap_ms`` of wall time, a guard that should never bind (an evaluation reports the share of
    epochs that reached it, ``ortools_cut_share``: where it is above 0, that method's results depend on the
    machine)."""

    solutions: int
    time_cap_ms: float

    def __post_init__(self) -> None:
        if self.solutions < 1:
            raise ConfigError("<ortools>", "solution_limit", "an integer >= 1", self.solutions)
        if not self.time_cap_ms > 0:
            raise ConfigError("<ortools>", "time_cap_ms", "a time > 0 ms", self.time_cap_ms)


@dataclass(frozen=True)
class OrtoolsConfig:
    """The solver's budget and the price of leaving an order for later (service and Ψ are the kernel's)."""

    solution_limit: int = EPOCH_SOLUTIONS  # solutions the search may find per epoch (a deterministic limit)
    time_cap_ms: float = 5_000.0  # a guard per epoch; a solve it cuts is counted (ortools_cut_share)
    drop_penalty_s: float = 3600.0  # per node: leaving a pending order (two nodes) unplanned costs twice this

    def __post_init__(self) -> None:
        SearchLimit(self.solution_limit, self.time_cap_ms)
        if not self.drop_penalty_s > 0:
            raise ConfigError("<ortools>", "drop_penalty_s", "a number > 0", self.drop_penalty_s)

    @property
    def limit(self) -> SearchLimit:
        return SearchLimit(self.solution_limit, self.time_cap_ms)


@dataclass(frozen=True)
class _Node:
    location: int
    stop: Stop | None  # None: a rider's start or the dummy end


def _planned_orders(routes: Sequence[Route], orders: dict[str, Order]) -> list[tuple[int, Order | None, Stop]]:
    """Per planned stop set: (rider, order if its pickup is planned, else None with the on-board drop-off)."""
    out: list[tuple[int, Order | None, Stop]] = []
    for r, route in enumerate(routes):
        picks = {s.order_id for s in route.stops if s.kind == StopKind.PICKUP}
        for s in route.stops:
            if s.kind == StopKind.PICKUP:
                out.append((r, orders[s.order_id], s))
            elif s.order_id not in picks:
                out.append((r, None, s))
    return out


def cheapest_insertions(
    routes: Sequence[Route], pending: Sequence[Order], paths: SlotPaths, params: KernelParams
) -> list[Route]:
    """The routes with the pending orders inserted one by one, oldest first, each where ΔC is least."""
    out = list(routes)
    best = replace(params, top_k=1)
    for order in pending:
        found = fast_candidates(out, [order], paths, best)
        if len(found):
            r = int(found.rider[0])
            out[r] = out[r].insert(order, int(found.i[0]), int(found.j[0]))
    return out


@dataclass(frozen=True)
class RoutingObjective:
    """The routing objective's integer weights: per second of travel, of each drop-off's time, of
    lateness past a deadline and of a route past its rider's shift; per pending order left unplanned;
    per second an order waits past its ready time for its pickup."""

    travel: int
    delivery: int
    late: int
    shift: int
    drop: int
    pickup_wait: int = 0  # per second from an order's ready time to its pickup

    @classmethod
    def of_epoch(cls, params: KernelParams, config: OrtoolsConfig) -> RoutingObjective:
        """The rolling-horizon baseline's: the kernel's Ψ for lateness, in seconds of travel."""
        return cls(1, DELIVERY_WEIGHT, round(params.late_weight), SHIFT_PENALTY_PER_S, round(2 * config.drop_penalty_s))


@dataclass(frozen=True)
class PdpProblem:
    """A pickup-and-delivery problem on given riders' routes: the nodes, their pairs and the travel times."""

    routes: tuple[Route, ...]  # the riders as they are (start, clock, load, capacity, shift)
    nodes: tuple[_Node, ...]  # one start per rider, then the dummy end, then the stops
    pairs: tuple[tuple[int, int, bool], ...]  # (pickup node, drop-off node, may be left unplanned)
    fixed: tuple[tuple[int, int], ...]  # (drop-off node, rider) of the orders on board
    now_s: float
    service_s: float

    @property
    def end(self) -> int:
        return len(self.routes)

    def locations(self) -> np.ndarray:
        return np.array([max(node.location, 0) for node in self.nodes], dtype=np.int64)


def pdp_problem(
    routes: Sequence[Route], pending: Sequence[Order], orders: dict[str, Order], now_s: float, service_s: float
) -> PdpProblem:
    """The problem of ``routes`` (their planned orders stay planned) and the ``pending`` orders (optional)."""
    nodes: list[_Node] = [_Node(route.location, None) for route in routes]  # vehicle starts
    nodes.append(_Node(-1, None))
    pairs: list[tuple[int, int, bool]] = []
    fixed: list[tuple[int, int]] = []
    for r, order, stop in _planned_orders(routes, orders):
        if order is None:
            fixed.append((len(nodes), r))
            nodes.append(_Node(stop.location, stop))
        else:
            pairs.append((len(nodes), len(nodes) + 1, False))
            nodes += [_Node(order.pickup, order.pickup_stop()), _Node(order.dropoff, order.dropoff_stop())]
    for order in pending:
        pairs.append((len(nodes), len(nodes) + 1, True))
        nodes += [_Node(order.pickup, order.pickup_stop()), _Node(order.dropoff, order.dropoff_stop())]
    return PdpProblem(tuple(routes), tuple(nodes), tuple(pairs), tuple(fixed), now_s, service_s)


def transit_matrix(problem: PdpProblem, eta_s: np.ndarray) -> np.ndarray:
    """Integer seconds from node to node: the travel time ``eta_s`` plus the service at the node left."""
    n, end = len(problem.nodes), problem.end
    service = np.array([problem.service_s if node.stop is not None else 0.0 for node in problem.nodes])
    transit: np.ndarray = np.rint(eta_s + service[:, None]).astype(np.int64)
    transit[:, end] = np.rint(service).astype(np.int64)  # open routes: ending costs nothing but the service
    transit[end, :] = 0
    transit[:end, :end] = 0  # starts never follow each other
    transit[np.arange(n), np.arange(n)] = 0
    return transit


def solve_pdp(
    problem: PdpProblem,
    transit: np.ndarray,
    objective: RoutingObjective,
    limit: SearchLimit,
    initial: Sequence[Route],
    on_solution: Callable[[], None] | None = None,
) -> list[Route] | None:
    """New routes for every rider from OR-Tools' routing solver, or None if it found none.

    ``initial`` (one route per rider, with planned and pending orders) is where the search
    starts: left to find a first solution itself under a short time limit, the solver often
    found none, or left the pending orders out.
    """
    require_ortools()
    from ortools.constraint_solver import pywrapcp, routing_enums_pb2

    routes, nodes, now_s, end = problem.routes, problem.nodes, problem.now_s, problem.end
    n = len(nodes)
    manager = pywrapcp.RoutingIndexManager(n, len(routes), list(range(len(routes))), [end] * len(routes))
    model = pywrapcp.RoutingModel(manager)
    arc = model.RegisterTransitMatrix(transit.tolist())
    if objective.travel == 1:
        model.SetArcCostEvaluatorOfAllVehicles(arc)
    else:
        weighted = model.RegisterTransitMatrix((transit * objective.travel).tolist())
        model.SetArcCostEvaluatorOfAllVehicles(weighted)
    horizon = int(max(r.shift_end_s for r in routes) - now_s + 4 * 3600)
    model.AddDimension(arc, horizon, horizon, False, "time")
    time_dim = model.GetDimensionOrDie("time")
    late_dim = time_dim
    if objective.delivery > 0 and objective.late > 0:
        # a copy of the clock, so that a drop-off can carry two soft costs: its delivery time (on "time")
        # and its lateness (on "late"); the solver has one soft upper bound per variable. The copy is
        # one constraint per stop, which slows the local search several times over
        model.AddDimension(arc, horizon, horizon, False, "late")
        late_dim = model.GetDimensionOrDie("late")
    demand = [node.stop.load if node.stop is not None else 0 for node in nodes]
    load = model.RegisterUnaryTransitVector(demand)
    model.AddDimensionWithVehicleCapacity(load, 0, [r.capacity for r in routes], False, "load")
    load_dim = model.GetDimensionOrDie("load")
    solver = model.solver()
    for v, route in enumerate(routes):
        start, finish = model.Start(v), model.End(v)
        time_dim.CumulVar(start).SetValue(round(max(route.t_start_s - now_s, 0.0)))
        # the last arrival within the shift (the end is one service later); soft, at a high price,
        # so that a plan the day already pushed past the shift stays a solution
        shift = max(0, int(route.shift_end_s - now_s + problem.service_s))
        time_dim.SetCumulVarSoftUpperBound(finish, shift, objective.shift)
        load_dim.CumulVar(start).SetValue(route.onboard)
    for k, node in enumerate(nodes):
        if node.stop is None:
            continue
        index = manager.NodeToIndex(k)
        if late_dim is not time_dim:
            solver.Add(late_dim.CumulVar(index) == time_dim.CumulVar(index))
        if node.stop.kind == StopKind.PICKUP:
            ready = int(max(0.0, np.ceil(node.stop.ready_s - now_s)))
            time_dim.CumulVar(index).SetMin(ready)
            if objective.pickup_wait > 0:
                time_dim.SetCumulVarSoftUpperBound(index, ready, objective.pickup_wait)
            continue
        if objective.delivery > 0:
            time_dim.SetCumulVarSoftUpperBound(index, 0, objective.delivery)  # every second until delivery
        if objective.late > 0:
            late_dim.SetCumulVarSoftUpperBound(index, max(0, int(node.stop.deadline_s - now_s)), objective.late)
    per_node = max(1, objective.drop // 2)
    for pick, drop, optional in problem.pairs:
        p, d = manager.NodeToIndex(pick), manager.NodeToIndex(drop)
        model.AddPickupAndDelivery(p, d)
        solver.Add(model.VehicleVar(p) == model.VehicleVar(d))
        solver.Add(time_dim.CumulVar(p) <= time_dim.CumulVar(d))
        if optional:
            model.AddDisjunction([p], per_node)
            model.AddDisjunction([d], per_node)
            solver.Add(model.ActiveVar(p) == model.ActiveVar(d))
    for drop, rider in problem.fixed:  # mandatory: its vehicle is its rider's
        solver.Add(model.VehicleVar(manager.NodeToIndex(drop)) == rider)

    search = pywrapcp.DefaultRoutingSearchParameters()
    search.first_solution_strategy = routing_enums_pb2.FirstSolutionStrategy.PARALLEL_CHEAPEST_INSERTION
    search.local_search_metaheuristic = routing_enums_pb2.LocalSearchMetaheuristic.GUIDED_LOCAL_SEARCH
    search.solution_limit = limit.solutions  # the deterministic limit
    search.time_limit.FromMilliseconds(max(1, int(limit.time_cap_ms)))  # a guard
    node_of_stop = {(node.stop.order_id, node.stop.kind): k for k, node in enumerate(nodes) if node.stop is not None}
    initial_routes = [[manager.NodeToIndex(node_of_stop[(s.order_id, s.kind)]) for s in route.stops]
                      for route in initial]  # fmt: skip
    if on_solution is not None:  # (a benchmark counts the solutions a time budget finds)
        model.AddAtSolutionCallback(on_solution)
    model.CloseModelWithParameters(search)
    solution = solve_from_routes(model, search, initial_routes)
    if solution is None:
        return None
    out = []
    for v, route in enumerate(routes):
        stops = []
        index = solution.Value(model.NextVar(model.Start(v)))
        while not model.IsEnd(index):
            stop = nodes[manager.IndexToNode(index)].stop
            assert stop is not None
            stops.append(stop)
            index = solution.Value(model.NextVar(index))
        out.append(replace(route, stops=tuple(stops)))
    return out


def solve_from_routes(model: Any, search: Any, routes: list[list[int]]) -> Any:
    """Solve a closed routing model from ``routes`` (node indices per vehicle) where it can read them as a
    solution, else from scratch; the solution, or None."""
    start_from = model.ReadAssignmentFromRoutes(routes, True)
    if start_from is not None:
        return model.SolveFromAssignmentWithParameters(start_from, search)
    return model.SolveWithParameters(search)


def solve_epoch(
    routes: Sequence[Route],
    pending: Sequence[Order],
    orders: dict[str, Order],
    paths: SlotPaths,
    now_s: float,
    params: KernelParams,
    config: OrtoolsConfig,
) -> list[Route] | None:
    """New routes for every rider (pending orders the solver takes included), or None if it found none.

    The travel times are the tables' at ``now_s`` for every arc (a static matrix, the usual
    rolling-horizon approximation); the search starts from the plans as they are, with each
    pending order at its cheapest insertion (the kernel's).
    """
    require_ortools()
    problem = pdp_problem(routes, pending, orders, now_s, params.service_s)
    loc = problem.locations()
    n = len(loc)
    eta, _ = paths.eta(loc[:, None], loc[None, :], np.full((n, n), now_s))
    transit = transit_matrix(problem, eta)
    initial = cheapest_insertions(routes, pending, paths, params)
    return solve_pdp(problem, transit, RoutingObjective.of_epoch(params, config), config.limit, initial)
