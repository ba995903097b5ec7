"""MaskablePPO on the training days: the vectorised environment, the model (new or resumed) and its loop.

sb3-contrib's MaskablePPO over ``n_envs`` processes (SubprocVecEnv, seeded), a small
learning rate and a target KL, rewards and the global features normalised (VecNormalize;
candidate rows are O(1) by construction and keep their ``valid`` column), TensorBoard logs.
The joint ETA head's prediction for each chosen candidate is injected during the rollouts
(Algorithm 2, line 12; :mod:`ueta_sumo.rl.inject`) and the head is fitted after each
(:mod:`ueta_sumo.rl.eta_head`); ``eta_lambda = 0`` is the ablation: neither.

Between rollouts, once every ``eval_every`` steps (at the first rollout's end at or past each
multiple of it, and at the end), the greedy policy plays the validation days (:class:`Evaluations`):
a point of the learning curve and a checkpoint of exactly the policy evaluated, with what
resuming needs (:mod:`~ueta_sumo.rl.resume`). A checkpoint's step count is thus a function
of the settings alone, and a run resumed from it (killed, or asked for more steps) goes on
as the run that was not stopped, to the bit. A rollout cut by a kill is played again.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from functools import partial
from pathlib import Path
from typing import Any, cast

import gymnasium as gym
import numpy as np
from sb3_contrib import MaskablePPO
from stable_baselines3.common.base_class import BaseAlgorithm
from stable_baselines3.common.callbacks import BaseCallback, CallbackList
from stable_baselines3.common.vec_env import SubprocVecEnv, VecNormalize

from ueta_sumo.env.dispatch_env import EnvConfig
from ueta_sumo.errors import UetaError
from ueta_sumo.rl.checkpoints import (
    check_checkpoint,
    checkpoint_state,
    checkpoint_stats,
    pickled_entries,
    record_checkpoint,
    save_checkpoint,
)
from ueta_sumo.rl.config import RLConfig
from ueta_sumo.rl.curve import CURVE, append_curve
from ueta_sumo.rl.demos import Demos
from ueta_sumo.rl.eta_head import EtaHeadSteps
from ueta_sumo.rl.inject import InjectVecEnv
from ueta_sumo.rl.model import CLIP_OBS, UetaModel
from ueta_sumo.rl.network import CandidatePolicy
from ueta_sumo.rl.resume import RunState, load_stats, read_state, restore, restore_rngs
from ueta_sumo.rl.training_env import DayPoolEnv
from ueta_sumo.rl.validation import acting, mean_level, play_each
from ueta_sumo.sim.world import World


def _make_env(days: list[Path], planning: list[Path], config: EnvConfig, fleets: tuple[float, ...],
              seed: int) -> DayPoolEnv:  # fmt: skip
    env = DayPoolEnv(days, planning, config, fleets)
    env.reset(seed=seed)
    return env


def training_env(cfg: RLConfig, days: list[Path], planning: list[Path]) -> VecNormalize:
    """The ``n_envs`` training processes (process ``i`` seeded ``seed + i``) under VecNormalize."""
    make = [partial(_make_env, days, planning, cfg.env_config(), cfg.fleets, cfg.seed + i) for i in range(cfg.n_envs)]
    return VecNormalize(SubprocVecEnv(cast(list[Callable[[], gym.Env[Any, Any]]], make)), norm_obs=True,
                        norm_obs_keys=["global"], norm_reward=True, gamma=cfg.gamma, clip_obs=CLIP_OBS,
                        epsilon=cfg.obs_epsilon)  # fmt: skip


def new_model(cfg: RLConfig, norm: VecNormalize, out: Path) -> MaskablePPO:
    """A fresh MaskablePPO of the candidate-scoring policy on ``norm`` (through the injecting wrapper)."""
    return MaskablePPO(
        CandidatePolicy, InjectVecEnv(norm), learning_rate=cfg.learning_rate, n_steps=cfg.n_steps,
        batch_size=cfg.batch_size, n_epochs=cfg.n_epochs, gamma=cfg.gamma, gae_lambda=cfg.gae_lambda,
        clip_range=cfg.clip_range, ent_coef=cfg.ent_coef, target_kl=cfg.target_kl, seed=cfg.seed,
        tensorboard_log=str(out / "tb"), policy_kwargs={"hidden": cfg.hidden}, verbose=0,
    )  # fmt: skip


def resumed_model(cfg: RLConfig, checkpoint: Path, norm: VecNormalize, out: Path) -> tuple[MaskablePPO, RunState]:
    """The model of ``checkpoint`` on ``norm``'s environments (its statistics put back into ``norm``), and the
    run's state saved with it; its files are checked first, and nothing of them is unpickled."""
    stats, state = checkpoint_stats(checkpoint), checkpoint_state(checkpoint)
    check_checkpoint(checkpoint, stats, state)
    load_stats(stats, norm)
    env = InjectVecEnv(norm)
    # what SB3 would unpickle, made here: the model's own classes and spaces, and the state the run saved
    made: dict[str, Any] = {"policy_class": CandidatePolicy, "observation_space": env.observation_space,
                            "action_space": env.action_space, "clip_range": cfg.clip_range, "lr_schedule": None,
                            "rollout_buffer_class": None, "_last_obs": None, "_last_episode_starts": None,
                            "_last_original_obs": None, "ep_info_buffer": None, "ep_success_buffer": None}  # fmt: skip
    pickled = pickled_entries(checkpoint)
    if pickled - made.keys():
        raise UetaError(f"{checkpoint}: holds pickled {', '.join(sorted(pickled - made.keys()))}, which a resume "
                        f"does not read; delete {checkpoint.parent} to start over")  # fmt: skip
    model = MaskablePPO.load(str(checkpoint), env=env, device="cpu", tensorboard_log=str(out / "tb"),
                             custom_objects={name: made[name] for name in pickled})  # fmt: skip
    return model, read_state(state)


