"""Benchmark of ``reopt``: its time per epoch, and its quality against the work budget.

    python scripts/benchmarks/reopt.py --scale main --days runs/days [--seeds 3000-3001] [--budgets 100,400,1600]

Plays Pareto and ``reopt`` at each budget on benchmark days (seeds 3000…, made with
SUMO if missing: neither evaluated days 0–9 nor training days, so the curve cannot
tune anything that is evaluated), planning on days 1000–1009, in this process, one
after the other. Per budget (orders priced per epoch, ``ReoptConfig.max_evaluations``):
the re-optimisation's wall time per epoch (p50, p99),
the share of epochs the budget cut short, the planned cost it saved, the outcome return
and on-time rate against Pareto on the same days, and the wall time per day; and the
OR-Tools baseline's wall time per day (``--no-ortools`` skips it). The last line is JSON.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from common import emit, scale_network

from ueta_sumo.dispatch.reopt import ReoptConfig
from ueta_sumo.env.dispatch_env import EnvConfig
from ueta_sumo.experiments.runner import play_episode
from ueta_sumo.pipeline import day_folder, make_days, parse_seeds
from ueta_sumo.seeds import PLANNING_DAYS, TRAINING_SEED_BASE
from ueta_sumo.sim.world import load_world
from ueta_sumo.sumo.network import default_network_path


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--scale", default="main")
    parser.add_argument("--days", type=Path, default=Path("runs/days"))
    parser.add_argument("--seeds", default="3000-3001", help="benchmark days (default 3000-3001)")
    parser.add_argument("--budgets", default="100,400,1600", help="per-epoch budgets, orders priced")
    parser.add_argument("--no-ortools", action="store_true", help="do not time the OR-Tools baseline")
    parser.add_argument("--out", type=Path)
    args = parser.parse_args()
    config, _ = scale_network(args.scale)
    seeds = parse_seeds(args.seeds)
    planning = [TRAINING_SEED_BASE + k for k in range(PLANNING_DAYS)]
    folder = args.days / config.name
    make_days(config, default_network_path(config.name), [*seeds, *planning], folder, show_progress=False)
    training = [day_folder(folder, s) for s in planning]
    worlds = {s: load_world(day_folder(folder, s), training) for s in seeds}
    base = EnvConfig()
    pareto = {s: play_episode(worlds[s], base, "pareto", s)[1] for s in seeds}
    result: dict[str, object] = {"scale": config.name, "seeds": seeds, "budgets": {}}
    for budget in [int(b) for b in args.budgets.split(",")]:
        ms, cut, saved, d_outcome, d_on_time, wall = [], [], [], [], [], 0.0
        for s in seeds:
            started = time.perf_counter()
            env, kpis = play_episode(worlds[s], EnvConfig(reopt=ReoptConfig(max_evaluations=budget)), "pareto", s)
            wall += time.perf_counter() - started
            ms += [e.ms for e in env.reopt_stats]
            cut += [e.cut_short for e in env.reopt_stats]
            saved += [e.saved_s for e in env.reopt_stats]
            d_outcome.append(kpis["outcome_return"] - pareto[s]["outcome_return"])
            d_on_time.append(kpis["on_time_rate"] - pareto[s]["on_time_rate"])
        row = {
            "epoch_ms_p50": float(np.percentile(ms, 50)),
            "epoch_ms_p99": float(np.percentile(ms, 99)),
            "cut_by_budget_share": float(np.mean(cut)),
            "planned_cost_saved_s_per_epoch": float(np.mean(saved)),
            "outcome_minus_pareto": float(np.mean(d_outcome)),
            "on_time_minus_pareto": float(np.mean(d_on_time)),
            "wall_s_per_day": wall / len(seeds),
        }
        result["budgets"][str(budget)] = row  # type: ignore[index]
        print(
            f"{config.name} budget {budget} orders priced: " + ", ".join(f"{k} {v:.3g}" for k, v in row.items()),
            flush=True,
        )
    if not args.no_ortools:  # at its default time limit per epoch (OrtoolsConfig)
        walls, d_on_time = [], []
        for s in seeds:
            started = time.perf_counter()
            kpis = play_episode(worlds[s], EnvConfig(), "ortools", s)[1]
            walls.append(time.perf_counter() - started)
            d_on_time.append(kpis["on_time_rate"] - pareto[s]["on_time_rate"])
        result["ortools"] = {"wall_s_per_day": float(np.mean(walls)), "on_time_minus_pareto": float(np.mean(d_on_time))}
        print(f"{config.name} ortools: {np.mean(walls):.1f} s/day", flush=True)
    emit(result, args.out)


if __name__ == "__main__":
    main()
