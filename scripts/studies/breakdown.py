"""Where one method gains or loses against another: the outcome yardstick order by order, by hour and by load.

    python scripts/breakdown.py --scale main --seeds 0-9 --methods ueta,pareto \
        --rl-model runs/ueta_main_v2 --out runs/breakdown_main

Both methods replay the same days (the evaluation's worlds, fleets and common random
numbers). Every order's outcome term (its delivery, refund, lateness and click-to-door
terms, or the rejection or undelivered penalty) is attributed to it, so an episode's
orders sum to its outcome return (checked). Orders are then grouped

* by **placement time**, in 15-minute slots of the day, and
* by **load**: orders placed in the 15 minutes before the order, per working rider
  (the same for every method, so the groups pair), in terciles over all days of a fleet,

and for each group the paired difference (first method − second) of the day's summed
outcome and on-time count is averaged over days with a 95% t interval. Both groupings pool
the days, so a loss confined to some days hides in them; ``by_day.csv`` (and the plot's last
row) gives each day's difference against its load, the day's orders. Writes ``orders.csv``
(one row per order, method and episode), ``by_slot.csv``, ``by_load.csv``, ``by_day.csv``
and ``breakdown.png``. ``--from-orders`` groups and plots an ``orders.csv`` written before,
without playing the episodes again.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
import pandas as pd
from scipy import stats
from tqdm import tqdm

from ueta_sumo.dispatch.outcome import OutcomeConfig
from ueta_sumo.env.dispatch_env import EnvConfig
from ueta_sumo.experiments.runner import (
    build_world,
    play_episode,
    setting_config,
    setting_world,
)
from ueta_sumo.experiments.spec import FINAL, TIGHT
from ueta_sumo.fileio import atomic_path, write_csv_atomic
from ueta_sumo.pipeline import day_folder, parse_seeds
from ueta_sumo.seeds import PLANNING_DAYS, TRAINING_SEED_BASE
from ueta_sumo.sim.simulator import OrderStatus

SLOT_S = 900.0
LOAD_TERCILES = ("low", "mid", "high")
SETTINGS = {"final": FINAL, "tight": TIGHT}
FLEET_NAMES = {"final": "normal"}  # the final setting runs the normal fleet


def order_rows(env, world, outcome: OutcomeConfig) -> pd.DataFrame:  # type: ignore[no-untyped-def]
    """One row per order of a finished episode: its placement, its outcome term, and whether it was on time."""
    placed = np.array([o.t_placed_s for o in world.orders])
    rows = []
    for k, (order, record) in enumerate(zip(world.orders, env.sim.records, strict=True)):
        if record.status == OrderStatus.DELIVERED:
            value = outcome.delivered(record.t_delivered_s - order.t_placed_s, record.t_delivered_s - order.deadline_s)
            on_time = record.t_delivered_s <= order.deadline_s
        else:
            value = -(outcome.rejection if record.status == OrderStatus.REJECTED else outcome.undelivered)
            on_time = False
        recent = int(np.sum((placed > order.t_placed_s - SLOT_S) & (placed <= order.t_placed_s)))
        rejected = record.status == OrderStatus.REJECTED
        rows.append({"order": k, "t_placed_s": order.t_placed_s, "load": recent / len(world.riders),
                     "outcome": value, "on_time": on_time, "rejected": rejected})  # fmt: skip
    return pd.DataFrame(rows)


def paired_by(orders: pd.DataFrame, group: str, first: str, second: str) -> pd.DataFrame:
    """Per setting and group: mean over days of (first − second) summed outcome and on-time count, 95% t CI."""
    per_day = orders.groupby(["setting", group, "seed", "method"], observed=True)[["outcome", "on_time"]].sum()
    wide = per_day.unstack("method")
    rows = []
    for (setting, value), g in wide.groupby(level=["setting", group], observed=True):
        row: dict[str, object] = {"setting": setting, group: value, "days": len(g)}
        for metric in ("outcome", "on_time"):
            d = (g[(metric, first)] - g[(metric, second)]).to_numpy(dtype=float)
            half = stats.t.ppf(0.975, len(d) - 1) * d.std(ddof=1) / np.sqrt(len(d)) if len(d) > 1 else np.nan
            row[f"{metric}_{second}"] = g[(metric, second)].mean()
            row[f"{metric}_diff"], row[f"{metric}_ci95"] = d.mean(), half
        rows.append(row)
    return pd.DataFrame(rows)


def by_day(orders: pd.DataFrame, first: str, second: str) -> pd.DataFrame:
    """Per setting and day: its orders, each method's outcome and on-time count, and their differences."""
    per_day = orders.groupby(["setting", "seed", "method"], observed=True).agg(
        orders=("order", "size"), outcome=("outcome", "sum"), on_time=("on_time", "sum"))  # fmt: skip
    wide = per_day.unstack("method")
    table = pd.DataFrame({"orders": wide[("orders", second)]})
    for metric in ("outcome", "on_time"):
        for method in (first, second):
            table[f"{metric}_{method}"] = wide[(metric, method)]
        table[f"{metric}_diff"] = wide[(metric, first)] - wide[(metric, second)]
    return table.reset_index().sort_values(["setting", "orders", "seed"], ignore_index=True)


