"""Several UETA training runs' learning curves on one plot, against Pareto's level on the same validation days.

    python scripts/learning_curves.py runs/ueta_main_v2 runs/ueta_seeds/seed_1 runs/ueta_main_eta0 \
        --out docs/results/ueta_learning_curves_main.png

Each folder is a ``ueta train-rl`` output (``learning_curve.csv``, ``rl_config.json``); a run is
labelled with its seed, λ_η, teacher, training days (where the runs differ in them), anchor and whether it
decides only the contested decisions.
Runs must share their validation days (the same Pareto level), or the plot says so.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import pandas as pd

from ueta_sumo.fileio import atomic_path


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("runs", type=Path, nargs="+")
    parser.add_argument("--out", type=Path, required=True)
    args = parser.parse_args()

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 4))
    levels = set()
    teachers: dict[str, float] = {}  # a teacher other than Pareto: its validation level, dotted
    configs = {run: json.loads((run / "rl_config.json").read_text()) for run in args.runs}
    train_days = {config.get("train_days") for config in configs.values()}
    for run in args.runs:
        curve = pd.read_csv(run / "learning_curve.csv")
        config = configs[run]
        teacher = config.get("teacher", "pareto")
        label = f"seed {config['seed']}, λ_η = {config['eta_lambda']:g}" + (
            "" if teacher == "pareto" else f", cloned from {teacher}"
        )
        if len(train_days) > 1:  # the runs differ in their training days: say how many each had
            label += f", {config['train_days']} training days"
        if config.get("anchor", 0.0) > 0:
            label += f", anchor {config['anchor']:g}"
        if config.get("contested_only"):  # its steps are contested decisions: about 4 decisions each at main
            label += ", contested decisions only"
        if config.get("selection", "best") == "paired":  # the model kept: the clone unless a point beat it, paired
            label += ", paired selection"
        (line,) = ax.plot(curve.timesteps, curve.outcome_return, marker="o", ms=3, label=label)
        summary = json.loads((run / "training.json").read_text()) if (run / "training.json").exists() else {}
        kept = summary.get("kept")
        if kept:  # the model kept (by the run's selection rule), starred
            ax.plot([kept["timesteps"]], [kept["validation_outcome_return"]], marker="*", ms=12, color=line.get_color())
        if summary.get("teacher_validation"):
            teachers[summary.get("teacher_level_of", teacher)] = float(summary["teacher_validation"]["outcome_return"])
        levels.add(round(float(curve.pareto_outcome_return.iloc[0]), 6))
    for level in sorted(levels):
        ax.axhline(level, color="k", ls="--", lw=1)
    for teacher, level in teachers.items():
        ax.axhline(level, color="tab:gray", ls=":", lw=1.5, label=f"{teacher}, its validation level")
    title = "Pareto's level on the same days: dashed"
    if len(levels) > 1:
        title = "runs with different validation days (one dashed line each)"
    ax.set_title(title, fontsize=9)
    ax.xaxis.set_major_formatter(lambda x, _: f"{x / 1000:.0f}k")
    ax.set_xlabel("PPO timesteps (after cloning); the last point is the last policy, ★ the model kept")
    ax.set_ylabel("outcome return, validation days")
    # below the axes: the labels are long, and inside they would hide the curves
    ax.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.16))
    fig.tight_layout()
    args.out.parent.mkdir(parents=True, exist_ok=True)
    with atomic_path(args.out) as tmp:
        fig.savefig(tmp, dpi=110, bbox_inches="tight")
    plt.close(fig)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
