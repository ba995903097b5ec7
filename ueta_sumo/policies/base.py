"""The Policy protocol and the scores heuristics rank candidates by."""

from __future__ import annotations

from dataclasses import replace
from typing import Protocol

import numpy as np
import numpy.typing as npt

from ueta_sumo.dispatch.pareto import non_dominated
from ueta_sumo.env.dispatch_env import Decision, EnvConfig

__all__ = ["Policy", "env_config_for", "kernel_beta_of", "non_dominated", "reward_score"]


class Policy(Protocol):
    """Chooses an action index (a candidate, or ``decision.wait_action``) for a decision.

    A policy's candidate generation is part of the method: it may have ``kernel_beta``
    (the risk weight β its kernel ranks candidates with), ``candidate_rule``,
    ``riders_per_order``, ``top_k``, ``reopt`` and ``ortools`` (see :class:`~ueta_sumo.env.dispatch_env.EnvConfig`);
    :func:`env_config_for` applies them.
    The yardsticks never change with them.
    """

    name: str

    def act(self, decision: Decision) -> int: ...


def kernel_beta_of(policy: Policy) -> float | None:
    """The β a policy's candidates are ranked with, or None for the environment's."""
    beta = getattr(policy, "kernel_beta", None)
    return None if beta is None else float(beta)


def env_config_for(policy: Policy, base: EnvConfig) -> EnvConfig:
    """``base`` with the policy's own candidate generation (kernel β, candidate rule)."""
    config = base
    beta = kernel_beta_of(policy)
    if beta is not None:
        config = replace(config, kernel=replace(config.kernel, beta=beta))
    for name in (
        "candidate_rule",
        "riders_per_order",
        "top_k",
        "reopt",
        "ortools",
    ):  # settings that are part of the method
        value = getattr(policy, name, None)
        if value is not None:
            config = replace(config, **{name: value})
    return config


def reward_score(decision: Decision, alpha: float, beta: float, risk_in_cost: bool = True) -> npt.NDArray[np.float64]:
    """The reward-shaped score of each candidate (Algorithm 1, l.20) under the *policy's* α and β.

    With ``risk_in_cost=False`` the kernel's risk term ``β_kernel Δσ`` is taken out of ΔC
    too (nothing to take when the kernel already ranked with β = 0, as the Ablation's does).
    """
    c = decision.candidates
    delta_cost = c.delta_cost if risk_in_cost else c.delta_cost - decision.kernel_beta * c.delta_sigma
    weights = replace(decision.reward, alpha=alpha, beta=beta)
    return weights.dispatch(delta_cost, c.eta_mu_s - decision.now_s, c.eta_sigma_s)
