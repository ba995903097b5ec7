"""How well common random numbers pair two methods: shared draws and the variance of paired differences.

    python scripts/benchmarks/crn.py --scale main --days runs/days

On day ``--day`` (default 0) of ``--days/<scale>``, planning on days 1000–1009:

1. Greedy and Pareto with the same day key. Of Pareto's traversals in an (edge, bucket)
   cell that Greedy's riders also crossed, the share that saw the same draw as under
   Greedy (its index n in the cell below Greedy's count there); and, for comparison, the
   share that the earlier key (rider, edge, entry time to 0.1 s) would have paired.
2. ``--reps`` day keys: the std over keys of Pareto − Greedy paired on the key, against
   unpaired (Pareto of key r − Greedy of key r + 1), for the outcome return, the on-time
   rate and click-to-door; the ratio of variances is the variance reduction. The same for
   Greedy under low noise against Greedy without noise (the noise group's comparison).

The last line is JSON.
"""

from __future__ import annotations

import argparse
import sys
from collections import Counter
from dataclasses import replace
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from common import emit

from ueta_sumo.env.dispatch_env import EnvConfig
from ueta_sumo.experiments.runner import play_episode
from ueta_sumo.pipeline import day_folder
from ueta_sumo.seeds import PLANNING_DAYS, TRAINING_SEED_BASE
from ueta_sumo.sim.simulator import Traversal
from ueta_sumo.sim.world import load_world

METRICS = ("outcome_return", "on_time_rate", "mean_click_to_door_s")


def pairing(greedy: list[Traversal], pareto: list[Traversal], bucket_s: float) -> dict[str, float]:
    def cell(t: Traversal) -> tuple[int, int]:
        return t.edge, int(t.t_enter_s // bucket_s)

    greedy_count = Counter(cell(t) for t in greedy)
    shared = [t for t in pareto if cell(t) in greedy_count]
    same_draw = sum(t.draw < greedy_count[cell(t)] for t in shared)
    old_keys = {(t.rider, t.edge, round(t.t_enter_s * 10)) for t in greedy}
    old_same = sum((t.rider, t.edge, round(t.t_enter_s * 10)) in old_keys for t in pareto)
    return {
        "pareto_traversals": float(len(pareto)),
        "in_shared_cells": float(len(shared)),
        "same_draw_share_of_shared": same_draw / max(1, len(shared)),
        "same_draw_share_of_all": same_draw / max(1, len(pareto)),
        "old_key_share_of_all": old_same / max(1, len(pareto)),
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scale", default="main")
    parser.add_argument("--days", type=Path, default=Path("runs/days"))
    parser.add_argument("--day", type=int, default=0)
    parser.add_argument("--train-days", type=int, default=PLANNING_DAYS)
    parser.add_argument("--reps", type=int, default=10)
    parser.add_argument("--out", type=Path)
    args = parser.parse_args()
    folder = args.days / args.scale
    training = [day_folder(folder, TRAINING_SEED_BASE + k) for k in range(args.train_days)]
    world = load_world(day_folder(folder, args.day), training)
    config = EnvConfig()
    runs = {"greedy": ("greedy", config), "pareto": ("pareto", config),
            "greedy_low": ("greedy", replace(config, noise="low"))}  # fmt: skip
    rows: dict[str, list[dict[str, float]]] = {name: [] for name in runs}
    logs: dict[str, list[Traversal]] = {}
    for rep in range(args.reps):
        for name, (method, cfg) in runs.items():
            env, row = play_episode(world, cfg, method, seed=rep)
            rows[name].append(row)
            if rep == 0:
                assert env.sim is not None
                logs[name] = env.sim.traversals
    result: dict[str, object] = {"scale": args.scale, "day": args.day, "reps": args.reps}
    result.update(pairing(logs["greedy"], logs["pareto"], world.truth.slot_s))
    for label, (a, b) in {
        "pareto_vs_greedy": ("pareto", "greedy"),
        "low_noise_vs_none": ("greedy_low", "greedy"),
    }.items():
        for metric in METRICS:
            base = np.array([r[metric] for r in rows[b]])
            other = np.array([r[metric] for r in rows[a]])
            paired, unpaired = other - base, other - np.roll(base, -1)
            tag = f"{label}.{metric}"
            result[f"{tag}.paired_std"] = float(paired.std(ddof=1))
            result[f"{tag}.unpaired_std"] = float(unpaired.std(ddof=1))
            result[f"{tag}.variance_ratio"] = float(unpaired.var(ddof=1) / max(paired.var(ddof=1), 1e-12))
            result[f"{tag}.mean_diff"] = float(paired.mean())
            result[f"{tag}.corr"] = float(np.corrcoef(base, other)[0, 1])
    emit(result, args.out)


if __name__ == "__main__":
    main()
