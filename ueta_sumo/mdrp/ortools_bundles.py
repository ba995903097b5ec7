"""OR-Tools on the MDRP: each minute's bundles routed over the couriers, several in a row where that is better.

``reopt`` matches one bundle to one courier a minute, so it cannot see that a courier who delivers one
bundle could take another after it, nor what a bundle left waiting will cost. Here the same bundles and
the same couriers (free within the lookahead) are a vehicle-routing problem for OR-Tools' routing solver:

* a node per bundle; its time is the bundle's pickup, no earlier than its ready time (waiting allowed);
* from a courier's start to a bundle: the drive to the restaurant and half the pickup service; from one
  bundle to the next: the bundle's own drop-offs (the minutes from its pickup to leaving its last
  customer), the drive from there, and half a pickup service;
* cost: every order's pickup time (click-to-door up to a constant) plus the driving; a bundle left out
  costs ``serve_weight`` minutes an order, so that as many as possible are served first;
* a courier may take a bundle only if it could pick it up first thing before its off-time.

The search starts from reopt's matching, so it returns nothing worse by its objective. As in reopt, only a
route's first bundle is sent, and only when its courier is idle and must leave now; the rest is a plan,
made again next minute. The solve is skipped when no such pair exists (nothing could be sent). A solve
stops after ``solutions`` solutions (the same plans on any machine); ``time_cap_ms`` is a guard.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ueta_sumo.dispatch.ortools_plan import require_ortools, solve_from_routes
from ueta_sumo.mdrp.dispatch import Fleet, IntArray, Matching, Reopt, Send
from ueta_sumo.mdrp.instance import Instance
from ueta_sumo.mdrp.plan import halves


@dataclass
class OrtoolsBundles:
    name: str = "ortools"
    reopt: Reopt = field(default_factory=Reopt)  # the bundles, the couriers and the first solution
    solutions: int = 8  # per solve (the project's ortools method: EPOCH_SOLUTIONS)
    time_cap_ms: int = 1000  # a guard per solve

    def __post_init__(self) -> None:
        require_ortools()

    def decide(self, inst: Instance, t: int, waiting: IntArray, fleet: Fleet) -> list[Send]:
        m = self.reopt.match(inst, t, waiting, fleet)
        if m is None or not m.due(t).any():
            return []  # nothing can be sent this minute, whatever the plan
        return m.sends(t, self.first_bundles(inst, t, fleet, m))

    def first_bundles(self, inst: Instance, t: int, fleet: Fleet, m: Matching) -> list[tuple[int, int]]:
        """Each courier's first bundle in the solver's routes, as (bundle, courier column) pairs."""
        from ortools.constraint_solver import pywrapcp, routing_enums_pb2

        n_b, n_v = len(m.bundles), m.soon.size
        end = n_b + n_v  # nodes: bundles, then each courier's start, then one end for all
        p_before, _ = halves(inst.params.pickup_service_min)
        _, d_after = halves(inst.params.dropoff_service_min)
        restaurant = np.array([inst.restaurant_point(r) for r, _, _ in m.bundles])
        last = np.array([inst.order_point(seq[-1]) for _, seq, _ in m.bundles])
        busy = np.array([int(offsets[-1]) + d_after for _, _, offsets in m.bundles])  # pickup -> last customer left
        transit = np.zeros((end + 1, end + 1), dtype=np.int64)
        transit[:n_b, :n_b] = busy[:, None] + inst.minutes(last[:, None], restaurant[None, :]) + p_before
        transit[n_b:end, :n_b] = inst.minutes(fleet.point[m.soon][:, None], restaurant[None, :]) + p_before
        np.fill_diagonal(transit, 0)
        transit[:, n_b:] = 0  # into a start (never used) or the end: free
        size = np.array([len(seq) for _, seq, _ in m.bundles])

        manager = pywrapcp.RoutingIndexManager(end + 1, n_v, list(range(n_b, end)), [end] * n_v)
        model = pywrapcp.RoutingModel(manager)
        arc = model.RegisterTransitMatrix(transit.tolist())
        model.SetArcCostEvaluatorOfAllVehicles(arc)
        horizon = int(inst.off_time.max() - t + 24 * 60)
        model.AddDimension(arc, horizon, horizon, False, "time")
        clock = model.GetDimensionOrDie("time")
        for v in range(n_v):
            clock.CumulVar(model.Start(v)).SetValue(int(m.start[v] - t))
        for b, (_, seq, _) in enumerate(m.bundles):
            index = manager.NodeToIndex(b)
            clock.CumulVar(index).SetMin(max(0, int(inst.ready[list(seq)].max()) - t))
            clock.SetCumulVarSoftUpperBound(index, 0, int(size[b]))  # every order's minutes until its pickup
            model.AddDisjunction([index], int(self.reopt.serve_weight * size[b]))
            model.VehicleVar(index).SetValues([-1, *(int(v) for v in np.flatnonzero(m.servable[b]))])  # -1: left out
        search = pywrapcp.DefaultRoutingSearchParameters()
        search.first_solution_strategy = routing_enums_pb2.FirstSolutionStrategy.PATH_CHEAPEST_ARC
        search.local_search_metaheuristic = routing_enums_pb2.LocalSearchMetaheuristic.GUIDED_LOCAL_SEARCH
        search.solution_limit = self.solutions
        search.time_limit.FromMilliseconds(self.time_cap_ms)
        model.CloseModelWithParameters(search)
        initial: list[list[int]] = [[] for _ in range(n_v)]
        for b, v in m.pairs:
            initial[v].append(manager.NodeToIndex(b))
        solution = solve_from_routes(model, search, initial)
        if solution is None:
            return m.pairs
        firsts = []
        for v in range(n_v):
            index = solution.Value(model.NextVar(model.Start(v)))
            if not model.IsEnd(index):
                firsts.append((manager.IndexToNode(index), v))
        return firsts
