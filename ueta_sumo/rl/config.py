"""The settings of a UETA training run: what ``rl_config.json`` records, checked, and the days they name.

A run folder is resumed only by a run of the same settings (:func:`made_as`). Settings that
left the code (the other teachers, the anchor, contested-only training and the paired selection:
commit ``12c0d19`` still has them) are compared at the value that meant the recipe kept, so an
older folder of this recipe resumes and one of a removed recipe is refused in one line.
"""

from __future__ import annotations

import json
from collections.abc import Callable
from dataclasses import asdict, dataclass, replace
from pathlib import Path
from typing import Any

import numpy as np

from ueta_sumo.env.dispatch_env import EnvConfig
from ueta_sumo.errors import ConfigError
from ueta_sumo.policies.heuristics import Admission, Pareto
from ueta_sumo.rl.model import ModelMeta
from ueta_sumo.seeds import PLANNING_DAYS, RL_TRAIN_SEED_BASE, RL_VAL_SEED_BASE, TRAINING_SEED_BASE

# the heuristics cloned, by name: Pareto (thesis, Algorithm 2) and pareto-admit, Pareto that refuses what the
# yardstick prices below a rejection (docs/studies/2026-12-18-ueta-teachers.md: the only teacher that paid)
TEACHERS: dict[str, Callable[[], Pareto | Admission]] = {"pareto": Pareto, "pareto-admit": Admission}

# settings removed from the code, at the value a run of the recipe kept recorded for them
RETIRED: dict[str, Any] = {"anchor": 0.0, "anchor_steps": 20, "teacher_model": None, "contested_only": False,
                           "selection": "best"}  # fmt: skip


@dataclass(frozen=True)
class RLConfig:
    """Everything a UETA training run depends on (written to ``rl_config.json``)."""

    train_days: int = 12
    val_days: int = 2
    planning_days: int = PLANNING_DAYS
    timesteps: int = 200_000
    n_envs: int = 2
    top_k: int = 16
    riders_per_order: int = 3
    hidden: int = 64
    bc_epochs: int = 50
    bc_lr: float = 1e-3
    bc_smoothing: float = 0.3  # target: 1 − ε on the teacher's action, ε spread over the valid ones (PPO explores)
    learning_rate: float = 1e-4
    target_kl: float = 0.03
    clip_range: float = 0.2
    n_steps: int = 1024
    batch_size: int = 256
    n_epochs: int = 4
    gamma: float = 0.999
    gae_lambda: float = 0.95
    ent_coef: float = 0.005
    eta_lambda: float = 0.1
    eta_steps: int = 20
    eval_every: int = 20_000
    seed: int = 0
    # a global feature that never varied in the demonstrations (rejections, at a normal fleet) must not jump
    # to ±10 when it first moves: the variance is floored by this epsilon (std >= 0.1)
    obs_epsilon: float = 1e-2
    fleets: tuple[float, ...] = (1.0, 2 / 3)  # fractions of the riders an episode may draw (the evaluation's)
    teacher: str = "pareto"  # the heuristic cloned (TEACHERS)

    @classmethod
    def quick(cls) -> RLConfig:
        return cls(train_days=2, val_days=1, timesteps=2_048, bc_epochs=5, n_steps=512, eval_every=1_024, fleets=(1.0,))

    def env_config(self) -> EnvConfig:
        return EnvConfig(
            top_k=self.top_k, candidate_rule="spread", riders_per_order=self.riders_per_order, reward_mode="outcome"
        )

    def model_meta(self, global_mean: np.ndarray, global_var: np.ndarray) -> ModelMeta:
        """The description of a model this run trains, with the normalisation of the global features."""
        return ModelMeta(self.top_k, "spread", self.riders_per_order, self.hidden,
                         tuple(map(float, global_mean)), tuple(map(float, global_var)), {}, self.obs_epsilon,
                         inject=self.eta_lambda > 0)  # fmt: skip

    def seed_groups(self) -> tuple[list[int], list[int], list[int]]:
        """The planning days behind the planner's tables, the training days and the validation days."""
        return ([TRAINING_SEED_BASE + k for k in range(self.planning_days)],
                [RL_TRAIN_SEED_BASE + k for k in range(self.train_days)],
                [RL_VAL_SEED_BASE + k for k in range(self.val_days)])  # fmt: skip


def rl_config(quick: bool, overrides: dict[str, Any] | None) -> RLConfig:
    """The run's settings: the quick or the full defaults with ``overrides``, checked."""
    cfg = replace(RLConfig.quick() if quick else RLConfig(), **(overrides or {}))
    if cfg.teacher not in TEACHERS:
        raise ConfigError("--teacher", "teacher", f"one of {', '.join(TEACHERS)} (the other teachers left the code; "
                          "commit 12c0d19 still has them)", cfg.teacher)  # fmt: skip
    if cfg.train_days > RL_VAL_SEED_BASE - RL_TRAIN_SEED_BASE:  # more would reach the validation days' seeds
        raise ConfigError("--train-days", "train_days", f"at most {RL_VAL_SEED_BASE - RL_TRAIN_SEED_BASE}",
                          cfg.train_days)  # fmt: skip
    return cfg


def day_seeds(cfg: RLConfig) -> list[int]:
    """Every day a training run reads: the planning days, its training days and its validation days."""
    return [seed for group in cfg.seed_groups() for seed in group]


def run_settings(scale: str, cfg: RLConfig) -> dict[str, Any]:
    """What ``rl_config.json`` holds: the scale and every setting, as JSON reads them back."""
    settings: dict[str, Any] = json.loads(json.dumps({"scale": scale, **asdict(cfg)}))
    return settings


def made_as(recorded: Path, settings: dict[str, Any], what: str, folder: Path) -> dict[str, Any]:
    """The settings a run folder was made with (``rl_config.json``), refused with a one-line error where they
    differ from ``settings`` in what was trained. The budget (``timesteps``: a run may train on) may differ;
    a setting the file lacks is the default it had before it existed, and a retired one (``RETIRED``) must
    hold the value of the recipe kept."""
    from ueta_sumo.fingerprints import refuse_if_made_otherwise

    defaults = json.loads(json.dumps({**asdict(RLConfig()), **RETIRED}))
    made: dict[str, Any] = refuse_if_made_otherwise(recorded, {**settings, **RETIRED}, what, folder,
                                                    may_differ=("timesteps",), defaults=defaults)  # fmt: skip
    return made
