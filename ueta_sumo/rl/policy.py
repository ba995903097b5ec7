"""UETA as a policy: a trained MaskablePPO model acting on the environment's observation.

Its candidate generation is the model's own (``spread``: the best riders of several
orders, as in training). One forward pass gives the logits and the joint ETA head's
(Ê, Σ̂) of every candidate; a model trained with the head injects the chosen
candidate's prediction into the environment (Algorithm 2, line 12), which later
observations read.

When the model cannot act (no observation, non-finite scores) the fall-back of
Algorithm 2, line 19, decides and ``fallbacks`` counts it (a column of
``episodes.csv``): ``greedy`` (the default), ``eta-greedy`` (the soonest delivery by
the head's Ê where it is finite, else by the planner's) or ``wait``.

A model trained on the contested decisions only (a recipe that has left the code, commit
``12c0d19`` still has it; :mod:`ueta_sumo.rl.gate`) takes Pareto's and pareto-admit's shared choice
wherever they agree, as in its training.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ueta_sumo.env.dispatch_env import Decision
from ueta_sumo.errors import ConfigError
from ueta_sumo.policies.base import Policy
from ueta_sumo.policies.heuristics import EtaGreedy, Greedy, Wait
from ueta_sumo.rl.gate import Gate
from ueta_sumo.rl.model import UetaModel, best_valid

FALLBACKS = ("greedy", "eta-greedy", "wait")


@dataclass
class HeadEtaGreedy:
    """Algorithm 2's η-greedy: the candidate the ETA head expects delivered soonest."""

    mu_s: np.ndarray | None = None  # the head's Ê of the current decision's candidates (set before act)
    name: str = "eta-greedy"

    def act(self, decision: Decision) -> int:
        n = decision.n_choices
        if self.mu_s is None or n == 0 or not np.all(np.isfinite(self.mu_s[:n])):
            return EtaGreedy().act(decision)
        return int(np.argmin(self.mu_s[:n]))


def make_fallback(name: str) -> Policy:
    if name == "greedy":
        return Greedy()
    if name == "eta-greedy":
        return HeadEtaGreedy()
    if name == "wait":
        return Wait()
    raise ConfigError("--rl-fallback", "fallback", f"one of {', '.join(FALLBACKS)}", name)


@dataclass
class UetaPolicy:
    model: UetaModel
    fallback: Policy = field(default_factory=Greedy)
    name: str = "ueta"
    fallbacks: int = 0
    gate: Gate | None = field(init=False, default=None)

    def __post_init__(self) -> None:
        if self.model.meta.contested_only:
            self.gate = Gate()

    @classmethod
    def from_folder(cls, folder: Path, fallback: str = "greedy") -> UetaPolicy:
        return cls(UetaModel.load(folder), make_fallback(fallback))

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
        agreed = self.gate.agreed(decision) if self.gate is not None else None
        if agreed is not None:
            return agreed
        mask = decision.action_mask()
        obs = decision.observation
        if obs is None:
            return self._fall_back(decision, None)
        # the ETA head only when something reads it: injection, or the eta-greedy fall-back
        with_eta = self.model.meta.inject or isinstance(self.fallback, HeadEtaGreedy)
        scores, mu_s, sigma_s = self.model.evaluate(obs, with_eta=with_eta)
        action = best_valid(scores, mask)
        if action is None:
            return self._fall_back(decision, mu_s)
        if self.model.meta.inject and action < decision.wait_action and decision.inject is not None:
            assert mu_s is not None and sigma_s is not None
            decision.inject(action, float(mu_s[action]), float(sigma_s[action]))
        return action

    def _fall_back(self, decision: Decision, mu_s: np.ndarray | None) -> int:
        self.fallbacks += 1
        if isinstance(self.fallback, HeadEtaGreedy):
            self.fallback.mu_s = mu_s
        return self.fallback.act(decision)
