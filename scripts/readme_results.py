"""Rewrite the README's results block and docs/results/ from the runs that scripts/reproduce.sh made.

    .venv/bin/python scripts/readme_results.py [--runs runs] [--readme README.md]

Reads only finished outputs (summary.csv and stats.csv of the evaluations, the ETA
model's eta_metrics.csv, the benchmarks' JSON); a part whose run is missing is left
out with a line saying which command makes it. The block sits between the markers
``<!-- results:begin -->`` and ``<!-- results:end -->``; everything else in the
README is kept as it is.
"""

from __future__ import annotations

import argparse
import datetime as dt
import json
import math
from pathlib import Path

import pandas as pd

BEGIN, END = "<!-- results:begin -->", "<!-- results:end -->"
METHODS = ("greedy", "pareto", "ablation", "reopt", "random", "ueta")
LABELS = {"greedy": "Greedy", "pareto": "Pareto", "ablation": "Ablation (β = 0)", "reopt": "reopt", "random": "Random",
          "ueta": "UETA"}  # fmt: skip
PLOT_WIDTH_PX = 900


def _p(value: float) -> str:
    if not math.isfinite(value):
        return "n/a"
    return f"{value:.0e}" if value < 1e-3 else f"{value:.3f}".rstrip("0").rstrip(".")


def _evaluation(folder: Path) -> tuple[pd.DataFrame, pd.DataFrame] | None:
    if not (folder / "summary.csv").is_file() or not (folder / "stats.csv").is_file():
        return None
    return pd.read_csv(folder / "summary.csv"), pd.read_csv(folder / "stats.csv")


def _mean(summary: pd.DataFrame, setting: str, scale: str, method: str, metric: str) -> float:
    rows = summary[(summary.setting == setting) & (summary.scale == scale) & (summary.method == method)]
    return float(rows[f"{metric}_mean"].iloc[0]) if len(rows) else math.nan


def _holm(stats: pd.DataFrame, setting: str, scale: str, method: str, baseline: str, metric: str) -> float:
    rows = stats[
        (stats.setting == setting)
        & (stats.scale == scale)
        & (stats.method == method)
        & (stats.baseline == baseline)
        & (stats.metric == metric)
    ]
    return float(rows.ttest_p_holm.iloc[0]) if len(rows) else math.nan


