"""Training UETA: behaviour cloning of a heuristic (Pareto), then MaskablePPO on the outcome reward.

``ueta train-rl --scale S --out DIR [--quick]``:

1. **Days.** Training days are seeds 2000… (never the planning days 1000–1009 behind
   the planner's tables, never the evaluated days 0–9), validation days 2100…. Each
   episode draws a day and a fleet (``fleets``: the normal and the tight fleet).
2. **Warm start.** The teacher (on the same *spread* candidates) plays every training
   day; the actor is cloned from its choices (cross-entropy) and the critic fitted to the
   discounted outcome returns (in the units of the reward normalisation that PPO then
   uses). The agreement with the teacher on a held-out day is reported. The teacher is
   Pareto (Algorithm 2), or ``--teacher pareto-admit``: Pareto that refuses what the
   yardstick prices below a rejection, so that PPO starts from the better heuristic
   instead of having to find refusals by exploration. ``--teacher pareto-admit-deviation``
   labels pareto-admit's contested decisions by one-step deviations, weighted by their gain
   (:class:`~ueta_sumo.rl.rollout.DeviationTeacher`, :func:`cloning_weights`);
   ``--teacher ueta-deviation --teacher-model DIR`` does the same along a trained model's own
   play, the model deciding after each deviation (the next step of policy iteration).
3. **PPO.** sb3-contrib's MaskablePPO over ``n_envs`` processes (SubprocVecEnv, seeded),
   a small learning rate and a target KL, rewards and the global features normalised
   (VecNormalize; candidate rows are O(1) by construction and keep their ``valid``
   column), TensorBoard logs, checkpoints every evaluation, a progress bar. An
   interrupted run resumes from its last checkpoint.
4. **The joint ETA head** (Algorithm 2, lines 10–15): after each rollout, ``eta_steps``
   gradient steps of ``λ_η × NLL`` on the delivery times of the orders the policy
   chose (labels arrive when the order is delivered), through the shared encoder. The
   PPO and ETA losses are minimised in alternation, not summed in one step (that would
   need a fork of sb3's training loop), with PPO's Adam: Adam's steps hardly depend on a
   gradient's scale, so λ_η acts as on/off more than as a weight. The head's prediction
   for each chosen candidate is injected into the environment (line 12;
   :mod:`ueta_sumo.rl.inject`), where later observations read it. ``--eta-lambda 0`` is
   the ablation: no ETA steps and no injection.
   ``--anchor W`` adds the teacher anchor (kickstarting): after each rollout, ``anchor_steps``
   steps of ``W ×`` the cloning cross-entropy on the teacher's demonstrations (kept in
   ``demos.npz``), in alternation with PPO's as the ETA head's are, so that PPO departs from
   the clone where its advantage points and is pulled back elsewhere.
5. **Learning curve.** Every evaluation, the greedy policy plays the validation days in
   every fleet; its outcome return is plotted against Pareto's on the same days.
6. **The model kept** is the evaluation with the best validation return (the clone, a
   checkpoint, or the last policy, which is also kept in ``last/``): PPO here can collapse
   late (a seed that learned to wait for every order), and the validation days, never
   evaluated on, are what early stopping is for. ``training.json`` says which was kept.
   ``--selection paired`` keeps the clone unless a later point beats it on the validation
   worlds in a paired test (:func:`paired_choice`; each point's returns by world are kept
   beside its checkpoint): the best of several noisy means is a biased choice.

Steps have different durations (assignments take no time, a ``wait`` 30 s); we do not
discount by elapsed time: the yardstick is the undiscounted episode return, and γ per
step close to 1 (0.999) keeps the credit of a delivery, a few hundred steps after its
assignment, nearly whole.
"""

from __future__ import annotations

import csv
import io
import json
import math
import time
from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass, replace
from functools import partial
from pathlib import Path
from typing import Any, cast

import numpy as np
import torch

from ueta_sumo.env.dispatch_env import DispatchEnv, EnvConfig
from ueta_sumo.env.observation import CANDIDATE_FEATURES, TIME_SCALE_S
from ueta_sumo.errors import ConfigError, UetaError
from ueta_sumo.policies.base import Policy
from ueta_sumo.policies.heuristics import Admission, Pareto, Wait
from ueta_sumo.rl.gate import Gate, skip_agreed
from ueta_sumo.rl.model import META, WEIGHTS, ModelMeta, UetaModel, make_policy_net, normalise_global, save_model
from ueta_sumo.rl.network import CandidatePolicy
from ueta_sumo.rl.policy import UetaPolicy
from ueta_sumo.rl.rollout import DeviationTeacher, RolloutTeacher
from ueta_sumo.rl.training_env import DayPoolEnv, EtaLabel
from ueta_sumo.scenario.manifest import file_sha256
from ueta_sumo.seeds import PLANNING_DAYS, RL_TRAIN_SEED_BASE, RL_VAL_SEED_BASE, TRAINING_SEED_BASE
from ueta_sumo.sim.kpis import episode_kpis
from ueta_sumo.sim.simulator import OrderStatus
from ueta_sumo.sim.world import World, load_world, with_fleet

DEMOS = "demos.npz"  # the teacher's play: what the anchor reads, and what a run started again clones from
DEMOS_MADE = "demos.json"  # the settings the teacher's play depends on (demos are reused only where they match)
# (the seed is not one of them: the teachers are deterministic, so training seeds may share one play)
DEMO_SETTINGS = ("train_days", "planning_days", "top_k", "riders_per_order", "gamma", "fleets", "teacher",
                 "contested_only")  # fmt: skip
# (and, for a model as the teacher's base, that model's weights and description: demos_made)
DEMOS_VERSION = 1  # raise it when a teacher, the environment or the observation changes what a play records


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
    bc_smoothing: float = 0.3  # target: 1 − ε on Pareto's action, ε spread over the valid ones (PPO must explore)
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
    # the teacher anchor (kickstarting): after each rollout, anchor_steps steps of anchor × the cloning
    # cross-entropy on the teacher's demonstrations, so that PPO moves from the clone without forgetting it
    anchor: float = 0.0
    anchor_steps: int = 20
    eval_every: int = 20_000
    seed: int = 0
    # a global feature that never varied in the demonstrations (rejections, at a normal fleet) must not jump
    # to ±10 when it first moves: the variance is floored by this epsilon (std >= 0.1)
    obs_epsilon: float = 1e-2
    fleets: tuple[float, ...] = (1.0, 2 / 3)  # fractions of the riders an episode may draw (the evaluation's)
    teacher: str = "pareto"  # the heuristic cloned (TEACHERS)
    # the base policy of the "ueta-deviation" teacher: a trained model's folder (contested-only, no injection)
    teacher_model: str | None = None
    # decide only where Pareto and pareto-admit differ, take their shared choice elsewhere (rl/gate.py)
    contested_only: bool = False
    # the model kept (module doc, 6): "best", the best validation point; "paired", the clone unless a later
    # point beats it on the validation worlds, paired (one-sided Wilcoxon, Bonferroni over the points)
    selection: str = "best"

    @classmethod
    def quick(cls) -> RLConfig:
        return cls(train_days=2, val_days=1, timesteps=2_048, bc_epochs=5, n_steps=512, eval_every=1_024, fleets=(1.0,))

    def env_config(self) -> EnvConfig:
        return EnvConfig(
            top_k=self.top_k, candidate_rule="spread", riders_per_order=self.riders_per_order, reward_mode="outcome"
        )


