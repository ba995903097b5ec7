"""TravelTimes from traces, and time-dependent shortest paths (exact and fast)."""

from __future__ import annotations

import itertools
from pathlib import Path

import networkx as nx
import numpy as np
import pandas as pd
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from tests.hand_graphs import network, random_table, square
from ueta_sumo.errors import ScenarioError
from ueta_sumo.roadnet import RoadNetwork
from ueta_sumo.traffic.paths import EdgeGraph, SlotPaths, td_dijkstra
from ueta_sumo.traffic.travel_times import TravelTimes, enforce_fifo, travel_times_from_traces


def day(rows: list[tuple[str, float, float, float, int]], slot_s: float = 60.0) -> pd.DataFrame:
    """An edges.parquet table from ``(edge, t_begin, mean, std, n)`` rows."""
    frame = pd.DataFrame(rows, columns=["edge_id", "t_begin_s", "mean_tt_s", "std_tt_s", "n"])
    frame["t_end_s"] = frame.t_begin_s + slot_s
    frame["speed_mps"] = 5.0
    frame["density"] = 1.0
    return frame


# --- TravelTimes ----------------------------------------------------------------------------------


def test_days_are_pooled_with_exact_moments() -> None:
    net = square()
    a = [12.0, 14.0, 19.0]
    b = [11.0, 16.0]
    days = [
        day([("s01", 0.0, float(np.mean(a)), float(np.std(a, ddof=1)), 3)]),
        day([("s01", 0.0, float(np.mean(b)), float(np.std(b, ddof=1)), 2)]),
    ]
    tt = travel_times_from_traces(days, net)
    e = net.edge_index()["s01"]
    assert tt.count[e, 0] == 5
    assert tt.mean_s[e, 0] == pytest.approx(np.mean(a + b))
    assert tt.std_s[e, 0] == pytest.approx(np.std(a + b, ddof=1))


def test_cells_without_samples_fall_back_to_scaled_free_flow() -> None:
    net = square()
    ff = net.free_flow_s
    idx = net.edge_index()
    s01, s12, s23 = idx["s01"], idx["s12"], idx["s23"]
    # slot 0: s01 at 2x free flow (std 2 s, 4 traversals), s12 at 3x with a single traversal;
    # slot 1: nothing sampled at all
    nan = float("nan")
    days = [day([("s01", 0.0, 2 * ff[s01], 2.0, 4), ("s12", 0.0, 3 * ff[s12], nan, 1), ("s01", 60.0, nan, nan, 0)])]
    tt = travel_times_from_traces(days, net)
    assert tt.count[s23, 0] == 0
    assert tt.mean_s[s23, 0] == pytest.approx(2.5 * ff[s23])  # median ratio of slot 0
    np.testing.assert_allclose(tt.mean_s[:, 1], ff)  # an empty slot is plain free flow
    # one traversal has no std of its own: it takes slot 0's median coefficient of variation
    cv = 2.0 / (2 * ff[s01])
    assert tt.std_s[s12, 0] == pytest.approx(cv * 3 * ff[s12])
    assert tt.std_s[s23, 0] == pytest.approx(cv * 2.5 * ff[s23])


def test_no_samples_at_all_is_plain_free_flow() -> None:
    net = square()
    tt = travel_times_from_traces([day([("s01", 0.0, float("nan"), float("nan"), 0)])], net)
    np.testing.assert_allclose(tt.mean_s[:, 0], net.free_flow_s)


def test_bad_traces_are_reported() -> None:
    net = square()
    with pytest.raises(ScenarioError, match="field 'edge_id'"):
        travel_times_from_traces([day([("nope", 0.0, 10.0, 1.0, 2)])], net)
    with pytest.raises(ScenarioError, match="field 'mean_tt_s'"):
        travel_times_from_traces([day([("s01", 0.0, -5.0, 1.0, 2)])], net)
    with pytest.raises(ScenarioError, match="at least one day"):
        travel_times_from_traces([], net)


def test_real_traces_give_a_table(simulated_day: Path, grid3: RoadNetwork) -> None:
    tt = travel_times_from_traces([pd.read_parquet(simulated_day / "traces" / "edges.parquet")], grid3)
    assert tt.mean_s.shape == (grid3.n_edges, 5)
    assert (tt.mean_s >= 0.9 * grid3.free_flow_s[:, None]).all()
    assert np.isfinite(tt.std_s).all() and (tt.std_s >= 0).all()


@settings(max_examples=30, deadline=None)
@given(st.integers(0, 2**31))
def test_edge_times_are_fifo(seed: int) -> None:
    """After enforce_fifo, entering an edge later never means leaving it earlier."""
    rng = np.random.default_rng(seed)
    raw = rng.uniform(1.0, 400.0, (5, 8))  # drops far steeper than one second per second
    tt = TravelTimes(enforce_fifo(raw, 60.0), np.zeros_like(raw), np.ones(raw.shape, np.int64), 60.0, np.ones(5))
    t = np.linspace(0, 600, 2001)
    exits = t[None, :] + tt.mean_at(np.arange(5)[:, None], t[None, :])
    assert (np.diff(exits, axis=1) >= -1e-9).all()


# --- shortest paths -------------------------------------------------------------------------------


