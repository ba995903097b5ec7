"""Write docs/results.md and the README's headline table from the raw results committed in docs/results/raw/.

    .venv/bin/python scripts/results_tables.py [--raw docs/results/raw] [--readme README.md] [--check]

Reads only committed files: ``docs/results/raw/table1_<scale>/`` (``summary.csv`` and ``stats.csv`` of
``ueta evaluate --experiment final,admission --scales <scale> --with-bound``, days 0–9) and
``docs/results/raw/confirm_<scale>/`` (the same groups on the confirmation days 10–29, without the
hindsight reference), and ``routing_<scale>/`` / ``routing_confirm_<scale>/`` where they exist (the
routing group: OR-Tools' rows join the table), see ``docs/results/raw/README.md``. A scale whose Table I
folder is missing is left out with a line naming the command that makes it. The README's block lies
between ``<!-- results:begin -->`` and ``<!-- results:end -->``; the rest of the README is kept as it is.
``--check`` writes nothing and fails when either file is not what the raw files give (CI-friendly).
"""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

import pandas as pd

BEGIN, END = "<!-- results:begin -->", "<!-- results:end -->"
SCALES = ("small", "main", "large")
FLEETS = (("final", "normal"), ("tight", "tight (2/3)"))
METHODS = ("greedy", "pareto", "pareto-admit", "ablation", "reopt", "ortools", "random", "ueta", "hindsight")
LABELS = {"greedy": "Greedy", "pareto": "Pareto", "pareto-admit": "pareto-admit", "ablation": "Ablation (no σ)",
          "reopt": "reopt", "ortools": "OR-Tools", "random": "Random", "ueta": "UETA",
          "hindsight": "hindsight (reference)"}  # fmt: skip
ROUTING = {"table1": "routing", "confirm": "routing_confirm"}  # the routing group's run beside each Table I run
COLUMNS = (
    ("outcome_return", "outcome return", "{:.1f}", 1.0),
    ("on_time_rate", "on time", "{:.3f}", 1.0),
    ("rejected", "rejected", "{:.1f}", 1.0),
    ("undelivered", "undelivered", "{:.1f}", 1.0),
    ("mean_click_to_door_s", "click-to-door [min]", "{:.1f}", 1 / 60),
    ("utilisation", "utilisation", "{:.2f}", 1.0),
    ("eta_mae_s", "leg ETA MAE [s]", "{:.0f}", 1.0),
)


def _p(value: float) -> str:
    if not math.isfinite(value):
        return "—"
    return f"{value:.0e}" if value < 1e-3 else f"{value:.3f}".rstrip("0").rstrip(".")


def _load(raw: Path, scale: str, run: str = "table1") -> tuple[pd.DataFrame, pd.DataFrame] | None:
    folder = raw / f"{run}_{scale}"
    if not (folder / "summary.csv").is_file() or not (folder / "stats.csv").is_file():
        return None
    summary = pd.read_csv(folder / "summary.csv")  # the final group, and the admission group's pareto-admit
    summary = summary[summary.experiment.isin(["final", "admission"])].drop_duplicates(["setting", "method"])
    stats = pd.read_csv(folder / "stats.csv")
    routing = raw / f"{ROUTING.get(run, run)}_{scale}"
    if (routing / "summary.csv").is_file() and (routing / "stats.csv").is_file():  # OR-Tools, on the same days
        extra, extra_stats = pd.read_csv(routing / "summary.csv"), pd.read_csv(routing / "stats.csv")
        extra = extra[extra.method == "ortools"]
        summary = pd.concat([summary, extra], ignore_index=True).drop_duplicates(["setting", "method"])
        stats = pd.concat([stats, extra_stats[extra_stats.method == "ortools"]], ignore_index=True)
    return summary, stats


def _holm_vs_pareto(stats: pd.DataFrame, setting: str, method: str, metric: str = "outcome_return") -> float:
    at = stats[(stats.setting == setting) & (stats.metric == metric)]
    rows = at[((at.method == method) & (at.baseline == "pareto")) | ((at.method == "pareto") & (at.baseline == method))]
    return float(rows.wilcoxon_p_holm.iloc[0]) if len(rows) else math.nan  # either way round: the test is symmetric


def _missing(scale: str) -> str:
    return (f"*{scale}: no `docs/results/raw/table1_{scale}/` yet — `SCALES={scale} scripts/reproduce.sh` makes "
            "it (see `docs/results/raw/README.md`).*")  # fmt: skip


def table(summary: pd.DataFrame, stats: pd.DataFrame, setting: str, days: str = "seeds 0–9") -> list[str]:
    """One fleet's Table I: a row per method, the outcome first, Holm-corrected Wilcoxon p against Pareto."""
    rows = summary[summary.setting == setting].set_index("method")
    n = int(rows.n.max()) if len(rows) else 0
    head = "| method | " + " | ".join(c[1] for c in COLUMNS) + " | Holm p vs Pareto (outcome) |"
    lines = [head, "|---" * (len(COLUMNS) + 2) + "|"]
    for method in (m for m in METHODS if m in rows.index):
        cells = []
        for metric, _, fmt, scale in COLUMNS:
            mean = rows.loc[method].get(f"{metric}_mean", math.nan)
            cells.append("—" if not math.isfinite(float(mean)) else fmt.format(float(mean) * scale))
        p = "" if method == "pareto" else _p(_holm_vs_pareto(stats, setting, method))
        lines.append(f"| {LABELS[method]} | " + " | ".join(cells) + f" | {p} |")
    note = (" OR-Tools' row is the routing group's run of the same days (`routing_*`), its p Holm-corrected over"
            " that run's comparisons." if "ortools" in rows.index else "")  # fmt: skip
    return [*lines, "", f"Means over {n} days ({days}).{note}"]


