"""The learning curve (``learning_curve.csv`` and its plot): UETA's validation level at every evaluation.

One row per evaluation (the clone's at 0 steps, then every ``eval_every`` steps, the last
policy's last), each of a checkpoint; beside each, Pareto's level on the same validation
days. A resumed run cuts the curve back to its checkpoint's row and goes on from there, clock
included: its rows are the uninterrupted run's, but for the wall time.
"""

from __future__ import annotations

import csv
import io
from pathlib import Path

CURVE = "learning_curve.csv"
COLUMNS = ["timesteps", "wall_s", "outcome_return", "on_time_rate", "pareto_outcome_return", "pareto_on_time_rate"]


def append_curve(path: Path, timesteps: int, wall_s: float, level: dict[str, float], pareto: dict[str, float]) -> None:
    """One evaluation of the learning curve: UETA's validation level and Pareto's on the same days."""
    new = not path.exists()
    with path.open("a", newline="") as fh:
        writer = csv.writer(fh)
        if new:
            writer.writerow(COLUMNS)
        writer.writerow([timesteps, round(wall_s, 1), level["outcome_return"], level["on_time_rate"],
                         pareto["outcome_return"], pareto["on_time_rate"]])  # fmt: skip


def last_level(path: Path) -> dict[str, float]:
    """The level of the curve's last point (the last policy's)."""
    with path.open(newline="") as fh:
        last = list(csv.DictReader(fh))[-1]
    return {"outcome_return": float(last["outcome_return"]), "on_time_rate": float(last["on_time_rate"])}


def cut_curve_at(path: Path, timesteps: int) -> float:
    """Cut the learning curve back to the evaluation of the checkpoint at ``timesteps`` (atomically) and
    return the wall time recorded there (0 without a curve).

    What follows that evaluation, a finished run's last policy too (which may share its step count),
    belongs to a path a resumed run does not take again. A run killed between saving a checkpoint and
    writing its point has no such row: the curve then ends at its last point before."""
    from ueta_sumo.fileio import write_text_atomic

    if not path.exists():
        return 0.0
    with path.open(newline="") as fh:
        rows = list(csv.reader(fh))
    kept = [rows[0]]
    for row in filter(None, rows[1:]):  # (a blank line is no point)
        if int(row[0]) > timesteps:
            break
        kept.append(row)
        if int(row[0]) == timesteps:
            break
    if len(kept) < len(rows):
        text = io.StringIO()
        csv.writer(text).writerows(kept)
        write_text_atomic(path, text.getvalue())
    return float(kept[-1][rows[0].index("wall_s")]) if len(kept) > 1 else 0.0


def plot_curve(csv_path: Path, png: Path, levels: dict[str, float] | None = None) -> None:
    """The learning curve: UETA's validation outcome return against Pareto's level (and other ``levels``)."""
    if not csv_path.exists():
        return
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import pandas as pd

    from ueta_sumo.fileio import atomic_path

    curve = pd.read_csv(csv_path)
    fig, ax = plt.subplots(figsize=(6, 3.6))
    ax.plot(curve.timesteps, curve.outcome_return, marker="o", label="UETA (greedy action)")
    ax.axhline(float(curve.pareto_outcome_return.iloc[0]), color="k", ls="--", label="Pareto")
    for name, level in (levels or {}).items():
        ax.axhline(level, ls=":", label=name)
    ax.xaxis.set_major_formatter(lambda x, _: f"{x / 1000:.0f}k")
    ax.set_xlabel("PPO timesteps (after cloning)")
    ax.set_ylabel("outcome return, validation days")
    ax.legend(fontsize=8)
    fig.tight_layout()
    with atomic_path(png) as tmp:
        fig.savefig(tmp, dpi=110)
    plt.close(fig)
