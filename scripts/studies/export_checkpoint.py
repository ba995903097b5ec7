"""One curve point of a UETA training run written as a model folder, for ``ueta evaluate --rl-model``.

    python scripts/export_checkpoint.py runs/ueta_deviation_main --steps 2 --out runs/ueta_deviation_main_clone

The run keeps one model (``training.json`` says which point); this writes another of its checkpoints
(``checkpoints/ppo_<steps>_steps.zip`` with its normalisation), the clone's (the first point) for
instance, to check on the evaluated days what the selection rule chose against. A model so written
is a check, not a model any rule kept.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from ueta_sumo.errors import UetaError
from ueta_sumo.rl.train import write_checkpoint_model


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("run", type=Path, help="a finished train-rl folder")
    p.add_argument("--steps", type=int, required=True, help="the checkpoint's step count (the clone's: 2)")
    p.add_argument("--out", type=Path, required=True, help="the model folder to write")
    args = p.parse_args()
    try:
        write_checkpoint_model(args.run, args.steps, args.out)
    except UetaError as exc:
        raise SystemExit(f"export_checkpoint: {exc}") from None
    print(f"wrote {args.out}: checkpoint ppo_{args.steps}_steps of {args.run}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
