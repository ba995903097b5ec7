"""How many riders a scale needs: Pareto on calibration days with shares of each day's scheduled fleet.

    python scripts/studies/fleet_sweep.py --scale main --seeds 4000-4007 --out runs/calib/fleet_main.csv

For calibration only (issue 37: seeds 4000…, never an evaluated day): the days are those
``ueta calibrate`` made (``runs/days/<scale>``, planning on days 1000–1009); a share ``f`` keeps the first
``ceil(f × riders)`` of a day's riders, as the tight fleet does, which is the fleet of ``riders.count × f``
up to rounding. One row per day and share: on time, refused, the workload bound.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import pandas as pd

from ueta_sumo.config import load_config
from ueta_sumo.env.dispatch_env import EnvConfig
from ueta_sumo.experiments.runner import play_episode
from ueta_sumo.fileio import write_csv_atomic
from ueta_sumo.pipeline import day_folder, parse_seeds
from ueta_sumo.seeds import PLANNING_DAYS, TRAINING_SEED_BASE
from ueta_sumo.sim.world import load_world, with_fleet


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scale", required=True)
    parser.add_argument("--seeds", default="4000-4007")
    parser.add_argument("--shares", default="0.5,0.6,0.7,0.8,0.9,1.0")
    parser.add_argument("--days", type=Path, default=Path("runs/days"))
    parser.add_argument("--out", type=Path, required=True)
    args = parser.parse_args()
    config = load_config(args.scale)
    seeds = parse_seeds(args.seeds)
    if any(not 4000 <= s < 5000 for s in seeds):
        parser.error("--seeds: calibration days only (4000-4999)")
    folder = args.days / config.name
    planning = [day_folder(folder, TRAINING_SEED_BASE + k) for k in range(PLANNING_DAYS)]
    rows = []
    for seed in seeds:
        world = load_world(day_folder(folder, seed), planning)
        for share in (float(x) for x in args.shares.split(",")):
            fleet = with_fleet(world, share)
            _, kpis = play_episode(fleet, EnvConfig(), "pareto", seed)
            rows.append({"seed": seed, "share": share, "riders": len(fleet.riders), "orders": len(world.orders),
                         "on_time": kpis["on_time_rate"], "rejected": kpis["rejected"],
                         "utilisation": kpis["utilisation"]})  # fmt: skip
            print(rows[-1], flush=True)
    table = pd.DataFrame(rows)
    write_csv_atomic(args.out, table)
    print(table.groupby("share")[["riders", "on_time", "rejected", "utilisation"]].mean().round(3).to_string())


if __name__ == "__main__":
    main()
