"""The reward of Algorithm 1 (lines 12–21), every coefficient in one place.

Times enter the reward in **minutes** (``time_unit_s = 60``): with ΔC, μ and σ in
seconds the thesis's ``0.01 ΔC`` would swamp the ``+1`` of a dispatch.

* dispatch: ``r = 1 − w_ΔC ΔC − α μ − β σ + b_disp``, with μ the predicted time until
  the order's delivery and σ its std (the candidate's ``eta_mu_s − now``, ``eta_sigma_s``);
* wait: ``r = r_wait``; an invalid action: ``r = r_inv`` (and it acts as wait);
* whenever time advances: ``− b_rep × (orders rejected) − b_backlog × (orders still pending)``.

Every method is scored with the same :class:`RewardConfig`. ΔC enters it with the
yardstick's own risk weight ``cost_beta``, whatever β the method's kernel ranked its
candidates with (ΔC is linear in Δσ, so the environment re-prices it exactly): a
method's *decision* weights — the Ablation's β = 0 — live in the policy and its kernel.

This is the thesis's reward, built from *planned* quantities at dispatch time; the
primary yardstick is the outcome return (:mod:`ueta_sumo.dispatch.outcome`).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TypeVar

import numpy as np
import numpy.typing as npt

from ueta_sumo.errors import ConfigError

Num = TypeVar("Num", float, npt.NDArray[np.float64])


@dataclass(frozen=True)
class RewardConfig:
    delta_cost_weight: float = 0.01  # per minute of ΔC
    alpha: float = 0.01  # per minute of predicted time to delivery μ
    beta: float = 0.01  # per minute of its std σ
    b_disp: float = 0.0  # bonus per dispatch
    b_rep: float = 1.0  # penalty per rejected order
    b_backlog: float = 0.01  # penalty per pending order at each epoch
    r_wait: float = 0.0
    r_inv: float = -1.0
    time_unit_s: float = 60.0
    cost_beta: float = 0.5  # β of the ΔC in the reward (the kernel's default risk weight)

    def __post_init__(self) -> None:
        for name in ("delta_cost_weight", "alpha", "beta", "b_rep", "b_backlog", "cost_beta"):
            if getattr(self, name) < 0:
                raise ConfigError("<reward>", name, "a weight >= 0", getattr(self, name))
        if self.time_unit_s <= 0:
            raise ConfigError("<reward>", "time_unit_s", "a time > 0 s", self.time_unit_s)

    def dispatch(self, delta_cost_s: Num, mu_s: Num, sigma_s: Num) -> Num:
        """Reward of dispatching a candidate (lines 17–21, before the advance terms); elementwise on arrays."""
        u = self.time_unit_s
        return (
            1.0
            - self.delta_cost_weight * delta_cost_s / u
            - self.alpha * mu_s / u
            - self.beta * sigma_s / u
            + self.b_disp
        )

    def advance(self, rejected: int, pending: int) -> float:
        """Reward of time moving on: rejections and the backlog."""
        return -self.b_rep * rejected - self.b_backlog * pending
