"""Benchmark of the insertion kernel: the fast kernel against the reference, in one run.

    python scripts/benchmarks/kernel.py --scale large

Prints human-readable lines and, last, one JSON object with ``candidates_per_s``,
``ratio_vs_reference``, ``p50_ms``, ``p99_ms`` (per decision) and the growth of the
cost with riders, orders and route length. A candidate is one (rider, order, i, j)
insertion evaluated, feasible or not. Both kernels run on one core in this process.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from common import emit, synthetic_paths, timed

from ueta_sumo.dispatch.kernel import fast_candidates, insertion_candidates
from ueta_sumo.dispatch.params import KernelParams
from ueta_sumo.dispatch.reference import reference_candidates
from ueta_sumo.dispatch.workload import Workload, random_workload
from ueta_sumo.traffic.paths import SlotPaths

WORKLOADS = {"small": (5, 5, 4), "main": (20, 10, 6), "large": (80, 30, 6)}  # riders, pending orders, max stops


def evaluated(w: Workload) -> int:
    """Insertions the kernel looks at: (L+1)(L+2)/2 per rider and order."""
    return sum((len(r.stops) + 1) * (len(r.stops) + 2) // 2 for r in w.routes) * len(w.orders)


def fixed_length_workload(n_edges: int, riders: int, orders: int, stops: int, rng: np.random.Generator) -> Workload:
    """A workload whose routes all have (about) ``stops`` stops, for the growth curves."""
    w = random_workload(n_edges, riders * 3, orders, stops, rng, t_now_s=1800.0)
    near = sorted(w.routes, key=lambda r: abs(len(r.stops) - stops))[:riders]
    return Workload(tuple(near), w.orders)


def growth(paths: SlotPaths, params: KernelParams, base: tuple[int, int, int], seed: int) -> dict[str, object]:
    """ms per decision as one of riders / orders / route length grows, the others at ``base``; log-log slopes."""
    n_edges = paths.tt.n_edges
    out: dict[str, object] = {}
    axes = {"riders": [10, 20, 40, 80], "orders": [5, 10, 20, 30], "stops": [0, 2, 4, 6]}
    for axis, values in axes.items():
        ms = []
        for value in values:
            r, o, s = base
            r, o, s = (value, o, s) if axis == "riders" else (r, value, s) if axis == "orders" else (r, o, value)
            rng = np.random.default_rng(seed)
            loads = [fixed_length_workload(n_edges, r, o, s, rng) for _ in range(5)]
            ms.append(
                1e3 * np.median([timed(lambda w=w: fast_candidates(w.routes, w.orders, paths, params)) for w in loads])
            )
        xs = np.array(values, dtype=float) + (1.0 if axis == "stops" else 0.0)  # L + 1 for route length
        slope = float(np.polyfit(np.log(xs), np.log(ms), 1)[0])
        out[axis] = {"values": values, "ms": [round(m, 3) for m in ms], "loglog_slope": round(slope, 2)}
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--scale", choices=sorted(WORKLOADS), default="large")
    parser.add_argument("--decisions", type=int, default=200, help="timed decisions of the fast kernel")
    parser.add_argument("--reference-decisions", type=int, default=3, help="decisions also run by the reference")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--out", type=Path, help="also write the JSON line to this file")
    args = parser.parse_args()

    network, paths = synthetic_paths(args.scale, args.seed)
    riders, orders, stops = WORKLOADS[args.scale]
    rng = np.random.default_rng(args.seed)
    loads = [
        random_workload(network.n_edges, riders, orders, stops, rng, t_now_s=1800.0) for _ in range(args.decisions)
    ]
    params = KernelParams(top_k=16)

    insertion_candidates(loads[0].routes, loads[0].orders, paths, params)  # compile (cached on disk)
    fast_s = np.array([timed(lambda w=w: insertion_candidates(w.routes, w.orders, paths, params)) for w in loads])
    n_eval = np.array([evaluated(w) for w in loads])

    ref_loads = loads[: args.reference_decisions]
    ref_s = np.array([timed(lambda w=w: reference_candidates(w.routes, w.orders, paths, params)) for w in ref_loads])
    for w in ref_loads:  # the speed-up only counts if the answers agree
        everything = KernelParams(top_k=0)
        a = reference_candidates(w.routes, w.orders, paths, everything).by_insertion()
        b = fast_candidates(w.routes, w.orders, paths, everything).by_insertion()
        assert a.rows() == b.rows() and np.allclose(a.delta_cost, b.delta_cost, rtol=1e-9, atol=1e-9)
    ratio = float(ref_s.sum() / fast_s[: len(ref_loads)].sum())

    result: dict[str, object] = {
        "scale": args.scale,
        "riders": riders,
        "pending_orders": orders,
        "max_stops": stops,
        "decisions": args.decisions,
        "candidates_per_decision_mean": float(n_eval.mean()),
        "candidates_per_s": float(n_eval.sum() / fast_s.sum()),
        "p50_ms": float(1e3 * np.percentile(fast_s, 50)),
        "p99_ms": float(1e3 * np.percentile(fast_s, 99)),
        "reference_ms_mean": float(1e3 * ref_s.mean()),
        "ratio_vs_reference": ratio,
        "growth": growth(paths, params, (riders, orders, stops), args.seed),
    }
    print(
        f"{args.scale}: {n_eval.mean():.0f} insertions/decision, {result['candidates_per_s']:.3g} insertions/s, "
        f"p50 {result['p50_ms']:.2f} ms, p99 {result['p99_ms']:.2f} ms, {ratio:.0f}x the reference"
    )
    emit(result, args.out)


if __name__ == "__main__":
    main()
