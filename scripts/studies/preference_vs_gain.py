"""Does a UETA model prefer accepting where accepting pays? Its preferences against the probe's gains.

    python scripts/deviation_probe.py --scale main --seeds 2100-2101 --out runs/deviation_main
    python scripts/preference_vs_gain.py --deviations runs/deviation_main/deviations.csv \
        --rl-model kept=docs/results/models/ueta_deviation_main \
        --rl-model clone=docs/results/models/ueta_deviation_main_clone

pareto-admit replays the probe's days (its play is deterministic, so the contested decisions
come back one for one: their number is checked against the probe's). At each, a model's
*preference* for accepting is the logit of Pareto's pick minus that of pareto-admit's answer
(the log-odds between the two, what the model acts on). Printed per world (day and fleet):
the share of decisions where it prefers accepting, and the Spearman correlation of its
preference with the measured gain of accepting. A model that had learned where accepting pays
would correlate positively within a world, not only prefer accepting more on some days than on
others. The planned margin's correlation (the probe's own column) is shown beside it for
comparison (not its share: a contested decision's margin is below zero by construction).
Writes ``preferences.csv`` (to ``--out``, by default next to the deviations).
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
import pandas as pd
from deviation_probe import FLEETS  # the probe's fleets, by the names in its rows (scripts/ is on the path)

from ueta_sumo.config import load_config
from ueta_sumo.env.dispatch_env import DispatchEnv
from ueta_sumo.fileio import write_text_atomic
from ueta_sumo.pipeline import day_folder
from ueta_sumo.rl.gate import Gate
from ueta_sumo.rl.model import UetaModel
from ueta_sumo.rl.train import RLConfig
from ueta_sumo.seeds import PLANNING_DAYS, TRAINING_SEED_BASE
from ueta_sumo.sim.world import load_world, with_fleet


def preferences(world_name: str, env: DispatchEnv, models: dict[str, UetaModel]) -> list[dict[str, float]]:
    """Each model's preference for accepting at each contested decision of pareto-admit's day (and its hour,
    to check the replay against the probe)."""
    gate, rows, done = Gate(), [], False
    while not done:
        decision = env.decision()
        pick, admit = gate.choices(decision)
        if pick != admit:
            if decision.observation is None:
                raise SystemExit(f"{world_name}: a contested decision without an observation")
            row = {"replay_t_h": decision.now_s / 3600}
            for name, model in models.items():
                logits = model.logits(decision.observation)
                row[name] = float(logits[pick] - logits[admit])
            rows.append(row)
        _, _, done, _, _ = env.step(admit)
    return rows


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--deviations", type=Path, required=True, help="deviations.csv of scripts/deviation_probe.py")
    ap.add_argument("--rl-model", action="append", required=True, metavar="NAME=DIR", help="a model, named")
    ap.add_argument("--scale", default="main")
    ap.add_argument("--days", type=Path, default=Path("runs/days"))
    ap.add_argument("--out", type=Path, help="the folder preferences.csv goes to (default: the deviations')")
    args = ap.parse_args()
    if not args.deviations.is_file():
        ap.error(f"--deviations: {args.deviations} is missing (written by scripts/deviation_probe.py)")
    probe = pd.read_csv(args.deviations)
    expected = {"seed", "fleet", "t_h", "margin", "gain_of_accepting"}
    if not expected <= set(probe.columns):
        ap.error(f"{args.deviations}: expected the columns {', '.join(sorted(expected))} of deviation_probe.py")
    if not set(probe.fleet) <= set(FLEETS):
        ap.error(f"{args.deviations}: field 'fleet': expected one of {', '.join(FLEETS)}, got {set(probe.fleet)}")
    models = {}
    for spec in args.rl_model:
        name, _, folder = spec.partition("=")
        if not name or not folder or name in models or name in probe.columns:
            ap.error(f"--rl-model {spec!r}: expected NAME=DIR, with a NAME used once and not a column of the probe")
        models[name] = UetaModel.load(Path(folder))
    folder = args.days / load_config(args.scale).name
    planning = [day_folder(folder, TRAINING_SEED_BASE + k) for k in range(PLANNING_DAYS)]
    frames = []
    for (seed, fleet), part in probe.groupby(["seed", "fleet"], sort=False):
        world = with_fleet(load_world(day_folder(folder, int(seed)), planning), FLEETS[str(fleet)])
        env = DispatchEnv(world, RLConfig().env_config())
        env.reset(seed=0)  # the probe's key
        rows = pd.DataFrame(preferences(f"{seed} {fleet}", env, models))
        part = part.reset_index(drop=True)
        # the replay must meet the probe's decisions one for one: as many, at the same times
        if len(rows) != len(part) or not np.allclose(rows.pop("replay_t_h"), part["t_h"]):
            raise SystemExit(f"{args.deviations}: day {seed}, {fleet} fleet: the replay's {len(rows)} contested "
                             f"decisions are not the probe's {len(part)} (another scale, days or code?)")  # fmt: skip
        frames.append(pd.concat([part, rows], axis=1))
    frame = pd.concat(frames, ignore_index=True)
    out = args.out or args.deviations.parent
    out.mkdir(parents=True, exist_ok=True)
    write_text_atomic(out / "preferences.csv", frame.to_csv(index=False))
    gain = "gain_of_accepting"
    print("day fleet | decisions | accepting pays | "
          + " | ".join(f"{n}: prefers accepting / Spearman" for n in models) + " | margin: Spearman")  # fmt: skip
    for (seed, fleet), part in frame.groupby(["seed", "fleet"], sort=False):
        cells = [f"{(part[n] > 0).mean():.0%} / {part[n].corr(part[gain], method='spearman'):+.2f}" for n in models]
        cells.append(f"{part['margin'].corr(part[gain], method='spearman'):+.2f}")
        print(f"{seed} {fleet} | {len(part)} | {(part[gain] > 0).mean():.0%} | " + " | ".join(cells))


if __name__ == "__main__":
    main()
