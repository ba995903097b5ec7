"""The reference insertion kernel: plain loops over riders, orders and positions; and the spread set, plainly.

Slow and obviously right — every insertion is built with :meth:`Route.insert`,
re-simulated from scratch and checked by :func:`insertion_feasible`. Kept for
tests and as the yardstick of ``scripts/benchmarks/kernel.py`` (and of ``spread.py``
for :func:`reference_spread`).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import numpy.typing as npt

from ueta_sumo.dispatch.candidates import Candidates
from ueta_sumo.dispatch.domain import Order, Route
from ueta_sumo.dispatch.eta import LegEta
from ueta_sumo.dispatch.params import KernelParams
from ueta_sumo.dispatch.route_sim import insertion_feasible, route_cost, route_utility, simulate_route


def reference_candidates(
    routes: Sequence[Route],
    orders: Sequence[Order],
    eta: LegEta,
    params: KernelParams,
    allowed: npt.NDArray[np.bool_] | None = None,
) -> Candidates:
    """Every feasible insertion of every order into every allowed rider's route, best ``top_k`` first.

    ``allowed[r, o]`` (optional) restricts which rider may take which order (pruning).
    """
    cols: dict[str, list[float]] = {k: [] for k in ("rider", "order", "i", "j", "delta_cost", "delta_utility",
                                                     "delta_mu", "delta_sigma", "eta_mu_s", "eta_sigma_s")}  # fmt: skip
    for r, route in enumerate(routes):
        base = simulate_route(route, eta, params)
        base_cost, base_utility = route_cost(base, params), route_utility(route, base)
        n = len(route.stops)
        for o, order in enumerate(orders):
            if allowed is not None and not allowed[r, o]:
                continue
            for i in range(1, n + 2):
                for j in range(i + 1, n + 3):
                    new_route = route.insert(order, i, j)
                    plan = simulate_route(new_route, eta, params)
                    if not insertion_feasible(base, new_route, plan, order.order_id, params):
                        continue
                    for key, value in (
                        ("rider", r), ("order", o), ("i", i), ("j", j),
                        ("delta_cost", route_cost(plan, params) - base_cost),
                        ("delta_utility", route_utility(new_route, plan) - base_utility),
                        ("delta_mu", plan.total_mu_s - base.total_mu_s),
                        ("delta_sigma", plan.total_sigma_s - base.total_sigma_s),
                        ("eta_mu_s", plan.arrival_s[j - 1]),
                        ("eta_sigma_s", plan.arrival_sigma_s[j - 1]),
                    ):  # fmt: skip
                        cols[key].append(value)
    if not cols["rider"]:
        return Candidates.empty()
    return Candidates.from_columns(cols).best(params.top_k)  # type: ignore[arg-type]


def reference_spread(cands: Candidates, riders_per_order: int) -> Candidates:
    """:meth:`Candidates.spread` (``k = 0``) by its definition: the rows in the total order (ΔC, rider,
    order, i, j) as plain tuples; each (order, rider) pair's first row is its best, and an order keeps the
    first ``riders_per_order`` of its pairs. The yardstick of ``scripts/benchmarks/spread.py`` and of the
    property test."""
    columns = [c.tolist() for c in (cands.delta_cost, cands.rider, cands.order, cands.i, cands.j)]
    total = sorted(range(len(cands)), key=lambda n: tuple(c[n] for c in columns))
    seen: set[tuple[int, int]] = set()
    taken: dict[int, int] = {}
    keep = []
    for n in total:
        order, rider = columns[2][n], columns[1][n]
        if (order, rider) in seen:
            continue  # not the pair's first row
        seen.add((order, rider))
        taken[order] = taken.get(order, 0) + 1
        if taken[order] <= riders_per_order:
            keep.append(n)
    return cands.take(np.array(keep, dtype=np.int64))
