"""Is there anything to learn where Pareto and pareto-admit differ? One-step deviations, measured.

    python scripts/deviation_probe.py --scale main --seeds 2100-2101 --out runs/deviation_main

On each day and fleet, ``pareto-admit`` plays the day on UETA's spread candidates. At
every contested decision (``rl/gate.py``: Pareto's pick is an insertion the yardstick
prices below a rejection, so pareto-admit takes another or holds the orders back) the
rest of the day is played out on a copy with the same random numbers, taking Pareto's
pick at that one decision and pareto-admit's after (the deviation teacher's labels,
:class:`~ueta_sumo.rl.rollout.DeviationTeacher`). The difference of the two
outcome returns is the value of *accepting* there (a one-step deviation: positive where
the refusal rule was wrong). A learned policy that decides the contested decisions can
gain at most about what these deviations are worth, and only as far as their sign can
be told from what it sees; so the probe also reports how the sign goes with the
planned margin (the pick's planned outcome change plus a rejection), the planner's σ,
the fleet and the hour.

The days should be training or validation days (seeds 2000…, 2100…), never the
evaluated days 0–9. Writes ``deviations.csv`` (one row per contested decision) and
prints a summary.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
import pandas as pd
from tqdm import tqdm

from ueta_sumo.config import load_config
from ueta_sumo.env.dispatch_env import DispatchEnv, EnvConfig
from ueta_sumo.fileio import write_text_atomic
from ueta_sumo.pipeline import day_folder, parse_seeds
from ueta_sumo.rl.rollout import DeviationTeacher
from ueta_sumo.rl.train import RLConfig
from ueta_sumo.seeds import PLANNING_DAYS, TRAINING_SEED_BASE
from ueta_sumo.sim.kpis import episode_kpis
from ueta_sumo.sim.world import World, load_world, with_fleet

FLEETS = {"normal": 1.0, "tight": 2 / 3}


def deviations(world: World, config: EnvConfig, key: int) -> list[dict]:
    """pareto-admit's day, with each contested decision's one-step deviation: what the decision looked like
    and the gain of accepting Pareto's pick there."""
    env = DispatchEnv(world, config)
    env.reset(seed=key)
    teacher = DeviationTeacher()
    contested: list[dict] = []
    actions, done = [], False
    with tqdm(desc=f"{world.name} deviations", unit="decision", leave=False) as bar:
        while not done:
            decision = env.decision()
            action = teacher.act(env)
            deviation = teacher.deviations[-1]
            if deviation is not None:  # contested
                pick = deviation[0]
                margin = decision.planned_outcome()[pick] + decision.outcome.rejection
                contested.append({"t_h": decision.now_s / 3600, "margin": float(margin),
                                  "sigma_min": float(decision.candidates.eta_sigma_s[pick]) / 60,
                                  "admit_waits": action == decision.wait_action})  # fmt: skip
                bar.update()
            actions.append(action)
            _, _, done, _, _ = env.step(action)
    assert env.sim is not None
    _, gains = teacher.labels(np.array(actions), float(episode_kpis(env.sim)["outcome_return"]))
    labelled = gains[np.isfinite(gains)]
    return [{**info, "gain_of_accepting": float(g)} for info, g in zip(contested, labelled, strict=True)]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--scale", default="main")
    ap.add_argument("--seeds", default="2100-2101", help="training or validation days (never 0-9)")
    ap.add_argument("--days", type=Path, default=Path("runs/days"))
    ap.add_argument("--out", type=Path, required=True)
    args = ap.parse_args()
    seeds = parse_seeds(args.seeds)
    if any(s < 1000 for s in seeds):
        ap.error("--seeds: the evaluated days (below 1000) are not probed")
    folder = args.days / load_config(args.scale).name
    planning = [day_folder(folder, TRAINING_SEED_BASE + k) for k in range(PLANNING_DAYS)]
    config = RLConfig().env_config()
    rows = []
    for seed in seeds:
        day = load_world(day_folder(folder, seed), planning)
        for fleet, share in FLEETS.items():
            for k, row in enumerate(deviations(with_fleet(day, share), config, key=0)):
                rows.append({"seed": seed, "fleet": fleet, "decision": k, **row})
    frame = pd.DataFrame(rows)
    args.out.mkdir(parents=True, exist_ok=True)
    write_text_atomic(args.out / "deviations.csv", frame.to_csv(index=False))
    lines = ["fleet | contested decisions | accepting helps | mean gain | positive gains summed, per day"]
    for fleet, part in frame.groupby("fleet"):
        g = part["gain_of_accepting"]
        lines.append(f"{fleet} | {len(part)} | {(g > 0).mean():.1%} | {g.mean():+.2f} | "
                     f"{g.clip(lower=0).sum() / part['seed'].nunique():+.1f}")  # fmt: skip
    g = frame["gain_of_accepting"]
    for column in ("margin", "sigma_min", "t_h"):
        terciles = frame.groupby(pd.qcut(frame[column], 3, duplicates="drop"), observed=True)["gain_of_accepting"]
        cells = [f"{k}: {(x > 0).mean():.0%} / {x.mean():+.2f}" for k, x in terciles]
        lines.append(f"by {column} terciles (share helped / mean gain): " + "; ".join(cells))
    lines.append(f"Spearman(margin, gain) = {frame['margin'].corr(g, method='spearman'):+.3f}; "
                 f"Spearman(sigma, gain) = {frame['sigma_min'].corr(g, method='spearman'):+.3f}")  # fmt: skip
    print("\n".join(lines))


if __name__ == "__main__":
    main()
