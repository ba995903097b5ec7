"""Edge travel-time data for learning, split by whole day (numpy only).

What is known at decision time ``t`` (the start of slot ``k``): the static network,
the historical average of the training days, and this day's traces of the slots
that *ended* by ``t`` (``k-2``, ``k-1``; a traversal entered in slot ``k-1`` but still
on its edge at ``t`` is counted as known — a few seconds of look-ahead, documented).
The target is the traversal time of an edge entered in slot ``k + h`` (h = 0 … H
slots ahead). Training uses per-cell moments (n, mean, var) of those traversals, so
the Gaussian NLL is exactly that of the individual traversals; evaluation uses the
traversals themselves.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import numpy.typing as npt
import pandas as pd

from ueta_sumo.errors import ScenarioError
from ueta_sumo.roadnet import RoadNetwork
from ueta_sumo.traffic.travel_times import TravelTimes, travel_times_from_traces

FloatArray = npt.NDArray[np.float64]
STATIC_FEATURES = ("log_length", "speed", "lanes", "tls", "in_degree", "out_degree")
DYNAMIC_FEATURES = ("ha_ratio", "ha_cv", "recent1_ratio", "recent1_known", "recent2_ratio", "anomaly1",
                    "tod_sin", "tod_cos", "horizon")  # fmt: skip


@dataclass(frozen=True)
class Days:
    """Per-cell traversal moments of several days: arrays of shape (D, E, S)."""

    names: tuple[str, ...]
    count: FloatArray
    mean: FloatArray  # NaN where count == 0
    var: FloatArray  # sample variance, 0 where count < 2
    slot_s: float
    edges: tuple[pd.DataFrame, ...]  # the edges.parquet tables, for the historical average
    traversals: tuple[pd.DataFrame, ...]

    @property
    def n_slots(self) -> int:
        return int(self.count.shape[2])


def load_days(folders: Sequence[Path], network: RoadNetwork) -> Days:
    """Read ``traces/`` of each scenario folder."""
    index = network.edge_index()
    edges, travs = [], []
    for folder in folders:
        path = folder / "traces" / "edges.parquet"
        if not path.exists():
            raise ScenarioError(f"{path}: no traces; run `ueta simulate {folder}` first")
        edges.append(pd.read_parquet(path))
        travs.append(pd.read_parquet(folder / "traces" / "traversals.parquet"))
    slot_s = float((edges[0].t_end_s - edges[0].t_begin_s).max())
    n_slots = round(float(edges[0].t_begin_s.max()) / slot_s) + 1
    shape = (len(folders), network.n_edges, n_slots)
    count, mean, var = np.zeros(shape), np.full(shape, np.nan), np.zeros(shape)
    for d, table in enumerate(edges):
        e = table.edge_id.map(index).to_numpy(dtype=np.int64)
        k = np.round(table.t_begin_s.to_numpy() / slot_s).astype(np.int64)
        count[d, e, k] = table.n.to_numpy(dtype=float)
        mean[d, e, k] = table.mean_tt_s.to_numpy(dtype=float)
        var[d, e, k] = np.nan_to_num(table.std_tt_s.to_numpy(dtype=float)) ** 2
    mean[count == 0] = np.nan
    return Days(tuple(f.name for f in folders), count, mean, var, slot_s, tuple(edges), tuple(travs))


def historical(days: Days, network: RoadNetwork) -> TravelTimes:
    """The historical-average table (mean and std per edge and slot) of these days."""
    return travel_times_from_traces(list(days.edges), network)


def static_features(network: RoadNetwork) -> FloatArray:
    """(E, len(STATIC_FEATURES)), each column scaled to O(1)."""
    n = len(network.node_ids)
    in_deg = np.bincount(network.to_node, minlength=n)[network.from_node]
    out_deg = np.bincount(network.from_node, minlength=n)[network.to_node]
    cols = (np.log(network.length_m / 100.0), network.speed_mps / 14.0, network.lanes.astype(float),
            network.tls.astype(float), in_deg / 4.0, out_deg / 4.0)  # fmt: skip
    return np.stack(cols, axis=1)


def dynamic_features(days: Days, d: int, k: int, h: int, ha: TravelTimes, horizon_max: int) -> FloatArray:
    """(E, len(DYNAMIC_FEATURES)) for day ``d``, decision slot ``k``, target slot ``k + h``."""
    ff = ha.free_flow_s
    target = min(k + h, days.n_slots - 1)
    ha_ratio = ha.mean_s[:, target] / ff
    ha_cv = ha.std_s[:, target] / ha.mean_s[:, target]
    recent = []
    for back in (1, 2):
        slot = k - back
        if slot >= 0:
            obs = days.mean[d, :, slot] / ff
            known = ~np.isnan(obs)
            recent.append((np.where(known, obs, ha.mean_s[:, slot] / ff), known.astype(float)))
        else:
            recent.append((ha_ratio.copy(), np.zeros_like(ha_ratio)))
    prev_ha = ha.mean_s[:, max(k - 1, 0)] / ff
    phase = 2 * np.pi * (target + 0.5) / days.n_slots

    def const(v: float) -> FloatArray:
        return np.full_like(ff, v)

    cols = (ha_ratio, ha_cv, recent[0][0], recent[0][1], recent[1][0], recent[0][0] - prev_ha,
            const(np.sin(phase)), const(np.cos(phase)), const(h / max(horizon_max, 1)))  # fmt: skip
    return np.stack(cols, axis=1)


@dataclass(frozen=True)
class Snapshots:
    """Stacked samples: features (B, E, F), targets as cell moments (B, E) and their keys."""

    x: FloatArray
    count: FloatArray
    mean: FloatArray  # 0 where count == 0 (masked by count)
    var: FloatArray
    ha_mean: FloatArray
    ha_std: FloatArray
    keys: tuple[tuple[int, int, int], ...]  # (day, decision slot, horizon)


def snapshots(
    days: Days, ha: TravelTimes, network: RoadNetwork, horizons: Sequence[int], slots: Sequence[int] | None = None
) -> Snapshots:
    """Every (day, decision slot, horizon) whose target slot lies in the day (decision slots ``slots``, or all)."""
    static = static_features(network)
    hmax = max(horizons)
    xs, cs, ms, vs, hm, hs, keys = [], [], [], [], [], [], []
    for d in range(len(days.names)):
        for k in range(days.n_slots) if slots is None else slots:
            for h in horizons:
                if k + h >= days.n_slots:
                    continue
                xs.append(np.concatenate([static, dynamic_features(days, d, k, h, ha, hmax)], axis=1))
                cs.append(days.count[d, :, k + h])
                ms.append(np.nan_to_num(days.mean[d, :, k + h]))
                vs.append(days.var[d, :, k + h])
                hm.append(ha.mean_s[:, k + h])
                hs.append(ha.std_s[:, k + h])
                keys.append((d, k, h))

    def stack(a: list[FloatArray]) -> FloatArray:
        return np.stack(a).astype(np.float64)

    return Snapshots(stack(xs), stack(cs), stack(ms), stack(vs), stack(hm), stack(hs), tuple(keys))
