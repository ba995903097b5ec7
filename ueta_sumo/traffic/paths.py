"""Time-dependent shortest paths η(u, v, t) between stop locations (edges).

Conventions (used everywhere in dispatch):

* A stop lies at the **end** of its edge. Leaving location ``u`` means starting at
  ``u``'s downstream junction; reaching location ``v`` means traversing ``v`` to
  its end. So ``η(u, v, t)`` is the time from ``to_node(u)`` through a path that
  ends with edge ``v``; ``η(u, u, t) = 0``.
* Couriers may turn at any junction (node-based routing, no turn restrictions).

Two implementations of the same model:

* :func:`td_dijkstra` — **exact** earliest-arrival search on the time-dependent
  network (Dijkstra with arrival-time labels; exact because τ is FIFO). It returns
  the time and the edge path. Used as the truth and for one-off queries.
* :class:`SlotPaths` — the **fast path** for the insertion kernel: for each slot,
  all-pairs static shortest paths with ``scipy.sparse.csgraph`` at that slot's τ,
  with the path variance Σσ² carried along each shortest-path tree; a query
  interpolates linearly between the two nearest slot centres. Its error against
  :func:`td_dijkstra` is measured by ``scripts/benchmarks/paths.py``.
"""

from __future__ import annotations

import heapq
import math
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt
from scipy.sparse import csr_array
from scipy.sparse.csgraph import dijkstra

from ueta_sumo.errors import ScenarioError
from ueta_sumo.roadnet import RoadNetwork
from ueta_sumo.traffic.travel_times import TravelTimes

FloatArray = npt.NDArray[np.float64]
IntArray = npt.NDArray[np.int64]


@dataclass(frozen=True)
class EdgeGraph:
    """The road graph's topology: junctions as nodes, edges as arcs."""

    n_nodes: int
    from_node: IntArray
    to_node: IntArray
    out_edges: tuple[tuple[int, ...], ...]
    edge_between: npt.NDArray[np.int32]  # (N, N): edge index from i to j, -1 if none

    @classmethod
    def from_network(cls, network: RoadNetwork) -> EdgeGraph:
        n = len(network.node_ids)
        out: list[list[int]] = [[] for _ in range(n)]
        between = np.full((n, n), -1, dtype=np.int32)
        for e, (a, b) in enumerate(zip(network.from_node, network.to_node, strict=True)):
            out[a].append(e)
            # parallel edges: keep the shortest free-flow one for path reconstruction
            if between[a, b] < 0 or network.free_flow_s[e] < network.free_flow_s[between[a, b]]:
                between[a, b] = e
        return cls(n, network.from_node, network.to_node, tuple(tuple(o) for o in out), between)


def td_dijkstra(graph: EdgeGraph, tt: TravelTimes, u: int, v: int, t_s: float) -> tuple[float, list[int]]:
    """Exact earliest arrival from location ``u`` to location ``v`` departing at ``t_s``.

    Returns:
        (travel time in seconds, the edges traversed in order, ending with ``v``).

    Raises:
        ScenarioError: ``v`` cannot be reached from ``u``.
    """
    if u == v:
        return 0.0, []
    start, goal = int(graph.to_node[u]), int(graph.from_node[v])
    best = {start: t_s}
    via: dict[int, int] = {}
    heap = [(t_s, start)]
    while heap:
        t, node = heapq.heappop(heap)
        if t > best.get(node, np.inf):
            continue
        if node == goal:
            break
        for e in graph.out_edges[node]:
            arrive = t + float(tt.mean_at(e, t))
            head = int(graph.to_node[e])
            if arrive < best.get(head, np.inf):
                best[head] = arrive
                via[head] = e
                heapq.heappush(heap, (arrive, head))
    if goal not in best:
        raise ScenarioError(f"no path from edge {u} to edge {v}: location unreachable in the network")
    path = [v]
    node = goal
    while node != start:
        e = via[node]
        path.append(e)
        node = int(graph.from_node[e])
    path.reverse()
    t_goal = best[goal]
    return t_goal + float(tt.mean_at(v, t_goal)) - t_s, path


