"""Benchmark of the ``spread`` candidate set (UETA's choices): Candidates.spread against the reference, in one run.

    python scripts/benchmarks/spread.py --scale main

Each decision's rows are every feasible insertion of a random workload with many orders
waiting (a policy that holds orders back: tens of thousands of rows at main), from the
fast kernel. Prints a line and, last, one JSON object with the rows per decision, p50 /
p99 ms of both and ``ratio_vs_reference`` (total time). Both run on one core in this process,
and their sets must be equal row for row.
"""

from __future__ import annotations

import argparse
import sys
from functools import partial
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from common import emit, synthetic_paths, timed

from ueta_sumo.dispatch.kernel import fast_candidates
from ueta_sumo.dispatch.params import KernelParams
from ueta_sumo.dispatch.reference import reference_spread
from ueta_sumo.dispatch.workload import random_workload

WORKLOADS = {"small": (8, 20, 4), "main": (30, 80, 6), "large": (160, 150, 6)}  # riders, pending orders, max stops
RIDERS_PER_ORDER = 3  # the training default (RLConfig.riders_per_order)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--scale", choices=sorted(WORKLOADS), default="main")
    parser.add_argument("--decisions", type=int, default=50)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--out", type=Path, help="also write the JSON line to this file")
    args = parser.parse_args()

    network, paths = synthetic_paths(args.scale, args.seed)
    riders, orders, stops = WORKLOADS[args.scale]
    rng = np.random.default_rng(args.seed)
    everything = KernelParams(top_k=0)
    sets = []
    for _ in range(args.decisions):
        w = random_workload(network.n_edges, riders, orders, stops, rng, t_now_s=1800.0)
        sets.append(fast_candidates(w.routes, w.orders, paths, everything))
    for rows in sets:  # the speed-up only counts if the answers agree
        assert rows.spread(0, RIDERS_PER_ORDER).rows() == reference_spread(rows, RIDERS_PER_ORDER).rows()
    fast_s = np.array([timed(partial(c.spread, 0, RIDERS_PER_ORDER)) for c in sets])
    ref_s = np.array([timed(partial(reference_spread, c, RIDERS_PER_ORDER)) for c in sets])
    n_rows = np.array([len(c) for c in sets])
    result: dict[str, object] = {
        "scale": args.scale,
        "riders": riders,
        "pending_orders": orders,
        "decisions": args.decisions,
        "rows_per_decision_mean": float(n_rows.mean()),
        "p50_ms": float(1e3 * np.percentile(fast_s, 50)),
        "p99_ms": float(1e3 * np.percentile(fast_s, 99)),
        "reference_p50_ms": float(1e3 * np.percentile(ref_s, 50)),
        "reference_p99_ms": float(1e3 * np.percentile(ref_s, 99)),
        "ratio_vs_reference": float(ref_s.sum() / fast_s.sum()),
    }
    print(
        f"{args.scale}: {n_rows.mean():.0f} rows/decision, spread p50 {result['p50_ms']:.2f} ms, p99 "
        f"{result['p99_ms']:.2f} ms; reference p50 {result['reference_p50_ms']:.2f} ms; "
        f"{result['ratio_vs_reference']:.1f}x the reference"
    )
    emit(result, args.out)


if __name__ == "__main__":
    main()
