"""Write docs/results/mdrp.md (and its figure) from a committed ``ueta mdrp`` results.csv.

    .venv/bin/python scripts/mdrp_table.py [--results docs/results/raw/mdrp/results.csv] [--out docs/results]

Means are over instances of each instance's figure (as Reyes et al. report theirs); the methods are
compared paired by instance (Wilcoxon signed-rank, Holm-corrected over the comparisons of a metric).
The published figures are those of Reyes et al. (2018), default rolling-horizon algorithm, over the
240 instances, and, for the 16 seed-0 o50/r50 instances, the clairvoyant solutions they compare with.
"""

from __future__ import annotations

import argparse
import itertools
import re
from pathlib import Path

import numpy as np
import pandas as pd
from scipy import stats

from ueta_sumo.experiments.report import holm

PUBLISHED = {  # Reyes et al. 2018, mean over the 240 instances, default rolling-horizon algorithm
    "undelivered_share": 0.0025,
    "click_to_door_mean_min": 32.74,
    "click_to_door_p90_min": 49.3,
    "overage_mean_min": 2.77,
    "ready_to_pickup_mean_min": 1.93,
    "cost_per_order": 11.42,
    "orders_per_bundle": 1.09,
}
CLAIRVOYANT_SEED0 = 30.67  # the 16 seed-0 o50/r50 instances: exact clairvoyant solutions (bundles <= 2)
REYES_SEED0 = 31.88  # the rolling-horizon algorithm on the same 16
COLUMNS = (
    ("undelivered_share", "undelivered", "{:.2%}"),
    ("click_to_door_mean_min", "click-to-door [min]", "{:.2f}"),
    ("click_to_door_p90_min", "p90", "{:.1f}"),
    ("overage_mean_min", "past 40 [min]", "{:.2f}"),
    ("ready_to_pickup_mean_min", "ready-to-pickup [min]", "{:.2f}"),
    ("cost_per_order", "cost per order [$]", "{:.2f}"),
    ("orders_per_bundle", "orders / bundle", "{:.3f}"),
    ("within_40_share", "within 40", "{:.3f}"),
    ("over_90_count", "past 90 (orders)", "{:.0f}"),
    ("wall_s", "wall [s]", "{:.1f}"),
)
NAME = re.compile(r"^(?P<seed>\d+)(?P<size>o100|o50|r50)t(?P<speed>75|100)s(?P<sched>[12])p(?P<prep>100|125)$")
FAMILIES = (("size", ("o100", "o50", "r50")), ("sched", ("1", "2")), ("speed", ("75", "100")), ("prep", ("100", "125")))
LABEL = {"size": "", "sched": "s", "speed": "t", "prep": "p"}


def _table(frame: pd.DataFrame, methods: list[str], published: bool) -> list[str]:
    head = "| method | instances | " + " | ".join(label for _, label, _ in COLUMNS) + " |"
    lines = [head, "|" + "---|" * (len(COLUMNS) + 2)]
    for m in methods:
        at = frame[frame.method == m]
        cells = [fmt.format(at[c].sum() if c == "over_90_count" else at[c].mean()) for c, _, fmt in COLUMNS]
        lines.append(f"| {m} | {len(at)} | " + " | ".join(cells) + " |")
    if published:
        cells = [fmt.format(PUBLISHED[c]) if c in PUBLISHED else "—" for c, _, fmt in COLUMNS]
        lines.append("| Reyes et al. 2018 (published) | 240 | " + " | ".join(cells) + " |")
    return lines


def _paired(frame: pd.DataFrame, methods: list[str], metric: str) -> list[str]:
    wide = frame.pivot(index="instance", columns="method", values=metric)[methods].dropna()
    rows = []
    for a, b in itertools.combinations(methods, 2):
        d = (wide[a] - wide[b]).to_numpy()
        p = stats.wilcoxon(d).pvalue if np.any(d != 0) else 1.0
        rows.append((a, b, float(d.mean()), float(np.median(d)), float(p)))
    adjusted = holm(np.array([r[4] for r in rows]))
    lines = [f"| {metric}: A − B | mean | median | Holm p (Wilcoxon, n = {len(wide)}) |", "|---|---|---|---|"]
    for (a, b, mean, median, _), p in zip(rows, adjusted, strict=True):
        p_text = f"{p:.1e}" if p < 1e-3 else f"{p:.3f}"
        lines.append(f"| {a} − {b} | {mean:+.2f} | {median:+.2f} | {p_text} |")
    return lines


