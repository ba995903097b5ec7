"""Benchmark of the live world: a day with the project's Pareto against the same day with SUMO's greedyShared.

    python scripts/benchmarks/live.py --scale main --days runs/days [--day 0]

Both run in this process, one after the other, on the same day (its background traffic,
conditions, orders and riders): first SUMO alone (the day's own headless run, no riders),
then the live day dispatched by SUMO's ``greedyShared``, then by the project's Pareto. The
target of the live-world issue is Pareto's wall time ≤ 2× greedyShared's. The last line
is JSON with the wall times and the ratios.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from common import emit, scale_network

from ueta_sumo.env.dispatch_env import EnvConfig
from ueta_sumo.experiments.runner import play_episode
from ueta_sumo.pipeline import day_folder, make_days
from ueta_sumo.seeds import PLANNING_DAYS, TRAINING_SEED_BASE
from ueta_sumo.sim.world import load_world
from ueta_sumo.sumo.network import default_network_path


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--scale", default="small")
    parser.add_argument("--days", type=Path, default=Path("runs/days"))
    parser.add_argument("--day", type=int, default=0)
    parser.add_argument("--out", type=Path)
    args = parser.parse_args()

    config, _ = scale_network(args.scale)
    folder = args.days / config.name
    training = [TRAINING_SEED_BASE + k for k in range(PLANNING_DAYS)]
    make_days(config, default_network_path(config.name), [args.day, *training], folder, show_progress=False)
    world = load_world(day_folder(folder, args.day), [day_folder(folder, s) for s in training])
    live = EnvConfig(world="sumo")
    result: dict[str, object] = {"scale": args.scale, "day": args.day}
    for method in ("sumo-greedyShared", "pareto"):
        started = time.perf_counter()
        _, kpis = play_episode(world, live, method, args.day)
        wall = time.perf_counter() - started
        result[method] = {"wall_s": wall, "on_time_rate": kpis["on_time_rate"], "delivered": kpis["delivered"]}
        print(f"{args.scale} day {args.day} {method}: {wall:.1f} s, on time {kpis['on_time_rate']:.3f}")
    ratio = result["pareto"]["wall_s"] / result["sumo-greedyShared"]["wall_s"]  # type: ignore[index]
    result["pareto_over_greedyShared"] = ratio
    print(f"Pareto / greedyShared wall time: {ratio:.2f} (target <= 2)")
    emit(result, args.out)


if __name__ == "__main__":
    main()