def test_exact_path_switches_with_departure_time() -> None:
    """From node 0 to the end of s23: around the square (0→1→2, 20 s) or the diagonal (15 s at first).

    The diagonal gets slow after the first slot, so a later departure goes around.
    """
    net = square()
    idx = net.edge_index()
    mean = np.repeat(net.free_flow_s[:, None], 4, axis=1)
    mean[idx["d02"], 1:] = 60.0
    tt = TravelTimes(
        enforce_fifo(mean, 100.0), np.zeros_like(mean), np.ones(mean.shape, np.int64), 100.0, net.free_flow_s
    )
    graph = EdgeGraph.from_network(net)
    early, path_early = td_dijkstra(graph, tt, idx["in0"], idx["s23"], 0.0)
    late, path_late = td_dijkstra(graph, tt, idx["in0"], idx["s23"], 300.0)
    assert [net.edge_ids[e] for e in path_early] == ["d02", "s23"]
    assert early == pytest.approx(15.0 + 10.0)
    assert [net.edge_ids[e] for e in path_late] == ["s01", "s12", "s23"]
    assert late == pytest.approx(30.0)


def _brute_force(net: RoadNetwork, tt: TravelTimes, u: int, v: int, t: float) -> float:
    """Minimum over every simple path of the time-dependent path time."""
    g = nx.MultiDiGraph()
    for e in range(net.n_edges):
        g.add_edge(int(net.from_node[e]), int(net.to_node[e]), key=e)
    start, goal = int(net.to_node[u]), int(net.from_node[v])
    best = np.inf
    paths = [[]] if start == goal else nx.all_simple_edge_paths(g, start, goal)
    for path in paths:
        clock = t
        for _, _, e in path:
            clock += float(tt.mean_at(e, clock))
        clock += float(tt.mean_at(v, clock))
        best = min(best, clock - t)
    return best


@settings(max_examples=25, deadline=None)
@given(st.integers(0, 2**31))
def test_exact_search_matches_brute_force_and_is_fifo(seed: int) -> None:
    net = square()
    rng = np.random.default_rng(seed)
    tt = random_table(net, rng, n_slots=6, slot_s=20.0)
    graph = EdgeGraph.from_network(net)
    for u, v in itertools.islice(itertools.permutations(range(net.n_edges), 2), 0, None, 7):
        t1, t2 = sorted(rng.uniform(0, 120, 2))
        eta1, path = td_dijkstra(graph, tt, u, v, t1)
        assert eta1 == pytest.approx(_brute_force(net, tt, u, v, t1))
        assert path[-1] == v and net.from_node[path[0]] == net.to_node[u]
        assert all(net.to_node[a] == net.from_node[b] for a, b in itertools.pairwise(path))
        eta2, _ = td_dijkstra(graph, tt, u, v, t2)
        assert t1 + eta1 <= t2 + eta2 + 1e-9  # FIFO: leaving later never arrives earlier


@settings(max_examples=20, deadline=None)
@given(seed=st.integers(0, 2**31))
def test_fast_paths_are_exact_on_a_static_table(seed: int, grid3: RoadNetwork) -> None:
    """With one slot, time-dependence vanishes and the fast tables must equal the exact search."""
    rng = np.random.default_rng(seed)
    tt = random_table(grid3, rng, n_slots=1)
    graph = EdgeGraph.from_network(grid3)
    fast = SlotPaths.build(graph, tt)
    u, v = rng.integers(0, grid3.n_edges, 2)
    exact, exact_path = td_dijkstra(graph, tt, int(u), int(v), 0.0)
    mean, std = fast.eta(np.array([u]), np.array([v]), np.array([0.0]))
    assert mean[0] == pytest.approx(exact, rel=1e-12)
    path = fast.path(int(u), int(v), 0.0)
    assert sum(tt.mean_s[e, 0] for e in path) == pytest.approx(mean[0])
    assert std[0] == pytest.approx(np.sqrt(sum(tt.std_s[e, 0] ** 2 for e in path)))
    if u == v:
        assert mean[0] == 0.0 and std[0] == 0.0 and path == exact_path == []


@settings(max_examples=20, deadline=None)
@given(seed=st.integers(0, 2**31))
def test_fast_paths_are_fifo(seed: int, grid3: RoadNetwork) -> None:
    """Departing later from the same place never reaches the same stop earlier on the fast tables either."""
    rng = np.random.default_rng(seed)
    fast = SlotPaths.build(EdgeGraph.from_network(grid3), random_table(grid3, rng))
    u = rng.integers(0, grid3.n_edges, 40)
    v = rng.integers(0, grid3.n_edges, 40)
    t = np.linspace(0.0, 600.0, 601)
    arrive = t[None, :] + fast.eta(u[:, None], v[:, None], t[None, :])[0]
    assert (np.diff(arrive, axis=1) >= -1e-9).all()


def test_unreachable_locations_are_reported() -> None:
    # 0 -> 1 -> 2 with no way back: location "b" cannot reach "a"
    net = network([("a", 0, 1, 100.0), ("b", 1, 2, 100.0)], 3)
    tt = TravelTimes.free_flow(net)
    graph = EdgeGraph.from_network(net)
    with pytest.raises(ScenarioError, match="unreachable"):
        td_dijkstra(graph, tt, 1, 0, 0.0)
    with pytest.raises(ScenarioError, match="not strongly connected"):
        SlotPaths.build(graph, tt)
