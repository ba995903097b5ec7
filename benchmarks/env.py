"""Benchmark of the dispatch environment: steps per second under a random masked policy.

    python benchmarks/env.py --scale main --days runs/days

Uses day 0 of ``--days/<scale>`` as the world and days 1000–1002 as its planning
tables (made with SUMO if missing). One step is one decision: a policy act plus the
environment's step (assignment, candidate refresh, and time advancing when due).
The last line is JSON with ``steps_per_s`` and decision latency percentiles.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from common import emit, scale_network

from ueta_sumo.env.dispatch_env import DispatchEnv, EnvConfig
from ueta_sumo.experiments.runner import TRAINING_SEED_BASE
from ueta_sumo.pipeline import day_folder, make_days
from ueta_sumo.policies.heuristics import Greedy, RandomPolicy
from ueta_sumo.sim.world import load_world
from ueta_sumo.sumo.network import default_network_path


def measure(env: DispatchEnv, policy: Greedy | RandomPolicy, seed: int) -> tuple[int, float, list[float], list[float]]:
    env.reset(seed=seed)
    latencies: list[float] = []
    steps, done = 0, False
    started = time.perf_counter()
    while not done:
        t = time.perf_counter()
        _, _, done, _, _ = env.step(policy.act(env.decision()))
        latencies.append(1e3 * (time.perf_counter() - t))
        steps += 1
    return steps, time.perf_counter() - started, latencies, env.kernel_ms


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--scale", default="small")
    parser.add_argument("--days", type=Path, default=Path("runs/days"))
    parser.add_argument("--episodes", type=int, default=10)
    parser.add_argument("--out", type=Path)
    args = parser.parse_args()

    config, _ = scale_network(args.scale)
    folder = args.days / config.name
    training = [TRAINING_SEED_BASE + k for k in range(3)]
    make_days(config, default_network_path(config.name), [0, *training], folder, show_progress=False)
    world = load_world(day_folder(folder, 0), [day_folder(folder, s) for s in training])
    result: dict[str, object] = {"scale": args.scale, "episodes": args.episodes}
    for name, policy in (("random", RandomPolicy(seed=0)), ("greedy", Greedy())):
        env = DispatchEnv(world, EnvConfig())
        measure(env, policy, seed=99)  # warm-up: numba's cached kernel is loaded on first use
        runs = [measure(env, policy, seed=s) for s in range(args.episodes)]
        steps = sum(r[0] for r in runs)
        wall = sum(r[1] for r in runs)
        lat = np.concatenate([r[2] for r in runs])
        kernel = np.concatenate([r[3] for r in runs])
        result[name] = {
            "steps": steps,
            "steps_per_s": steps / wall,
            "decision_ms_p50": float(np.percentile(lat, 50)),
            "decision_ms_p99": float(np.percentile(lat, 99)),
            "kernel_ms_p50": float(np.percentile(kernel, 50)),
            "kernel_ms_p99": float(np.percentile(kernel, 99)),
        }
        print(f"{args.scale} {name}: {steps / wall:.0f} steps/s, decision p50 {np.percentile(lat, 50):.2f} ms, "
              f"p99 {np.percentile(lat, 99):.2f} ms")  # fmt: skip
    result["steps_per_s"] = result["random"]["steps_per_s"]  # type: ignore[index]
    emit(result, args.out)


if __name__ == "__main__":
    main()
