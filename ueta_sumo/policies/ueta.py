"""UETA as a policy: a trained MaskablePPO model acting on the environment's observation.

Its candidate generation is the model's own (``spread``: the best riders of several
orders, as in training). When the model cannot act (no observation, non-finite
scores) the fall-back of Algorithm 2, line 19, decides — Greedy by default — and
``fallbacks`` counts it; the count is a column of ``episodes.csv``.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

from ueta_sumo.env.dispatch_env import Decision
from ueta_sumo.policies.base import Policy
from ueta_sumo.policies.heuristics import Greedy
from ueta_sumo.rl.model import UetaModel


@dataclass
class UetaPolicy:
    model: UetaModel
    fallback: Policy = field(default_factory=Greedy)
    name: str = "ueta"
    fallbacks: int = 0

    @classmethod
    def from_folder(cls, folder: Path) -> UetaPolicy:
        return cls(UetaModel.load(folder))

    @property
    def candidate_rule(self) -> str:
        return self.model.meta.candidate_rule

    @property
    def riders_per_order(self) -> int:
        return self.model.meta.riders_per_order

    @property
    def top_k(self) -> int:
        return self.model.meta.top_k

    def act(self, decision: Decision) -> int:
        if len(decision.candidates) == 0:
            return decision.wait_action
        mask = decision.action_mask()
        action = None if decision.observation is None else self.model.act(decision.observation, mask)
        if action is None:
            self.fallbacks += 1
            return self.fallback.act(decision)
        return action
