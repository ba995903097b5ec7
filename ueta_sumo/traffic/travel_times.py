"""TravelTimes: the table τ[edge, slot] (mean) and its spread, built from SUMO traces.

Several days are pooled per (edge, slot) with the exact pooled moments of their
traversals. Where a cell has no traversal, the **fall-back** is the edge's free-flow
time (length / speed limit) scaled by the slot's *network congestion ratio* — the
median over sampled edges of ``mean / free flow`` in that slot (1.0 when no edge is
sampled, i.e. plain free flow). Free flow alone would be biased: on a signalised
grid even an empty road takes ~1.4× free flow (junction crossing, turns, lights).
A cell with one traversal has no std of its own and takes the slot's median
coefficient of variation times its mean.

Lookups are by (edge, time). Between slot centres τ is interpolated linearly, which
keeps arrival times ``t + τ(t)`` increasing (FIFO) as long as τ never falls faster
than one second per second; :func:`enforce_fifo` makes sure of it.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt
import pandas as pd

from ueta_sumo.errors import ScenarioError
from ueta_sumo.roadnet import RoadNetwork

FloatArray = npt.NDArray[np.float64]
IntArray = npt.NDArray[np.int64]


@dataclass(frozen=True)
class TravelTimes:
    """Time-dependent edge travel times.

    Attributes:
        mean_s: τ̄[edge, slot] in seconds, shape (E, S), FIFO-consistent.
        std_s: spread of a single traversal in that cell, seconds, shape (E, S).
        count: traversals behind each cell, shape (E, S) (0: fall-back value).
        slot_s: slot length in seconds; slot k covers ``[k slot_s, (k+1) slot_s)``.
        free_flow_s: length / speed limit per edge, shape (E,).
    """

    mean_s: FloatArray
    std_s: FloatArray
    count: IntArray
    slot_s: float
    free_flow_s: FloatArray

    # cached: read in every per-event lookup (slot_weights_one), several times per traversal
    @functools.cached_property
    def n_edges(self) -> int:
        return int(self.mean_s.shape[0])

    @functools.cached_property
    def n_slots(self) -> int:
        return int(self.mean_s.shape[1])

    @property
    def horizon_s(self) -> float:
        return self.n_slots * self.slot_s

    def slot_weights(self, t_s: FloatArray | float) -> tuple[IntArray, IntArray, FloatArray]:
        """Linear interpolation between slot centres: (k0, k1, w) with τ = (1-w) τ[k0] + w τ[k1].

        Before the first centre and after the last, τ is held constant.
        """
        x = np.asarray(t_s, dtype=np.float64) / self.slot_s - 0.5
        x = np.clip(x, 0.0, self.n_slots - 1.0)
        k0 = np.floor(x).astype(np.int64)
        k1 = np.minimum(k0 + 1, self.n_slots - 1)
        return k0, k1, x - k0

    def slot_weights_one(self, t_s: float) -> tuple[int, int, float]:
        """:meth:`slot_weights` for one time, in plain Python numbers (for per-event loops)."""
        x = min(max(t_s / self.slot_s - 0.5, 0.0), self.n_slots - 1.0)
        k0 = math.floor(x)
        return k0, min(k0 + 1, self.n_slots - 1), x - k0

    def mean_at(self, edges: IntArray | int, t_s: FloatArray | float) -> FloatArray:
        """Mean traversal time of ``edges`` entered at ``t_s`` (broadcast), seconds."""
        k0, k1, w = self.slot_weights(t_s)
        e = np.asarray(edges, dtype=np.int64)
        return np.asarray((1.0 - w) * self.mean_s[e, k0] + w * self.mean_s[e, k1])

    def std_at(self, edges: IntArray | int, t_s: FloatArray | float) -> FloatArray:
        """Std of the traversal time of ``edges`` entered at ``t_s``, seconds."""
        k0, k1, w = self.slot_weights(t_s)
        e = np.asarray(edges, dtype=np.int64)
        return np.asarray((1.0 - w) * self.std_s[e, k0] + w * self.std_s[e, k1])

    def slot_of(self, t_s: FloatArray | float) -> IntArray:
        """The slot holding time ``t_s`` (clamped to the table)."""
        return np.clip(np.asarray(t_s, dtype=np.float64) // self.slot_s, 0, self.n_slots - 1).astype(np.int64)

    @classmethod
    def free_flow(cls, network: RoadNetwork, slot_s: float = 300.0, n_slots: int = 1) -> TravelTimes:
        """A table at plain free flow with zero spread (no traces needed)."""
        ff = network.free_flow_s
        shape = (network.n_edges, n_slots)
        return cls(np.repeat(ff[:, None], n_slots, axis=1), np.zeros(shape), np.zeros(shape, np.int64), slot_s, ff)


def enforce_fifo(mean_s: FloatArray, slot_s: float) -> FloatArray:
    """Limit drops of τ between slot centres to just under ``slot_s`` so that t + τ(t) increases."""
    out = mean_s.copy()
    floor = slot_s * (1.0 - 1e-6)
    for k in range(1, out.shape[1]):
        out[:, k] = np.maximum(out[:, k], out[:, k - 1] - floor)
    return out


def travel_times_from_traces(days: Sequence[pd.DataFrame], network: RoadNetwork) -> TravelTimes:
    """Pool the ``edges.parquet`` tables of one or more days into a TravelTimes table.

    Raises:
        ScenarioError: no day given, days with different intervals, or edges the network lacks.
    """
    if not days:
        raise ScenarioError("travel times: expected at least one day of traces, got none")
    index = network.edge_index()
    slot_s = float((days[0].t_end_s - days[0].t_begin_s).max())
    n_slots = round(float(days[0].t_begin_s.max()) / slot_s) + 1
    e_count, e_sum, e_sq = (np.zeros((network.n_edges, n_slots)) for _ in range(3))
    for day in days:
        unknown = set(day.edge_id.unique()) - set(index)
        if unknown:
            raise ScenarioError(
                f"traces: field 'edge_id': expected edges of {network.path.name}, got {sorted(unknown)[:3]}"
            )
        sampled = day[day.n > 0]
        if not (sampled.mean_tt_s > 0).all():
            raise ScenarioError("traces: field 'mean_tt_s': expected times > 0 s wherever n > 0")
        e = sampled.edge_id.map(index).to_numpy(dtype=np.int64)
        k = np.round(sampled.t_begin_s.to_numpy() / slot_s).astype(np.int64)
        if (k >= n_slots).any() or not np.allclose(k * slot_s, sampled.t_begin_s):
            raise ScenarioError(f"traces: field 't_begin_s': expected multiples of {slot_s:g} s in every day")
        n = sampled.n.to_numpy(dtype=np.float64)
        mean = sampled.mean_tt_s.to_numpy()
        var = np.nan_to_num(sampled.std_tt_s.to_numpy()) ** 2
        np.add.at(e_count, (e, k), n)
        np.add.at(e_sum, (e, k), n * mean)
        np.add.at(e_sq, (e, k), (n - 1) * var + n * mean**2)  # Σ x² recovered from the sample moments
    return _table(e_count, e_sum, e_sq, slot_s, network.free_flow_s)


def _table(count: FloatArray, total: FloatArray, sq: FloatArray, slot_s: float, ff: FloatArray) -> TravelTimes:
    sampled = count > 0
    mean = np.divide(total, count, out=np.zeros_like(total), where=sampled)
    var = np.divide(sq - count * mean**2, count - 1, out=np.full_like(total, np.nan), where=count > 1)
    std = np.sqrt(np.maximum(var, 0.0))
    ratio = np.where(sampled, mean / ff[:, None], np.nan)
    cv = np.where(count > 1, std / np.where(sampled, mean, 1.0), np.nan)
    with np.errstate(all="ignore"):
        slot_ratio = np.nan_to_num(_nanmedian(ratio), nan=1.0)
        slot_cv = np.nan_to_num(_nanmedian(cv), nan=0.0)
    mean = np.where(sampled, mean, ff[:, None] * slot_ratio[None, :])
    std = np.where(count > 1, std, mean * slot_cv[None, :])
    return TravelTimes(enforce_fifo(mean, slot_s), std, count.astype(np.int64), slot_s, ff)


def _nanmedian(a: FloatArray) -> FloatArray:
    """Column medians ignoring NaN; NaN for an all-NaN column (without numpy's warning)."""
    out = np.full(a.shape[1], np.nan)
    for k in range(a.shape[1]):
        col = a[:, k]
        col = col[~np.isnan(col)]
        if col.size:
            out[k] = float(np.median(col))
    return out
