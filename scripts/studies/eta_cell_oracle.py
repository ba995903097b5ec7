"""How much of the historical average's edge MAE could a predictor of an edge's slot remove? A reference.

    python scripts/studies/eta_cell_oracle.py --scale main --train-seeds 1000-1009 --seeds 0-9 \
        --out docs/results/eta_cell_oracle_main.md

The reference is a predictor told the slot's own outcome: for each traversal of the test days, the
mean of the *other* traversals of the same edge, entered in the same 5-min slot of the same day
(leave-one-out; traversals alone in their slot are left out). What it still misses is the spread
between vehicles in one slot — a red light or a green one, a car turning in front — which no
prediction per edge and slot can know. Its gain over the history is a reference for the GNN's edge-MAE
gain, which predicts 10 min before the slot begins — not a strict bound: the mean is not what minimises
the absolute error, and the traversals alone in their slot are left out. Regimes as `ueta eval-eta` scores them (peak,
incident: within two hops of an incident active in the slot); the first two slots are left out, as
there (no 10-min-ahead prediction exists for them).
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
import pandas as pd

from ueta_sumo.config import ScaleConfig, load_config
from ueta_sumo.eta.dataset import Days, historical, load_days
from ueta_sumo.eta.scoring import _rain, _regime, incident_zone
from ueta_sumo.fileio import write_text_atomic
from ueta_sumo.pipeline import day_folder, parse_seeds
from ueta_sumo.roadnet import RoadNetwork, load_network
from ueta_sumo.sumo.network import scale_network
from ueta_sumo.traffic.travel_times import TravelTimes

LEAD_SLOTS = 2  # 10 min ahead at 5-min slots


def traversals(days: Days, ha: TravelTimes, network: RoadNetwork, config: ScaleConfig) -> tuple[pd.DataFrame, float]:
    """The test days' traversals with the history's and the told predictor's value; the share left out."""
    index = network.edge_index()
    zone, rain = incident_zone(days, network), _rain(days)
    rows = []
    for d, trav in enumerate(days.traversals):
        e = trav.edge_id.map(index).to_numpy()
        s = (trav.t_enter_s // days.slot_s).astype(np.int64).to_numpy()
        ok = (s >= LEAD_SLOTS) & (s < days.n_slots)
        e, s = e[ok], s[ok]
        y = (trav.t_exit_s - trav.t_enter_s).to_numpy()[ok]
        rows.append(pd.DataFrame({"d": d, "e": e, "s": s, "y": y, "ha": ha.mean_s[e, s], "incident": zone[d, e, s],
                                  "rain": rain[d]}))  # fmt: skip
    t = pd.concat(rows, ignore_index=True)
    t["peak"] = _regime(t.s.to_numpy(), days.slot_s, config)
    cell = t.groupby(["d", "e", "s"]).y
    t["n"], t["total"] = cell.transform("size"), cell.transform("sum")
    kept = t[t.n >= 2].copy()
    kept["told"] = (kept.total - kept.y) / (kept.n - 1)
    return kept, 1.0 - len(kept) / max(1, len(t))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scale", default="main")
    parser.add_argument("--train-seeds", default="1000-1009", help="the history's days (the model's training days)")
    parser.add_argument("--seeds", default="0-9", help="the test days")
    parser.add_argument("--days", type=Path, default=Path("runs/days"))
    parser.add_argument("--out", type=Path, required=True)
    args = parser.parse_args()
    config = load_config(args.scale)
    network = load_network(scale_network(config))
    folder = args.days / config.name
    train = load_days([day_folder(folder, s) for s in parse_seeds(args.train_seeds)], network)
    test = load_days([day_folder(folder, s) for s in parse_seeds(args.seeds)], network)
    t, left_out = traversals(test, historical(train, network), network, config)
    lines = [f"# The edge-MAE reference on {config.name}: history of {args.train_seeds}, test days {args.seeds}", "",
             "| regime | traversals | MAE history [s] | MAE told the slot's own mean [s] | its gain over history |",
             "|---|---|---|---|---|"]  # fmt: skip
    for name, mask in (("all", t.y >= 0), ("peak", t.peak), ("free", ~t.peak), ("incident", t.incident),
                       ("rain", t.rain), ("dry", ~t.rain)):  # fmt: skip
        x = t[mask]
        history, told = (x.y - x.ha).abs().mean(), (x.y - x.told).abs().mean()
        lines.append(f"| {name} | {len(x)} | {history:.2f} | {told:.2f} | {1 - told / history:+.1%} |")
    lines += ["", f"Traversals alone in their edge's slot ({left_out:.1%} here) are left out; "
              "`scripts/studies/eta_cell_oracle.py`.", ""]  # fmt: skip
    write_text_atomic(args.out, "\n".join(lines))
    print("\n".join(lines))


if __name__ == "__main__":
    main()