@dataclass
class Demos:
    """The teacher's play: observations, masks, actions, and discounted outcome returns."""

    candidates: np.ndarray
    globals_: np.ndarray
    masks: np.ndarray
    actions: np.ndarray
    returns: np.ndarray
    running_returns: np.ndarray  # VecNormalize's running discounted return, to seed its scale
    day: np.ndarray
    eta_targets: np.ndarray  # the chosen order's delivery after the decision [10 min]; NaN: none (wait, undelivered)
    # a deviation teacher's gain of the answer its base did not take over the base's (outcome return); NaN: none
    gains: np.ndarray
    deviated_to: np.ndarray  # that answer, the one played out (−1: none), so a label tells which way it went

    def save(self, path: Path) -> None:
        from ueta_sumo.fileio import atomic_path

        with atomic_path(path) as tmp, tmp.open("wb") as f:
            np.savez(f, **asdict(self))

    @classmethod
    def load(cls, path: Path) -> Demos:
        if not path.is_file():
            raise UetaError(f"{path}: the teacher's demonstrations are missing (a run with --anchor resumes from them)")
        with np.load(path) as data:
            fields = {name: data[name] for name in data.files}
        fields.setdefault("gains", np.full(len(fields["actions"]), np.nan))  # (written before gains were)
        fields.setdefault("deviated_to", np.full(len(fields["actions"]), -1))  # (and before this was)
        return cls(**fields)

    def held_out(self, n_days: int) -> np.ndarray:
        """The last of ``n_days`` training days, in every fleet (row ``day`` is a world index: fleet by fleet,
        day by day): the rows that measure the clone's agreement, never cloned."""
        return self.day % n_days == n_days - 1 if n_days > 1 else np.zeros(len(self.day), bool)


def pareto_action(obs: dict[str, np.ndarray], mask: np.ndarray) -> int:
    """The teacher: the row the observation marks as the Pareto policy's choice (wait when there is none)."""
    valid = np.flatnonzero(mask[:-1])
    if valid.size == 0:
        return int(mask.size - 1)
    return int(valid[np.argmax(obs["candidates"][valid, CANDIDATE_FEATURES.index("pareto_choice")])])


# the heuristics cloned, by name: each teacher's heuristic, whose validation level goes on the learning curve
# (the rollout teacher's is its base, pareto-admit: its own, played with hindsight, would be a clairvoyant's;
# the pareto-admit deviation teacher plays pareto-admit, and its labels are made in _teacher_day)
TEACHERS: dict[str, Callable[[], Pareto | Admission]] = {
    "pareto": Pareto, "pareto-admit": Admission, "pareto-admit-rollout": Admission,
    "pareto-admit-deviation": Admission}  # fmt: skip
MODEL_TEACHER = "ueta-deviation"  # a trained model plays, its contested decisions labelled by one-step deviations
DEVIATION_TEACHERS = ("pareto-admit-deviation", MODEL_TEACHER)


def teacher_base(teacher: str, teacher_model: str | None) -> Policy:
    """The policy a teacher plays: the heuristic, or for the model teacher the model (named after its folder,
    for the learning curve's legend). A deviation teacher's base plays the day and decides after each
    deviation; its level on the validation days is the teacher's line on the learning curve."""
    if teacher == MODEL_TEACHER:
        assert teacher_model is not None  # (rl_config refuses it missing)
        return UetaPolicy(UetaModel.load(Path(teacher_model), "--teacher-model"), fallback=Wait(),
                          name=f"UETA {Path(teacher_model).name} (the teacher's base)")  # fmt: skip
    return TEACHERS[teacher]()


def teacher_act(teacher: str) -> Callable[[DispatchEnv, dict[str, np.ndarray]], int]:
    """The teacher acting in the training env, on the env's own candidates (so within its action space).
    Pareto's choice is read off the observation, which marks it."""
    if teacher == "pareto":
        return lambda env, obs: pareto_action(obs, env.action_masks())
    if teacher == "pareto-admit-rollout":
        return RolloutTeacher().act
    policy = TEACHERS[teacher]()
    return lambda env, obs: policy.act(env.decision())


def collect_demos(worlds: Sequence[World], config: EnvConfig, gamma: float, teacher: str = "pareto",
                  contested_only: bool = False, jobs: int = 1, teacher_model: str | None = None) -> Demos:  # fmt: skip
    """One episode of the teacher per world (its choice is always among the candidates), step by step; with
    ``contested_only``, the contested decisions only, as the training environment asks them (the agreed
    steps between them are taken, and their rewards added to the step before). World ``d`` is played with
    key ``d``; ``jobs`` > 1 plays the worlds in that many processes, with the same result."""
    from tqdm import tqdm

    tasks = [(d, world, config, gamma, teacher, contested_only, teacher_model) for d, world in enumerate(worlds)]
    days = partial(tqdm, total=len(tasks), desc=f"{teacher} plays", unit="day", leave=False, disable=len(tasks) < 2)
    if jobs <= 1 or len(worlds) <= 1:
        parts = list(days(_teacher_day(*task) for task in tasks))
    else:
        from ueta_sumo.workers import run_parallel

        parts = list(days(run_parallel(_teacher_day, tasks, jobs)))
    parts = sorted((p for p in parts if len(p.day)), key=lambda p: int(p.day[0]))  # (a day may ask nothing)
    if not parts:
        raise UetaError(f"the teacher {teacher} made no decision on the {len(worlds)} training world(s)")
    return Demos(**{name: np.concatenate([getattr(p, name) for p in parts]) for name in Demos.__dataclass_fields__})


def _teacher_day(d: int, world: World, config: EnvConfig, gamma: float, teacher: str,
                 contested_only: bool, teacher_model: str | None = None) -> Demos:  # fmt: skip
    """The teacher's play of one world (key ``d``), as :func:`collect_demos` returns it."""
    deviation = DeviationTeacher(teacher_base(teacher, teacher_model)) if teacher in DEVIATION_TEACHERS else None
    act = deviation.act if deviation is not None else teacher_act(teacher)
    gate = Gate() if contested_only else None
    rows: dict[str, list[Any]] = {k: [] for k in ("c", "g", "m", "a", "r", "d", "day", "eta")}
    env = DispatchEnv(world, config)
    obs, _ = env.reset(seed=d)
    obs, unpaid, done, _ = skip_agreed(env, gate, obs) if gate else (obs, 0.0, False, {})  # paid with the first row
    chosen: list[tuple[int, int, float]] = []  # (row, order, decision time): labelled when the day is over
    while not done:
        action = act(env, obs)
        decision = env.decision()
        if action < decision.n_choices:
            chosen.append((len(rows["a"]), int(decision.candidates.order[action]), decision.now_s))
        rows["c"].append(obs["candidates"])
        rows["g"].append(obs["global"])
        rows["m"].append(env.action_masks())
        rows["a"].append(action)
        rows["eta"].append(math.nan)
        obs, r, done, _, _ = env.step(action)
        if gate is not None:
            obs, skipped, done, _ = skip_agreed(env, gate, obs, done)
            r, unpaid = r + skipped + unpaid, 0.0
        rows["r"].append(r)
        rows["d"].append(done)
        rows["day"].append(d)
    assert env.sim is not None
    for row, order, t_decided in chosen:
        record = env.sim.records[order]
        if record.status == OrderStatus.DELIVERED:
            rows["eta"][row] = (record.t_delivered_s - t_decided) / TIME_SCALE_S
    actions, gains = np.array(rows["a"], dtype=np.int64), np.full(len(rows["a"]), np.nan)
    deviated_to = np.full(len(actions), -1, dtype=np.int64)
    if deviation is not None:  # labelled now that the day's own outcome (the base's answers') is known
        played = actions
        actions, gains = deviation.labels(actions, float(episode_kpis(env.sim)["outcome_return"]))
        deviated_to = np.array([-1 if dv is None else dv[0] for dv in deviation.deviations], dtype=np.int64)
        # a delivery time is the label of the candidate taken: a relabelled row's was not taken
        rows["eta"] = [math.nan if a != b else eta for a, b, eta in zip(actions, played, rows["eta"], strict=True)]
    rewards, dones = np.array(rows["r"]), np.array(rows["d"])
    returns, running = np.zeros_like(rewards), np.zeros_like(rewards)
    acc = 0.0
    for t in range(len(rewards) - 1, -1, -1):
        acc = rewards[t] + gamma * acc * (0.0 if dones[t] else 1.0)
        returns[t] = acc
    acc = 0.0
    for t in range(len(rewards)):
        acc = acc * gamma + rewards[t]
        running[t] = acc
        if dones[t]:
            acc = 0.0
    return Demos(np.array(rows["c"]), np.array(rows["g"]), np.array(rows["m"]), actions, returns,
                 running, np.array(rows["day"]), np.array(rows["eta"]), gains, deviated_to)  # fmt: skip


