"""From episode results to the files a reader opens: CSVs, paired tests, tables and plots.

The **outcome return** (:mod:`ueta_sumo.dispatch.outcome`) is the primary yardstick and
comes first everywhere; Algorithm 1's reward (``reward``, from planned quantities)
is reported next to it as the thesis's column. Paired tests compare methods on the
same days (and the same common random numbers); their p values are Holm-corrected
over the distinct comparisons of the run, one family per metric (``*_p_holm``).
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Sequence
from pathlib import Path

import numpy as np
import pandas as pd
from scipy import stats

from ueta_sumo.experiments.spec import Experiment
from ueta_sumo.fileio import atomic_path, write_csv_atomic, write_text_atomic

METRICS = (
    "outcome_return", "outcome_delivery", "outcome_lateness", "outcome_delay", "outcome_rejection",
    "outcome_undelivered", "outcome_share_lateness", "outcome_share_delay", "outcome_share_rejection",
    "reward", "delivered", "on_time_rate", "mean_click_to_door_s", "mean_lateness_s", "p95_lateness_s",
    "rejected", "undelivered", "utilisation", "workload_gini",
    "promise_kept_rate", "quote_mae_s", "quote_bias_s",
    "eta_mae_s", "eta_rmse_s", "eta_nll", "eta_picp90", "eta_bias_s", "eta_legs",
    "eta_mae_s_lead_0_10", "eta_mae_s_lead_10_20", "eta_mae_s_lead_20_40",
    "eta_picp90_lead_0_10", "eta_picp90_lead_10_20", "eta_picp90_lead_20_40",
    "decision_ms_p50", "decision_ms_p99", "env_step_ms_p50", "env_step_ms_p99",
)  # fmt: skip
TESTED = ("outcome_return", "reward", "on_time_rate", "mean_click_to_door_s", "promise_kept_rate", "eta_mae_s")
KEYS = ["experiment", "setting", "scale", "method"]
WILCOXON_MIN_SEEDS = 6  # with 5 or fewer pairs the two-sided Wilcoxon p is at least 0.0625


def episodes_table(rows: Sequence[dict[str, float | str]], experiments: Sequence[Experiment]) -> pd.DataFrame:
    """One row per (experiment, setting, scale, method, seed): an episode appears in every experiment using it."""
    frame = pd.DataFrame(rows)
    parts = []
    for exp in experiments:
        settings = [s.name for s in exp.settings]
        part = frame[frame.setting.isin(settings) & frame.method.isin(exp.methods)]
        parts.append(part.assign(experiment=exp.name))
    out = pd.concat(parts, ignore_index=True)
    return out[[*KEYS, "seed", *[c for c in out.columns if c not in (*KEYS, "seed")]]]


def summary_table(episodes: pd.DataFrame) -> pd.DataFrame:
    """``<metric>_mean``, ``<metric>_std`` (ddof=1) and ``n`` over seeds."""
    grouped = episodes.groupby(KEYS, sort=False)
    table = grouped[list(METRICS)].agg(["mean", "std"])
    table.columns = ["_".join(map(str, pair)) for pair in table.columns.to_list()]
    table["n"] = grouped.size()
    return table.reset_index()


def paired_tests(episodes: pd.DataFrame, experiments: Sequence[Experiment]) -> pd.DataFrame:
    """Wilcoxon signed-rank and paired t-test of each comparison, on the same seeds, with effect sizes."""
    rows: list[dict[str, object]] = []
    for exp in experiments:
        ep = episodes[episodes.experiment == exp.name]
        for (setting, scale), group in ep.groupby(["setting", "scale"], sort=False):
            for method, baseline in exp.comparisons:
                a = group[group.method == method].set_index("seed")
                b = group[group.method == baseline].set_index("seed")
                seeds = a.index.intersection(b.index)
                for metric in TESTED:
                    d = (a.loc[seeds, metric] - b.loc[seeds, metric]).dropna().to_numpy(dtype=float)
                    if d.size == 0:  # e.g. Alg. 1's reward of SUMO's dispatchers: no test, and none in the family
                        continue
                    rows.append({"experiment": exp.name, "setting": setting, "scale": scale, "method": method,
                                 "baseline": baseline, "metric": metric, **paired_test(d)})  # fmt: skip
    if exp_noise := [e for e in experiments if e.name == "noise"]:
        rows += _noise_effect(episodes[episodes.experiment == "noise"], exp_noise[0])
    return holm_correct(pd.DataFrame(rows))


def holm(p: np.ndarray) -> np.ndarray:
    """Holm–Bonferroni adjusted p values (NaN stays NaN and does not count in the family)."""
    p = np.asarray(p, dtype=float)
    out = np.full_like(p, np.nan)
    ok = np.flatnonzero(~np.isnan(p))
    order = ok[np.argsort(p[ok], kind="stable")]
    m = len(order)
    running = 0.0
    for rank, idx in enumerate(order):
        running = max(running, min(1.0, (m - rank) * p[idx]))
        out[idx] = running
    return out


def holm_correct(frame: pd.DataFrame) -> pd.DataFrame:
    """Add ``wilcoxon_p_holm`` and ``ttest_p_holm``: per metric, the family is every distinct comparison of the run.

    An episode pair shared by two experiments (final's Pareto vs Greedy is also the
    noise group's noise-free row) is one comparison, not two. Families are per metric
    because each metric answers its own question (the outcome return is the primary one).
    """
    if frame.empty:
        return frame
    ident = ["setting", "scale", "method", "baseline", "metric"]
    distinct = frame.drop_duplicates(ident)
    parts = []
    for _, family in distinct.groupby("metric", sort=False):
        parts.append(
            family[ident].assign(**{f"{t}_holm": holm(family[t].to_numpy()) for t in ("wilcoxon_p", "ttest_p")})
        )
    return frame.merge(pd.concat(parts), on=ident, how="left")


def paired_test(d: np.ndarray) -> dict[str, float]:
    """Tests of paired differences ``d`` (method − baseline, one per seed) against zero."""
    n = int(d.size)
    mean = float(d.mean()) if n else math.nan
    sd = float(d.std(ddof=1)) if n > 1 else math.nan
    out = {"n": float(n), "mean_diff": mean, "effect_size_dz": mean / sd if sd and sd > 0 else math.nan}
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        try:
            out["wilcoxon_p"] = math.nan if n == 0 else float(stats.wilcoxon(d).pvalue) if np.any(d != 0) else 1.0
        except ValueError:
            out["wilcoxon_p"] = math.nan
        out["ttest_p"] = float(stats.ttest_rel(d, np.zeros_like(d)).pvalue) if n > 1 and sd > 0 else math.nan
    return out


def _noise_effect(episodes: pd.DataFrame, exp: Experiment) -> list[dict[str, object]]:
    """Does noise change outcomes? Each noisy setting against the noise-free one, per method."""
    rows: list[dict[str, object]] = []
    for (scale, method), group in episodes.groupby(["scale", "method"], sort=False):
        base = group[group.setting == "final"].set_index("seed")
        for setting in [s.name for s in exp.settings if s.name != "final"]:
            noisy = group[group.setting == setting].set_index("seed")
            seeds = noisy.index.intersection(base.index)
            for metric in TESTED:
                d = (noisy.loc[seeds, metric] - base.loc[seeds, metric]).dropna().to_numpy(dtype=float)
                rows.append({"experiment": "noise_effect", "setting": setting, "scale": scale, "method": method,
                             "baseline": f"{method}@final", "metric": metric, **paired_test(d)})  # fmt: skip
    return rows


def _pm(mean: float, std: float, digits: int) -> str:
    if math.isnan(mean):
        return "n/a"
    return f"{mean:.{digits}f} ± {0.0 if math.isnan(std) else std:.{digits}f}"


TABLE_COLUMNS = (
    ("outcome_return", "**Outcome return** (↑)", 1), ("reward", "Alg. 1 reward (↑)", 1),
    ("on_time_rate", "On-time (↑)", 3), ("mean_click_to_door_s", "Click-to-door s (↓)", 0),
    ("rejected", "Rejected (↓)", 1), ("promise_kept_rate", "Promise kept (↑)", 3),
    ("eta_mae_s", "Leg ETA MAE s (↓)", 1), ("eta_rmse_s", "Leg ETA RMSE s (↓)", 1),
    ("eta_nll", "Leg ETA NLL (↓)", 2), ("eta_picp90", "Leg PICP90", 3),
    ("decision_ms_p50", "Decision ms p50", 2),
)  # fmt: skip
TESTS_SHOWN = ("outcome_return", "reward", "on_time_rate")
HINDSIGHT = "hindsight"
HINDSIGHT_NOTE = (
    "*hindsight*: the whole day routed at once (a yardstick-aware insertion, the relocate search, then OR-Tools) "
    "with every order and the day's own travel-time tables known from the start (the traversal draws around "
    "them are not), under a time limit. It is a "
    "reference found by a heuristic, not a proven bound: a method may beat it. Gap = hindsight − method, "
    "same days."
)


def tables_markdown(summary: pd.DataFrame, stats_frame: pd.DataFrame) -> str:
    """Tables I–III (and D, E) laid out like the thesis: mean ± std over seeds."""
    titles = {
        "final": "Table I. Overall performance in the final setting",
        "runtime": "Table II. Performance in the runtime (short-horizon) setting",
        "noise": "Table III. Robustness under noise (τ̃ = τ(1+ε), ε ~ N(0, δ²); none / low 0.1 / mid 0.25 / high 0.5)",
        "ablation": "Table D. Ablation without risk terms (same yardstick)",
        "random": "Table E. Random baseline",
        "routing": "Table F. Re-optimisation and the OR-Tools rolling-horizon baseline",
        "bound": "The hindsight reference (perfect information)",
    }
    lines: list[str] = [
        "The **outcome return** is the primary yardstick: per delivered order +1 − 0.02/min of click-to-door, "
        "and if late −1 (refunded) − 0.1/min of lateness; −2 per rejected and per undelivered order "
        "(``OutcomeConfig``). "
        "Alg. 1 reward is the thesis's reward from planned quantities, reported beside it. "
        "Leg ETA: each leg as planned at assignment against its realised time; promise kept: delivered "
        "≤ quote + 5 min (method-dependent by design).",
        "",
    ]
    lines += _shares(summary)
    for exp, title in titles.items():
        part = summary[summary.experiment == exp]
        if part.empty:
            continue
        lines += [f"## {title} (mean ± std, n seeds each)", ""]
        others = (part.method != HINDSIGHT).any()
        bound = {(r["setting"], r["scale"]): r for r in part[part.method == HINDSIGHT].to_dict("records") if others}
        head = ["Setting", "Scale", "Method", *[c[1] for c in TABLE_COLUMNS]]
        head += ["Gap to hindsight: outcome", "Gap to hindsight: on-time"] if bound else []
        lines += ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
        for r in part.to_dict("records"):
            cells = [r["setting"], r["scale"], r["method"],
                     *[_pm(r[f"{m}_mean"], r[f"{m}_std"], d) for m, _, d in TABLE_COLUMNS]]  # fmt: skip
            if bound:
                ref = bound.get((r["setting"], r["scale"]))
                cells += ["n/a", "n/a"] if ref is None else [
                    f"{ref['outcome_return_mean'] - r['outcome_return_mean']:+.1f}",
                    f"{ref['on_time_rate_mean'] - r['on_time_rate_mean']:+.3f}"]  # fmt: skip
            lines.append("| " + " | ".join(str(c) for c in cells) + " |")
        if (part.method == HINDSIGHT).any():
            lines += ["", HINDSIGHT_NOTE]
        n = int(part.n.min())
        lines += ["", f"n = {n} seeds per row.", ""]
        if n < WILCOXON_MIN_SEEDS:
            lines += [f"With {n} seeds the two-sided Wilcoxon test cannot reach p < 0.05 (its smallest p is "
                      f"{2 / 2**n:.4g}); use at least {WILCOXON_MIN_SEEDS} seeds.", ""]  # fmt: skip
        if stats_frame.empty:  # a group without comparisons (the hindsight reference alone)
            continue
        tests = stats_frame[(stats_frame.experiment == exp) & stats_frame.metric.isin(TESTS_SHOWN)]
        if not tests.empty:
            lines += _tests_table("Paired tests (same days, same random numbers; p Holm-corrected over the run):",
                                  tests)  # fmt: skip
    effect = stats_frame[stats_frame.experiment == "noise_effect"] if not stats_frame.empty else stats_frame
    if not effect.empty:
        lines += ["## Noise effect: each noise level against no noise, same method and seeds", ""]
        lines += _tests_table("", effect[effect.metric.isin(TESTS_SHOWN)])
    return "\n".join(lines)


def _shares(summary: pd.DataFrame) -> list[str]:
    """How much of the outcome return's mass lateness, delay and rejections carry, per scale (final setting)."""
    part = summary[(summary.experiment == "final") & (summary.setting == "final")]
    if part.empty or "outcome_share_lateness_mean" not in part:
        return []
    lines = ["Share of the outcome return's mass (final setting, mean over methods and seeds):", "",
             "| Scale | lateness | delay (click-to-door) | rejections |", "|---|---|---|---|"]  # fmt: skip
    for scale, rows in part.groupby("scale", sort=False):
        cells = [f"{rows[f'outcome_share_{t}_mean'].mean():.1%}" for t in ("lateness", "delay", "rejection")]
        lines.append(f"| {scale} | " + " | ".join(cells) + " |")
    return [*lines, ""]


def _tests_table(title: str, tests: pd.DataFrame) -> list[str]:
    lines = [title, ""] if title else []
    head = "| Setting | Scale | Method vs baseline | Metric | mean diff | d_z | Wilcoxon p (Holm) | t-test p (Holm) |"
    lines += [head, "|---|---|---|---|---|---|---|---|"]
    for t in tests.itertuples(index=False):
        lines.append(f"| {t.setting} | {t.scale} | {t.method} vs {t.baseline} | {t.metric} | {t.mean_diff:+.3f} | "
                     f"{t.effect_size_dz:.2f} | {t.wilcoxon_p:.3g} ({t.wilcoxon_p_holm:.3g}) | "
                     f"{t.ttest_p:.3g} ({t.ttest_p_holm:.3g}) |")  # fmt: skip
    return [*lines, ""]


def plot_summary(summary: pd.DataFrame, out_dir: Path) -> list[Path]:
    """Bar charts with error bars (std over seeds): reward and KPIs by method and scale, per experiment."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    written = []
    for exp, part in summary.groupby("experiment", sort=False):
        metrics = ("outcome_return", "reward", "on_time_rate", "mean_click_to_door_s")
        fig, axes = plt.subplots(1, len(metrics), figsize=(4.2 * len(metrics), 3.6))
        groups = [f"{s}\n{sc}" for s, sc in part[["setting", "scale"]].drop_duplicates().itertuples(index=False)]
        methods = list(dict.fromkeys(part.method))
        width = 0.8 / max(1, len(methods))
        for ax, metric in zip(axes, metrics, strict=True):
            for m, method in enumerate(methods):
                rows = part[part.method == method]
                labels = [f"{s}\n{sc}" for s, sc in rows[["setting", "scale"]].itertuples(index=False)]
                x = np.array([groups.index(lab) for lab in labels]) + (m - (len(methods) - 1) / 2) * width
                ax.bar(x, rows[f"{metric}_mean"], width, yerr=rows[f"{metric}_std"].fillna(0), capsize=3, label=method)
            ax.set_xticks(range(len(groups)), groups, fontsize=7)
            ax.set_title(metric, fontsize=9)
        axes[0].legend(fontsize=7)
        fig.suptitle(f"{exp}: mean ± std over seeds", fontsize=10)
        fig.tight_layout()
        path = out_dir / f"{exp}.png"
        with atomic_path(path) as tmp:
            fig.savefig(tmp, dpi=110)
        plt.close(fig)
        written.append(path)
    return written


def write_report(out: Path, rows: Sequence[dict[str, float | str]], experiments: Sequence[Experiment]) -> pd.DataFrame:
    """Write episodes.csv, summary.csv, stats.csv, tables.md and plots/; return the summary."""
    episodes = episodes_table(rows, experiments)
    summary = summary_table(episodes)
    stats_frame = paired_tests(episodes, experiments)
    write_csv_atomic(out / "episodes.csv", episodes)
    write_csv_atomic(out / "summary.csv", summary)
    write_csv_atomic(out / "stats.csv", stats_frame)
    write_text_atomic(out / "tables.md", tables_markdown(summary, stats_frame))
    plot_summary(summary, out / "plots")
    return summary
