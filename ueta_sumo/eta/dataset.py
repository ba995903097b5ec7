"""Edge travel-time data for learning, split by whole day (numpy only).

What is known at decision time ``t`` (the start of slot ``k``): the static network,
the historical average of the training days, and this day's traces of the slots
that *ended* by ``t`` (``k-2``, ``k-1``, …). A traversal entered in a slot but still on
its edge when the slot ends counts with the time it has spent so far (a lower bound,
censored at the slot's end): in a jam a tenth of the traversals last beyond their slot,
by up to six minutes, and their exit times are not known yet.
The target is the traversal time of an edge entered in slot ``k + h`` (h = 0 … H
slots ahead). Training uses per-cell moments (n, mean, var) of those traversals, so
the Gaussian NLL is exactly that of the individual traversals; evaluation uses the
traversals themselves.

Ratios are on a log scale (a gridlocked edge runs 30 × free flow). On days that differ
(incidents, rain, demand) the features say how today departs from history: each edge's
log ratio of its last observed slot to its historical average (``log_anomaly1``), its
neighbours' (``nbr_log_anomaly1``, the mean over the edges it feeds and is fed by), how many
slots in a row it has run well above history (``anomaly_age``: the time since an
anomaly began) and the network's level today (``day_level``: the median over observed
edges of log(observed / historical) in the last slot, which rain and busy days raise).
What a platform is told rather than sees is a feature too: whether it rains today (``rain``)
and how close the edge is to an incident already under way (``incident_near``: 1 on its
edge, ½ and ⅓ one and two line-graph hops away), so that a rainy day is not learned as
an average of wet and dry ones.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import numpy.typing as npt
import pandas as pd
from scipy import sparse

from ueta_sumo.errors import ScenarioError
from ueta_sumo.roadnet import RoadNetwork
from ueta_sumo.scenario.conditions import DayConditions, read_conditions
from ueta_sumo.scenario.manifest import load_scenario
from ueta_sumo.traffic.travel_times import TravelTimes, travel_times_from_traces

FloatArray = npt.NDArray[np.float64]
STATIC_FEATURES = ("log_length", "speed", "lanes", "tls", "in_degree", "out_degree")
DYNAMIC_FEATURES = ("log_ha_ratio", "ha_cv", "log_recent1_ratio", "recent1_known", "log_recent2_ratio",
                    "log_anomaly1", "nbr_log_anomaly1", "anomaly_age", "day_level", "tod_sin", "tod_cos",
                    "horizon", "rain", "incident_near")  # fmt: skip
ANOMALY_RATIO = 1.5  # an edge runs "anomalously" in a slot when it is this much slower than its history
MAX_AGE_SLOTS = 6
INCIDENT_HOPS = 2  # how far from an incident's edge ``incident_near`` reaches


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
    conditions: tuple[DayConditions, ...] = ()  # per day (empty: unknown, treated as calm)
    known: FloatArray | None = None  # (D, E, S) mean censored at each slot's end (None: ``mean``)

    @property
    def observed(self) -> FloatArray:
        """What was known of each cell when its slot ended: the censored mean (features use only this)."""
        return self.mean if self.known is None else self.known

    @property
    def n_slots(self) -> int:
        return int(self.count.shape[2])


def load_days(folders: Sequence[Path], network: RoadNetwork) -> Days:
    """Read ``traces/`` of each scenario folder."""
    index = network.edge_index()
    edges, travs, conditions = [], [], []
    for folder in folders:
        path = folder / "traces" / "edges.parquet"
        if not path.exists():
            raise ScenarioError(f"{path}: no traces; run `ueta simulate {folder}` first")
        edges.append(pd.read_parquet(path))
        travs.append(pd.read_parquet(folder / "traces" / "traversals.parquet"))
        conditions.append(read_conditions(folder, network, load_scenario(folder).config.horizon_s))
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
    known = np.full(shape, np.nan)
    for d, trav in enumerate(travs):
        known[d] = censored_means(trav, index, slot_s, shape[1:])
    names = tuple(f.name for f in folders)
    return Days(names, count, mean, var, slot_s, tuple(edges), tuple(travs), tuple(conditions), known)


def censored_means(
    traversals: pd.DataFrame, index: dict[str, int], slot_s: float, shape: tuple[int, int]
) -> FloatArray:
    """(E, S) mean traversal time by entry slot, each time cut at the end of its entry slot: what is
    known when the slot ends (NaN where nothing entered)."""
    s = (traversals.t_enter_s.to_numpy() // slot_s).astype(np.int64)
    e = traversals.edge_id.map(index).to_numpy()
    ok = s < shape[1]
    s, e = s[ok], e[ok]
    t_in = traversals.t_enter_s.to_numpy()[ok]
    t_known = np.minimum(traversals.t_exit_s.to_numpy()[ok], (s + 1) * slot_s) - t_in
    flat = e * shape[1] + s
    total = np.bincount(flat, weights=t_known, minlength=shape[0] * shape[1])
    n = np.bincount(flat, minlength=shape[0] * shape[1])
    with np.errstate(invalid="ignore", divide="ignore"):
        return (total / n).reshape(shape)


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


def line_graph_adjacency(network: RoadNetwork) -> sparse.csr_matrix:
    """(E, E) 0/1: edge e and e' are neighbours when one feeds the other (to(e) == from(e'), either way)."""
    feeds = network.to_node[:, None] == network.from_node[None, :]
    a = sparse.csr_matrix((feeds | feeds.T).astype(np.float64))
    a.setdiag(0.0)
    a.eliminate_zeros()
    return a


def neighbour_mean(network: RoadNetwork) -> sparse.csr_matrix:
    """(E, E) operator: the mean over each edge's line-graph neighbours."""
    a = line_graph_adjacency(network)
    degree = np.asarray(a.sum(axis=1)).ravel()
    return sparse.csr_matrix(sparse.diags(1.0 / np.maximum(degree, 1.0)) @ a)


