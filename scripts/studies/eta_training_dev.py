"""A quick look at a training setting of the GNN on development days: edge MAE against the history, and bias.

    python scripts/studies/eta_training_dev.py --beta 1.0 --lr 1e-3 --epochs 15

Two members trained on 1000–1009 (validation 1010–1011), scored 10 min ahead on days 1012–1019 — never
trained on, never evaluated on — by regime: MAE of the ensemble's μ against the historical average's, and
the mean of y − μ (negative: μ above the truth). The choices of issue 40 (β = 1, the one-cycle schedule,
the told features) were made on these figures, before the test days were scored.
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import numpy as np
import pandas as pd

from ueta_sumo.config import load_config
from ueta_sumo.eta.dataset import Days, historical, load_days, snapshots
from ueta_sumo.eta.pipeline import training_snapshots
from ueta_sumo.eta.scoring import _rain, _regime
from ueta_sumo.pipeline import day_folder, parse_seeds
from ueta_sumo.roadnet import load_network
from ueta_sumo.sumo.network import scale_network

LEAD = 2  # slots: 10 min ahead


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--beta", type=float, default=1.0)
    parser.add_argument("--lr", type=float, default=1e-3)
    parser.add_argument("--epochs", type=int, default=15)
    parser.add_argument("--dev-seeds", default="1012-1019")
    parser.add_argument("--days", type=Path, default=Path("runs/days/main"))
    args = parser.parse_args()
    import torch

    from ueta_sumo.eta.ensemble import Ensemble, EnsembleConfig, train_member
    from ueta_sumo.eta.model import line_graph

    torch.set_num_threads(2)
    config = load_config("main")
    network = load_network(scale_network(config))

    def days(seeds: list[int]) -> Days:
        return load_days([day_folder(args.days, s) for s in seeds], network)

    train, val, dev = days(list(range(1000, 1010))), days([1010, 1011]), days(parse_seeds(args.dev_seeds))
    ha = historical(train, network)
    eta = EnsembleConfig(members=2, epochs=args.epochs, patience=args.epochs, lr=args.lr, beta_nll=args.beta)
    train_snaps = training_snapshots(train, network, eta.horizons)
    val_snaps = snapshots(val, ha, network, eta.horizons)
    edges = line_graph(network)
    started = time.perf_counter()
    members = [train_member(train_snaps, val_snaps, edges, eta, seed)[0] for seed in range(eta.members)]
    print(f"beta {args.beta}, lr {args.lr}, {args.epochs} epochs: trained in {time.perf_counter() - started:.0f} s")
    snaps = snapshots(dev, ha, network, [LEAD])
    mu, _ = Ensemble(members, edges, eta).predict(snaps)
    keys = np.array(snaps.keys)
    table = np.full((len(dev.names), dev.n_slots, network.n_edges), np.nan)
    table[keys[:, 0], keys[:, 1] + LEAD] = mu
    index, rain, rows = network.edge_index(), _rain(dev), []
    for d, trav in enumerate(dev.traversals):
        e = trav.edge_id.map(index).to_numpy()
        s = (trav.t_enter_s // dev.slot_s).astype(np.int64).to_numpy()
        ok = (s >= LEAD) & (s < dev.n_slots)
        rows.append(pd.DataFrame({"y": (trav.t_exit_s - trav.t_enter_s).to_numpy()[ok], "gnn": table[d, s[ok], e[ok]],
                                  "ha": ha.mean_s[e[ok], s[ok]], "s": s[ok], "rain": rain[d]}))  # fmt: skip
    t = pd.concat(rows, ignore_index=True)
    t["peak"] = _regime(t.s.to_numpy(), dev.slot_s, config)
    for name, mask in (("all", t.y >= 0), ("peak", t.peak), ("free", ~t.peak), ("rain", t.rain), ("dry", ~t.rain)):
        x = t[mask]
        history, gnn = (x.y - x.ha).abs().mean(), (x.y - x.gnn).abs().mean()
        print(f"  {name:5s} MAE history {history:.2f} s, GNN {gnn:.2f} s ({1 - gnn / history:+.1%}); "
              f"bias y - mu {(x.y - x.gnn).mean():+.2f} s")  # fmt: skip


if __name__ == "__main__":
    main()
