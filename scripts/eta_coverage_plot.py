"""The ETA intervals' coverage by regime, pooled σ against σ by regime and lead time, beside the band.

    python scripts/eta_coverage_plot.py docs/results/eta_regimes_main --out docs/results/eta_coverage_main.png

Reads ``eta_metrics.csv`` of each folder ``test`` (the test days 0–9) and of any other folder in the
results folder (days unlike the training days), 10 min ahead, edge and trip level.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import pandas as pd

from ueta_sumo.fileio import atomic_path

REGIMES = ("all", "peak", "free", "incident", "rain", "dry")
MODELS = {"gnn_ensemble": "pooled σ", "gnn_ensemble (by regime)": "σ by regime and lead time"}
BAND = (0.88, 0.92)
TITLES = {"test": "test days 0–9", "main_late_rush": "unlike: later, heavier rush", "main_stormy": "unlike: stormy"}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("results", type=Path, help="a folder of eval-eta folders (test/, and unlike-days ones)")
    parser.add_argument("--out", type=Path, required=True)
    args = parser.parse_args()
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    folders = sorted((p for p in args.results.iterdir() if (p / "eta_metrics.csv").is_file() and p.name in TITLES),
                     key=lambda p: list(TITLES).index(p.name))  # fmt: skip
    fig, axes = plt.subplots(2, len(folders), figsize=(4.2 * len(folders), 5.6), sharey=True, squeeze=False)
    for col, folder in enumerate(folders):
        m = pd.read_csv(folder / "eta_metrics.csv")
        m = m[(m.horizon_min == 10.0) & m.model.isin(list(MODELS))]
        for row, level in enumerate(("edge", "trip")):
            ax = axes[row, col]
            at = m[m.level == level].pivot_table(index="regime", columns="model", values="picp90")
            at = at.reindex([r for r in REGIMES if r in at.index])
            x = range(len(at))
            for i, (model, label) in enumerate(MODELS.items()):
                ax.bar([v + (i - 0.5) * 0.38 for v in x], at[model], width=0.38, label=label)
            ax.axhspan(*BAND, color="green", alpha=0.15, label="target 0.88–0.92")
            ax.set_xticks(list(x), list(at.index), fontsize=8)
            ax.set_ylim(0.7, 1.0)
            ax.set_title(f"{level}, {TITLES[folder.name]}", fontsize=9)
            if col == 0:
                ax.set_ylabel("PICP90, 10 min ahead")
    axes[0, 0].legend(fontsize=7, loc="lower left")
    fig.tight_layout()
    with atomic_path(args.out) as tmp:
        fig.savefig(tmp, dpi=110, format="png")
    plt.close(fig)
    print(args.out)


if __name__ == "__main__":
    main()
