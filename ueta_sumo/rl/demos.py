"""The teacher's demonstrations: a heuristic plays every training world, step by step, for cloning.

The teacher chooses among the training environment's own candidates (*spread*), so its
every choice is an action of the policy cloned. Each row keeps the observation, the mask,
the action, the discounted outcome return from that step on (the critic's target), the
running return VecNormalize's reward scale starts from, and the chosen order's delivery
after the decision (the ETA head's label, known once the day is over).

The play is kept in the run folder (``demos.npz``) with the settings it depends on
(``demos.json``): a run stopped before its first checkpoint, or another training seed of
the same settings, clones from it instead of playing again (the teachers are deterministic).
"""

from __future__ import annotations

import json
import math
from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass, fields
from functools import partial
from pathlib import Path
from typing import Any

import numpy as np

from ueta_sumo.env.dispatch_env import DispatchEnv, EnvConfig
from ueta_sumo.env.observation import CANDIDATE_FEATURES, TIME_SCALE_S
from ueta_sumo.errors import UetaError
from ueta_sumo.rl.config import TEACHERS
from ueta_sumo.sim.simulator import OrderStatus
from ueta_sumo.sim.world import World

DEMOS = "demos.npz"  # the teacher's play, which a run started again clones from
DEMOS_MADE = "demos.json"  # the settings the teacher's play depends on (demos are reused only where they match)
# (the seed is not one of them: the teachers are deterministic, so training seeds may share one play)
DEMO_SETTINGS = ("train_days", "planning_days", "top_k", "riders_per_order", "gamma", "fleets", "teacher")
DEMOS_VERSION = 1  # raise it when a teacher, the environment or the observation changes what a play records


@dataclass
class Demos:
    """The teacher's play: observations, masks, actions, and discounted outcome returns (one row a decision)."""

    candidates: np.ndarray
    globals_: np.ndarray
    masks: np.ndarray
    actions: np.ndarray
    returns: np.ndarray
    running_returns: np.ndarray  # VecNormalize's running discounted return, to seed its scale
    day: np.ndarray  # the world's index (fleet by fleet, day by day)
    eta_targets: np.ndarray  # the chosen order's delivery after the decision [10 min]; NaN: none (wait, undelivered)

    def save(self, path: Path) -> None:
        from ueta_sumo.fileio import atomic_path

        with atomic_path(path) as tmp, tmp.open("wb") as f:
            np.savez(f, **asdict(self))

    @classmethod
    def load(cls, path: Path) -> Demos:
        if not path.is_file():
            raise UetaError(f"{path}: the teacher's demonstrations are missing")
        with np.load(path) as data:  # (a play written by a removed teacher holds more columns: not read)
            return cls(**{field.name: data[field.name] for field in fields(cls)})

    def held_out(self, n_days: int) -> np.ndarray:
        """The last of ``n_days`` training days, in every fleet (row ``day`` is a world index: fleet by fleet,
        day by day): the rows that measure the clone's agreement, never cloned."""
        return self.day % n_days == n_days - 1 if n_days > 1 else np.zeros(len(self.day), bool)


def pareto_action(obs: dict[str, np.ndarray], mask: np.ndarray) -> int:
    """The row the observation marks as the Pareto policy's choice (wait when there is none)."""
    valid = np.flatnonzero(mask[:-1])
    if valid.size == 0:
        return int(mask.size - 1)
    return int(valid[np.argmax(obs["candidates"][valid, CANDIDATE_FEATURES.index("pareto_choice")])])


def teacher_act(teacher: str) -> Callable[[DispatchEnv, dict[str, np.ndarray]], int]:
    """The teacher acting in the training env, on the env's own candidates (so within its action space).
    Pareto's choice is read off the observation, which marks it."""
    if teacher == "pareto":
        return lambda env, obs: pareto_action(obs, env.action_masks())
    policy = TEACHERS[teacher]()
    return lambda env, obs: policy.act(env.decision())