def hops_from(adjacency: sparse.csr_matrix, edge: int, max_hops: int = INCIDENT_HOPS) -> npt.NDArray[np.int64]:
    """(E,) line-graph hops from ``edge`` to every edge (either direction), ``max_hops + 1`` beyond
    ``max_hops``; ``adjacency`` is :func:`line_graph_adjacency` of the network."""
    hops = np.full(adjacency.shape[0], max_hops + 1, dtype=np.int64)
    reached = np.zeros(adjacency.shape[0], dtype=bool)
    reached[edge] = True
    for h in range(max_hops + 1):
        hops[reached & (hops > h)] = h
        reached |= adjacency @ reached.astype(np.float64) > 0
    return hops


def incident_proximity(
    days: Days, d: int, network: RoadNetwork, adjacency: sparse.csr_matrix | None = None
) -> FloatArray:
    """(S, E) ``incident_near`` at the start of each slot of day ``d``: 1 / (1 + hops) to the nearest
    incident under way then (begun, not yet over), 0 beyond :data:`INCIDENT_HOPS`; ``adjacency`` is
    :func:`line_graph_adjacency` of ``network`` (made here when not given)."""
    near = np.zeros((days.n_slots, network.n_edges))
    if not days.conditions or not days.conditions[d].incidents:
        return near
    adjacency = line_graph_adjacency(network) if adjacency is None else adjacency
    index = network.edge_index()
    starts = np.arange(days.n_slots) * days.slot_s
    for incident in days.conditions[d].incidents:
        row = hops_from(adjacency, index[incident.edge_id])
        value = np.where(row <= INCIDENT_HOPS, 1.0 / (1.0 + row), 0.0)
        on = (incident.t_start_s <= starts) & (starts < incident.t_end_s)
        near[on] = np.maximum(near[on], value[None, :])
    return near


def observed_ratio(days: Days, d: int, slot: int, ha: TravelTimes) -> tuple[FloatArray, npt.NDArray[np.bool_]]:
    """(observed / historical mean, known) per edge in ``slot`` of day ``d``; 1 where unobserved."""
    obs = days.observed[d, :, slot] / ha.mean_s[:, slot]
    known = ~np.isnan(obs)
    return np.where(known, obs, 1.0), known