def demos_made(scale_config: Any, settings: dict[str, Any]) -> dict[str, Any]:
    """What the teacher's play depends on: the scale's configuration (its days and riders), the run's settings
    in ``DEMO_SETTINGS``, the features observed and the code's ``DEMOS_VERSION``."""
    import hashlib

    from ueta_sumo.env.observation import GLOBAL_FEATURES

    scale_text = json.dumps(asdict(scale_config), sort_keys=True, default=str)
    made = {"scale": settings["scale"], "scale_sha256": hashlib.sha256(scale_text.encode()).hexdigest()[:16],
            **{k: settings[k] for k in DEMO_SETTINGS}, "features": [*CANDIDATE_FEATURES, *GLOBAL_FEATURES],
            "version": DEMOS_VERSION}  # fmt: skip
    if settings.get("teacher_model"):  # the model played, by its bytes (not its folder's name)
        folder = Path(settings["teacher_model"])
        model_bytes = b"".join((folder / name).read_bytes() for name in (WEIGHTS, META))
        made["teacher_model_sha256"] = hashlib.sha256(model_bytes).hexdigest()[:16]
    return made


def reused_demos(out: Path, made: dict[str, Any]) -> Demos | None:
    """The teacher's play already in ``out`` (a run stopped before its first checkpoint, or one copied from
    another training seed), if it was made with the settings ``made``; else None (and it is played again)."""
    if not (out / DEMOS).is_file() or not (out / DEMOS_MADE).is_file():
        return None
    try:
        recorded = json.loads((out / DEMOS_MADE).read_text(encoding="utf-8"))
    except json.JSONDecodeError:
        return None
    if recorded != made:
        print(f"{out / DEMOS}: made with other settings; the teacher plays again")
        return None
    print(f"the teacher's play from {out / DEMOS} (made with these settings)")
    return Demos.load(out / DEMOS)


def gaussian_nll(mu: torch.Tensor, log_sigma: torch.Tensor, target: torch.Tensor) -> torch.Tensor:
    """Mean Gaussian negative log-likelihood (without the constant) of ``target`` under (μ, σ = e^log σ)."""
    return (log_sigma + 0.5 * ((target - mu) / log_sigma.exp()) ** 2).mean()


def chosen_eta(policy: CandidatePolicy, obs: dict[str, torch.Tensor], action: torch.Tensor) -> tuple[
        torch.Tensor, torch.Tensor]:  # fmt: skip
    """The joint ETA head's (μ, log σ) of the chosen candidate of each row."""
    mu, log_sigma = policy.eta(obs)
    return mu.gather(1, action[:, None]).squeeze(1), log_sigma.gather(1, action[:, None]).squeeze(1)


def cloning_weights(gains: np.ndarray) -> np.ndarray:
    """Each demonstration's weight in cloning: 1, or for a row the deviation teacher labelled (a finite gain)
    its |gain| over the mean |gain| of such rows: a cost-sensitive label counts by what it is worth. (Where
    every gain is 0, nothing gives a scale: all count 1.)"""
    weights = np.ones(len(gains))
    labelled = np.isfinite(gains)
    size = np.abs(gains[labelled])
    if size.size and size.mean() > 0:
        weights[labelled] = size / size.mean()
    return weights


def teacher_cross_entropy(policy: CandidatePolicy, features: torch.Tensor, mask: torch.Tensor, action: torch.Tensor,
                          smoothing: float, weights: torch.Tensor | None = None) -> torch.Tensor:  # fmt: skip
    """The actor's mean cross-entropy to the teacher's action, smoothed: the target is 1 − ε on it and ε
    spread over the valid actions (masked actions get none); with ``weights``, each row counts by its weight."""
    logits = policy.mlp_extractor.forward_actor(features)  # type: ignore[operator]
    log_p = torch.log_softmax(logits.masked_fill(~mask, -1e8), dim=1).masked_fill(~mask, 0.0)
    target = smoothing * mask / mask.sum(dim=1, keepdim=True)
    target = target + (1.0 - smoothing) * torch.nn.functional.one_hot(action, mask.shape[1])
    per_row = -(target * log_p).sum(dim=1)
    return per_row.mean() if weights is None else (weights * per_row).mean()


def clone(policy: CandidatePolicy, demos: Demos, train: np.ndarray, meta: ModelMeta, return_scale: float,
          epochs: int, lr: float, seed: int, smoothing: float = 0.0, eta_weight: float = 0.0) -> None:  # fmt: skip
    """Behaviour cloning of the actor (cross-entropy to Pareto's action, smoothed over the valid actions so that
    the clone keeps some entropy to explore with) and the critic (MSE to the scaled discounted returns); with
    ``eta_weight`` > 0 also the joint ETA head (``eta_weight`` × NLL of the chosen orders' deliveries), so that
    what it injects from the first rollout on is a forecast, not an untrained head's noise."""
    gen = torch.Generator().manual_seed(seed)
    opt = torch.optim.Adam(policy.parameters(), lr=lr)
    idx = np.flatnonzero(train)
    cands = torch.as_tensor(demos.candidates[idx])
    globs = torch.as_tensor(normalise_global(demos.globals_[idx], meta))
    masks = torch.as_tensor(demos.masks[idx])
    actions = torch.as_tensor(demos.actions[idx])
    weights = torch.as_tensor(cloning_weights(demos.gains[idx]), dtype=torch.float32)
    targets = torch.as_tensor(demos.returns[idx] / return_scale, dtype=torch.float32)
    eta_targets = torch.as_tensor(demos.eta_targets[idx], dtype=torch.float32)
    for _ in range(epochs):
        for batch in torch.randperm(len(idx), generator=gen).split(256):  # type: ignore[no-untyped-call]
            obs = {"candidates": cands[batch], "global": globs[batch]}
            features = cast(torch.Tensor, policy.extract_features(obs, policy.features_extractor))
            imitation = teacher_cross_entropy(policy, features, masks[batch], actions[batch], smoothing, weights[batch])
            values = policy.value_net(policy.mlp_extractor.forward_critic(features)).squeeze(-1)  # type: ignore[arg-type]
            loss = imitation + torch.nn.functional.mse_loss(values, targets[batch])
            labelled = batch[torch.isfinite(eta_targets[batch])]
            if eta_weight > 0 and labelled.numel():
                mu, log_sigma = chosen_eta(policy, {"candidates": cands[labelled], "global": globs[labelled]},
                                           actions[labelled])  # fmt: skip
                loss = loss + eta_weight * gaussian_nll(mu, log_sigma, eta_targets[labelled])
            opt.zero_grad()
            loss.backward()  # type: ignore[no-untyped-call]
            opt.step()


