"""How often does the risk term change a decision? Pareto's choice against the same choice without σ.

    python scripts/studies/risk_reorders.py --scale main --seeds 0-9 --out docs/results/risk_reorders_main.csv

Pareto plays each day (the evaluation's world and common random numbers, normal fleet, planning on the
history). At every decision with at least two candidates the choice is made twice on the same candidates:
Pareto's (Δσ among its objectives, β σ in its score) and the Ablation's rule (neither). The share of
decisions where they differ is how often uncertainty reorders the top; where they differ, how far apart
the two picks are in planned mean (Δμ) and in spread (Δσ). The episode follows Pareto's choices.
"""

from __future__ import annotations

import argparse
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pandas as pd

from ueta_sumo.config import load_config
from ueta_sumo.env.dispatch_env import Decision, DispatchEnv, EnvConfig
from ueta_sumo.fileio import write_csv_atomic
from ueta_sumo.pipeline import day_folder, parse_seeds
from ueta_sumo.policies.heuristics import Pareto
from ueta_sumo.seeds import PLANNING_DAYS, TRAINING_SEED_BASE
from ueta_sumo.sim.world import load_world


@dataclass
class Spy:
    """Pareto that also asks the risk-free rule on each decision, and keeps what differs."""

    pareto: Pareto = field(default_factory=Pareto)
    riskless: Pareto = field(default_factory=lambda: Pareto(risk_terms=False))
    rows: list[dict[str, float]] = field(default_factory=list)

    def act(self, decision: Decision) -> int:
        chosen = self.pareto.act(decision)
        if decision.n_choices >= 2:
            other = self.riskless.act(decision)
            c = decision.candidates
            self.rows.append({"candidates": float(decision.n_choices), "differs": float(chosen != other),
                              "d_mu_s": float(c.delta_mu[chosen] - c.delta_mu[other]) if chosen != other else 0.0,
                              "d_sigma_s": float(c.delta_sigma[chosen] - c.delta_sigma[other])
                              if chosen != other else 0.0})  # fmt: skip
        return chosen


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scale", required=True)
    parser.add_argument("--seeds", default="0-9")
    parser.add_argument("--days", type=Path, default=Path("runs/days"))
    parser.add_argument("--out", type=Path, required=True)
    args = parser.parse_args()
    config = load_config(args.scale)
    folder = args.days / config.name
    planning = [day_folder(folder, TRAINING_SEED_BASE + k) for k in range(PLANNING_DAYS)]
    rows = []
    for seed in parse_seeds(args.seeds):
        env = DispatchEnv(load_world(day_folder(folder, seed), planning), EnvConfig(observe=False))
        spy = Spy()
        env.reset(seed=seed)
        done = False
        while not done:
            _, _, done, _, _ = env.step(spy.act(env.decision()))
        env.close()
        frame = pd.DataFrame(spy.rows)
        moved = frame[frame.differs > 0]
        rows.append({"seed": seed, "decisions": len(frame), "differs_share": float(frame.differs.mean()),
                     "d_mu_s_median": float(moved.d_mu_s.median()) if len(moved) else np.nan,
                     "d_sigma_s_median": float(moved.d_sigma_s.median()) if len(moved) else np.nan})  # fmt: skip
        print(rows[-1], flush=True)
    table = pd.DataFrame(rows)
    write_csv_atomic(args.out, table)
    print(f"risk term changes {table.differs_share.mean():.3f} of Pareto's decisions with ≥ 2 candidates "
          f"(by day {table.differs_share.min():.3f}–{table.differs_share.max():.3f})")  # fmt: skip


if __name__ == "__main__":
    main()
