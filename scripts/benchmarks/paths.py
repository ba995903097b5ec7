"""Error and speed of the kernel's fast η against the exact time-dependent search, on SUMO traces.

    python scripts/benchmarks/paths.py --scale main --days runs/main

Uses the simulated days in ``--days`` (made there with ``ueta simulate`` if missing).
Prints the relative error of :class:`SlotPaths` against :func:`td_dijkstra` over
random (origin, destination, departure) queries, the speed of both, and the share
of path times the FIFO guard had to raise. The last line is JSON.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np
import pandas as pd

sys.path.insert(0, str(Path(__file__).resolve().parent))
from common import emit, scale_network, timed

from ueta_sumo.pipeline import day_folder, make_days
from ueta_sumo.sumo.network import default_network_path
from ueta_sumo.traffic.paths import EdgeGraph, SlotPaths, td_dijkstra
from ueta_sumo.traffic.travel_times import travel_times_from_traces


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--scale", default="main")
    parser.add_argument("--days", type=Path, required=True, help="folder of simulated days (day_<seed>/)")
    parser.add_argument("--seeds", type=int, default=2, help="days to pool (seeds 0..n-1)")
    parser.add_argument("--queries", type=int, default=1000)
    parser.add_argument("--out", type=Path)
    args = parser.parse_args()

    config, network = scale_network(args.scale)
    seeds = list(range(args.seeds))
    make_days(config, default_network_path(config.name), seeds, args.days, show_progress=False)
    tables = [pd.read_parquet(day_folder(args.days, s) / "traces" / "edges.parquet") for s in seeds]
    tt = travel_times_from_traces(tables, network)
    graph = EdgeGraph.from_network(network)
    build_s = timed(lambda: SlotPaths.build(graph, tt))
    fast = SlotPaths.build(graph, tt)

    rng = np.random.default_rng(0)
    u = rng.integers(0, network.n_edges, args.queries)
    v = rng.integers(0, network.n_edges, args.queries)
    keep = u != v
    u, v = u[keep], v[keep]
    t = rng.uniform(0.0, config.horizon_s, len(u))
    exact = np.empty(len(u))
    exact_s = timed(lambda: [exact.__setitem__(k, td_dijkstra(graph, tt, int(u[k]), int(v[k]), float(t[k]))[0])
                            for k in range(len(u))])  # fmt: skip
    fast_s = timed(lambda: fast.eta(u, v, t))
    approx, _ = fast.eta(u, v, t)
    rel = (approx - exact) / exact
    result = {
        "scale": args.scale,
        "days": len(seeds),
        "queries": len(u),
        "rel_error_mean": float(rel.mean()),
        "rel_error_abs_p50": float(np.median(np.abs(rel))),
        "rel_error_abs_p95": float(np.quantile(np.abs(rel), 0.95)),
        "rel_error_abs_max": float(np.abs(rel).max()),
        "exact_us_per_query": 1e6 * exact_s / len(u),
        "fast_us_per_query": 1e6 * fast_s / len(u),
        "speedup": exact_s / fast_s,
        "build_s": build_s,
        "fifo_raised_share": fast.fifo_raised_share,
    }
    print(
        f"{args.scale}: fast η vs exact: |rel err| p50 {result['rel_error_abs_p50']:.2%}, "
        f"p95 {result['rel_error_abs_p95']:.2%}, max {result['rel_error_abs_max']:.2%}; "
        f"{result['speedup']:.0f}x faster"
    )
    emit(result, args.out)


if __name__ == "__main__":
    main()