def eta_fit(policy: CandidatePolicy, demos: Demos, rows: np.ndarray, meta: ModelMeta) -> dict[str, float]:
    """The joint ETA head against the planner on the labelled decisions in ``rows``: MAE [min] of the
    chosen order's delivery after the decision, and the head's NLL (10-minute units)."""
    idx = np.flatnonzero(rows & np.isfinite(demos.eta_targets))
    if idx.size == 0:
        return {"head_mae_min": math.nan, "planner_mae_min": math.nan, "head_nll": math.nan, "labels": 0}
    obs = {"candidates": torch.as_tensor(demos.candidates[idx]),
           "global": torch.as_tensor(normalise_global(demos.globals_[idx], meta))}  # fmt: skip
    action = torch.as_tensor(demos.actions[idx])
    target = torch.as_tensor(demos.eta_targets[idx], dtype=torch.float32)
    with torch.no_grad():
        mu, log_sigma = chosen_eta(policy, obs, action)
    planner = demos.candidates[idx, demos.actions[idx], CANDIDATE_FEATURES.index("eta_to_delivery")]
    minutes = TIME_SCALE_S / 60.0
    return {"head_mae_min": float((mu - target).abs().mean()) * minutes,
            "planner_mae_min": float(np.abs(planner - demos.eta_targets[idx]).mean()) * minutes,
            "head_nll": float(gaussian_nll(mu, log_sigma, target)), "labels": int(idx.size)}  # fmt: skip


def agreement(model: UetaModel, demos: Demos, rows: np.ndarray) -> float:
    """Share of the recorded decisions in ``rows`` on which the model picks Pareto's action."""
    idx = np.flatnonzero(rows)
    same = [
        model.act({"candidates": demos.candidates[i], "global": demos.globals_[i]}, demos.masks[i]) == demos.actions[i]
        for i in idx
    ]
    return float(np.mean(same)) if same else math.nan


def play_each(worlds: Sequence[World], config: EnvConfig, act: Any, seed: int = 0) -> list[dict[str, float]]:
    """The outcome return and on-time rate of ``act(decision) -> action`` on each of ``worlds`` (world ``d``
    with key seed + d)."""
    each = []
    for d, world in enumerate(worlds):
        env = DispatchEnv(world, config)
        env.reset(seed=seed + d)
        done = False
        while not done:
            _, _, done, _, _ = env.step(act(env.decision()))
        assert env.sim is not None
        k = episode_kpis(env.sim)
        each.append({"outcome_return": float(k["outcome_return"]), "on_time_rate": float(k["on_time_rate"])})
    return each


def play(worlds: Sequence[World], config: EnvConfig, act: Any, seed: int = 0) -> dict[str, float]:
    """Mean outcome return and on-time rate of ``act(decision) -> action`` over ``worlds``."""
    return mean_level(play_each(worlds, config, act, seed))


def mean_level(each: list[dict[str, float]]) -> dict[str, float]:
    """The mean outcome return and on-time rate over the worlds of :func:`play_each`'s answer."""
    return {key: float(np.mean([world[key] for world in each])) for key in ("outcome_return", "on_time_rate")}


def _make_env(days: list[Path], planning: list[Path], config: EnvConfig, fleets: tuple[float, ...],
              seed: int, contested_only: bool = False) -> DayPoolEnv:  # fmt: skip
    env = DayPoolEnv(days, planning, config, fleets, contested_only)
    env.reset(seed=seed)
    return env


def load_coverage(train_days: Sequence[World], val_days: Sequence[World]) -> dict[str, Any]:
    """How the training days' loads (orders a day) cover the validation days': their ranges, and the
    validation days heavier than every training day. A policy fitted on light days meets the overloaded
    ones untrained; the README's "More training days" section has the case that asked for this."""
    train, val = ([len(w.orders) for w in days] for days in (train_days, val_days))
    return {"train_orders": [min(train), max(train)], "val_orders": [min(val), max(val)],
            "val_days_heavier_than_every_train_day": sum(n > max(train) for n in val)}  # fmt: skip


def rl_config(quick: bool, overrides: dict[str, Any] | None) -> RLConfig:
    cfg = replace(RLConfig.quick() if quick else RLConfig(), **(overrides or {}))
    if cfg.teacher not in (*TEACHERS, MODEL_TEACHER):
        raise ConfigError("--teacher", "teacher", f"one of {', '.join((*TEACHERS, MODEL_TEACHER))}", cfg.teacher)
    if (cfg.teacher == MODEL_TEACHER) != (cfg.teacher_model is not None):
        raise ConfigError("--teacher-model", "teacher_model", f"a model folder with --teacher {MODEL_TEACHER}, "
                          "and only with it", cfg.teacher_model)  # fmt: skip
    if cfg.teacher_model is not None:
        check_teacher_model(Path(cfg.teacher_model), cfg)
    if cfg.selection not in SELECTIONS:
        raise ConfigError("--selection", "selection", f"one of {', '.join(SELECTIONS)}", cfg.selection)
    if cfg.selection == "paired" and cfg.val_days * len(cfg.fleets) < PAIRED_MIN_WORLDS:
        raise ConfigError("--val-days", "val_days", f"with --selection paired, at least {PAIRED_MIN_WORLDS} "
                          f"validation worlds (days × {len(cfg.fleets)} fleet(s))", cfg.val_days)  # fmt: skip
    if cfg.train_days > RL_VAL_SEED_BASE - RL_TRAIN_SEED_BASE:  # more would reach the validation days' seeds
        raise ConfigError("--train-days", "train_days", f"at most {RL_VAL_SEED_BASE - RL_TRAIN_SEED_BASE}",
                          cfg.train_days)  # fmt: skip
    return cfg


def check_teacher_model(folder: Path, cfg: RLConfig) -> None:
    """The model teacher's base must act on the training environment's candidates, decide only the contested
    decisions (those are the ones labelled) and leave the environment as it found it (no injection: a
    deviation's copy is taken after the base has acted)."""
    meta = UetaModel.load(folder, "--teacher-model").meta  # (a missing or corrupt model: its one-line error)
    wanted = {"top_k": cfg.top_k, "candidate_rule": "spread", "riders_per_order": cfg.riders_per_order,
              "contested_only": True, "inject": False}  # fmt: skip
    for name, value in wanted.items():
        if getattr(meta, name) != value:
            raise ConfigError(folder / META, name, f"{value!r} for --teacher-model (a model trained with "
                              "--contested-only --eta-lambda 0 on this run's candidates)",
                              getattr(meta, name))  # fmt: skip


def made_as(recorded: Path, settings: dict[str, Any], what: str, folder: Path) -> dict[str, Any]:
    """The settings a run folder was made with (``rl_config.json``), refused with a one-line error where they
    differ from ``settings`` in what was trained. The budget (``timesteps``: a run may train on) and the
    selection rule (it chooses among the points, asked again of a finished run) may differ; a setting the
    file lacks is the default it had before it existed."""
    from ueta_sumo.fingerprints import refuse_if_made_otherwise

    defaults = json.loads(json.dumps(asdict(RLConfig())))
    made = refuse_if_made_otherwise(recorded, settings, what, folder, may_differ=("timesteps", "selection"),
                                    defaults=defaults)  # fmt: skip
    return {"selection": defaults["selection"], **made}


