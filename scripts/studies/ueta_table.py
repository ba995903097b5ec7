"""Several UETA evaluations side by side with the heuristics: the final-setting table of the README.

    python scripts/ueta_table.py --scale main runs/ueta_eval_main_best "UETA, seed 0" \
        runs/ueta_eval_main_s1_best "UETA, seed 1"

Each pair is an evaluation folder (``ueta evaluate --rl-model``: ``summary.csv``, ``stats.csv``) and
the label of its ``ueta`` row; one folder without a label gives the heuristics alone. The heuristics'
rows come from the first folder; every folder must hold the same heuristic results (the evaluations
shared their episodes), or the script says which differs. The p values are the evaluation's own:
paired on the same days against Pareto (the final group's test) and against pareto-admit (the
admission group's, where it ran), Holm-corrected over the run's comparisons, per metric.
"""

from __future__ import annotations

import argparse
import math
from pathlib import Path

import pandas as pd

HEURISTICS = ("greedy", "pareto", "ablation", "reopt", "pareto-admit", "ortools", "random", "hindsight")
COLUMNS = ("fleet", "method", "outcome", "on-time", "click-to-door s", "rejected", "vs Pareto: outcome (Holm p W / t)",
           "vs Pareto: on-time (Holm p W / t)", "vs pareto-admit: outcome (Holm p W / t)",
           "vs pareto-admit: on-time (Holm p W / t)", "decision ms p50 / p99")  # fmt: skip


def _p(value: float) -> str:
    return "n/a" if not math.isfinite(value) else f"{value:.2g}"


def _row(setting: str, label: str, s: pd.Series) -> list[str]:
    decision = f"{s.decision_ms_p50_mean:.2f} / {s.decision_ms_p99_mean:.1f}"
    if s.method == "hindsight":
        decision = f"({s.decision_ms_p50_mean / 1000:.1f} s a day)"
    return [setting, label, f"{s.outcome_return_mean:.1f}", f"{s.on_time_rate_mean:.3f}",
            f"{s.mean_click_to_door_s_mean:.0f}", f"{s.rejected_mean:.1f}", "—", "—", "—", "—", decision]  # fmt: skip


def _vs(stats: pd.DataFrame, setting: str, baseline: str, metric: str, digits: int) -> str:
    """UETA minus ``baseline``: the mean paired difference and its Holm p values, or n/a where not run."""
    rows = stats[(stats.setting == setting) & (stats.method == "ueta") & (stats.baseline == baseline)
                 & (stats.metric == metric)]  # fmt: skip
    if not len(rows):
        return "n/a"
    row = rows.iloc[0]
    return f"{row.mean_diff:+.{digits}f} ({_p(row.wilcoxon_p_holm)} / {_p(row.ttest_p_holm)})"


def _one_row_each(summary: pd.DataFrame, scale: str) -> pd.DataFrame:
    """One row per setting and method: the final group's, else the routing group's (ortools) or the
    admission group's (pareto-admit)."""
    rows = summary[(summary.scale == scale) & summary.experiment.isin(("final", "routing", "admission"))]
    rows = rows.assign(first=(rows.experiment != "final").astype(int)).sort_values("first", kind="stable")
    return rows.drop_duplicates(["setting", "method"]).drop(columns="first")


def table(scale: str, runs: list[tuple[Path, str]], with_ueta: bool = True) -> str:
    summaries = [_one_row_each(pd.read_csv(folder / "summary.csv"), scale) for folder, _ in runs]
    base = summaries[0][summaries[0].method.isin(HEURISTICS)].set_index(["setting", "method"]).outcome_return_mean
    for (folder, _), frame in zip(runs[1:], summaries[1:], strict=True):
        other = frame[frame.method.isin(HEURISTICS)].set_index(["setting", "method"]).outcome_return_mean
        if not other.reindex(base.index).round(6).equals(base.round(6)):
            raise SystemExit(f"{folder}/summary.csv: its heuristic results differ from {runs[0][0]}'s")
    stats = [pd.read_csv(folder / "stats.csv") for folder, _ in runs] if with_ueta else []
    # against Pareto: the final group's tests (the same in routing; the admission group's where only it ran);
    # against pareto-admit: the admission group's
    stats = [s[s.experiment.isin(("final", "admission")) & (s.scale == scale)] for s in stats]
    lines = ["| " + " | ".join(COLUMNS) + " |", "|" + "---|" * len(COLUMNS)]
    first = summaries[0]
    for setting in ("final", "tight"):
        label_of = {"final": "normal", "tight": "tight"}[setting]
        for method in HEURISTICS:
            rows = first[(first.setting == setting) & (first.method == method)]
            if len(rows):
                name = "*hindsight*" if method == "hindsight" else method
                lines.append("| " + " | ".join(_row(label_of, name, rows.iloc[0])) + " |")
        for (folder, label), frame, tests in zip(runs, summaries, stats, strict=False):  # none: heuristics alone
            rows = frame[(frame.setting == setting) & (frame.method == "ueta")]
            if not len(rows):
                raise SystemExit(f"{folder}/summary.csv: no ueta row for the {setting} setting at {scale}")
            cells = _row(label_of, f"**{label}**", rows.iloc[0])
            final, admission = tests[tests.experiment == "final"], tests[tests.experiment == "admission"]
            against_pareto = final if (final.method == "ueta").any() else admission  # admission alone: its test
            cells[6] = _vs(against_pareto, setting, "pareto", "outcome_return", 1)
            cells[7] = _vs(against_pareto, setting, "pareto", "on_time_rate", 3)
            cells[8] = _vs(admission, setting, "pareto-admit", "outcome_return", 1)
            cells[9] = _vs(admission, setting, "pareto-admit", "on_time_rate", 3)
            lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--scale", required=True)
    parser.add_argument("runs", nargs="+", help="pairs: an evaluation folder and the label of its ueta row")
    args = parser.parse_args()
    if len(args.runs) == 1:  # one folder, no label: the heuristics alone
        print(table(args.scale, [(Path(args.runs[0]), "")], with_ueta=False))
        return
    if len(args.runs) % 2:
        parser.error("expected pairs of FOLDER LABEL (or one folder, for the heuristics alone)")
    pairs = [(Path(args.runs[i]), args.runs[i + 1]) for i in range(0, len(args.runs), 2)]
    print(table(args.scale, pairs))


if __name__ == "__main__":
    main()
