"""MDRP methods compared on instances drawn here: the development set, apart from Grubhub's 240.

    .venv/bin/python scripts/studies/mdrp_dev.py --methods greedy,reopt [--instances 12] [--out runs/mdrp_dev]

A change to an MDRP method is tried here first (seeds 5000…, never the published instances), so that
the 240 are run once per method, as a test set. The drawn instances have 200 or 400 orders over six
hours and 1.5 to 3 orders per courier-hour (the real ones: 1.2 to 2.4), so some are overloaded.
Prints one line per instance and the means; every solution is checked against the problem's rules.
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import numpy as np
import pandas as pd

from ueta_sumo.mdrp.dispatch import make_methods
from ueta_sumo.mdrp.instance import load_instance
from ueta_sumo.mdrp.simulate import play
from ueta_sumo.mdrp.solution import check_solution, write_solution
from ueta_sumo.mdrp.synthetic import write_instance

SEED_BASE = 5000


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--methods", default="reopt")
    ap.add_argument("--instances", type=int, default=12)
    ap.add_argument("--out", type=Path, default=Path("runs/mdrp_dev"))
    args = ap.parse_args()
    methods = make_methods(args.methods.split(","))
    rows = []
    for k in range(args.instances):
        rng = np.random.default_rng(k)
        orders = int(rng.choice([200, 400]))
        couriers = int(orders / (rng.uniform(1.5, 3.0) * 3.0))  # shifts of about three hours
        folder = write_instance(args.out / f"dev{k}", SEED_BASE + k, orders=orders, restaurants=orders // 5,
                                couriers=couriers, hours=6.0, side_m=9000.0)  # fmt: skip
        inst = load_instance(folder)
        for m in methods:
            t0 = time.perf_counter()
            record = play(inst, m)
            wall = time.perf_counter() - t0
            write_solution(record, folder / m.name)
            checked = check_solution(inst, folder / m.name)
            if checked.violations:
                raise SystemExit(f"{folder / m.name}: {checked.violations[0]}")
            rows.append({"instance": folder.name, "orders": orders, "couriers": couriers, "method": m.name,
                         **{c: checked.figures[c] for c in ("click_to_door_mean_min", "undelivered_share",
                                                            "orders_per_bundle", "over_90_count")},
                         "wall_s": wall})  # fmt: skip
    frame = pd.DataFrame(rows)
    print(frame.pivot(index=["instance", "orders", "couriers"], columns="method",
                      values="click_to_door_mean_min").round(2).to_string())  # fmt: skip
    print(frame.groupby("method", sort=False).mean(numeric_only=True).round(3).to_string())


if __name__ == "__main__":
    main()