def _figure(frame: pd.DataFrame, methods: list[str], path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    groups = [(f"{LABEL[k]}{v}", frame[frame[k] == v]) for k, values in FAMILIES for v in values]
    fig, ax = plt.subplots(figsize=(9, 3.6))
    width = 0.8 / len(methods)
    for i, m in enumerate(methods):
        means = [g[g.method == m].click_to_door_mean_min.mean() for _, g in groups]
        ax.bar(np.arange(len(groups)) + (i - (len(methods) - 1) / 2) * width, means, width, label=m)
    ax.axhline(PUBLISHED["click_to_door_mean_min"], color="k", ls="--", lw=1, label="Reyes et al. (all 240)")
    ax.set_xticks(np.arange(len(groups)), [name for name, _ in groups])
    ax.set_ylabel("mean click-to-door [min]")
    ax.set_title("MDRP instances by family")
    ax.legend(ncol=len(methods) + 1, fontsize=8, loc="upper center", bbox_to_anchor=(0.5, -0.12))
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def build(results: Path, out: Path) -> str:
    frame = pd.read_csv(results)
    parts = frame.instance.str.extract(NAME)
    if parts.isna().any().any():
        bad = frame.instance[parts.isna().any(axis=1)].iloc[0]
        raise SystemExit(f"{results}: field 'instance': {bad!r} is not an MDRP instance name like 0o100t75s1p100")
    frame = pd.concat([frame, parts], axis=1)
    methods = [m for m in ("greedy", "pareto", "reopt", "ortools", "hindsight", "ueta") if m in set(frame.method)]
    n = frame.instance.nunique()
    # a slower method may have run on some instances only (the 26): the tables over all instances and
    # by family are of the methods that ran on every one; the others join where they ran
    full = [m for m in methods if frame[frame.method == m].instance.nunique() == n]
    some = [m for m in methods if m not in full]
    subset = frame[frame.instance.isin(frame[frame.method.isin(some)].instance)]
    lines = [
        "# Results on Grubhub's MDRP instances",
        "",
        f"Made by `scripts/mdrp_table.py` from `{results}` (`ueta mdrp` on {n} instances of a clone of",
        "`grubhub/mdrplib`, every solution FEASIBLE under its official evaluator, whose figures ours match",
        "to its two decimals). Means over instances; the cost is the couriers' pay ($10 an order, at least",
        "$15 an hour) per delivered order. 'past 90' counts orders delivered after the 90-minute maximum.",
        "The published row is Reyes et al. (2018), default rolling-horizon algorithm, mean over the 240.",
        "",
        "## All instances",
        "",
        *_table(frame, full, published=True),
        "",
        "Paired by instance:",
        "",
        *_paired(frame, full, "click_to_door_mean_min"),
        "",
        "## The 16 seed-0 o50/r50 instances",
        "",
    ]
    seed0 = frame[(frame.seed == "0") & frame["size"].isin(["o50", "r50"])]
    lines += _table(seed0, methods, published=False)
    lines += ["", f"Published on these 16: Reyes et al. {REYES_SEED0}, clairvoyant (exact, bundles ≤ 2) "
              f"{CLAIRVOYANT_SEED0} min click-to-door.", "", "## By family", ""]  # fmt: skip
    for key, values in FAMILIES:
        for v in values:
            lines += [f"### {LABEL[key]}{v}", "", *_table(frame[frame[key] == v], full, published=False), ""]
    lines += ["## The 10 seed instances (o100, s1, t100, p100)", ""]
    base = frame[(frame["size"] == "o100") & (frame.sched == "1") & (frame.speed == "100") & (frame.prep == "100")]
    lines += _table(base, methods, published=False)
    if some:
        lines += ["", f"## Where {', '.join(some)} ran ({subset.instance.nunique()} instances)", "",
                  *_table(subset, methods, published=False), "", "Paired by instance:", "",
                  *_paired(subset, methods, "click_to_door_mean_min")]  # fmt: skip
    _figure(frame, full, out / "mdrp_families.png")
    lines += ["", "![click-to-door by family](mdrp_families.png)", ""]
    text = "\n".join(lines)
    (out / "mdrp.md").write_text(text)
    return text


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--results", type=Path, default=Path("docs/results/raw/mdrp/results.csv"))
    parser.add_argument("--out", type=Path, default=Path("docs/results"))
    args = parser.parse_args()
    text = build(args.results, args.out)
    print(text.split("## The 16")[0])


if __name__ == "__main__":
    main()
