"""``ueta calibrate``: does a scale's world look like delivery? Its days measured against real operations.

For each calibration day (seeds 4000…, never evaluated or trained on) the command makes the day, runs
Pareto on it (the one method run while calibrating; the normal fleet and the tight one) and measures
what the bands of DESIGN.md ("Scales: a world that looks like delivery") are about: traffic
(congestion at the peak, teleports), geography and time (trip length, preparation, service), load
(orders per rider-hour, a lower bound of the riders' busy time) and outcome (on time, refusals).
``calibration.csv`` has one row a day; ``calibration.md`` each band, the measured figure, in or out.

The bands are the anchors' (TomTom's congestion index, Grubhub's MDRP instances), not a method's
results: a world is tuned against them on these days, then frozen, before any method is compared.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd
from scipy import stats

from ueta_sumo.config import ScaleConfig
from ueta_sumo.env.dispatch_env import EnvConfig
from ueta_sumo.experiments.runner import play_episode
from ueta_sumo.experiments.spec import TIGHT
from ueta_sumo.fileio import write_csv_atomic, write_text_atomic
from ueta_sumo.pipeline import day_folder, make_days
from ueta_sumo.report.congestion import congestion_figures
from ueta_sumo.roadnet import load_network
from ueta_sumo.scenario.conditions import read_conditions
from ueta_sumo.scenario.manifest import load_scenario
from ueta_sumo.seeds import PLANNING_DAYS, TRAINING_SEED_BASE
from ueta_sumo.sim.world import World, load_world, with_fleet
from ueta_sumo.sumo.run import EDGES_FILE, DaySummary
from ueta_sumo.traffic.paths import EdgeGraph, SlotPaths

HOUR_S = 3600.0


@dataclass(frozen=True)
class Band:
    """One figure of the calibration and the range it should lie in (``lo``/``hi``: None is open)."""

    figure: str  # how the days are reduced to one number, said in words
    column: str
    reduce: Callable[[pd.DataFrame], float]
    lo: float | None
    hi: float | None
    anchor: str

    def measured(self, days: pd.DataFrame) -> float:
        return float(self.reduce(days))

    def holds(self, value: float) -> bool:
        return math.isfinite(value) and (self.lo is None or value >= self.lo) and (self.hi is None or value <= self.hi)

    def wanted(self) -> str:
        if self.lo is not None and self.hi is not None:
            return f"{self.lo:g}–{self.hi:g}"
        return f"≥ {self.lo:g}" if self.lo is not None else f"≤ {self.hi:g}"


def _ordinary(days: pd.DataFrame) -> pd.DataFrame:
    return days[~days.bad_day]


def _bad(days: pd.DataFrame) -> pd.DataFrame:
    return days[days.bad_day]


def _mean_or_nan(values: pd.Series) -> float:
    return float(values.mean()) if len(values) else math.nan


BANDS = (
    Band("mean over ordinary days", "peak_median_ratio", lambda d: _mean_or_nan(_ordinary(d).peak_median_ratio),
         1.4, 2.0, "TomTom: the most congested cities average +71% over free flow"),
    Band("worst day", "peak_median_ratio", lambda d: d.peak_median_ratio.max(), None, 2.5, "no gridlock"),
    Band("worst day", "peak_p90_ratio", lambda d: d.peak_p90_ratio.max(), None, 5.0, "no gridlock"),
    Band("worst day", "teleport_share", lambda d: d.teleport_share.max(), None, 0.005, "SUMO runs without jams"),
    Band("median over days", "median_pickup_dropoff_m", lambda d: d.median_pickup_dropoff_m.median(), 1500.0,
         None, "Grubhub MDRP: ~2.3 km"),
    Band("median over days", "median_prep_s", lambda d: d.median_prep_s.median(), 300.0, 1200.0,
         "MDRP: ~17 min"),
    Band("per stop", "service_s", lambda d: d.service_s.median(), 120.0, 240.0, "MDRP: 4 + 4 min per order"),
    Band("mean over days", "orders_per_rider_hour", lambda d: d.orders_per_rider_hour.mean(), 1.5, 4.0,
         "MDRP: 1.2–2.4 per courier-hour"),
    Band("mean over days", "workload_bound", lambda d: d.workload_bound.mean(), None, 0.7,
         "a fleet that can carry the orders"),
    Band("mean over ordinary days", "pareto_on_time", lambda d: _mean_or_nan(_ordinary(d).pareto_on_time),
         0.90, 0.95, "room above for better methods"),
    Band("mean over bad days (rain, incidents and a surge)", "pareto_on_time",
         lambda d: _mean_or_nan(_bad(d).pareto_on_time), 0.75, 0.85, "a bad day is worse, not hopeless"),
    Band("worst day", "pareto_on_time", lambda d: d.pareto_on_time.min(), 0.70, None, "no hopeless day"),
    Band("mean over days", "pareto_rejected_share", lambda d: d.pareto_rejected_share.mean(), None, 0.03,
         "refusals are rare: they must not decide the ranking"),
    Band("mean over days", "pareto_tight_on_time", lambda d: d.pareto_tight_on_time.mean(), 0.65, 0.80,
         "the stress setting (2/3 of the riders)"),
    Band("over days", "abs_spearman_orders_on_time", lambda d: _abs_spearman(d.orders, d.pareto_on_time),
         None, 0.5, "a day's load does not decide its outcome"),
    Band("over days", "spearman_orders_riders", lambda d: _spearman(d.orders, d.riders), 0.5, None,
         "shifts planned to the day's forecast"),
)  # fmt: skip


def _spearman(a: pd.Series, b: pd.Series) -> float:
    if len(a) < 3 or a.nunique() < 2 or b.nunique() < 2:
        return math.nan
    return float(stats.spearmanr(a, b).statistic)


def _abs_spearman(a: pd.Series, b: pd.Series) -> float:
    return abs(_spearman(a, b))


def _rider_hours(world: World) -> float:
    return sum(r.shift_end_s - r.shift_start_s for r in world.riders) / HOUR_S


def _workload_bound(world: World) -> float:
    """Loaded driving at the day's own travel times (each order's pickup to its drop-off, leaving at its
    ready time) plus two stops of service, over the riders' hours: a lower bound of the share of their
    time the orders take, since empty drives to the pickups are left out."""
    paths = SlotPaths.build(EdgeGraph.from_network(world.network), world.truth)
    pick = np.array([o.pickup for o in world.orders], dtype=np.int64)
    drop = np.array([o.dropoff for o in world.orders], dtype=np.int64)
    ready = np.array([o.t_ready_s for o in world.orders])
    loaded, _ = paths.eta(pick, drop, ready)
    return float((loaded.sum() + 2 * world.service_s * len(world.orders)) / (_rider_hours(world) * HOUR_S))


def _straight_line_m(world: World) -> np.ndarray:
    """Each order's restaurant → customer distance, between the midpoints of the two edges."""
    net = world.network
    mid = (net.node_xy[net.from_node] + net.node_xy[net.to_node]) / 2
    pick = np.array([o.pickup for o in world.orders], dtype=np.int64)
    drop = np.array([o.dropoff for o in world.orders], dtype=np.int64)
    return np.asarray(np.linalg.norm(mid[pick] - mid[drop], axis=1))