def day_seeds(cfg: RLConfig) -> list[int]:
    """Every day a training run reads: the planning days, its training days and its validation days."""
    return [*(TRAINING_SEED_BASE + k for k in range(cfg.planning_days)),
            *(RL_TRAIN_SEED_BASE + k for k in range(cfg.train_days)),
            *(RL_VAL_SEED_BASE + k for k in range(cfg.val_days))]  # fmt: skip


def train_rl(scale: str, out: Path, days_root: Path, quick: bool = False, jobs: int = 2,
             overrides: dict[str, Any] | None = None, network: Path | None = None) -> dict[str, Any]:  # fmt: skip
    """The whole training run (see the module docstring); returns the summary written to ``training.json``.

    ``network``: the scale's network if not the repository's ``networks/<scale>.net.xml`` (a Ray
    worker's unpacked copy)."""
    from ueta_sumo.rl import require_rl

    require_rl()
    from sb3_contrib import MaskablePPO
    from stable_baselines3.common.callbacks import BaseCallback, CallbackList
    from stable_baselines3.common.vec_env import SubprocVecEnv, VecNormalize

    from ueta_sumo.config import load_config
    from ueta_sumo.fileio import write_text_atomic
    from ueta_sumo.pipeline import day_folder, make_days
    from ueta_sumo.rl.inject import InjectVecEnv
    from ueta_sumo.sumo.network import scale_network

    torch.set_num_threads(1)
    cfg = rl_config(quick, overrides)
    env_config = cfg.env_config()
    settings = json.loads(json.dumps({"scale": scale, **asdict(cfg)}))
    previous = out / "rl_config.json"
    if previous.is_file() and any((out / "checkpoints").glob("ppo_*_steps.zip")):
        # checkpoints resume only their own run; a run may be given more steps (its curve goes on)
        made = made_as(previous, settings, "the checkpoints", out)
        made_for = int(made["timesteps"])
        if made_for > cfg.timesteps:
            raise UetaError(f"{previous}: field 'timesteps': the checkpoints there are of a run of {made_for} steps, "
                            f"this run asks {cfg.timesteps}; ask at least {made_for} or use another --out")  # fmt: skip
        if made_for == cfg.timesteps and (out / "training.json").is_file():
            finished = cast(dict[str, Any], json.loads((out / "training.json").read_text()))
            if made["selection"] == cfg.selection:
                print(f"{out} holds this run, finished: kept as it is")
                return finished
            print(f"{out} holds this run, finished: the model kept chosen again, by the rule {cfg.selection!r}")
            finished["kept"] = keep_best(out, cfg.selection)
            write_text_atomic(out / "training.json", json.dumps(finished, indent=2) + "\n")
            write_text_atomic(previous, json.dumps(settings, indent=2) + "\n")
            return finished
    scale_config = load_config(scale)
    network = network or scale_network(scale_config)
    folder = days_root / scale_config.name
    planning_seeds = [TRAINING_SEED_BASE + k for k in range(cfg.planning_days)]
    train_seeds = [RL_TRAIN_SEED_BASE + k for k in range(cfg.train_days)]
    val_seeds = [RL_VAL_SEED_BASE + k for k in range(cfg.val_days)]
    make_days(scale_config, network, day_seeds(cfg), folder, jobs=jobs)
    planning = [day_folder(folder, s) for s in planning_seeds]
    train_days = [day_folder(folder, s) for s in train_seeds]
    day_worlds = [load_world(d, planning) for d in train_days]
    # every day in every fleet, fleet by fleet (so a world's day is its index modulo the number of days)
    train_worlds = [with_fleet(w, f) for f in cfg.fleets for w in day_worlds]
    val_day_worlds = [load_world(day_folder(folder, s), planning) for s in val_seeds]
    val_worlds = [with_fleet(w, f) for f in cfg.fleets for w in val_day_worlds]
    coverage = load_coverage(day_worlds, val_day_worlds)
    print(f"orders a day: training days {'–'.join(map(str, coverage['train_orders']))}, validation days "
          f"{'–'.join(map(str, coverage['val_orders']))} ({coverage['val_days_heavier_than_every_train_day']} "
          f"of {len(val_seeds)} heavier than every training day)")  # fmt: skip
    out.mkdir(parents=True, exist_ok=True)
    write_text_atomic(previous, json.dumps(settings, indent=2) + "\n")
    started = time.perf_counter()
    curve_path = out / "learning_curve.csv"

    def describe(mean: np.ndarray, var: np.ndarray) -> ModelMeta:
        return ModelMeta(cfg.top_k, "spread", cfg.riders_per_order, cfg.hidden,
                         tuple(map(float, mean)), tuple(map(float, var)), {}, cfg.obs_epsilon,
                         inject=cfg.eta_lambda > 0, contested_only=cfg.contested_only)  # fmt: skip

    norm = VecNormalize(
        SubprocVecEnv([partial(_make_env, train_days, planning, env_config, cfg.fleets, cfg.seed + i,
                               cfg.contested_only) for i in range(cfg.n_envs)]),
        norm_obs=True, norm_obs_keys=["global"], norm_reward=True, gamma=cfg.gamma, clip_obs=10.0,
        epsilon=cfg.obs_epsilon,
    )  # fmt: skip
    found = sorted((out / "checkpoints").glob("ppo_*_steps.zip"), key=checkpoint_steps)
    # a newest checkpoint without its record is one whose writing was cut: resume from the last one recorded
    # (with none recorded, the last is checked below and refused)
    checkpoints = [c for c in found if _checkpoint_record(c).is_file()] or found
    if checkpoints:  # the clone is in the checkpoint: no demonstrations to collect again
        print(f"resuming from {checkpoints[-1]}")
        resumed_at = checkpoint_steps(checkpoints[-1])
        started -= cut_curve_at(curve_path, resumed_at)  # the curve's clock goes on from where it stopped
        stats = checkpoints[-1].with_name(checkpoints[-1].stem.replace("ppo_", "ppo_vecnormalize_") + ".pkl")
        check_checkpoint(checkpoints[-1], stats)  # before anything of it is unpickled
        if stats.exists():
            norm = VecNormalize.load(str(stats), norm.venv)
        venv = InjectVecEnv(norm)
        model = MaskablePPO.load(str(checkpoints[-1]), env=venv, tensorboard_log=str(out / "tb"))
        bc_agreement = json.loads((out / "bc.json").read_text())["agreement"]
        anchor_demos = Demos.load(out / DEMOS) if cfg.anchor > 0 else None
    else:
        # --- warm start: clone the teacher ----------------------------------------------------
        print(f"behaviour cloning: {cfg.teacher} on {len(day_worlds)} training day(s) × {len(cfg.fleets)} fleet(s)")
        resumed_at = 0
        made = demos_made(scale_config, settings)
        demos = reused_demos(out, made)
        if demos is None:
            demos = collect_demos(train_worlds, env_config, cfg.gamma, cfg.teacher, cfg.contested_only, jobs,
                                  cfg.teacher_model)  # fmt: skip
            (out / DEMOS_MADE).unlink(missing_ok=True)  # (killed between the two writes: no record, no reuse)
            demos.save(out / DEMOS)  # (the anchor reads it, and a run stopped before its first checkpoint)
            write_text_atomic(out / DEMOS_MADE, json.dumps(made, indent=2) + "\n")
        held_out = demos.held_out(len(day_worlds))
        anchor_demos = demos if cfg.anchor > 0 else None
        glob_mean, glob_var = demos.globals_.mean(axis=0), demos.globals_.var(axis=0)
        return_scale = float(np.sqrt(demos.running_returns.var() + 1e-8))
        cloned_meta = describe(glob_mean, glob_var)
        norm.obs_rms["global"].mean, norm.obs_rms["global"].var = glob_mean.astype(np.float64), glob_var
        norm.obs_rms["global"].count = float(len(demos.actions))
        norm.ret_rms.var, norm.ret_rms.count = np.array(return_scale**2), float(len(demos.actions))
        venv = InjectVecEnv(norm)
        model = MaskablePPO(
            CandidatePolicy, venv, learning_rate=cfg.learning_rate, n_steps=cfg.n_steps, batch_size=cfg.batch_size,
            n_epochs=cfg.n_epochs, gamma=cfg.gamma, gae_lambda=cfg.gae_lambda, clip_range=cfg.clip_range,
            ent_coef=cfg.ent_coef, target_kl=cfg.target_kl, seed=cfg.seed, tensorboard_log=str(out / "tb"),
            policy_kwargs={"hidden": cfg.hidden}, verbose=0,
        )  # fmt: skip
        clone(
            cast(CandidatePolicy, model.policy),
            demos,
            ~held_out,
            cloned_meta,
            return_scale,
            cfg.bc_epochs,
            cfg.bc_lr,
            cfg.seed,
            cfg.bc_smoothing,
            eta_weight=cfg.eta_lambda,
        )
        bc_agreement = agreement(UetaModel(cast(CandidatePolicy, model.policy), cloned_meta), demos, held_out)
        head = eta_fit(cast(CandidatePolicy, model.policy), demos, held_out, cloned_meta)
        model.policy.train()
        write_text_atomic(out / "bc.json", json.dumps({"agreement": bc_agreement, "decisions": int(held_out.sum()),
                                                       **head}) + "\n")  # fmt: skip
        print(
            f"cloned: agrees with {cfg.teacher} on {bc_agreement:.1%} of {int(held_out.sum())} held-out decisions; "
            f"ETA head MAE {head['head_mae_min']:.2f} min against the planner's {head['planner_mae_min']:.2f} min"
        )

    # the evaluation's Pareto (its own candidates), and the teacher where it is not Pareto (a line on the
    # curve: has PPO added to the clone?); each world's return is kept, to pair a curve point with them
    pareto_each = play_each(val_worlds, EnvConfig(), Pareto().act)
    write_validation(out / PARETO_VALIDATION, pareto_each)
    pareto_level = mean_level(pareto_each)
    teacher_level = None
    base = teacher_base(cfg.teacher, cfg.teacher_model)  # whose level that is (the rollout teacher's base)
    if cfg.teacher != "pareto":
        # a heuristic on its own candidates (as evaluated), a model on the training run's (its own)
        teacher_each = play_each(val_worlds, env_config if cfg.teacher == MODEL_TEACHER else EnvConfig(), base.act)
        write_validation(out / TEACHER_VALIDATION, teacher_each)
        teacher_level = mean_level(teacher_each)
    level_of = base.name

    def current_model() -> UetaModel:
        meta = describe(norm.obs_rms["global"].mean, norm.obs_rms["global"].var)
        return UetaModel(cast(CandidatePolicy, model.policy), meta)

    class Curve(BaseCallback):  # type: ignore[misc]
        """Every ``eval_every`` steps: the greedy policy on the validation days, logged and written."""

        def __init__(self) -> None:
            super().__init__()
            self.next_eval = resumed_at + cfg.eval_every if resumed_at else 0  # not the checkpoint's point again

        def _on_step(self) -> bool:
            if self.num_timesteps >= self.next_eval:
                self.next_eval = self.num_timesteps + cfg.eval_every
                was_training = model.policy.training  # read first: UetaModel() puts the policy in eval mode
                ueta = current_model()
                each = play_each(val_worlds, env_config, _acting(ueta))
                level = mean_level(each)
                model.policy.train(was_training)
                self.logger.record("eval/outcome_return", level["outcome_return"])
                self.logger.record("eval/on_time_rate", level["on_time_rate"])
                # the checkpoint of exactly the policy (and normalisation) evaluated: resumable, and a
                # candidate for the model kept
                # (the statistics first: a run resumes from the last zip, which must have them)
                (out / "checkpoints").mkdir(exist_ok=True)
                # (its returns by world first too: a point whose checkpoint is on disk has them)
                write_validation(out / "checkpoints" / f"ppo_validation_{self.num_timesteps}_steps.json", each)
                norm.save(str(out / "checkpoints" / f"ppo_vecnormalize_{self.num_timesteps}_steps.pkl"))
                model.save(out / "checkpoints" / f"ppo_{self.num_timesteps}_steps.zip")
                record_checkpoint(out / "checkpoints" / f"ppo_{self.num_timesteps}_steps.zip",
                                  out / "checkpoints" / f"ppo_vecnormalize_{self.num_timesteps}_steps.pkl")  # fmt: skip
                append_curve(curve_path, self.num_timesteps, time.perf_counter() - started, level, pareto_level)
            return True

    class EtaHead(BaseCallback):  # type: ignore[misc]
        """Collects delivery-time labels as they arrive; trains the ETA head after each rollout."""

        def __init__(self) -> None:
            super().__init__()
            self.labels: list[EtaLabel] = []
            self.rng = np.random.default_rng(cfg.seed)

        def _on_step(self) -> bool:
            for info in self.locals["infos"]:
                self.labels.extend(info.get("eta_labels", ()))
            self.labels = self.labels[-20_000:]
            return True

        def _on_rollout_end(self) -> None:
            if cfg.eta_lambda <= 0 or len(self.labels) < cfg.batch_size:
                return
            policy = cast(CandidatePolicy, model.policy)
            losses = []
            for _ in range(cfg.eta_steps):
                pick = self.rng.choice(len(self.labels), cfg.batch_size, replace=False)
                batch = [self.labels[i] for i in pick]
                obs = {
                    "candidates": torch.as_tensor(np.stack([b[0]["candidates"] for b in batch])),
                    "global": torch.as_tensor(
                        np.stack([norm.normalize_obs({"global": b[0]["global"]})["global"] for b in batch]),
                        dtype=torch.float32,
                    ),
                }
                action = torch.as_tensor([b[1] for b in batch])
                target = torch.as_tensor([b[2] for b in batch], dtype=torch.float32)
                nll = gaussian_nll(*chosen_eta(policy, obs, action), target)
                policy.optimizer.zero_grad()
                (cfg.eta_lambda * nll).backward()  # type: ignore[no-untyped-call]
                policy.optimizer.step()
                losses.append(float(nll.detach()))
            self.logger.record("eta/nll", float(np.mean(losses)))

    class TeacherAnchor(BaseCallback):  # type: ignore[misc]
        """After each rollout, ``anchor_steps`` steps of ``anchor`` × the cloning cross-entropy on the teacher's
        demonstrations (kickstarting): PPO's steps move the policy, these pull it back towards the teacher."""

        def __init__(self, demos: Demos) -> None:
            super().__init__()
            rows = np.flatnonzero(~demos.held_out(len(day_worlds)))
            self.cands = torch.as_tensor(demos.candidates[rows])
            self.globs = demos.globals_[rows]
            self.masks, self.actions = torch.as_tensor(demos.masks[rows]), torch.as_tensor(demos.actions[rows])
            self.weights = torch.as_tensor(cloning_weights(demos.gains[rows]), dtype=torch.float32)
            self.rng = np.random.default_rng(cfg.seed + 1)

        def _on_step(self) -> bool:
            return True

        def _on_rollout_end(self) -> None:
            policy = cast(CandidatePolicy, model.policy)
            losses = []
            for _ in range(cfg.anchor_steps):
                pick = self.rng.choice(len(self.actions), min(cfg.batch_size, len(self.actions)), replace=False)
                glob = norm.normalize_obs({"global": self.globs[pick]})["global"]  # as the policy sees them now
                obs = {"candidates": self.cands[pick], "global": torch.as_tensor(glob, dtype=torch.float32)}
                features = policy.features_extractor(obs)  # sb3's preprocessing of a Box is the identity
                loss = teacher_cross_entropy(policy, features, self.masks[pick], self.actions[pick], cfg.bc_smoothing,
                                             self.weights[pick])  # fmt: skip
                policy.optimizer.zero_grad()
                (cfg.anchor * loss).backward()  # type: ignore[no-untyped-call]
                policy.optimizer.step()
                losses.append(float(loss.detach()))
            self.logger.record("anchor/cross_entropy", float(np.mean(losses)))

    if cfg.eta_lambda > 0:
        venv.policy = cast(CandidatePolicy, model.policy)  # Algorithm 2, line 12, during the rollouts
    callbacks = CallbackList([Curve(), EtaHead(), *([TeacherAnchor(anchor_demos)] if anchor_demos is not None else [])])
    remaining = max(0, cfg.timesteps - model.num_timesteps)
    print(f"PPO: {remaining} steps on {cfg.n_envs} processes (TensorBoard: tensorboard --logdir {out / 'tb'})")
    model.learn(remaining, callback=callbacks, progress_bar=True, reset_num_timesteps=not checkpoints)
    wall_s = time.perf_counter() - started
    final = current_model()
    meta = replace(final.meta, extra={"scale": scale, "train_seeds": train_seeds, "eta_lambda": cfg.eta_lambda,
                                      "timesteps": int(model.num_timesteps), "bc_agreement": bc_agreement})  # fmt: skip
    save_model(out / LAST, cast(CandidatePolicy, model.policy), meta)
    venv.close()
    summary: dict[str, Any] = {
        "scale": scale, "wall_s": round(wall_s, 1), "timesteps": int(model.num_timesteps),
        "fleets": list(cfg.fleets), "injected_in_rollouts": venv.injected, "bc_agreement": bc_agreement,
        "pareto_validation": pareto_level, "teacher": cfg.teacher, "teacher_validation": teacher_level,
        "teacher_level_of": level_of, "load_coverage": coverage,
    }  # fmt: skip
    each = play_each(val_worlds, env_config, _acting(UetaModel.load(out / LAST)))
    write_validation(out / LAST / VALIDATION, each)
    summary["ueta_validation"] = mean_level(each)
    # the last point is the last policy (PPO updates once more after the last evaluation)
    append_curve(curve_path, int(model.num_timesteps), wall_s, summary["ueta_validation"], pareto_level)
    summary["kept"] = keep_best(out, cfg.selection)
    write_text_atomic(out / "training.json", json.dumps(summary, indent=2) + "\n")
    plot_curve(curve_path, out / "learning_curve.png", {} if teacher_level is None else
               {level_of: teacher_level["outcome_return"]})  # fmt: skip
    return summary


