"""The methods in the MDRP world: each is asked every minute which assignments to send now.

A method sees the orders placed and not yet assigned and the fleet (where each courier is, and from
when it can take an instruction), and answers with (courier, restaurant, drop-off sequence) triples
that the simulator executes at once. Only a courier on duty and idle can be told anything: the
problem has no diversion and no assignment updates (Reyes et al., section 1), so what is sent is final.

* ``greedy``: every order as soon as it is placed, alone, to the idle courier who picks it up first.
* ``pareto``: the project's Pareto rule on the same candidates: the front of (drop-off time, empty
  driving), then the best of their sum. It spares driving where the food is not ready yet, since a
  courier who waits at the restaurant delays nothing.
* ``reopt``: a rolling horizon. Every minute the orders waiting are bundled by restaurant and the
  bundles matched to couriers (idle, or becoming idle soon) by a minimum-cost assignment on the
  predicted click-to-door; an assignment is sent only when its courier is idle and must leave now for
  the pickup not to wait, so until then a later order can join the bundle or a better courier free up.
* ``ortools``: reopt's bundles and couriers routed by OR-Tools, a courier taking several bundles in a row
  where that is better (:mod:`~ueta_sumo.mdrp.ortools_bundles`; the ``ortools`` extra).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Protocol

import numpy as np
import numpy.typing as npt
from scipy.optimize import linear_sum_assignment

from ueta_sumo.dispatch.pareto import best_on_front, non_dominated
from ueta_sumo.errors import ConfigError
from ueta_sumo.mdrp.instance import Instance
from ueta_sumo.mdrp.plan import best_sequence, halves

IntArray = npt.NDArray[np.int64]
Send = tuple[int, int, tuple[int, ...]]  # courier, restaurant, drop-off sequence


@dataclass
class Fleet:
    """Where each courier is (a point of the instance) and the first minute it can take an instruction."""

    point: IntArray
    free_at: IntArray

    @classmethod
    def at_start(cls, inst: Instance) -> Fleet:
        return cls(np.asarray(inst.courier_point(np.arange(inst.n_couriers)), dtype=np.int64), inst.on_time.copy())

    def idle(self, inst: Instance, t: int) -> IntArray:
        """Couriers that can be told something at minute ``t``: on duty, not executing an assignment."""
        return np.flatnonzero((self.free_at <= t) & (inst.on_time <= t) & (inst.off_time >= t))


class Method(Protocol):
    name: str

    def decide(self, inst: Instance, t: int, waiting: IntArray, fleet: Fleet) -> list[Send]: ...


@dataclass
class Greedy:
    """Each order, oldest first, alone to the idle courier who picks it up first."""

    name: str = "greedy"

    def decide(self, inst: Instance, t: int, waiting: IntArray, fleet: Fleet) -> list[Send]:
        return _one_by_one(inst, t, waiting, fleet, lambda pickup, empty: pickup)


@dataclass
class Pareto:
    """Each order, oldest first, alone to a courier on the front of (pickup, empty driving): the best sum."""

    name: str = "pareto"

    def decide(self, inst: Instance, t: int, waiting: IntArray, fleet: Fleet) -> list[Send]:
        def choose(pickup: IntArray, empty: IntArray) -> npt.NDArray[np.float64]:
            objectives = np.stack([pickup, empty], axis=1).astype(np.float64)
            front = non_dominated(objectives)
            best = best_on_front(front, -(objectives[:, 0] + objectives[:, 1]))
            key = np.full(len(pickup), np.inf)
            key[best] = 0.0
            return key

        return _one_by_one(inst, t, waiting, fleet, choose)


def _one_by_one(
    inst: Instance, t: int, waiting: IntArray, fleet: Fleet, key: Callable[[IntArray, IntArray], npt.ArrayLike]
) -> list[Send]:
    """Orders oldest first, each to the idle courier of least ``key(pickup, empty driving)``."""
    idle = list(fleet.idle(inst, t))
    sends: list[Send] = []
    before, _ = halves(inst.params.pickup_service_min)
    for o in waiting[np.lexsort((waiting, inst.placed[waiting]))]:
        if not idle:
            break
        couriers = np.array(idle)
        r = int(inst.order_restaurant[o])
        empty = inst.minutes(fleet.point[couriers], inst.restaurant_point(r))
        pickup = np.maximum(t + empty + before, inst.ready[o])
        ok = pickup <= inst.off_time[couriers]
        if not ok.any():
            continue
        couriers, pickup, empty = couriers[ok], pickup[ok], empty[ok]
        c = int(couriers[int(np.argmin(key(pickup, empty)))])
        sends.append((c, r, (int(o),)))
        idle.remove(c)
    return sends


Bundle = tuple[int, tuple[int, ...], IntArray]  # restaurant, drop-off sequence, minutes from pickup to each drop-off


@dataclass
class Matching:
    """One minute's bundles (rows) and couriers free soon (columns, ``soon``), which pairs can be served
    (``servable``: the pickup within the courier's shift), when each pair must leave (``leave_by``), and the
    pairs chosen (bundle, courier column)."""

    bundles: list[Bundle]
    soon: IntArray
    start: IntArray  # when each courier of ``soon`` can leave
    servable: npt.NDArray[np.bool_]
    leave_by: IntArray
    pairs: list[tuple[int, int]]

    def due(self, t: int) -> npt.NDArray[np.bool_]:
        """Pairs that would be sent now if chosen: the courier idle and on duty, the departure not deferrable."""
        idle = self.start <= t  # (start: the later of the courier's free time, its on-time and t)
        return self.servable & idle[None, :] & (self.leave_by <= t)

    def sends(self, t: int, pairs: Sequence[tuple[int, int]]) -> list[Send]:
        """What of ``pairs`` must go now: its courier can be told and leaving later would delay the pickup;
        the rest stays open, so that a later order can join a bundle or a better courier free up."""
        due = self.due(t)
        return [(int(self.soon[j]), self.bundles[i][0], self.bundles[i][1]) for i, j in pairs if due[i, j]]


@dataclass
class Reopt:
    """The rolling horizon: bundle, match, and send only what must leave now."""

    name: str = "reopt"
    lookahead_min: int = 10  # couriers becoming idle (or coming on duty) within this are matched too
    max_bundle: int = 3  # (at most plan.MAX_BUNDLE)
    ready_spread_min: int = 10  # orders of one restaurant bundle only if ready within this of each other
    overage_weight: float = 2.0  # each predicted minute past the target counts this much more
    serve_weight: float = 1000.0  # minutes a served order is worth: serve as many as possible first

    def decide(self, inst: Instance, t: int, waiting: IntArray, fleet: Fleet) -> list[Send]:
        m = self.match(inst, t, waiting, fleet)
        return [] if m is None else m.sends(t, m.pairs)

    def match(self, inst: Instance, t: int, waiting: IntArray, fleet: Fleet) -> Matching | None:
        """This minute's bundles, the couriers free within the lookahead, and the least-cost matching of them."""
        soon = np.flatnonzero(
            (np.maximum(fleet.free_at, inst.on_time) <= t + self.lookahead_min) & (inst.off_time >= t)
        )
        if soon.size == 0 or waiting.size == 0:
            return None
        size = int(np.clip(np.ceil(waiting.size / soon.size), 1, self.max_bundle))
        bundles = self._bundles(inst, waiting, size)
        start = np.maximum(np.maximum(fleet.free_at[soon], inst.on_time[soon]), t)
        before, _ = halves(inst.params.pickup_service_min)
        target = inst.params.target_click_to_door_min
        cost = np.full((len(bundles), soon.size), np.inf)
        pickups = np.zeros_like(cost, dtype=np.int64)
        leave_by = np.zeros_like(cost, dtype=np.int64)
        for i, (r, seq, offsets) in enumerate(bundles):
            ready = int(inst.ready[list(seq)].max())
            empty = inst.minutes(fleet.point[soon], inst.restaurant_point(r))
            pickup = np.maximum(start + empty + before, ready)
            ctd = pickup[:, None] + offsets[None, :] - inst.placed[list(seq)][None, :]
            over = np.maximum(ctd - target, 0).sum(axis=1)
            c = ctd.sum(axis=1) + self.overage_weight * over - self.serve_weight * len(seq)
            cost[i] = np.where(pickup <= inst.off_time[soon], c, np.inf)
            pickups[i] = pickup
            leave_by[i] = ready - before - empty  # the latest departure that does not delay the pickup
        finite = np.isfinite(cost)
        if not finite.any():
            return None
        rows, cols = linear_sum_assignment(np.where(finite, cost, 1e12))
        pairs = [(int(i), int(j)) for i, j in zip(rows, cols, strict=True) if finite[i, j]]
        return Matching(bundles, soon, start, finite, leave_by, pairs)

    def _bundles(self, inst: Instance, waiting: IntArray, size: int) -> list[Bundle]:
        """The waiting orders grouped by restaurant, by ready time, at most ``size`` to a bundle; each with its
        best drop-off sequence and the minutes from the pickup to each drop-off."""
        out = []
        rest = inst.order_restaurant[waiting]
        for r in np.unique(rest):
            orders = waiting[rest == r]
            orders = orders[np.lexsort((orders, inst.ready[orders]))]
            group: list[int] = []
            for o in orders:
                if group and (len(group) >= size or inst.ready[o] - inst.ready[group[0]] > self.ready_spread_min):
                    out.append((int(r), *best_sequence(inst, int(r), tuple(group))))
                    group = []
                group.append(int(o))
            out.append((int(r), *best_sequence(inst, int(r), tuple(group))))
        return out


def _ortools() -> Method:
    from ueta_sumo.mdrp.ortools_bundles import OrtoolsBundles  # the ortools extra, only when asked for

    return OrtoolsBundles()


METHODS: dict[str, Callable[[], Method]] = {"greedy": Greedy, "pareto": Pareto, "reopt": Reopt, "ortools": _ortools}


def make_methods(names: Sequence[str]) -> list[Method]:
    """The methods named, in order; an unknown name is a one-line error listing the known ones."""
    unknown = [n for n in names if n not in METHODS]
    if unknown or not names:
        raise ConfigError("--methods", "methods", f"a comma-separated list of {', '.join(METHODS)}", ",".join(names))
    return [METHODS[n]() for n in names]