def headline(runs: Path) -> list[str]:
    """Outcome return by scale and fleet, UETA beside the heuristics, Holm p against Pareto."""
    base = _evaluation(runs / "eval_all")
    if base is None:
        return ["(no `runs/eval_all`: `ueta evaluate --experiment all --scales small,main,large --out runs/eval_all`)"]
    summary, stats = base
    ueta = {"main": _evaluation(runs / "eval_ueta"), "large": _evaluation(runs / "eval_ueta_large")}
    lines = [
        "| scale | fleet | Greedy | Pareto | Ablation (β = 0) | reopt (Holm p vs Pareto) | UETA (Holm p vs Pareto) "
        "| on-time Pareto → UETA | rejected Pareto → UETA |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for scale in ("small", "main", "large"):
        for setting, fleet in (("final", "normal"), ("tight", "tight")):
            g, p, a = (_mean(summary, setting, scale, m, "outcome_return") for m in ("greedy", "pareto", "ablation"))
            if math.isnan(p):
                continue
            u_cells = ["—", "—", "—"]
            found = ueta.get(scale)
            if found is not None and not math.isnan(_mean(found[0], setting, scale, "ueta", "outcome_return")):
                us, ut = found
                u = _mean(us, setting, scale, "ueta", "outcome_return")
                u_cells = [
                    f"{u:.1f} ({_p(_holm(ut, setting, scale, 'ueta', 'pareto', 'outcome_return'))})",
                    f"{_mean(us, setting, scale, 'pareto', 'on_time_rate'):.3f} → "
                    f"{_mean(us, setting, scale, 'ueta', 'on_time_rate'):.3f}",
                    f"{_mean(us, setting, scale, 'pareto', 'rejected'):.0f} → "
                    f"{_mean(us, setting, scale, 'ueta', 'rejected'):.0f}",
                ]
            r = _mean(summary, setting, scale, "reopt", "outcome_return")
            r_cell = (
                "—"
                if math.isnan(r)
                else f"{r:.1f} ({_p(_holm(stats, setting, scale, 'reopt', 'pareto', 'outcome_return'))})"
            )
            lines.append(
                f"| {scale} | {fleet} | {g:.1f} | {p:.1f} | {a:.1f} | {r_cell} | " + " | ".join(u_cells) + " |"
            )
    pg = [_p(_holm(stats, "final", s, "pareto", "greedy", "outcome_return")) for s in ("small", "main", "large")]
    lines += [
        "",
        f"Pareto against Greedy, final setting, Holm p: small {pg[0]}, main {pg[1]}, large {pg[2]}.",
    ]
    return lines


def table_one(runs: Path) -> list[str]:
    """Table I at each scale: the final setting, every method, the outcome and the KPIs behind it."""
    base = _evaluation(runs / "eval_all")
    if base is None:
        return []
    summary = base[0]
    metrics = (
        ("outcome_return", "outcome return", "{:.1f}"),
        ("on_time_rate", "on-time", "{:.3f}"),
        ("mean_click_to_door_s", "click-to-door [min]", "{:.1f}"),
        ("p95_lateness_s", "p95 lateness [min]", "{:.1f}"),
        ("rejected", "rejected", "{:.1f}"),
        ("utilisation", "utilisation", "{:.2f}"),
        ("reward", "Algorithm 1 reward", "{:.1f}"),
    )
    lines = []
    for scale in ("small", "main", "large"):
        lines += [f"**{scale}**", "", "| method | " + " | ".join(m[1] for m in metrics) + " |"]
        lines.append("|---" * (len(metrics) + 1) + "|")
        for method in METHODS:
            values = [_mean(summary, "final", scale, method, m[0]) for m in metrics]
            if math.isnan(values[0]):
                continue
            minutes = [v / 60.0 if key.endswith("_s") else v for (key, _, _), v in zip(metrics, values, strict=True)]
            cells = [fmt.format(v) for (_, _, fmt), v in zip(metrics, minutes, strict=True)]
            lines.append(f"| {LABELS[method]} | " + " | ".join(cells) + " |")
        lines.append("")
    return lines


def routing_table(runs: Path) -> list[str]:
    """Group F: Pareto, reopt and OR-Tools on the same days, with wall time per day and Holm p values."""
    found = _evaluation(runs / "eval_routing")
    if found is None:
        return [
            "(no `runs/eval_routing`: `ueta evaluate --experiment routing --scales small,main --out runs/eval_routing`)"
        ]
    summary, stats = found
    lines = [
        "| scale | fleet | method | outcome return | on-time | click-to-door [min] | rejected "
        "| vs Pareto: outcome (Holm p), on-time (Holm p) |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for scale in ("small", "main", "large"):
        for setting, fleet in (("final", "normal"), ("tight", "tight")):
            for method in ("pareto", "reopt", "ortools"):
                o = _mean(summary, setting, scale, method, "outcome_return")
                if math.isnan(o):
                    continue
                test = "—"
                if method != "pareto":
                    po = _p(_holm(stats, setting, scale, method, "pareto", "outcome_return"))
                    pt = _p(_holm(stats, setting, scale, method, "pareto", "on_time_rate"))
                    do = o - _mean(summary, setting, scale, "pareto", "outcome_return")
                    dt = _mean(summary, setting, scale, method, "on_time_rate") - _mean(
                        summary, setting, scale, "pareto", "on_time_rate"
                    )
                    test = f"{do:+.1f} ({po}), {dt:+.3f} ({pt})"
                on_time = _mean(summary, setting, scale, method, "on_time_rate")
                c2d = _mean(summary, setting, scale, method, "mean_click_to_door_s") / 60
                rejected = _mean(summary, setting, scale, method, "rejected")
                lines.append(
                    f"| {scale} | {fleet} | {method} | {o:.1f} | {on_time:.3f} | {c2d:.1f} | {rejected:.1f} | {test} |"
                )
    lines += ["", "Wall time per day: see the reopt benchmark below (the same days for reopt and OR-Tools)."]
    return lines


def eta_table(runs: Path) -> list[str]:
    path = runs / "eta_main" / "eta_metrics.csv"
    if not path.is_file():
        return ["(no `runs/eta_main`: `ueta train-eta --scale main --out runs/eta_main`)"]
    m = pd.read_csv(path)
    pick = m[(m.level == "edge") & (m.regime == "peak") & (m.horizon_min.isin([0.0, 30.0]))]
    lines = ["| model | horizon [min] | MAE [s] | RMSE [s] | NLL | PICP90 |", "|---|---|---|---|---|---|"]
    for r in pick.sort_values(["horizon_min", "mae_s"], ascending=[True, False]).itertuples():
        nll = "—" if pd.isna(r.nll) else f"{r.nll:.2f}"
        picp = "—" if pd.isna(r.picp90) else f"{r.picp90:.3f}"
        lines.append(f"| {r.model} | {r.horizon_min:g} | {r.mae_s:.2f} | {r.rmse_s:.2f} | {nll} | {picp} |")
    return lines


def _bench(runs: Path, name: str) -> dict[str, object] | None:
    path = runs / "bench" / f"{name}.json"
    return json.loads(path.read_text()) if path.is_file() else None


def benchmarks(runs: Path) -> list[str]:
    lines = ["| benchmark | figure |", "|---|---|"]
    for scale in ("small", "main", "large"):
        k = _bench(runs, f"kernel_{scale}")
        if k:
            lines.append(
                f"| insertion kernel, {scale} | {float(k['candidates_per_s']):.3g} insertions/s, "
                f"{float(k['ratio_vs_reference']):.0f}× the reference, p99 {float(k['p99_ms']):.2f} ms/decision |"
            )
    p = _bench(runs, "paths_main")
    if p:
        lines.append(
            "| fast η vs exact time-dependent Dijkstra, main | relative error (absolute) p95 "
            f"{float(p['rel_error_abs_p95']):.2%}, "
            f"{float(p['speedup']):.0f}× faster |"
        )
    e = _bench(runs, "env_main")
    if e:
        for method in ("greedy", "pareto", "ueta"):
            row = e.get(method)
            if isinstance(row, dict):
                lines.append(
                    f"| environment, main, {method} | {row['steps_per_s']:.0f} steps/s, decision p50 "
                    f"{row['decision_ms_p50']:.2f} ms, p99 {row['decision_ms_p99']:.2f} ms |"
                )
    for scale in ("small", "main", "large"):
        b = _bench(runs, f"reopt_{scale}")
        ort = b.get("ortools") if b else None
        if isinstance(ort, dict):
            lines.append(f"| OR-Tools baseline, {scale} (200 ms/epoch) | {ort['wall_s_per_day']:.1f} s/day, on-time "
                         f"{ort['on_time_minus_pareto']:+.3f} vs Pareto |")  # fmt: skip
        if b and isinstance(b.get("budgets"), dict):
            for budget, row in sorted(b["budgets"].items(), key=lambda item: float(item[0])):
                lines.append(
                    f"| reopt, {scale}, budget {budget} ms | epoch p50 {row['epoch_ms_p50']:.1f} ms, "
                    f"p99 {row['epoch_ms_p99']:.1f} ms, cut by the budget {row['cut_by_budget_share']:.0%}; "
                    f"outcome {row['outcome_minus_pareto']:+.1f}, on-time {row['on_time_minus_pareto']:+.3f} "
                    f"vs Pareto, {row['wall_s_per_day']:.1f} s/day |"
                )
    c = _bench(runs, "crn_main")
    if c:
        lines.append(
            f"| common random numbers, main | {float(c['same_draw_share_of_shared']):.0%} of shared cells "
            "draw the same value for two methods |"
        )
    return lines if len(lines) > 2 else ["(no benchmarks in `runs/bench/`: see `scripts/reproduce.sh`)"]


def _episodes(folder: Path) -> pd.DataFrame | None:
    path = folder / "episodes.csv"
    return pd.read_csv(path) if path.is_file() else None


def plot_paired_differences(runs: Path, target: Path) -> bool:
    """Each method's outcome return minus Pareto's on the same day: mean and 95% t interval, per scale and fleet."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from scipy import stats

    frames = [f for f in (_episodes(runs / n) for n in ("eval_all", "eval_ueta", "eval_ueta_large")) if f is not None]
    if not frames:
        return False
    ep = pd.concat(frames).drop_duplicates(subset=["setting", "scale", "method", "seed"])
    ep = ep[ep.setting.isin(["final", "tight"])]
    fig, axes = plt.subplots(1, 2, figsize=(9, 3.4), sharey=False)
    for ax, (setting, fleet) in zip(axes, (("final", "normal fleet"), ("tight", "tight fleet")), strict=True):
        rows = []
        for scale in ("small", "main", "large"):
            wide = ep[(ep.setting == setting) & (ep.scale == scale)].pivot(
                index="seed", columns="method", values="outcome_return"
            )
            for method in ("greedy", "ablation", "reopt", "ueta"):
                if method in wide and "pareto" in wide:
                    d = (wide[method] - wide["pareto"]).dropna()
                    half = stats.t.ppf(0.975, len(d) - 1) * d.std(ddof=1) / math.sqrt(len(d)) if len(d) > 1 else 0
                    rows.append((scale, method, d.mean(), half))
        labels = sorted({r[0] for r in rows}, key=["small", "main", "large"].index)
        colours = {"greedy": "tab:blue", "ablation": "tab:red", "reopt": "tab:green", "ueta": "tab:purple"}
        for k, method in enumerate(("greedy", "ablation", "reopt", "ueta")):
            pts = [(labels.index(r[0]) + (k - 1.5) * 0.18, r[2], r[3]) for r in rows if r[1] == method]
            if pts:
                x, y, e = zip(*pts, strict=True)
                ax.errorbar(x, y, yerr=e, fmt="o", capsize=3, color=colours[method], label=LABELS[method])
        ax.axhline(0.0, color="grey", lw=0.8)
        ax.set_xticks(range(len(labels)), labels)
        ax.set_title(f"{fleet}: minus Pareto, same days")
        ax.set_ylabel("outcome return difference")
    axes[0].legend(fontsize=8)
    fig.tight_layout()
    target.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(target, dpi=100)
    plt.close(fig)
    return True


def copy_plot(source: Path, target: Path) -> bool:
    """A small copy of a plot for the README (at most PLOT_WIDTH_PX wide)."""
    if not source.is_file():
        return False
    from PIL import Image

    target.parent.mkdir(parents=True, exist_ok=True)
    with Image.open(source) as image:
        if image.width > PLOT_WIDTH_PX:
            image = image.resize((PLOT_WIDTH_PX, round(image.height * PLOT_WIDTH_PX / image.width)))
        image.save(target, optimize=True)
    return True


def block(runs: Path, docs: Path) -> str:
    today = dt.date.today().isoformat()
    plots = [
        (runs / "eval_all" / "plots" / "final.png", "final.png", "Final setting, every scale (outcome return)"),
        (runs / "ueta_main" / "learning_curve.png", "ueta_learning_curve.png", "UETA training at main"),
        (runs / "eta_main" / "plots" / "reliability.png", "eta_reliability.png", "ETA reliability at main"),
    ]
    shown = [(name, title) for source, name, title in plots if copy_plot(source, docs / name)]
    paired = "paired_vs_pareto.png"
    if plot_paired_differences(runs, docs / paired):
        title = "Outcome return minus Pareto's on the same day (mean, 95% t interval over days 0–9)"
        shown.insert(0, (paired, title))
    lines = [
        BEGIN,
        f"## Results ({today}, a 2-core machine)",
        "",
        "Made by `scripts/reproduce.sh` (about 3 h 30 min here; every step resumes), which runs the experiment",
        "groups A–E at small, main and large (`runs/eval_all`), group F (Pareto, reopt, OR-Tools) at small and main",
        "(`runs/eval_routing`), `ueta train-rl --scale main`, `ueta evaluate --rl-model runs/ueta_main` (every group",
        "at main, the final group at large), `ueta train-eta --scale main` and the benchmarks, then this block",
        "(`scripts/readme_results.py`). Evaluated days 0–9, planning tables from days 1000–1009, UETA trained on",
        "2000–2011, reopt's budget curve on 3000–3001; nothing is trained or tuned on 0–9.",
        "",
        "### Outcome return (the primary yardstick), mean over the 10 days",
        "",
        *headline(runs),
        "",
        "### Table I: the final setting at each scale (normal fleet)",
        "",
        *table_one(runs),
        "### Group F: re-optimisation and the OR-Tools baseline (days 0–9)",
        "",
        *routing_table(runs),
        "",
        "### ETA at main: edge level, at the peak (test days)",
        "",
        *eta_table(runs),
        "",
        "### Benchmarks (ratios against a reference in the same process)",
        "",
        *benchmarks(runs),
        "",
    ]
    for name, title in shown:
        lines += [f"**{title}** (`docs/results/{name}`)", "", f"![{title}](docs/results/{name})", ""]
    lines.append(END)
    return "\n".join(lines)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=Path, default=Path("runs"))
    parser.add_argument("--readme", type=Path, default=Path("README.md"))
    parser.add_argument("--docs", type=Path, default=Path("docs/results"))
    args = parser.parse_args()
    text = args.readme.read_text(encoding="utf-8")
    if BEGIN not in text or END not in text:
        raise SystemExit(f"{args.readme}: expected the markers {BEGIN} and {END}")
    head, rest = text.split(BEGIN, 1)
    _, tail = rest.split(END, 1)
    args.readme.write_text(head + block(args.runs, args.docs) + tail, encoding="utf-8")
    print(f"rewrote the results block of {args.readme}; plots in {args.docs}/")


if __name__ == "__main__":
    main()
