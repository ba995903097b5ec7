"""Heuristic policies (thesis §3.4), all ranking the same top-K candidates.

* :class:`Greedy` — the best reward-shaped score (Algorithm 1, l.20).
* :class:`Pareto` — non-dominated candidates on (ΔUtility ↑, Δμ ↓, Δσ ↓), then the best score.
* :class:`Ablation` — Pareto with β = 0 everywhere it decides: its kernel ranks the
  top-K by ΔC without β σ (``kernel_beta = 0``), its filter drops Δσ and its score
  drops the β σ term; the mean-ETA term α μ stays. Only its *decision* changes; it is
  judged by the same yardsticks as the others (the thesis changed the yardstick instead).
* :class:`Admission` — Pareto among the candidates the outcome yardstick prices above refusing
  the order (``pareto-admit``), offered the K best such (refused orders drop out); none left: wait.
* :func:`Reopt` — Pareto's insertions, and at every epoch a relocate local search that
  moves planned, not-yet-picked-up orders between riders while the planned cost falls
  (``dispatch/reopt.py``; the environment runs it, ``EnvConfig.reopt``).
* :class:`Ortools` — the rolling-horizon OR-Tools baseline: each epoch's pickup-and-delivery
  problem solved under a time limit (``dispatch/ortools_plan.py``); the ``ortools`` extra.
* :class:`RandomPolicy` — uniform over the valid actions (every candidate and ``wait``).
* :class:`EtaGreedy` — the earliest predicted delivery (a fall-back rule).
* :class:`Fallback` — asks a primary policy, and when its answer is not a valid action,
  uses a fall-back (greedy, η-greedy or wait), as Algorithm 2 l.19.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import numpy.typing as npt

from ueta_sumo.dispatch.ortools_plan import OrtoolsConfig
from ueta_sumo.dispatch.pareto import best_on_front
from ueta_sumo.dispatch.reopt import ReoptConfig
from ueta_sumo.env.dispatch_env import Decision
from ueta_sumo.policies.base import Policy, non_dominated, reward_score


@dataclass
class Greedy:
    name: str = "greedy"

    def act(self, decision: Decision) -> int:
        n = decision.n_choices
        if n == 0:
            return decision.wait_action
        return int(np.argmax(reward_score(decision, decision.reward.alpha, decision.reward.beta)[:n]))


@dataclass
class Pareto:
    """Non-dominated candidates on (ΔU ↑, Δμ ↓, Δσ ↓), then the best reward-shaped score.

    ``risk_terms=False`` is the Ablation: no Δσ objective, β = 0 in the score and, through
    ``kernel_beta = 0``, in the kernel that ranks its top-K.
    """

    name: str = "pareto"
    risk_terms: bool = True
    kernel_beta: float | None = None  # None: the environment's kernel β
    reopt: ReoptConfig | None = None  # re-optimise the plans every epoch (the ``reopt`` method)

    def act(self, decision: Decision) -> int:
        return self.choose(decision, np.arange(decision.n_choices))

    def choose(self, decision: Decision, among: npt.NDArray[np.int64]) -> int:
        """Pareto's choice among the candidates ``among`` (indices into the valid ones); wait if none."""
        if among.size == 0:
            return decision.wait_action
        c = decision.candidates
        columns = [-c.delta_utility[among], c.delta_mu[among]] + ([c.delta_sigma[among]] if self.risk_terms else [])
        front = non_dominated(np.stack(columns, axis=1))
        beta = decision.reward.beta if self.risk_terms else 0.0
        score = reward_score(decision, decision.reward.alpha, beta, risk_in_cost=self.risk_terms)[among]
        return int(among[best_on_front(front, score)])