@dataclass(frozen=True)
class SlotPaths:
    """Per-slot all-pairs shortest paths: the kernel's fast η(u, v, t) and path σ.

    Attributes:
        time_s: (S, N, N) shortest node-to-node time at each slot's τ (raised where needed for FIFO).
        var_s2: (S, N, N) Σ σ_e² along those paths (independent edges).
        pred: (S, N, N) predecessor node on the shortest path (-9999: none).
        fifo_raised_share: share of ``time_s`` entries the FIFO guard had to raise.
    """

    graph: EdgeGraph
    tt: TravelTimes
    time_s: FloatArray
    var_s2: FloatArray
    pred: npt.NDArray[np.int32]
    fifo_raised_share: float = 0.0

    @classmethod
    def build(cls, graph: EdgeGraph, tt: TravelTimes) -> SlotPaths:
        n, s = graph.n_nodes, tt.n_slots
        time_s = np.empty((s, n, n))
        var_s2 = np.empty((s, n, n))
        pred = np.empty((s, n, n), dtype=np.int32)
        for k in range(s):
            weights = csr_array((tt.mean_s[:, k], (graph.from_node, graph.to_node)), shape=(n, n))
            dist, pr = dijkstra(weights, directed=True, return_predecessors=True)
            time_s[k], pred[k] = dist, pr
            var_s2[k] = _tree_sums(dist, pr, graph.edge_between, tt.std_s[:, k] ** 2)
        if not np.isfinite(time_s).all():
            raise ScenarioError("network is not strongly connected: some locations cannot reach others")
        guarded = _fifo_paths(time_s, tt)
        return cls(graph, tt, guarded, var_s2, pred, float(np.mean(guarded > time_s)))

    def eta(self, u: IntArray, v: IntArray, t_s: FloatArray) -> tuple[FloatArray, FloatArray]:
        """Mean and std of the travel time from location ``u`` to ``v`` departing at ``t_s`` (broadcast)."""
        u, v = np.asarray(u, dtype=np.int64), np.asarray(v, dtype=np.int64)
        k0, k1, w = self.tt.slot_weights(t_s)
        a, b = self.graph.to_node[u], self.graph.from_node[v]
        mean_s, std_s = self.tt.mean_s, self.tt.std_s
        m0 = self.time_s[k0, a, b] + mean_s[v, k0]
        m1 = self.time_s[k1, a, b] + mean_s[v, k1]
        q0 = self.var_s2[k0, a, b] + std_s[v, k0] ** 2
        q1 = self.var_s2[k1, a, b] + std_s[v, k1] ** 2
        same = u == v
        mean = np.where(same, 0.0, (1.0 - w) * m0 + w * m1)
        std = np.where(same, 0.0, np.sqrt((1.0 - w) * q0 + w * q1))
        return mean, std

    def eta_one(self, u: int, v: int, t_s: float) -> tuple[float, float]:
        """:meth:`eta` for one query, in plain floats (same arithmetic; for loops over stops)."""
        if u == v:
            return 0.0, 0.0
        tt = self.tt
        k0, k1, w = tt.slot_weights_one(t_s)
        a, b = int(self.graph.to_node[u]), int(self.graph.from_node[v])
        time_s, var_s2, mean_s, std_s = self.time_s, self.var_s2, tt.mean_s, tt.std_s
        m0 = float(time_s[k0, a, b] + mean_s[v, k0])
        m1 = float(time_s[k1, a, b] + mean_s[v, k1])
        q0 = float(var_s2[k0, a, b] + std_s[v, k0] ** 2)
        q1 = float(var_s2[k1, a, b] + std_s[v, k1] ** 2)
        return (1.0 - w) * m0 + w * m1, math.sqrt((1.0 - w) * q0 + w * q1)

    def path(self, u: int, v: int, t_s: float) -> list[int]:
        """Edges of the fast path from ``u`` to ``v`` at the slot holding ``t_s``, ending with ``v``."""
        if u == v:
            return []
        k = int(self.tt.slot_of(t_s))
        start, node = int(self.graph.to_node[u]), int(self.graph.from_node[v])
        edges = [v]
        while node != start:
            prev = int(self.pred[k, start, node])
            edges.append(int(self.graph.edge_between[prev, node]))
            node = prev
        edges.reverse()
        return edges


def _fifo_paths(time_s: FloatArray, tt: TravelTimes) -> FloatArray:
    """Raise path times where they fall too fast between slots, so that η(u, v, t) stays FIFO.

    A query adds the last edge's τ to the node-to-node time; both are interpolated
    between the same slot centres, so their drops must together stay under
    ``slot_s``. τ already obeys its own bound; the path time gets what is left,
    ``slot_s − (largest edge drop between the two slots)``. On real traces this never
    binds (see ``scripts/benchmarks/paths.py``); on wild random tables it does.
    """
    out = time_s.copy()
    for k in range(1, out.shape[0]):
        edge_drop = float(np.max(tt.mean_s[:, k - 1] - tt.mean_s[:, k], initial=0.0))
        budget = max(0.0, tt.slot_s * (1.0 - 1e-6) - edge_drop)
        np.maximum(out[k], out[k - 1] - budget, out=out[k])
    return out


def _tree_sums(
    dist: FloatArray, pred: npt.NDArray[np.int32], edge_between: npt.NDArray[np.int32], w: FloatArray
) -> FloatArray:
    """Σ w_e along every shortest path, by walking each source's tree in order of distance."""
    n = dist.shape[0]
    out = np.zeros((n, n))
    order = np.argsort(dist, axis=1, kind="stable")
    rows = np.arange(n)
    for rank in range(1, n):  # rank 0 is the source itself
        node = order[:, rank]
        parent = pred[rows, node]
        ok = parent >= 0
        edge = edge_between[parent.clip(0), node]
        out[rows[ok], node[ok]] = out[rows[ok], parent[ok]] + w[edge[ok]]
    return out
