"""The gap between the worlds: each method in the replay and live in SUMO, on the same days, paired.

    python scripts/compare_worlds.py --replay runs/replay_small --live runs/live_small \
        --out docs/results/worlds_small.md

The folders are ``ueta evaluate`` runs of the same scale and seeds, the live one with
``--world sumo``; several replay folders (one per group, say) count as one. For every
method in both (and every setting), a day's two episodes are a pair: live − replay of
on-time rate, click-to-door, the leg ETA error and the outcome return, tested as in the
evaluation report (paired t-test and Wilcoxon), Holm-corrected per metric over the rows
of the table.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import pandas as pd

from ueta_sumo.experiments.report import holm, paired_test

METRICS = ("on_time_rate", "mean_click_to_door_s", "eta_mae_s", "outcome_return")


def gap_table(replay: pd.DataFrame, live: pd.DataFrame) -> pd.DataFrame:
    keys = ["setting", "scale", "method", "seed"]
    both = replay.drop_duplicates(keys).merge(live.drop_duplicates(keys), on=keys, suffixes=("_replay", "_live"))
    rows = []
    for (setting, scale, method), group in both.groupby(["setting", "scale", "method"], sort=False):
        row: dict[str, object] = {"setting": setting, "scale": scale, "method": method, "days": len(group)}
        for metric in METRICS:
            d = (group[f"{metric}_live"] - group[f"{metric}_replay"]).dropna().to_numpy()
            test = paired_test(d)
            row[f"{metric}_replay"] = group[f"{metric}_replay"].mean()
            row[f"{metric}_live"] = group[f"{metric}_live"].mean()
            row[f"{metric}_p"] = test["wilcoxon_p"]
        rows.append(row)
    table = pd.DataFrame(rows)
    for metric in METRICS:
        table[f"{metric}_p_holm"] = holm(table[f"{metric}_p"].fillna(1.0).to_numpy())
    return table


def markdown(table: pd.DataFrame) -> str:
    lines = [
        "| setting | method | days | on-time replay → live (Holm p) | click-to-door [min] replay → live (Holm p) | "
        "leg ETA MAE [s] replay → live (Holm p) | outcome return replay → live (Holm p) |",
        "|---|---|---|---|---|---|---|",
    ]
    for r in table.to_dict("records"):
        cells = [
            f"{r['on_time_rate_replay']:.3f} → {r['on_time_rate_live']:.3f} ({r['on_time_rate_p_holm']:.2g})",
            f"{r['mean_click_to_door_s_replay'] / 60:.1f} → {r['mean_click_to_door_s_live'] / 60:.1f} "
            f"({r['mean_click_to_door_s_p_holm']:.2g})",
            f"{r['eta_mae_s_replay']:.0f} → {r['eta_mae_s_live']:.0f} ({r['eta_mae_s_p_holm']:.2g})",
            f"{r['outcome_return_replay']:.1f} → {r['outcome_return_live']:.1f} ({r['outcome_return_p_holm']:.2g})",
        ]
        lines.append(f"| {r['setting']} | {r['method']} | {r['days']} | " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--replay", type=Path, nargs="+", required=True,
                        help="evaluations in the replay world (several: their episodes together)")  # fmt: skip
    parser.add_argument("--live", type=Path, required=True, help="the same evaluation with --world sumo")
    parser.add_argument("--out", type=Path, help="write the table here (markdown)")
    args = parser.parse_args()
    replay = pd.concat([pd.read_csv(folder / "episodes.csv") for folder in args.replay], ignore_index=True)
    table = gap_table(replay, pd.read_csv(args.live / "episodes.csv"))
    if table.empty:
        raise SystemExit(f"{', '.join(map(str, args.replay))} and {args.live} share no (setting, scale, method, seed)")
    text = markdown(table)
    if args.out is not None:
        args.out.parent.mkdir(parents=True, exist_ok=True)
        args.out.write_text(text)
    print(text)


if __name__ == "__main__":
    main()