LAST = "last"  # the last policy of a run, beside the model kept
VALIDATION = "validation.json"  # a curve point's outcome return on each validation world (the paired selection's)
PARETO_VALIDATION, TEACHER_VALIDATION = "pareto_validation.json", "teacher_validation.json"  # theirs, the same
SELECTIONS = ("best", "paired")
PAIRED_MIN_WORLDS = 10  # fewer cannot reach p < 0.05 over a handful of points (one-sided Wilcoxon: p ≥ 2^-n)
PAIRED_ALPHA = 0.05


def write_validation(path: Path, each: list[dict[str, float]]) -> None:
    from ueta_sumo.fileio import write_text_atomic

    write_text_atomic(path, json.dumps({"outcome_return": [world["outcome_return"] for world in each]}) + "\n")


def read_validation(path: Path) -> np.ndarray:
    if not path.is_file():
        raise UetaError(f"{path}: missing: --selection paired needs each curve point's validation returns "
                        f"(written by runs since it exists)")  # fmt: skip
    try:
        return np.asarray(json.loads(path.read_text(encoding="utf-8"))["outcome_return"], dtype=float)
    except (json.JSONDecodeError, KeyError, TypeError, ValueError) as exc:
        raise UetaError(f"{path}: field 'outcome_return': expected a list of numbers ({exc!r})") from None


