"""The leg overhead of the live world, learned on planning days: what riders lose at a stop that traffic does not.

    ueta evaluate --world sumo --experiment final --settings final --scales small --seeds 1010-1014 \
        --out runs/live_small_planning
    .venv/bin/python scripts/studies/leg_overhead.py runs/live_small_planning [--method pareto]

Reads the run's episodes.csv and prints, per method, the leg ETA bias (realised − planned, seconds) and
MAE weighted by each episode's legs; the overhead for ``ueta evaluate --world sumo --leg-overhead S``
is the bias of ``--method`` (default pareto, the planner that uses it). Use days that are never
evaluated (1010… : after the history's 1000–1009).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import pandas as pd


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run", type=Path, help="an `ueta evaluate --world sumo` folder")
    ap.add_argument("--method", default="pareto")
    args = ap.parse_args()
    path = args.run / "episodes.csv"
    if not path.is_file():
        sys.exit(f"{path}: missing (the folder of an `ueta evaluate --world sumo` run)")
    episodes = pd.read_csv(path)
    if (episodes.seed < 1000).any():
        sys.exit(f"{path}: field 'seed': expected planning days (1000…), got {sorted(episodes.seed.unique())[:3]}…")
    legs = episodes[episodes.eta_legs > 0]
    rows = []
    for method, g in legs.groupby("method"):
        w = g.eta_legs
        rows.append({"method": method, "legs": int(w.sum()), "bias_s": (g.eta_bias_s * w).sum() / w.sum(),
                     "mae_s": (g.eta_mae_s * w).sum() / w.sum()})  # fmt: skip
    table = pd.DataFrame(rows).set_index("method")
    print(table.round(2).to_string())
    if args.method not in table.index:
        sys.exit(f"--method {args.method}: not in {path}")
    print(
        f"\n--leg-overhead {table.loc[args.method, 'bias_s']:.1f}  (the {args.method} legs' mean bias, "
        f"days {', '.join(map(str, sorted(legs.seed.unique())))})"
    )


if __name__ == "__main__":
    main()