def day_row(
    summary: DaySummary, folder: Path, planning: Sequence[Path], config: ScaleConfig, seed: int
) -> dict[str, object]:
    """One calibration day's figures (see the module docstring)."""
    scenario = load_scenario(folder)
    network = load_network(scenario.network_path)
    conditions = read_conditions(folder, network, config.horizon_s)
    figures = congestion_figures(pd.read_parquet(scenario.traces_dir / EDGES_FILE), network,
                                 config.profile.peak_center_s)  # fmt: skip
    world = load_world(folder, list(planning))
    base = EnvConfig()
    _, normal = play_episode(world, base, "pareto", seed)
    _, tight = play_episode(with_fleet(world, TIGHT.fleet_fraction), base, "pareto", seed)
    orders = len(world.orders)
    return {
        "seed": seed,
        "conditions": conditions.label,
        "bad_day": bool(conditions.rain and conditions.incidents and conditions.surges),
        "orders": orders,
        "riders": len(world.riders),
        "fleet_forecast": scenario.fleet_forecast,
        "orders_factor": conditions.orders_factor,
        "orders_per_rider_hour": orders / _rider_hours(world),
        "workload_bound": _workload_bound(world),
        "peak_median_ratio": figures.peak_median,
        "peak_p90_ratio": figures.peak_p90,
        "teleport_share": summary.teleports / max(1, summary.vehicles_inserted),
        "median_pickup_dropoff_m": float(np.median(_straight_line_m(world))),
        "median_prep_s": float(np.median([o.t_ready_s - o.t_placed_s for o in world.orders])),
        "service_s": world.service_s,
        "pareto_on_time": normal["on_time_rate"],
        "pareto_rejected_share": normal["rejected"] / max(1, orders),
        "pareto_undelivered_share": normal["undelivered"] / max(1, orders),
        "utilisation": normal["utilisation"],
        "pareto_tight_on_time": tight["on_time_rate"],
        "sumo_wall_s": summary.wall_s,
    }


