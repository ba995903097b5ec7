"""Re-optimisation of the riders' plans within an epoch's work budget (the ``reopt`` method).

Insertion places each order once. Here, at every epoch, an order that is planned but
not yet picked up may move to another rider or to other positions: a *relocate*
local search. For each such order, its two stops are taken out of its route, the
fast kernel prices the best insertion of the order into every route (its own,
shortened, included), and the move is made when it lowers the summed planned cost
``Σ_r C(π_r)`` (μ + βσ + Ψ·lateness, the kernel's cost) by more than ``min_gain_s``.
Passes repeat until no move improves, ``max_passes`` is reached or the budget is spent.
The budget is work, not time: ``max_evaluations`` orders priced per epoch, summed over
the passes (a pass that would take the sum past it is not started; the first always
runs), so the same day gives the same plans on any machine, however busy. The wall
time is reported beside it (``ReoptEpoch.ms``).
An order is offered to the ``neighbours`` riders nearest its pickup (a granular
neighbourhood: far riders almost never win and would cost most of the time).

Only improving moves are made, so the plan's cost never rises above what plain
insertion left; picked-up orders (a drop-off without its pickup in the route) are
never touched. The search is deterministic, its budget included (``cut_short`` says when the
budget ended it).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, replace

import numpy as np
import numpy.typing as npt

from ueta_sumo.dispatch.candidates import Candidates
from ueta_sumo.dispatch.domain import Order, Route, StopKind
from ueta_sumo.dispatch.kernel import all_insertions, nearest_rider_mask, route_costs
from ueta_sumo.dispatch.params import KernelParams
from ueta_sumo.errors import ConfigError
from ueta_sumo.traffic.paths import SlotPaths

MAX_EVALUATIONS = 400


@dataclass(frozen=True)
class ReoptConfig:
    """Budget and acceptance of the relocate search, per epoch."""

    # orders priced per epoch, over all passes: it ends 12% of main's epochs (days 0-9, normal fleet); the 50 ms
    # wall-time budget it replaced ended 20%
    max_evaluations: int = MAX_EVALUATIONS
    max_passes: int = 8  # passes over the movable orders
    min_gain_s: float = 1.0  # a move must lower the planned cost by more than this
    neighbours: int = 8  # an order may move to the riders nearest its pickup (0: every rider)

    def __post_init__(self) -> None:
        if self.max_evaluations < 1:
            raise ConfigError("<reopt>", "max_evaluations", "an integer >= 1", self.max_evaluations)
        if self.max_passes < 1:
            raise ConfigError("<reopt>", "max_passes", "an integer >= 1", self.max_passes)
        if self.neighbours < 0:
            raise ConfigError("<reopt>", "neighbours", "an integer >= 0", self.neighbours)
        if self.min_gain_s < 0:
            raise ConfigError("<reopt>", "min_gain_s", "a cost >= 0 s", self.min_gain_s)


@dataclass(frozen=True)
class Move:
    order_id: str
    from_rider: int
    to_rider: int
    gain_s: float  # planned cost saved


@dataclass(frozen=True)
class ReoptResult:
    routes: tuple[Route, ...]
    moves: tuple[Move, ...]
    cost_before_s: float
    cost_after_s: float
    evaluations: int  # orders priced
    passes: int
    cut_short: bool  # the work budget ended the search (not convergence, not max_passes)


def without(route: Route, order_id: str) -> Route:
    """``route`` with both stops of ``order_id`` taken out."""
    return replace(route, stops=tuple(s for s in route.stops if s.order_id != order_id))


def movable_orders(route: Route) -> list[str]:
    """Orders of the route that are not picked up yet: their pickup is still planned."""
    return [s.order_id for s in route.stops if s.kind == StopKind.PICKUP]


def best_per_order(found: Candidates, n_orders: int) -> npt.NDArray[np.int64]:
    """Row of each order's cheapest candidate (``-1`` if it has none); ties go to the kernel's first row."""
    best = np.full(n_orders, np.inf)
    np.minimum.at(best, found.order, found.delta_cost)
    rows = np.flatnonzero(found.delta_cost == best[found.order])
    out = np.full(n_orders, -1, dtype=np.int64)
    seen, first = np.unique(found.order[rows], return_index=True)
    out[seen] = rows[first]
    return out


def reoptimise(
    routes: Sequence[Route],
    orders: Mapping[str, Order],
    paths: SlotPaths,
    params: KernelParams,
    config: ReoptConfig,
) -> ReoptResult:
    """Relocate not-yet-picked-up orders between and within routes while the planned cost falls.

    One pass prices every relocation in a single kernel call: the routes as they are
    (for moving an order to another rider) and, per movable order, its own route
    without it (for moving it within its route), each such shortened route paired
    with its order alone. The moves are then made best gain first, skipping any that
    touches a rider an earlier move of the pass changed; those are priced anew in the
    next pass.
    """
    current = list(routes)
    costs = route_costs(current, paths, params)[0]
    before = float(costs.sum())
    moves: list[Move] = []
    evaluations, passes, cut_short = 0, 0, False
    n = len(current)
    while passes < config.max_passes:
        candidates = [(r, o) for r, route in enumerate(current) for o in movable_orders(route)]
        reduced = [without(current[r], o) for r, o in candidates]
        reduced_cost, reduced_last = route_costs(reduced, paths, params)
        # never let the search make a shift overrun: a shortened route must end within the shift
        keep = [m for m, route in enumerate(reduced) if reduced_last[m] <= route.shift_end_s]
        movable = [candidates[m] for m in keep]
        shortened = [reduced[m] for m in keep]
        shortened_cost = reduced_cost[keep]
        if not movable:
            break
        if passes and evaluations + len(movable) > config.max_evaluations:  # the pass would overrun the budget
            cut_short = True
            break
        passes += 1
        evaluations += len(movable)
        allowed = np.zeros((n + len(movable), len(movable)), dtype=np.bool_)
        allowed[:n] = nearest_rider_mask(current, [orders[o] for _, o in movable], paths, config.neighbours)
        for m, (r, _) in enumerate(movable):
            allowed[r, m] = False  # its own route still holds it: priced through the shortened one
            allowed[n + m, m] = True
        found = all_insertions([*current, *shortened], [orders[o] for _, o in movable], paths, params, allowed)
        options = []
        for m, row in enumerate(best_per_order(found, len(movable)).tolist()):
            if row < 0:
                continue
            r = movable[m][0]
            gain = float(costs[r] - shortened_cost[m] - found.delta_cost[row])
            if gain > config.min_gain_s:
                options.append((gain, m, row))
        touched: set[int] = set()
        for gain, m, row in sorted(options, key=lambda x: (-x[0], x[1])):
            r, order_id = movable[m]
            to = int(found.rider[row])
            target = r if to >= n else to
            if r in touched or target in touched:
                continue
            base = shortened[m] if to >= n else current[to]
            if target != r:
                current[r] = shortened[m]
                costs[r] = shortened_cost[m]
            current[target] = base.insert(orders[order_id], int(found.i[row]), int(found.j[row]))
            costs[target] = costs[target] - gain if target == r else costs[target] + found.delta_cost[row]
            touched |= {r, target}
            moves.append(Move(order_id, r, target, gain))
        if not touched:
            break
    after = float(route_costs(current, paths, params)[0].sum())  # recomputed, not accumulated
    return ReoptResult(tuple(current), tuple(moves), before, after, evaluations, passes, cut_short)
