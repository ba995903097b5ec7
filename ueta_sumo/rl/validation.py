"""The validation days: how a policy scores on them, and how the training days' loads cover theirs.

The validation days (seeds 2100…, never evaluated) are where a run is measured while it
trains: the learning curve's points, the heuristics' levels beside them, and the point kept.
A world ``d`` is played with the random-number key ``seed + d``, the same for every policy.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any

import numpy as np

from ueta_sumo.env.dispatch_env import Decision, DispatchEnv, EnvConfig
from ueta_sumo.policies.base import Policy
from ueta_sumo.policies.heuristics import Wait
from ueta_sumo.rl.model import UetaModel
from ueta_sumo.rl.policy import UetaPolicy
from ueta_sumo.sim.kpis import episode_kpis
from ueta_sumo.sim.world import World

Act = Callable[[Decision], int]


def play_each(worlds: Sequence[World], config: EnvConfig, act: Act, seed: int = 0) -> list[dict[str, float]]:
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


def mean_level(each: list[dict[str, float]]) -> dict[str, float]:
    """The mean outcome return and on-time rate over the worlds of :func:`play_each`'s answer."""
    return {key: float(np.mean([world[key] for world in each])) for key in ("outcome_return", "on_time_rate")}


def play(worlds: Sequence[World], config: EnvConfig, act: Act, seed: int = 0) -> dict[str, float]:
    """Mean outcome return and on-time rate of ``act(decision) -> action`` over ``worlds``."""
    return mean_level(play_each(worlds, config, act, seed))


def heuristic_level(policy: Policy, worlds: Sequence[World]) -> dict[str, float]:
    """A heuristic's mean level on ``worlds``, on its own candidates (as it is evaluated)."""
    return play(worlds, EnvConfig(), policy.act)


def acting(model: UetaModel) -> Act:
    """The model as a policy that waits when it cannot act (validation play during training)."""
    return UetaPolicy(model, fallback=Wait()).act


def load_coverage(train_days: Sequence[World], val_days: Sequence[World]) -> dict[str, Any]:
    """How the training days' loads (orders a day) cover the validation days': their ranges, and the
    validation days heavier than every training day. A policy fitted on light days meets the overloaded
    ones untrained; the README's "More training days" section has the case that asked for this."""
    train, val = ([len(w.orders) for w in days] for days in (train_days, val_days))
    return {"train_orders": [min(train), max(train)], "val_orders": [min(val), max(val)],
            "val_days_heavier_than_every_train_day": sum(n > max(train) for n in val)}  # fmt: skip
