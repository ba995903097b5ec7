"""The model kept: the learning curve's best validation point (the clone, a checkpoint, or the last policy).

PPO here can collapse late (a seed that learned to wait for every order), and the validation
days, never evaluated on, are what early stopping is for. ``training.json`` says which point
was kept; the last policy stays in ``last/`` either way.
"""

from __future__ import annotations

import shutil
from pathlib import Path
from typing import Any

from ueta_sumo.rl.checkpoints import LAST, checkpoint_steps, saved_checkpoints, write_checkpoint_model
from ueta_sumo.rl.curve import CURVE
from ueta_sumo.rl.model import META, WEIGHTS


def keep_best(out: Path) -> dict[str, Any]:
    """Write the model of the learning curve's best validation point to ``out`` (the earliest of equal ones).

    A curve point at t steps is the checkpoint saved with its evaluation (``ppo_<t>_steps``), or the
    last policy (``out/last``) for the curve's last point. Points without one on disk are skipped."""
    import pandas as pd

    curve = pd.read_csv(out / CURVE)
    saved = {checkpoint_steps(p) for p in saved_checkpoints(out)}
    candidates: list[tuple[float, int, int | None]] = []
    rows = list(zip(curve["timesteps"].astype(int).tolist(), curve["outcome_return"].tolist(), strict=True))
    for row, (steps, value) in enumerate(rows):
        # the last row is the last policy (its checkpoint holds the same weights; last/ has its description)
        if row == len(rows) - 1:
            candidates.append((float(value), steps, None))
        elif steps in saved:
            candidates.append((float(value), steps, steps))
    level, steps, checkpoint = max(candidates, key=lambda c: (c[0], -c[1]))
    if checkpoint is None:
        for name in (WEIGHTS, META):
            shutil.copyfile(out / LAST / name, out / name)
    else:
        write_checkpoint_model(out, checkpoint, out)
    return {"timesteps": steps, "checkpoint": checkpoint, "validation_outcome_return": level}