def paired_choice(points: Sequence[tuple[int, np.ndarray]], alpha: float = PAIRED_ALPHA) -> tuple[int, list[
        dict[str, Any]]]:  # fmt: skip
    """The paired selection: of ``points`` (steps, outcome return on each validation world; the first is the
    clone), the clone, unless later points beat it on the same worlds with a one-sided Wilcoxon signed-rank
    p below ``alpha`` over their number (Bonferroni): then the passing point of the best mean gain. Returns
    the index of the point kept (the last policy may share the last evaluation's step count) and each later
    point's test.

    Why: the validation worlds' noise is larger than the gains PPO makes (adjacent points differ by 10–60,
    clones of one teacher by 46), so the best of several means mostly picks noise."""
    from scipy.stats import wilcoxon

    (_, clone), later = points[0], points[1:]
    tests = []
    for index, (steps, returns) in enumerate(later, start=1):
        if returns.shape != clone.shape:
            raise UetaError(f"curve point at {steps} steps: {returns.size} validation worlds, the clone's {clone.size}")
        diff = returns - clone
        p = 1.0 if not np.any(diff) else float(wilcoxon(diff, alternative="greater").pvalue)
        tests.append({"point": index, "timesteps": steps, "mean_gain": float(diff.mean()), "wilcoxon_p": p})
    passing = [t for t in tests if t["wilcoxon_p"] < alpha / max(1, len(tests))]
    kept = max(passing, key=lambda t: (t["mean_gain"], -t["point"]))["point"] if passing else 0
    return int(kept), tests


def keep_best(out: Path, selection: str = "best") -> dict[str, Any]:
    """Write the model of the learning curve's best validation point to ``out`` (see the module doc, 6), or
    with ``selection="paired"`` the point :func:`paired_choice` keeps.

    A curve point at t steps is the checkpoint saved with its evaluation (``ppo_<t>_steps``), or the
    last policy (``out/last``) for the curve's last point. Points without one on disk are skipped."""
    import shutil

    import pandas as pd

    curve = pd.read_csv(out / "learning_curve.csv")
    saved = {checkpoint_steps(p): p for p in (out / "checkpoints").glob("ppo_*_steps.zip")}
    candidates: list[tuple[float, int, int | None]] = []
    rows = list(zip(curve["timesteps"].astype(int).tolist(), curve["outcome_return"].tolist(), strict=True))
    for row, (steps, value) in enumerate(rows):
        # the last row is the last policy, even where an evaluation fell on the same step count
        if row == len(rows) - 1:
            candidates.append((float(value), steps, None))
        elif steps in saved:
            candidates.append((float(value), steps, steps))
    tests: list[dict[str, Any]] = []
    if selection == "paired":
        first = int(curve["timesteps"].iloc[0])
        if candidates[0][2] != first:  # the clone is the curve's first point; without it there is no baseline
            raise UetaError(f"{out / 'checkpoints'}: the clone's checkpoint (ppo_{first}_steps.zip) is missing: "
                            f"--selection paired compares every point with it")  # fmt: skip
        files = [out / LAST / VALIDATION if c is None else out / "checkpoints" / f"ppo_validation_{c}_steps.json"
                 for _, _, c in candidates]  # fmt: skip
        kept_at, tests = paired_choice([(c[1], read_validation(f)) for c, f in zip(candidates, files, strict=True)])
        for test in tests:  # which policy each test was of: a checkpoint's, or the last policy's
            test["last_policy"] = candidates[int(test["point"])][2] is None
        level, steps, checkpoint = candidates[kept_at]
    else:
        level, steps, checkpoint = max(candidates, key=lambda c: (c[0], -c[1]))  # the earliest of equal best
    if checkpoint is None:
        for name in (WEIGHTS, META):
            shutil.copyfile(out / LAST / name, out / name)
    else:
        write_checkpoint_model(out, checkpoint, out)
    kept: dict[str, Any] = {"timesteps": steps, "checkpoint": checkpoint, "validation_outcome_return": level}
    return kept | ({"rule": "paired", "tests": tests} if selection == "paired" else {})


