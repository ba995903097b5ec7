"""Insertion candidates as a struct of arrays, ordered best first.

A candidate is ``(rider, order, i, j)`` with the thesis's 1-based positions in the
new route (``1 <= i < j <= L + 2``) and its objective vector:

* ``delta_cost``: ΔC = C(π') − C(π), seconds of risk-adjusted cost (lower is better);
* ``delta_utility``: ΔU, change of service utility (minus summed planned click-to-door), higher is better;
* ``delta_mu`` / ``delta_sigma``: change of summed leg means / stds, seconds;
* ``eta_mu_s`` / ``eta_sigma_s``: planned arrival time of the new order's drop-off and
  its std (independent legs from the route start) — the order's predicted delivery.

Order: ΔC ascending, then rider, order, i, j — a total order, so ties are broken
the same way by every implementation.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, fields

import numpy as np
import numpy.typing as npt

FloatArray = npt.NDArray[np.float64]
IntArray = npt.NDArray[np.int64]


@dataclass(frozen=True)
class Candidates:
    rider: IntArray
    order: IntArray
    i: IntArray
    j: IntArray
    delta_cost: FloatArray
    delta_utility: FloatArray
    delta_mu: FloatArray
    delta_sigma: FloatArray
    eta_mu_s: FloatArray
    eta_sigma_s: FloatArray

    def __len__(self) -> int:
        return int(self.rider.shape[0])

    def added_lateness_s(self, kernel_beta: float, late_weight: float) -> FloatArray:
        """The planned lateness each insertion adds, the order's own included, recovered exactly from
        ΔC = Δμ + β Δσ + Ψ Δlateness (zero when the kernel gives lateness no weight: it cannot be told)."""
        if not late_weight:
            return np.zeros(len(self))
        return (self.delta_cost - self.delta_mu - kernel_beta * self.delta_sigma) / late_weight

    @classmethod
    def empty(cls) -> Candidates:
        ints = np.zeros(0, dtype=np.int64)
        floats = np.zeros(0, dtype=np.float64)
        return cls(ints, ints, ints, ints, floats, floats, floats, floats, floats, floats)

    @classmethod
    def from_columns(cls, columns: dict[str, npt.ArrayLike]) -> Candidates:
        kinds = {f.name: (np.int64 if f.name in ("rider", "order", "i", "j") else np.float64) for f in fields(cls)}
        return cls(**{name: np.asarray(columns[name], dtype=kind) for name, kind in kinds.items()})  # type: ignore[arg-type]

    @classmethod
    def concat(cls, parts: Sequence[Candidates]) -> Candidates:
        """The rows of ``parts``, in that order."""
        return cls(*(np.concatenate([getattr(p, name) for p in parts]) for name in _COLUMNS))

    def take(self, index: IntArray) -> Candidates:
        return Candidates(*(getattr(self, name)[index] for name in _COLUMNS))

    def best(self, k: int) -> Candidates:
        """The ``k`` best in the total order (all of them, sorted, when ``k == 0``)."""
        n = len(self)
        if k and n > k:
            # partition on cost first (cheap), then sort the survivors with the full key
            cut = np.partition(self.delta_cost, k - 1)[k - 1]
            keep = np.flatnonzero(self.delta_cost <= cut)
            return self.take(keep).best(0).take(np.arange(k))
        order = np.lexsort((self.j, self.i, self.order, self.rider, self.delta_cost))
        return self.take(order)

    def spread(self, k: int, riders_per_order: int) -> Candidates:
        """Up to ``k`` candidates spanning several orders: each order's best insertion for each of its
        ``riders_per_order`` best riders, then best ΔC first (the same total order as :meth:`best`).

        The ΔC top-K mostly holds one order's insertions; this set gives a policy a real choice
        between orders, riders and holding back.
        """
        if len(self) == 0:
            return self
        # Only a row at its (order, rider) pair's cheapest ΔC can be that pair's best insertion, and only a
        # pair no dearer than its order's riders_per_order-th cheapest pair can be among the order's best
        # riders: the total order is sorted over those rows alone (a few per order), not over every row
        # (tens of thousands at main when many orders wait: the full sort was most of a decision's time).
        n_riders = int(self.rider.max()) + 1
        pair = self.order * n_riders + self.rider
        cheapest = np.full(int(pair.max()) + 1, np.inf)
        np.minimum.at(cheapest, pair, self.delta_cost)
        pairs = np.flatnonzero(np.isfinite(cheapest))
        pair_order, pair_cost = pairs // n_riders, cheapest[pairs]
        by_order = np.lexsort((pair_cost, pair_order))
        # each order's riders_per_order-th cheapest pair bounds the order's rows
        last = by_order[_rank_in_runs(pair_order[by_order]) == riders_per_order - 1]
        bound = np.full(int(self.order.max()) + 1, np.inf)  # orders with fewer pairs keep them all
        bound[pair_order[last]] = pair_cost[last]
        contenders = (self.delta_cost <= cheapest[pair]) & (self.delta_cost <= bound[self.order])
        ranked = self.take(np.flatnonzero(contenders)).best(0)
        pair = ranked.order * (int(ranked.rider.max()) + 1) + ranked.rider
        _, first = np.unique(pair, return_index=True)  # each pair's first row in the total order: its best
        per_pair = ranked.take(np.sort(first))
        # rank of each rider within its order, in ΔC order
        order_sorted = np.argsort(per_pair.order, kind="stable")
        keep = np.sort(order_sorted[_rank_in_runs(per_pair.order[order_sorted]) < riders_per_order])
        chosen = per_pair.take(keep)
        return chosen.take(np.arange(min(k, len(chosen)))) if k else chosen

    def by_insertion(self) -> Candidates:
        """The same candidates ordered by (rider, order, i, j): for comparing sets of candidates."""
        return self.take(np.lexsort((self.j, self.i, self.order, self.rider)))

    def rows(self) -> list[tuple[int, int, int, int]]:
        """``(rider, order, i, j)`` of each candidate, in order."""
        return list(zip(self.rider.tolist(), self.order.tolist(), self.i.tolist(), self.j.tolist(), strict=True))


def _rank_in_runs(keys: IntArray) -> IntArray:
    """Each element's position within its run of equal ``keys`` (sorted keys: its rank within its group)."""
    starts = np.flatnonzero(np.r_[True, keys[1:] != keys[:-1]])
    return np.arange(len(keys)) - np.repeat(starts, np.diff(np.r_[starts, len(keys)]))


_COLUMNS = tuple(f.name for f in fields(Candidates))  # in field order (take and concat run every step)