def results_md(raw: Path) -> str:
    out = [
        "# Results",
        "",
        "Generated by `scripts/results_tables.py` from the raw files in `docs/results/raw/` (do not edit by hand;",
        "the commands that made them are in `docs/results/raw/README.md`). The outcome return is the primary",
        'yardstick (`docs/design.md`, "The yardstick"); p values are paired Wilcoxon signed-rank tests over',
        "the days, Holm-corrected over each run's comparisons. Earlier results, made before the correctness",
        "fixes of issue 34, are studies in `docs/studies/`.",
        "",
    ]
    for scale in SCALES:
        out += [f"## Table I at {scale}", ""]
        loaded = _load(raw, scale)
        if loaded is None:
            out += [_missing(scale), ""]
            continue
        for setting, fleet in FLEETS:
            if (loaded[0].setting == setting).any():
                out += [f"### {fleet} fleet", "", *table(*loaded, setting), ""]
        figure = raw.parent / f"table1_{scale}.png"  # the run's plots/final.png, copied by reproduce.sh
        if figure.is_file():
            out += [f"![Table I at {scale}: each method's mean ± std over the days, both fleets]"
                    f"(results/{figure.name})", ""]  # fmt: skip
        confirm = _load(raw, scale, "confirm")
        if confirm is not None:
            out += [f"### Confirmation at {scale}: days 10–29", "",
                    "The same groups on the confirmation days, never used before for anything (each headline",
                    "claim is checked here once); no hindsight reference.", ""]  # fmt: skip
            for setting, fleet in FLEETS:
                if (confirm[0].setting == setting).any():
                    out += [f"#### {fleet} fleet", "", *table(*confirm, setting, "seeds 10–29"), ""]
    return "\n".join(out).rstrip() + "\n"


def headline(raw: Path) -> str:
    """The README's block: per scale and fleet, each heuristic's outcome return and on-time rate."""
    methods = ("greedy", "pareto", "ablation", "reopt", "ortools", "ueta", "hindsight")
    lines = ["| scale | fleet | " + " | ".join(LABELS[m] for m in methods) + " |", "|---" * (len(methods) + 2) + "|"]
    notes = []
    runs = [(scale, run) for scale in SCALES for run in ("table1", "confirm")]
    for scale, run in runs:
        loaded = _load(raw, scale, run)
        if loaded is None:
            if run == "table1":
                notes.append(_missing(scale))
            continue
        summary = loaded[0].set_index(["setting", "method"])
        label = scale if run == "table1" else f"{scale}, days 10–29"
        for setting, fleet in FLEETS:
            cells = []
            for m in methods:
                if (setting, m) in summary.index:
                    row = summary.loc[(setting, m)]
                    cells.append(f"{row.outcome_return_mean:.1f} ({row.on_time_rate_mean:.2f})")
                else:
                    cells.append("—")
            if any(c != "—" for c in cells):
                lines.append(f"| {label} | {fleet} | " + " | ".join(cells) + " |")
    if len(lines) == 2:  # no scale has its raw files yet
        return "\n".join(notes) + "\n"
    text = ["Outcome return (on-time rate), mean over days 0–9, and over the confirmation days 10–29 where a row",
            "says so ([docs/results.md](docs/results.md) has every method, the KPIs behind it and the paired tests):",
            "", *lines]  # fmt: skip
    return "\n".join([*text, "", *notes]).rstrip() + "\n"


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--raw", type=Path, default=Path("docs/results/raw"))
    parser.add_argument("--readme", type=Path, default=Path("README.md"))
    parser.add_argument("--results", type=Path, default=Path("docs/results.md"))
    parser.add_argument("--check", action="store_true", help="write nothing; fail if a file is out of date")
    args = parser.parse_args()
    readme = args.readme.read_text(encoding="utf-8")
    if BEGIN not in readme or END not in readme:
        print(f"{args.readme}: expected the markers {BEGIN} and {END}", file=sys.stderr)
        return 2
    before, rest = readme.split(BEGIN, 1)
    after = rest.split(END, 1)[1]
    new_readme = f"{before}{BEGIN}\n{headline(args.raw)}{END}{after}"
    new_results = results_md(args.raw)
    if args.check:
        stale = [str(p) for p, new in ((args.readme, new_readme), (args.results, new_results))
                 if not p.is_file() or p.read_text(encoding="utf-8") != new]  # fmt: skip
        if stale:
            print(f"out of date: {', '.join(stale)}; run scripts/results_tables.py", file=sys.stderr)
            return 1
        return 0
    args.readme.write_text(new_readme, encoding="utf-8")
    args.results.write_text(new_results, encoding="utf-8")
    print(f"wrote {args.results} and the results block of {args.readme}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
