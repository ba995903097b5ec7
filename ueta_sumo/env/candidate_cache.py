"""Every feasible insertion of every rider and pending order, kept up to date incrementally.

A row depends only on its rider's route (start edge and time, load, stops) and its
order, so a row stays exact while both are unchanged. On each refresh:

* riders whose route changed (an assignment, a stop reached, an idle rider's clock
  moving on) are recomputed against every pending order;
* riders whose route did not change (busy on an edge, anchored in the future) are
  computed only against the orders placed since;
* rows of orders no longer pending (assigned, rejected) are dropped.

The test ``test_cached_candidates_equal_a_fresh_computation`` holds it to a
from-scratch kernel run after every step.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import replace

import numpy as np

from ueta_sumo.dispatch.candidates import Candidates
from ueta_sumo.dispatch.domain import Order, Route
from ueta_sumo.dispatch.kernel import fast_candidates
from ueta_sumo.dispatch.params import KernelParams
from ueta_sumo.traffic.paths import SlotPaths


class CandidateCache:
    def __init__(self, planning: SlotPaths, params: KernelParams) -> None:
        self.planning = planning
        self.params = replace(params, top_k=0)
        self.rows = Candidates.empty()  # rider and order are world indices
        self._routes: dict[int, Route] = {}
        self._orders: set[int] = set()

    def _kernel(
        self, riders: list[int], routes: Sequence[Route], orders: list[int], world: Sequence[Order]
    ) -> Candidates:
        if not riders or not orders:
            return Candidates.empty()
        found = fast_candidates([routes[r] for r in riders], [world[o] for o in orders], self.planning, self.params)
        return replace(found, rider=np.asarray(riders, dtype=np.int64)[found.rider],
                       order=np.asarray(orders, dtype=np.int64)[found.order])  # fmt: skip

    def refresh(
        self, routes: Sequence[Route], pending: Sequence[int], world: Sequence[Order], planning: SlotPaths
    ) -> Candidates:
        """All rows for ``routes`` (by rider index) and the ``pending`` world orders, on ``planning``."""
        if planning is not self.planning:  # new beliefs (a learned planner moved on): start over
            self.planning, self.rows, self._routes, self._orders = planning, Candidates.empty(), {}, set()
        pending_set = set(pending)
        changed = [r for r, route in enumerate(routes) if self._routes.get(r) != route]
        unchanged = [r for r in range(len(routes)) if r not in set(changed)]
        new_orders = [o for o in pending if o not in self._orders]
        alive = np.zeros(len(world), dtype=np.bool_)
        alive[list(pending)] = True
        stale = np.zeros(len(routes), dtype=np.bool_)
        stale[changed] = True
        keep = alive[self.rows.order] & ~stale[self.rows.rider]
        self.rows = Candidates.concat([
            self.rows.take(np.flatnonzero(keep)),
            self._kernel(changed, routes, list(pending), world),
            self._kernel(unchanged, routes, new_orders, world),
        ])  # fmt: skip
        self._routes = dict(enumerate(routes))
        self._orders = pending_set
        return self.rows