def calibration_markdown(days: pd.DataFrame, config: ScaleConfig) -> str:
    riders = config.riders
    schedule = ("the same fleet every day." if riders.schedule == "fixed" else
                f"round({riders.count} × the day's forecast), forecast error σ {riders.forecast_sigma:g}.")  # fmt: skip
    lines = [
        f"# Calibration of `{config.name}` on days {int(days.seed.min())}–{int(days.seed.max())} ({len(days)} days, "
        f"{int(days.bad_day.sum())} bad)",
        "",
        "Pareto is the only method run (normal fleet; the tight one for its band). A figure of no day (no bad day",
        f"among these) is n/a. Riders are scheduled `{config.riders.schedule}` (`riders.schedule`): {schedule}",
        "",
        "| figure | column | measured | band | in? | anchor |",
        "|---|---|---|---|---|---|",
    ]
    for band in BANDS:
        value = band.measured(days)
        verdict = "n/a" if not math.isfinite(value) else ("in" if band.holds(value) else "**out**")
        lines.append(f"| {band.figure} | `{band.column}` | {value:.3g} | {band.wanted()} | {verdict} | {band.anchor} |")
    lines += ["", f"SUMO wall time per day: mean {days.sumo_wall_s.mean():.1f} s, max {days.sumo_wall_s.max():.1f} s."]
    return "\n".join(lines) + "\n"


def calibrate(config: ScaleConfig, network: Path, seeds: Sequence[int], days_root: Path, out: Path,
              jobs: int = 2, show_progress: bool = True) -> pd.DataFrame:  # fmt: skip
    """Make (or reuse) the days, run Pareto on each, write ``calibration.csv`` and ``calibration.md``."""
    from tqdm import tqdm

    folder = days_root / config.name
    planning_seeds = [TRAINING_SEED_BASE + k for k in range(PLANNING_DAYS)]
    summaries = {s.seed: s for s in make_days(config, network, [*seeds, *planning_seeds], folder, jobs=jobs,
                                              show_progress=show_progress)}  # fmt: skip
    planning = [day_folder(folder, s) for s in planning_seeds]
    bar = tqdm(seeds, desc="calibration days (Pareto)", unit="day", disable=not show_progress)
    rows = [day_row(summaries[seed], day_folder(folder, seed), planning, config, seed) for seed in bar]
    table = pd.DataFrame(rows)
    out.mkdir(parents=True, exist_ok=True)
    write_csv_atomic(out / "calibration.csv", table)
    write_text_atomic(out / "calibration.md", calibration_markdown(table, config))
    return table