def dynamic_features(
    days: Days,
    d: int,
    k: int,
    h: int,
    ha: TravelTimes,
    horizon_max: int,
    neighbours: sparse.csr_matrix,
    incident_near: FloatArray | None = None,
) -> FloatArray:
    """(E, len(DYNAMIC_FEATURES)) for day ``d``, decision slot ``k``, target slot ``k + h``;
    ``neighbours`` is :func:`neighbour_mean` of the network, ``incident_near`` the (E,) row of
    :func:`incident_proximity` at slot ``k`` (None: no incident)."""
    ff = ha.free_flow_s
    target = min(k + h, days.n_slots - 1)
    # ratios on a log scale: on a gridlocked day an edge runs 30 × free flow, and the head predicts
    # a log-multiplier of the historical average anyway
    ha_ratio = np.log(ha.mean_s[:, target] / ff)
    ha_cv = ha.std_s[:, target] / ha.mean_s[:, target]
    recent = []
    for back in (1, 2):
        slot = k - back
        if slot >= 0:
            obs = days.observed[d, :, slot]
            known = ~np.isnan(obs)
            recent.append((np.log(np.where(known, obs, ha.mean_s[:, slot]) / ff), known.astype(float)))
        else:
            recent.append((ha_ratio.copy(), np.zeros_like(ha_ratio)))
    anomaly = recent[0][0] - np.log(ha.mean_s[:, max(k - 1, 0)] / ff)  # log(observed / history), last slot
    age = np.zeros_like(ff)
    running = np.ones(ff.shape, dtype=bool)
    for back in range(1, MAX_AGE_SLOTS + 1):  # slots in a row, up to k - 1, that ran well above history
        if k - back < 0:
            break
        ratio, known = observed_ratio(days, d, k - back, ha)
        running &= known & (ratio > ANOMALY_RATIO)
        age += running
    level = 0.0
    if k >= 1:
        ratio, known = observed_ratio(days, d, k - 1, ha)
        level = float(np.median(np.log(ratio[known]))) if known.sum() >= 5 else 0.0
    phase = 2 * np.pi * (target + 0.5) / days.n_slots

    def const(v: float) -> FloatArray:
        return np.full_like(ff, v)

    cols = (ha_ratio, ha_cv, recent[0][0], recent[0][1], recent[1][0], anomaly,
            neighbours @ anomaly, age / MAX_AGE_SLOTS, const(level),
            const(np.sin(phase)), const(np.cos(phase)), const(h / max(horizon_max, 1)),
            const(float(bool(days.conditions) and days.conditions[d].rain)),
            np.zeros_like(ff) if incident_near is None else incident_near)  # fmt: skip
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
    neighbours = neighbour_mean(network)
    adjacency = line_graph_adjacency(network)
    hmax = max(horizons)
    xs, cs, ms, vs, hm, hs, keys = [], [], [], [], [], [], []
    for d in range(len(days.names)):
        near = incident_proximity(days, d, network, adjacency)
        for k in range(days.n_slots) if slots is None else slots:
            for h in horizons:
                if k + h >= days.n_slots:
                    continue
                dynamic = dynamic_features(days, d, k, h, ha, hmax, neighbours, near[k])
                xs.append(np.concatenate([static, dynamic], axis=1))
                cs.append(days.count[d, :, k + h])
                ms.append(np.nan_to_num(days.mean[d, :, k + h]))
                vs.append(days.var[d, :, k + h])
                hm.append(ha.mean_s[:, k + h])
                hs.append(ha.std_s[:, k + h])
                keys.append((d, k, h))

    def stack(a: list[FloatArray]) -> FloatArray:
        return np.stack(a).astype(np.float64)

    return Snapshots(stack(xs), stack(cs), stack(ms), stack(vs), stack(hm), stack(hs), tuple(keys))
