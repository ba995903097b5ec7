"""Benchmark of the Ray backend: episodes per second with 1 and 2 workers, against local processes.

    python scripts/benchmarks/ray_scaling.py --scale small --days runs/days [--seeds 0-9] [--methods ...]

The same episodes (the final and tight settings of ``--methods`` on ``--seeds``) are run
four times into fresh folders: local processes with 1 and 2 jobs, then a local Ray with
1 and 2 workers (each Ray started anew, its start-up timed apart). Per run: tasks per
second and the efficiency against ideal scaling (rate with 2 ÷ twice the rate with 1).
The episodes' results must agree across the four (timing columns aside). The days are
made first and are not timed. The last line is JSON.
"""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from common import emit, scale_network

from ueta_sumo.cluster import LOCAL, Backend, connect
from ueta_sumo.env.dispatch_env import EnvConfig
from ueta_sumo.experiments.evaluate import episode_keys
from ueta_sumo.experiments.runner import run_episodes
from ueta_sumo.experiments.spec import select
from ueta_sumo.pipeline import day_folder, make_days, parse_seeds
from ueta_sumo.seeds import PLANNING_DAYS, TRAINING_SEED_BASE
from ueta_sumo.sumo.network import default_network_path

# timing columns, and reopt's share of epochs its wall-clock budget cut short (machine-dependent too)
TIMING = ("wall_s", "decision_ms_p50", "decision_ms_p99", "env_step_ms_p50", "env_step_ms_p99", "reopt_cut_share")


def _rows(folder: Path) -> dict[str, dict[str, object]]:
    return {
        p.name: {k: v for k, v in json.loads(p.read_text()).items() if k not in TIMING}
        for p in sorted(folder.glob("*__*.json"))
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--scale", default="small")
    parser.add_argument("--days", type=Path, default=Path("runs/days"))
    parser.add_argument("--seeds", default="0-9")
    parser.add_argument("--methods", default="greedy,pareto,ablation,reopt")
    parser.add_argument("--out", type=Path)
    args = parser.parse_args()

    config, _ = scale_network(args.scale)
    seeds = parse_seeds(args.seeds)
    training = [TRAINING_SEED_BASE + k for k in range(PLANNING_DAYS)]
    folder = args.days / config.name
    make_days(config, default_network_path(config.name), [*seeds, *training], folder, show_progress=False)
    methods = set(args.methods.split(","))
    keys = [k for k in episode_keys(select("final"), [config.name], seeds) if k.method in methods]
    days = {(config.name, s): day_folder(folder, s) for s in seeds}
    train = {config.name: [day_folder(folder, s) for s in training]}
    result: dict[str, object] = {"scale": args.scale, "episodes": len(keys)}
    rows = {}
    for name, backend, jobs in (("local", LOCAL, 1), ("local", LOCAL, 2), ("ray", Backend("ray"), 1),
                                ("ray", Backend("ray"), 2)):  # fmt: skip
        startup = 0.0
        if backend.is_ray:
            import ray

            ray.shutdown()
            started = time.perf_counter()
            connect(backend, jobs)
            startup = time.perf_counter() - started
        with tempfile.TemporaryDirectory() as tmp:
            started = time.perf_counter()
            run_episodes(keys, days, train, EnvConfig(), Path(tmp), jobs=jobs, show_progress=False, backend=backend)
            wall = time.perf_counter() - started
            rows[f"{name}{jobs}"] = _rows(Path(tmp))
        result[f"{name}_{jobs}"] = {"wall_s": wall, "tasks_per_s": len(keys) / wall, "startup_s": startup}
        print(f"{name} x{jobs}: {len(keys)} episodes in {wall:.1f} s, {len(keys) / wall:.2f} /s"
              + (f" (Ray start {startup:.1f} s, not counted)" if startup else ""))  # fmt: skip
    for name in ("local", "ray"):
        one, two = result[f"{name}_1"], result[f"{name}_2"]
        efficiency = two["tasks_per_s"] / (2 * one["tasks_per_s"])  # type: ignore[index]
        result[f"{name}_efficiency"] = efficiency
        print(f"{name}: efficiency with 2 workers {efficiency:.2f} of ideal")
    ray_over_local = result["ray_2"]["tasks_per_s"] / result["local_2"]["tasks_per_s"]  # type: ignore[index]
    result["ray2_over_local2"] = ray_over_local
    result["same_results"] = all(r == rows["local1"] for r in rows.values())
    print(f"Ray / local with 2 workers: {ray_over_local:.2f}; results identical: {result['same_results']}")
    emit(result, args.out)


if __name__ == "__main__":
    main()
