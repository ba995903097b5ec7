"""Does the ranking of methods depend on what a refusal costs? Table I's outcome under other rejection weights.

    python scripts/studies/rejection_weights.py docs/results/raw/table1_main --out docs/results/rejection_main.md

The outcome yardstick charges a rejected order ``rejection`` (2 by default, as much as an undelivered one);
the others terms do not depend on it, so a run's episodes give the return under any weight ``w`` exactly:
``outcome_return − (w − 2) × rejected``. The variant "2 + wait" also charges the customer's wait before the
refusal at the yardstick's click-to-door price (0.02 a minute): every rejection in the simulator is an order
that waited ``max_wait_s`` (600 s) unassigned, to within one dispatch period, so that is 0.2 per rejection.
For each setting and weight: each method's mean over the days, its rank, and the paired test of each
method against Pareto (Holm-corrected within the weight). Nothing is rerun.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
import pandas as pd

from ueta_sumo.dispatch.outcome import OutcomeConfig
from ueta_sumo.experiments.report import holm, paired_test
from ueta_sumo.fileio import write_text_atomic

WEIGHTS = (("2 (the yardstick)", 2.0, 0.0), ("5", 5.0, 0.0), ("10", 10.0, 0.0), ("2 + wait", 2.0, 1.0))
WAIT_MIN = 10.0  # SimParams.max_wait_s / 60


def reweighted(episodes: pd.DataFrame, weight: float, wait: float) -> pd.Series:
    base = OutcomeConfig()
    extra = (weight - base.rejection) + wait * base.click_to_door_per_min * WAIT_MIN
    return episodes.outcome_return - extra * episodes.rejected


def table(episodes: pd.DataFrame, baseline: str = "pareto") -> str:
    lines = []
    for (setting, scale), group in episodes.groupby(["setting", "scale"], sort=False):
        lines += [f"## {scale}, {setting} fleet ({group.seed.nunique()} days)", "",
                  "| rejection weight | " + " | ".join(sorted(group.method.unique())) + " | ranking |",
                  "|---|" + "---|" * (group.method.nunique() + 1)]  # fmt: skip
        for label, weight, wait in WEIGHTS:
            frame = group.assign(score=reweighted(group, weight, wait))
            wide = frame.pivot_table(index="seed", columns="method", values="score")
            means = wide.mean().sort_index()
            others = [m for m in means.index if m != baseline and baseline in wide]
            tests = [paired_test((wide[m] - wide[baseline]).dropna().to_numpy(float)) for m in others]
            adjusted = dict(zip(others, holm(np.array([t["wilcoxon_p"] for t in tests])), strict=True))
            cells = []
            for method, mean in means.items():
                p = adjusted.get(str(method))
                cells.append(f"{mean:.1f}" + ("" if p is None else f" (p {p:.2g})"))
            ranking = " > ".join(str(m) for m in means.sort_values(ascending=False).index)
            lines.append(f"| {label} | " + " | ".join(cells) + f" | {ranking} |")
        lines.append("")
    return "\n".join(lines)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("run", type=Path, help="a run folder with episodes.csv (e.g. docs/results/raw/table1_main)")
    parser.add_argument("--out", type=Path)
    args = parser.parse_args()
    episodes = pd.read_csv(args.run / "episodes.csv")
    episodes = episodes[episodes.experiment == "final"]
    text = (f"# Table I under other rejection weights ({args.run})\n\nOutcome return, mean over the days; in brackets "
            "the Holm-corrected Wilcoxon p of each method against Pareto. Made by "
            "`scripts/studies/rejection_weights.py`.\n\n" + table(episodes))  # fmt: skip
    if args.out:
        write_text_atomic(args.out, text)
    print(text)


if __name__ == "__main__":
    main()
