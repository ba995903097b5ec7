"""The riders' effect on traffic, with a control: the same live days with the riders parked.

    python scripts/traffic_control.py --live runs/live_main --scale main --seeds 0-9 \
        --out docs/results/traffic_main.md

Every live episode reports ``traffic_tt_change``: the background's mean edge traversal
time against the day's own run without riders. Part of that figure is not the riders'
driving: once riders are in SUMO, its random draws (insertion, driver imperfection) fall
differently. The control separates the two. It runs each day live with the riders in
SUMO but never dispatched — they stand parked where their shift starts, the orders are
refused as they expire — and reports that run's ``traffic_tt_change``. Each method's
episode minus the control of its day (same fleet) is then the effect of the riders
driving, tested as in the evaluation report (Wilcoxon and paired t, Holm over the rows).
"""

from __future__ import annotations

import argparse
import json
from collections.abc import Sequence
from pathlib import Path

import pandas as pd

from ueta_sumo.env.dispatch_env import EnvConfig
from ueta_sumo.experiments.report import holm, paired_test
from ueta_sumo.experiments.runner import setting_world
from ueta_sumo.experiments.spec import FINAL, TIGHT, Setting
from ueta_sumo.fileio import write_text_atomic
from ueta_sumo.pipeline import day_folder, parse_seeds
from ueta_sumo.seeds import PLANNING_DAYS, TRAINING_SEED_BASE
from ueta_sumo.sim.live import LiveSimulator
from ueta_sumo.sim.realised import RealisedTimes
from ueta_sumo.sim.world import World, load_world


def parked_change(world: World, config: EnvConfig, seed: int) -> float:
    """``traffic_tt_change`` of the day with its riders in SUMO and never sent anywhere."""
    sim = LiveSimulator(world, RealisedTimes(world.truth, 0.0), config.sim, seed, dispatcher="traci",
                        dispatch_period_s=config.dispatch_period_s)  # fmt: skip
    try:
        while not sim.done():
            sim.advance(min(sim.now + config.dispatch_period_s, sim.end_s))
    finally:
        sim.close()
    return sim.traffic_change()


def controls(days: Path, scale: str, seeds: list[int], cache: Path, settings: Sequence[Setting]) -> pd.DataFrame:
    """The parked run of every (fleet, day), kept in ``cache`` (JSON) so that a rerun resumes."""
    done = json.loads(cache.read_text()) if cache.exists() else {}
    folder = days / scale
    training = [day_folder(folder, TRAINING_SEED_BASE + k) for k in range(PLANNING_DAYS)]
    config = EnvConfig(world="sumo")
    for seed in seeds:
        todo = [s for s in settings if f"{s.name}/{seed}" not in done]
        day = load_world(day_folder(folder, seed), training) if todo else None  # one load for both fleets
        for setting in todo:
            key = f"{setting.name}/{seed}"
            assert day is not None
            world = setting_world(day, setting)
            done[key] = parked_change(world, config, seed)
            write_text_atomic(cache, json.dumps(done, indent=2, sort_keys=True) + "\n")
            print(f"{scale} {key}: parked riders {done[key]:+.4f}", flush=True)
    rows = [{"setting": k.split("/")[0], "seed": int(k.split("/")[1]), "parked": v} for k, v in done.items()]
    return pd.DataFrame(rows)


def effect_table(live: pd.DataFrame, parked: pd.DataFrame) -> pd.DataFrame:
    both = live.dropna(subset=["traffic_tt_change"]).merge(parked, on=["setting", "seed"])
    rows = []
    for (setting, method), group in both.groupby(["setting", "method"], sort=False):
        d = (group.traffic_tt_change - group.parked).to_numpy(dtype=float)
        test = paired_test(d)
        rows.append({"setting": setting, "method": method, "days": len(group), "parked": group.parked.mean(),
                     "driving": group.traffic_tt_change.mean(), "effect": test["mean_diff"],
                     "p": test["wilcoxon_p"]})  # fmt: skip
    table = pd.DataFrame(rows)
    table["p_holm"] = holm(table.p.fillna(1.0).to_numpy())
    return table


def markdown(table: pd.DataFrame, scale: str) -> str:
    lines = [
        f"Background mean edge traversal time against the day's run without riders ({scale}; "
        "`scripts/traffic_control.py`).",
        "",
        "| fleet | method | days | riders parked | riders driving | driving − parked (Wilcoxon Holm p) |",
        "|---|---|---|---|---|---|",
    ]
    for r in table.to_dict("records"):
        lines.append(f"| {r['setting']} | {r['method']} | {r['days']} | {100 * r['parked']:+.2f}% | "
                     f"{100 * r['driving']:+.2f}% | {100 * r['effect']:+.2f} points ({r['p_holm']:.2g}) |")  # fmt: skip
    return "\n".join(lines) + "\n"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--live", type=Path, required=True, help="an `ueta evaluate --world sumo` folder")
    parser.add_argument("--scale", default="small")
    parser.add_argument("--seeds", default="0-9")
    parser.add_argument("--days", type=Path, default=Path("runs/days"))
    parser.add_argument("--out", type=Path, help="the markdown table (default: printed)")
    args = parser.parse_args()
    episodes = args.live / "episodes.csv"
    if not episodes.is_file():
        raise SystemExit(f"{episodes}: expected the episodes of a finished `ueta evaluate --world sumo` run")
    live = pd.read_csv(episodes)
    if "traffic_tt_change" not in live.columns:
        raise SystemExit(f"{episodes}: field 'traffic_tt_change': expected a live-world run (--world sumo)")
    live = live[(live.scale == args.scale) & live.setting.isin([FINAL.name, TIGHT.name])]
    live = live.drop_duplicates(["setting", "method", "seed"])
    fleets = [s for s in (FINAL, TIGHT) if s.name in set(live.setting)]  # a run of --settings final: no tight
    parked = controls(args.days, args.scale, parse_seeds(args.seeds), args.live / "traffic_parked.json", fleets)
    text = markdown(effect_table(live, parked), args.scale)
    if args.out:
        write_text_atomic(args.out, text)
    print(text)


if __name__ == "__main__":
    main()