def _checkpoint_record(zipped: Path) -> Path:
    return zipped.with_name(zipped.stem + ".sha256.json")


def record_checkpoint(zipped: Path, stats: Path) -> None:
    """Write the sha256 of a checkpoint's files (SB3's zip and VecNormalize's pickle) beside them."""
    from ueta_sumo.fileio import write_text_atomic

    digests = {p.name: file_sha256(p) for p in (zipped, stats) if p.is_file()}
    write_text_atomic(_checkpoint_record(zipped), json.dumps(digests, indent=2) + "\n")


def check_checkpoint(zipped: Path, stats: Path) -> None:
    """Refuse a checkpoint whose files are not those the run wrote (:func:`record_checkpoint`), before SB3 and
    pickle read them: both can run code from a crafted file. This catches a damaged, swapped or edited
    checkpoint; it cannot stop someone who rewrites the record too (a training folder is trusted data)."""
    record = _checkpoint_record(zipped)
    try:
        digests = json.loads(record.read_text(encoding="utf-8"))
    except (OSError, ValueError):
        raise UetaError(
            f"{record}: missing or unreadable: the checkpoint {zipped.name} is not resumed (nothing "
            f"says it is the one this run wrote); delete {zipped.parent} to start over"
        ) from None
    for path in (zipped, stats):
        if path.is_file() and digests.get(path.name) != file_sha256(path):
            raise UetaError(f"{path}: not the file this run wrote (its sha256 differs from {record.name}); it is "
                            f"not unpickled: delete {zipped.parent} to start over")  # fmt: skip


def write_checkpoint_model(out: Path, steps: int, dest: Path) -> None:
    """Write checkpoint ``ppo_<steps>_steps`` of the run in ``out`` (its policy, with the normalisation saved
    beside it) as a model folder ``dest``, which ``ueta evaluate --rl-model`` reads.
    ``scripts/studies/export_checkpoint.py`` does it for any curve point, the clone's (the first) for instance."""
    import pickle

    from stable_baselines3.common.save_util import load_from_zip_file

    zipped = out / "checkpoints" / f"ppo_{steps}_steps.zip"
    stats = out / "checkpoints" / f"ppo_vecnormalize_{steps}_steps.pkl"
    for path in (zipped, stats, out / LAST / META):
        if not path.is_file():
            raise UetaError(f"{path}: missing (a finished run's checkpoint and its normalisation are needed)")
    last_meta = json.loads((out / LAST / META).read_text())
    check_checkpoint(zipped, stats)
    _, params, _ = load_from_zip_file(zipped, device="cpu")
    with stats.open("rb") as fh:
        rms = pickle.load(fh).obs_rms["global"]
    meta = ModelMeta(**{**last_meta, "global_mean": tuple(map(float, rms.mean)),
                        "global_var": tuple(map(float, rms.var)),
                        "extra": {**last_meta["extra"], "timesteps": steps}})  # fmt: skip
    policy = make_policy_net(meta.top_k, meta.hidden)
    policy.load_state_dict(cast(dict[str, Any], params["policy"]))
    save_model(dest, policy, meta)


def checkpoint_steps(path: Path) -> int:
    """The step count of a checkpoint ``ppo_<steps>_steps.zip``."""
    return int(path.stem.split("_")[1])


def cut_curve_at(path: Path, timesteps: int) -> float:
    """Cut the learning curve back to the evaluation of the checkpoint at ``timesteps`` (atomically) and
    return the wall time recorded there (0 without a curve).

    What follows that evaluation, a finished run's last policy too (which may share its step count),
    belongs to a path a resumed run does not take again. A run killed between saving a checkpoint and
    writing its point has no such row: the curve then ends at its last point before."""
    from ueta_sumo.fileio import write_text_atomic

    if not path.exists():
        return 0.0
    with path.open(newline="") as fh:
        rows = list(csv.reader(fh))
    kept = [rows[0]]
    for row in filter(None, rows[1:]):  # (a blank line is no point)
        if int(row[0]) > timesteps:
            break
        kept.append(row)
        if int(row[0]) == timesteps:
            break
    if len(kept) < len(rows):
        text = io.StringIO()
        csv.writer(text).writerows(kept)
        write_text_atomic(path, text.getvalue())
    return float(kept[-1][rows[0].index("wall_s")]) if len(kept) > 1 else 0.0


def append_curve(path: Path, timesteps: int, wall_s: float, level: dict[str, float], pareto: dict[str, float]) -> None:
    """One evaluation of the learning curve: UETA's validation level and Pareto's on the same days."""
    new = not path.exists()
    with path.open("a", newline="") as fh:
        writer = csv.writer(fh)
        if new:
            writer.writerow(["timesteps", "wall_s", "outcome_return", "on_time_rate", "pareto_outcome_return",
                             "pareto_on_time_rate"])  # fmt: skip
        writer.writerow([timesteps, round(wall_s, 1), level["outcome_return"], level["on_time_rate"],
                         pareto["outcome_return"], pareto["on_time_rate"]])  # fmt: skip


def _acting(model: UetaModel) -> Any:
    """The model as a policy that waits when it cannot act (validation play during training)."""
    return UetaPolicy(model, fallback=Wait()).act


def plot_curve(csv_path: Path, png: Path, levels: dict[str, float] | None = None) -> None:
    """The learning curve: UETA's validation outcome return against Pareto's level (and other ``levels``)."""
    if not csv_path.exists():
        return
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import pandas as pd

    from ueta_sumo.fileio import atomic_path

    curve = pd.read_csv(csv_path)
    fig, ax = plt.subplots(figsize=(6, 3.6))
    ax.plot(curve.timesteps, curve.outcome_return, marker="o", label="UETA (greedy action)")
    ax.axhline(float(curve.pareto_outcome_return.iloc[0]), color="k", ls="--", label="Pareto")
    for name, level in (levels or {}).items():
        ax.axhline(level, ls=":", label=name)
    ax.xaxis.set_major_formatter(lambda x, _: f"{x / 1000:.0f}k")
    ax.set_xlabel("PPO timesteps (after cloning)")
    ax.set_ylabel("outcome return, validation days")
    ax.legend(fontsize=8)
    fig.tight_layout()
    with atomic_path(png) as tmp:
        fig.savefig(tmp, dpi=110)
    plt.close(fig)
