"""Does slack in the planned travel times pay? The history's planner with every μ × f, on days not evaluated.

    python scripts/studies/planning_slack.py --scale main --seeds 1012-1019 --factors 1.0,1.1,1.2 \
        --out docs/results/planning_slack_main.csv

The first GNN model's μ ran 7–13% above the truth and gained more on the outcome than the unbiased one
(docs/studies/2026-12-21-eta-retrained-by-regime.md). If slack is what it bought, the historical
average planned × 1.1 should gain too. Each day is played by each method in the replay world
(the evaluation's defaults, normal fleet, the day's common random numbers) with the planning tables'
means — edge τ and the all-pairs path times alike, so routes do not change — multiplied by f; σ and
the truth are untouched. Days 1012–1019 are planning days outside the history (1000–1009), never
evaluated on. Paired by day against f = 1.
"""

from __future__ import annotations

import argparse
from dataclasses import replace
from pathlib import Path

import pandas as pd
from scipy import stats

from ueta_sumo.config import load_config
from ueta_sumo.env.dispatch_env import EnvConfig
from ueta_sumo.experiments.runner import run_episode
from ueta_sumo.fileio import write_csv_atomic
from ueta_sumo.pipeline import day_folder, parse_seeds
from ueta_sumo.seeds import PLANNING_DAYS, TRAINING_SEED_BASE
from ueta_sumo.sim.world import World, load_world

METRICS = ("outcome_return", "on_time_rate", "mean_click_to_door_s", "eta_bias_s")


def with_slack(world: World, factor: float) -> World:
    """``world`` whose history-planned means are ``factor`` × as long (its truth unchanged)."""
    paths = world.planning
    tt = replace(paths.tt, mean_s=paths.tt.mean_s * factor)
    return replace(world, planning=replace(paths, tt=tt, time_s=paths.time_s * factor))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scale", default="main")
    parser.add_argument("--seeds", default="1012-1019")
    parser.add_argument("--factors", default="1.0,1.1,1.2")
    parser.add_argument("--methods", default="pareto,ablation")
    parser.add_argument("--days", type=Path, default=Path("runs/days"))
    parser.add_argument("--out", type=Path, required=True)
    args = parser.parse_args()
    folder = args.days / load_config(args.scale).name
    history = [day_folder(folder, TRAINING_SEED_BASE + i) for i in range(PLANNING_DAYS)]
    factors = [float(f) for f in args.factors.split(",")]
    rows = []
    for seed in parse_seeds(args.seeds):
        world = load_world(day_folder(folder, seed), history)
        for factor in factors:
            for method in args.methods.split(","):
                kpis = run_episode(with_slack(world, factor), EnvConfig(), method, seed)
                rows.append({"seed": seed, "factor": factor, "method": method, **{m: kpis[m] for m in METRICS}})
                print(rows[-1], flush=True)
    table = pd.DataFrame(rows)
    write_csv_atomic(args.out, table)
    base = table[table.factor == factors[0]].set_index(["method", "seed"])
    for factor in factors[1:]:
        other = table[table.factor == factor].set_index(["method", "seed"])
        for method in args.methods.split(","):
            a, b = base.loc[method], other.loc[method]
            diff = b.outcome_return - a.outcome_return
            p = stats.wilcoxon(diff).pvalue if (diff != 0).any() else 1.0
            print(f"{method} × {factor:g} − × {factors[0]:g}: outcome {diff.mean():+.2f} (Wilcoxon p {p:.3g}, "
                  f"n {len(diff)}), on time {(b.on_time_rate - a.on_time_rate).mean():+.3f}, leg bias "
                  f"{a.eta_bias_s.mean():+.1f} → {b.eta_bias_s.mean():+.1f} s")  # fmt: skip


if __name__ == "__main__":
    main()
