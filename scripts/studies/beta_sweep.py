"""The planner's risk weight β (c = μ + βσ) swept: on-time rate against click-to-door, per method.

    python scripts/beta_sweep.py --scale main --eta-model runs/eta_main --out runs/beta_main

One ``ueta evaluate --experiment final --beta B`` run per β (into ``<out>/beta_<B>``,
resumable), Greedy and Pareto on the evaluated days 0–9; then ``sweep.csv`` (means and
paired differences against β = 0.5, the default) and ``beta_sweep.png``. The yardsticks do
not depend on β: only the planner's cost does.
"""

from __future__ import annotations

import argparse
from dataclasses import replace
from pathlib import Path

import pandas as pd

from ueta_sumo.env.dispatch_env import EnvConfig
from ueta_sumo.experiments.evaluate import evaluate
from ueta_sumo.experiments.report import paired_test
from ueta_sumo.experiments.runner import LearnedModels
from ueta_sumo.experiments.spec import FINAL, Experiment
from ueta_sumo.fileio import atomic_path, write_csv_atomic
from ueta_sumo.pipeline import parse_seeds

BETAS = (0.0, 0.25, 0.5, 1.0, 2.0)
SWEEP = Experiment("final", (FINAL,), ("greedy", "pareto"), (("pareto", "greedy"),))


def run(scale: str, seeds: list[int], out: Path, days: Path, eta_model: Path | None, train_days: int,
        jobs: int) -> pd.DataFrame:  # fmt: skip
    frames = []
    for beta in BETAS:
        base = EnvConfig()
        base = replace(base, kernel=replace(base.kernel, beta=beta))
        folder = out / f"beta_{beta:g}"
        print(f"β = {beta:g} → {folder}", flush=True)
        evaluate([SWEEP], [scale], seeds, folder, days, train_days, jobs, base=base,
                 models=LearnedModels(eta_model=eta_model))  # fmt: skip
        frames.append(pd.read_csv(folder / "episodes.csv").assign(beta=beta))
    return pd.concat(frames, ignore_index=True)


def summarise(episodes: pd.DataFrame, reference: float = 0.5) -> pd.DataFrame:
    rows = []
    for (method, beta), g in episodes.groupby(["method", "beta"]):
        ref = episodes[(episodes.method == method) & (episodes.beta == reference)].set_index("seed")
        here = g.set_index("seed")
        seeds = here.index.intersection(ref.index)
        row: dict[str, object] = {"method": method, "beta": beta, "n": len(g)}
        for metric in ("on_time_rate", "mean_click_to_door_s", "outcome_return", "promise_kept_rate"):
            row[metric] = float(g[metric].mean())
            test = paired_test((here.loc[seeds, metric] - ref.loc[seeds, metric]).to_numpy(dtype=float))
            row[f"{metric}_vs_ref"] = test["mean_diff"]
            row[f"{metric}_vs_ref_p"] = test["ttest_p"]
        rows.append(row)
    return pd.DataFrame(rows)


def plot(summary: pd.DataFrame, out: Path, title: str) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(5.6, 4.2))
    for method, g in summary.groupby("method"):
        g = g.sort_values("beta")
        ax.plot(g.mean_click_to_door_s / 60.0, g.on_time_rate, marker="o", label=method)
        for r in g.itertuples():
            ax.annotate(f"β={r.beta:g}", (r.mean_click_to_door_s / 60.0, r.on_time_rate), fontsize=7,
                        xytext=(3, 3), textcoords="offset points")  # fmt: skip
    ax.set_xlabel("mean click-to-door [min]")
    ax.set_ylabel("on-time rate")
    ax.set_title(title, fontsize=9)
    ax.legend(fontsize=8)
    fig.tight_layout()
    with atomic_path(out) as tmp:
        fig.savefig(tmp, dpi=120)
    plt.close(fig)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--scale", default="main")
    parser.add_argument("--seeds", default="0-9")
    parser.add_argument("--out", type=Path, required=True)
    parser.add_argument("--days", type=Path, default=Path("runs/days"))
    parser.add_argument("--eta-model", type=Path, help="plan on this ETA model (default: the historical average)")
    parser.add_argument("--train-days", type=int, default=10, help="planning days 1000… (default 10)")
    parser.add_argument("--jobs", type=int, default=2)
    args = parser.parse_args()
    episodes = run(args.scale, parse_seeds(args.seeds), args.out, args.days, args.eta_model, args.train_days,
                   args.jobs)  # fmt: skip
    summary = summarise(episodes)
    write_csv_atomic(args.out / "sweep.csv", summary)
    planner = "GNN ensemble" if args.eta_model else "historical average"
    plot(summary, args.out / "beta_sweep.png",
         f"{args.scale}, days {args.seeds}: β in μ + βσ, planning on the {planner}")  # fmt: skip
    cols = ["method", "beta", "on_time_rate", "mean_click_to_door_s", "outcome_return", "on_time_rate_vs_ref_p"]
    print(summary[cols].to_string(index=False, float_format=lambda v: f"{v:.3f}"))
    print(f"wrote {args.out / 'sweep.csv'} and {args.out / 'beta_sweep.png'}")


if __name__ == "__main__":
    main()
