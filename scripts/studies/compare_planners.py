"""Planning on the GNN ensemble against planning on the historical average, paired by day.

    python scripts/compare_planners.py --history runs/cond_ha --learned runs/cond_gnn \
        --days runs/days/main --out runs/cond_planners.md

Both folders are ``ueta evaluate`` runs of the same experiment, scale and seeds, one with
``--eta-model`` and one without (and with the same planning history: ``--train-days 10``
gives the historical-average planner the model's training days 1000–1009). Each
(setting, method) pair of episodes on one day is a pair; the tests are those of the
evaluation report (paired t-test and Wilcoxon on GNN − history), Holm-corrected for each
metric over the rows of the table: the methods asked for (``--methods``, default Greedy and
Pareto, the comparison the conditions issue names) in each setting, on all days and — when
it is a different set — on the days with incidents.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
import pandas as pd

from ueta_sumo.experiments.report import holm, paired_test
from ueta_sumo.pipeline import day_folder
from ueta_sumo.roadnet import load_network
from ueta_sumo.scenario.conditions import read_conditions
from ueta_sumo.scenario.manifest import load_scenario

METRICS = ("outcome_return", "on_time_rate", "mean_click_to_door_s", "promise_kept_rate", "eta_mae_s")


def day_labels(days: Path, seeds: list[int]) -> dict[int, bool]:
    """Seed → whether the day had at least one incident."""
    scenarios = [load_scenario(day_folder(days, seed)) for seed in seeds]
    network = load_network(scenarios[0].network_path) if scenarios else None  # one scale: one network
    return {seed: bool(read_conditions(sc.folder, network, sc.config.horizon_s).incidents)
            for seed, sc in zip(seeds, scenarios, strict=True) if network is not None}  # fmt: skip


def compare(
    history: pd.DataFrame, learned: pd.DataFrame, incident_days: dict[int, bool], methods: list[str]
) -> pd.DataFrame:
    keys = ["setting", "scale", "method", "seed"]
    both = history.drop_duplicates(keys).merge(learned.drop_duplicates(keys), on=keys, suffixes=("_ha", "_gnn"))
    unknown = sorted(set(methods) - set(both.method))
    if unknown:
        raise SystemExit(f"--methods: expected methods of both runs ({', '.join(sorted(set(both.method)))}), "
                         f"got {unknown}")  # fmt: skip
    both = both[both.method.isin(methods)]
    rows = []
    for (setting, scale, method), group in both.groupby(["setting", "scale", "method"], sort=False):
        subsets = [("all days", np.ones(len(group), dtype=bool))]
        with_incidents = group.seed.map(incident_days).to_numpy(dtype=bool)
        if with_incidents.any() and not with_incidents.all():  # the same days twice would inflate the family
            subsets.append(("incident days", with_incidents))
        for subset, mask in subsets:
            g = group[mask]
            for metric in METRICS:
                d = (g[f"{metric}_gnn"] - g[f"{metric}_ha"]).dropna().to_numpy(dtype=float)
                rows.append({"setting": setting, "scale": scale, "method": method, "days": subset, "metric": metric,
                             "history": float(g[f"{metric}_ha"].mean()), "gnn": float(g[f"{metric}_gnn"].mean()),
                             **paired_test(d)})  # fmt: skip
    table = pd.DataFrame(rows)
    for metric in METRICS:
        at = table.metric == metric
        table.loc[at, "ttest_p_holm"] = holm(table.loc[at, "ttest_p"].to_numpy())
    return table


def markdown(table: pd.DataFrame) -> str:
    lines = ["| setting | method | days | n | metric | history | GNN | GNN − history | d_z | t-test p (Holm) |",
             "|---|---|---|---|---|---|---|---|---|---|"]  # fmt: skip
    for r in table.itertuples():
        lines.append(f"| {r.setting} | {r.method} | {r.days} | {r.n:.0f} | {r.metric} | {r.history:.3f} | "
                     f"{r.gnn:.3f} | {r.mean_diff:+.3f} | {r.effect_size_dz:+.2f} | {r.ttest_p:.3g} "
                     f"({r.ttest_p_holm:.3g}) |")  # fmt: skip
    return "\n".join(lines) + "\n"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--history", type=Path, required=True, help="evaluate folder planned on the history")
    parser.add_argument("--learned", type=Path, required=True, help="evaluate folder planned on the GNN")
    parser.add_argument("--days", type=Path, required=True, help="the folder of the evaluated days")
    parser.add_argument("--methods", default="greedy,pareto", help="methods compared (one Holm family)")
    parser.add_argument("--out", type=Path, help="markdown file to write (default: print only)")
    args = parser.parse_args()
    history = pd.read_csv(args.history / "episodes.csv")
    learned = pd.read_csv(args.learned / "episodes.csv")
    seeds = sorted(set(history.seed) & set(learned.seed))
    labels = day_labels(args.days, seeds)
    share = sum(labels.values())
    text = f"Days with incidents: {share} of {len(labels)}.\n\n"
    text += markdown(compare(history, learned, labels, args.methods.split(",")))
    print(text)
    if args.out is not None:
        args.out.write_text(text)


if __name__ == "__main__":
    main()