@dataclass
class Admission:
    """Pareto that refuses what the outcome yardstick says to refuse: it never takes an insertion whose
    planned change of the outcome return (:meth:`Decision.planned_outcome`) is below that of refusing
    the order (−rejection). Such an order waits: a later epoch may offer it a better insertion, or it
    expires and is rejected. With no weight of its own to tune, it is the heuristic answer to what
    UETA learned in the tight fleet (to refuse), and to SUMO's dispatchers, which leave hopeless orders
    undelivered instead of delivering them an hour late.
    """

    name: str = "pareto-admit"
    pareto: Pareto = field(default_factory=Pareto)
    # as a method, it is offered the K best admissible insertions (env/candidate_rules.py): an order it
    # refuses drops out and the rest are ranked without it; where it only judges a set made for another
    # policy (rl/gate.py), it filters that set the same way
    candidate_rule: str = "admissible"

    def act(self, decision: Decision) -> int:
        if decision.n_choices == 0:  # nothing to price (and no deadlines needed to say so)
            return decision.wait_action
        worth = decision.planned_outcome() > -decision.outcome.rejection
        return self.pareto.choose(decision, np.flatnonzero(worth))


def Reopt(config: ReoptConfig | None = None) -> Pareto:
    """Pareto's insertions, and every epoch a relocate search over the planned, not-yet-picked-up orders."""
    return Pareto(name="reopt", reopt=config or ReoptConfig())


def Ablation() -> Pareto:
    """Pareto with β = 0 in its kernel, its filter and its score; μ kept."""
    return Pareto(name="ablation", risk_terms=False, kernel_beta=0.0)


@dataclass
class RandomPolicy:
    seed: int = 0
    name: str = "random"
    rng: np.random.Generator = field(init=False)

    def __post_init__(self) -> None:
        self.rng = np.random.default_rng(self.seed)

    def act(self, decision: Decision) -> int:
        n = decision.n_choices
        choice = int(self.rng.integers(0, n + 1))
        return choice if choice < n else decision.wait_action


@dataclass
class EtaGreedy:
    name: str = "eta_greedy"

    def act(self, decision: Decision) -> int:
        n = decision.n_choices
        if n == 0:
            return decision.wait_action
        return int(np.argmin(decision.candidates.eta_mu_s[:n]))


@dataclass
class Ortools:
    """The rolling-horizon OR-Tools baseline: the environment solves each epoch's routing problem
    (``dispatch/ortools_plan.py``, ``EnvConfig.ortools``); between epochs it only waits."""

    name: str = "ortools"
    ortools: OrtoolsConfig = field(default_factory=OrtoolsConfig)

    def act(self, decision: Decision) -> int:
        return decision.wait_action


@dataclass
class Wait:
    name: str = "wait"

    def act(self, decision: Decision) -> int:
        return decision.wait_action


@dataclass
class Fallback:
    """``primary``'s action when valid, else ``fallback``'s."""

    primary: Policy
    fallback: Policy
    name: str = ""

    def __post_init__(self) -> None:
        self.name = self.name or self.primary.name

    def act(self, decision: Decision) -> int:
        action = self.primary.act(decision)
        if action == decision.wait_action or 0 <= action < decision.n_choices:
            return action
        return self.fallback.act(decision)


HEURISTICS = ("greedy", "pareto", "pareto-admit", "reopt", "ortools", "random", "ablation")


def make_policy(name: str, seed: int) -> Policy:
    """A heuristic by its method name (``ueta``, a trained model, is ``ueta_sumo.methods.make_method``'s)."""
    from ueta_sumo.errors import ConfigError

    if name == "greedy":
        return Greedy()
    if name == "pareto":
        return Pareto()
    if name == "ablation":
        return Ablation()
    if name == "pareto-admit":
        return Admission()
    if name == "reopt":
        return Reopt()
    if name == "ortools":
        from ueta_sumo.dispatch.ortools_plan import require_ortools

        require_ortools()
        return Ortools()
    if name == "random":
        return RandomPolicy(seed=seed)
    if name == "eta_greedy":
        return EtaGreedy()
    raise ConfigError("--methods", "method", f"one of {', '.join((*HEURISTICS, 'ueta'))}", name)
