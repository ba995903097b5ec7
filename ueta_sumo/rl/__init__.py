"""UETA: the MaskablePPO dispatcher (thesis Algorithm 2), its network and its training.

The room, by concept: ``network`` (the candidate-scoring policy and its ETA head), ``model``
(a trained model on disk), ``policy`` (a model acting as a dispatch policy), ``gate`` (the
decisions where Pareto and pareto-admit differ); training: ``config`` (a run's settings),
``training_env`` (a day per episode), ``demos`` (the teacher's play), ``cloning`` (the warm
start), ``eta_head`` (the joint ETA head's loss), ``inject`` (its predictions during the rollouts),
``ppo`` (MaskablePPO's loop), ``checkpoints``, ``resume`` (what a checkpoint holds beyond SB3's
zip), ``validation`` (play on the validation days), ``curve`` (the learning curve), ``selection``
(the model kept), ``train`` (``train_rl``, composing them) and ``seeds`` (several training seeds,
here or on Ray).

Needs the ``rl`` extra (torch, sb3-contrib, tensorboard); :func:`require_rl` says so in one line.
"""

from __future__ import annotations

import importlib

from ueta_sumo.errors import UetaError


def require_rl() -> None:
    """Raise a one-line UetaError naming the extra when the RL stack is not installed."""
    missing = []
    for name in ("torch", "sb3_contrib", "tensorboard"):
        try:
            importlib.import_module(name)
        except ImportError:
            missing.append(name)
    if missing:
        raise UetaError(f"UETA needs the 'rl' extra ({', '.join(missing)} missing): pip install -e '.[rl]'")