def start_normalisation(norm: VecNormalize, demos: Demos) -> tuple[np.ndarray, np.ndarray, float]:
    """Start VecNormalize's statistics from the teacher's play (the global features' mean and variance, the
    running returns' scale), so that PPO sees what the clone was fitted on. Returns the three."""
    glob_mean, glob_var = demos.globals_.mean(axis=0), demos.globals_.var(axis=0)
    return_scale = float(np.sqrt(demos.running_returns.var() + 1e-8))
    norm.obs_rms["global"].mean, norm.obs_rms["global"].var = glob_mean.astype(np.float64), glob_var
    norm.obs_rms["global"].count = float(len(demos.actions))
    norm.ret_rms.var, norm.ret_rms.count = np.array(return_scale**2), float(len(demos.actions))
    return glob_mean, glob_var, return_scale


def current_model(cfg: RLConfig, model: BaseAlgorithm, norm: VecNormalize) -> UetaModel:
    """The policy as it stands, with the normalisation it sees through (the model ``ueta evaluate`` would load)."""
    meta = cfg.model_meta(norm.obs_rms["global"].mean, norm.obs_rms["global"].var)
    return UetaModel(cast(CandidatePolicy, model.policy), meta)


class Evaluations(BaseCallback):  # type: ignore[misc]
    """Between rollouts, once every ``eval_every`` steps, and at the end: the greedy policy on the validation
    worlds, logged, checkpointed and written to the learning curve (the clock counts from ``started``, a
    ``time.perf_counter()``). A resumed run (``resumed``: its state, saved at ``evaluated`` steps) has its
    global generators put back as training starts."""

    def __init__(self, cfg: RLConfig, norm: VecNormalize, val_worlds: Sequence[World], out: Path, started: float,
                 pareto_level: dict[str, float], eta_head: EtaHeadSteps, resumed: RunState | None = None,
                 evaluated: int | None = None) -> None:  # fmt: skip
        super().__init__()
        self.cfg, self.norm, self.val_worlds, self.out = cfg, norm, val_worlds, out
        self.started, self.pareto_level, self.eta_head, self.resumed = started, pareto_level, eta_head, resumed
        self.evaluated = evaluated  # the step count last evaluated (None: none yet)

    def _on_training_start(self) -> None:
        if self.resumed is not None:  # SB3's load seeded them again
            restore_rngs(self.resumed)

    def _on_rollout_start(self) -> None:
        every = self.cfg.eval_every
        if self.evaluated is None or self.num_timesteps // every > self.evaluated // every:
            self._evaluate()

    def _on_training_end(self) -> None:
        if self.num_timesteps != self.evaluated:  # the last policy
            self._evaluate()
            self.logger.dump(self.num_timesteps)  # (SB3 wrote its logs before the last update)

    def _on_step(self) -> bool:
        return True

    def _evaluate(self) -> None:
        was_training = self.model.policy.training  # read first: UetaModel() puts the policy in eval mode
        ueta = current_model(self.cfg, self.model, self.norm)
        level = mean_level(play_each(self.val_worlds, self.cfg.env_config(), acting(ueta)))
        self.model.policy.train(was_training)
        self.logger.record("eval/outcome_return", level["outcome_return"])
        self.logger.record("eval/on_time_rate", level["on_time_rate"])
        zipped = save_checkpoint(self.model, self.norm, self.eta_head, self.out, self.num_timesteps)
        # the point before the record: a checkpoint recorded always has its point (a resume cuts the curve there)
        append_curve(self.out / CURVE, self.num_timesteps, time.perf_counter() - self.started,
                     level, self.pareto_level)  # fmt: skip
        record_checkpoint(zipped)
        self.evaluated = self.num_timesteps


def run_ppo(cfg: RLConfig, model: MaskablePPO, norm: VecNormalize, out: Path, val_worlds: Sequence[World],
            started: float, pareto_level: dict[str, float], resumed: RunState | None = None) -> None:  # fmt: skip
    """PPO up to ``cfg.timesteps`` steps in all (rounded up to whole rollouts; a resumed model, with the
    run's state ``resumed``, goes on from its count), with the validation evaluations and the ETA head's
    steps after each rollout."""
    if cfg.eta_lambda > 0:
        cast(InjectVecEnv, model.get_env()).policy = cast(CandidatePolicy, model.policy)  # Algorithm 2, line 12
    eta_head = EtaHeadSteps(norm, cfg.eta_lambda, cfg.eta_steps, cfg.batch_size, cfg.seed)
    evaluated = None
    if resumed is not None:
        restore(resumed, model, norm, eta_head)
        evaluated = int(model.num_timesteps)  # the checkpoint's: not evaluated again
    evaluations = Evaluations(cfg, norm, val_worlds, out, started, pareto_level, eta_head, resumed, evaluated)
    remaining = max(0, cfg.timesteps - model.num_timesteps)
    print(f"PPO: {remaining} steps on {cfg.n_envs} processes (TensorBoard: tensorboard --logdir {out / 'tb'})")
    model.learn(remaining, callback=CallbackList([evaluations, eta_head]), progress_bar=True,
                reset_num_timesteps=resumed is None)  # fmt: skip