def collect_demos(worlds: Sequence[World], config: EnvConfig, gamma: float, teacher: str = "pareto",
                  jobs: int = 1) -> Demos:  # fmt: skip
    """One episode of the teacher per world (its choice is always among the candidates), step by step. World
    ``d`` is played with key ``d``; ``jobs`` > 1 plays the worlds in that many processes, with the same result."""
    from tqdm import tqdm

    tasks = [(d, world, config, gamma, teacher) for d, world in enumerate(worlds)]
    days = partial(tqdm, total=len(tasks), desc=f"{teacher} plays", unit="day", leave=False, disable=len(tasks) < 2)
    if jobs <= 1 or len(worlds) <= 1:
        parts = list(days(_teacher_day(*task) for task in tasks))
    else:
        from ueta_sumo.workers import run_parallel

        parts = list(days(run_parallel(_teacher_day, tasks, jobs)))
    parts = sorted((p for p in parts if len(p.day)), key=lambda p: int(p.day[0]))  # (a day may ask nothing)
    if not parts:
        raise UetaError(f"the teacher {teacher} made no decision on the {len(worlds)} training world(s)")
    return Demos(**{field.name: np.concatenate([getattr(p, field.name) for p in parts]) for field in fields(Demos)})


def _teacher_day(d: int, world: World, config: EnvConfig, gamma: float, teacher: str) -> Demos:
    """The teacher's play of one world (key ``d``), as :func:`collect_demos` returns it."""
    act = teacher_act(teacher)
    rows: dict[str, list[Any]] = {k: [] for k in ("c", "g", "m", "a", "r", "d", "eta")}
    env = DispatchEnv(world, config)
    obs, _ = env.reset(seed=d)
    done = False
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
        rows["r"].append(r)
        rows["d"].append(done)
    assert env.sim is not None
    for row, order, t_decided in chosen:
        record = env.sim.records[order]
        if record.status == OrderStatus.DELIVERED:
            rows["eta"][row] = (record.t_delivered_s - t_decided) / TIME_SCALE_S
    returns, running = discounted_returns(np.array(rows["r"]), np.array(rows["d"]), gamma)
    return Demos(np.array(rows["c"]), np.array(rows["g"]), np.array(rows["m"]), np.array(rows["a"], dtype=np.int64),
                 returns, running, np.full(len(rows["a"]), d), np.array(rows["eta"]))  # fmt: skip


def discounted_returns(rewards: np.ndarray, dones: np.ndarray, gamma: float) -> tuple[np.ndarray, np.ndarray]:
    """Each step's discounted return to the episode's end (the critic's target), and the running discounted
    return from the episode's start (what VecNormalize's reward scale tracks)."""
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
    return returns, running


def demos_made(scale_config: Any, settings: dict[str, Any]) -> dict[str, Any]:
    """What the teacher's play depends on: the scale's configuration (its days and riders), the run's settings
    in ``DEMO_SETTINGS``, the features observed and the code's ``DEMOS_VERSION``."""
    import hashlib

    from ueta_sumo.env.observation import GLOBAL_FEATURES

    scale_text = json.dumps(asdict(scale_config), sort_keys=True, default=str)
    return {"scale": settings["scale"], "scale_sha256": hashlib.sha256(scale_text.encode()).hexdigest()[:16],
            **{k: settings[k] for k in DEMO_SETTINGS}, "features": [*CANDIDATE_FEATURES, *GLOBAL_FEATURES],
            "version": DEMOS_VERSION}  # fmt: skip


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


def teacher_demos(out: Path, made: dict[str, Any], worlds: Sequence[World], config: EnvConfig, gamma: float,
                  teacher: str, jobs: int) -> Demos:  # fmt: skip
    """The teacher's play of ``worlds``: reused from ``out`` where it was made with ``made``, else played
    and kept there."""
    from ueta_sumo.fileio import write_text_atomic

    demos = reused_demos(out, made)
    if demos is None:
        demos = collect_demos(worlds, config, gamma, teacher, jobs)
        (out / DEMOS_MADE).unlink(missing_ok=True)  # (killed between the two writes: no record, no reuse)
        demos.save(out / DEMOS)
        write_text_atomic(out / DEMOS_MADE, json.dumps(made, indent=2) + "\n")
    return demos