def plot(by_slot: pd.DataFrame, by_load: pd.DataFrame, days: pd.DataFrame, first: str, second: str,
         png: Path) -> None:  # fmt: skip
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    settings = list(dict.fromkeys(by_slot.setting))
    fig, axes = plt.subplots(3, len(settings), figsize=(5 * len(settings), 9.6), squeeze=False)
    for col, setting in enumerate(settings):
        for row, (table, group, label) in enumerate(
            ((by_slot, "slot", "placement slot start (min)"), (by_load, "load", "load tercile (orders/rider/15 min)"))
        ):
            t = table[table.setting == setting]
            ax = axes[row, col]
            x = np.arange(len(t))
            ax.bar(x, t.outcome_diff, yerr=t.outcome_ci95, capsize=3, color="tab:blue")
            ax.axhline(0.0, color="k", lw=0.8)
            ax.set_xticks(x, [str(v) for v in t[group]], fontsize=7, rotation=30)
            ax.set_xlabel(label)
            ax.set_ylabel(f"outcome, {first} − {second}")
            ax.set_title(f"{FLEET_NAMES.get(setting, setting)} fleet", fontsize=9)
        d, ax = days[days.setting == setting], axes[2, col]
        ax.scatter(d.orders, d.outcome_diff, color="tab:blue")
        for _, day in d.iterrows():
            ax.annotate(str(int(day.seed)), (day.orders, day.outcome_diff), fontsize=7, xytext=(3, 3),
                        textcoords="offset points")  # fmt: skip
        ax.axhline(0.0, color="k", lw=0.8)
        ax.set_xlabel("the day's orders (each point a day, labelled by its seed)")
        ax.set_ylabel(f"outcome, {first} − {second}")
    fig.tight_layout()
    with atomic_path(png) as tmp:
        fig.savefig(tmp, dpi=110)
    plt.close(fig)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--scale", default="main")
    parser.add_argument("--seeds", default="0-9")
    parser.add_argument("--settings", default="final,tight")
    parser.add_argument("--methods", default="ueta,pareto", help="two methods: first − second")
    parser.add_argument("--rl-model", type=Path, default=None)
    parser.add_argument("--days", type=Path, default=Path("runs/days"))
    parser.add_argument("--out", type=Path, required=True)
    parser.add_argument(
        "--from-orders",
        action="store_true",
        help="group and plot <out>/orders.csv, not replayed "
        "(the episodes it holds decide the days, settings and model)",
    )
    args = parser.parse_args()
    first, second = args.methods.split(",")
    if args.from_orders:
        if not (args.out / "orders.csv").is_file():
            parser.error(f"--from-orders: {args.out / 'orders.csv'} is missing (written by a run without it)")
        orders = pd.read_csv(args.out / "orders.csv")
        orders["load"] = pd.Categorical(orders["load"], LOAD_TERCILES, ordered=True)  # read back as text
        missing = {first, second} - set(orders.method)
        if missing:
            parser.error(f"{args.out / 'orders.csv'}: field 'method': no rows of {', '.join(sorted(missing))}")
    else:
        orders = play_orders(args, first, second)
    write_tables(orders, args.out, first, second)


def play_orders(args: argparse.Namespace, first: str, second: str) -> pd.DataFrame:
    """Both methods' episodes on every day and setting asked: their orders, with slot and load, written."""
    folder = args.days / args.scale
    training = tuple(day_folder(folder, TRAINING_SEED_BASE + k) for k in range(PLANNING_DAYS))
    outcome = OutcomeConfig()
    frames = []
    jobs = [(s, seed, m) for s in args.settings.split(",") for seed in parse_seeds(args.seeds) for m in (first, second)]
    for setting_name, seed, method in tqdm(jobs, desc="episodes", unit="ep"):
        setting = SETTINGS[setting_name]
        world = setting_world(build_world(day_folder(folder, seed), training), setting)
        env, kpis = play_episode(world, setting_config(EnvConfig(), setting, world), method, seed, args.rl_model)
        orders = order_rows(env, world, outcome)
        assert abs(orders.outcome.sum() - kpis["outcome_return"]) < 1e-6 * max(1.0, abs(kpis["outcome_return"]))
        frames.append(orders.assign(setting=setting_name, seed=seed, method=method))
    orders = pd.concat(frames, ignore_index=True)
    orders["slot"] = (orders.t_placed_s // SLOT_S * SLOT_S / 60).astype(int)  # the slot's first minute
    # terciles within each fleet: a tight fleet's riders are busier, and its groups should split its own orders
    orders["load"] = orders.groupby("setting").load.transform(lambda x: pd.qcut(x, 3, labels=list(LOAD_TERCILES)))
    args.out.mkdir(parents=True, exist_ok=True)
    write_csv_atomic(args.out / "orders.csv", orders)
    return orders


def write_tables(orders: pd.DataFrame, out: Path, first: str, second: str) -> None:
    by_slot = paired_by(orders, "slot", first, second)
    by_load = paired_by(orders, "load", first, second)
    days = by_day(orders, first, second)
    write_csv_atomic(out / "by_slot.csv", by_slot)
    write_csv_atomic(out / "by_load.csv", by_load)
    write_csv_atomic(out / "by_day.csv", days)
    plot(by_slot, by_load, days, first, second, out / "breakdown.png")
    with pd.option_context("display.width", 200, "display.max_columns", 20):
        print(by_slot.round(3).to_string(index=False))
        print(by_load.round(3).to_string(index=False))
        print(days.round(3).to_string(index=False))
    print(f"results in {out}: orders.csv, by_slot.csv, by_load.csv, by_day.csv, breakdown.png")


if __name__ == "__main__":
    main()
