"""Heuristic policies on hand-made decisions: what each must pick, and why."""

from __future__ import annotations

import numpy as np
import pytest

from ueta_sumo.dispatch.candidates import Candidates
from ueta_sumo.env.dispatch_env import Decision
from ueta_sumo.env.reward import RewardConfig
from ueta_sumo.policies.base import kernel_beta_of, non_dominated, reward_score
from ueta_sumo.policies.heuristics import (
    Ablation,
    Admission,
    EtaGreedy,
    Fallback,
    Greedy,
    Ortools,
    Pareto,
    RandomPolicy,
    Reopt,
    Wait,
)


def decision(rows: list[tuple[float, float, float, float, float, float]], beta: float = 0.5) -> Decision:
    """Candidates from (ΔC, ΔU, Δμ, Δσ, eta_mu_s, eta_sigma_s) rows, now = 0."""
    cols = np.array(rows, dtype=float).T
    n = len(rows)
    cands = Candidates.from_columns({
        "rider": np.arange(n), "order": np.zeros(n), "i": np.ones(n), "j": np.full(n, 2),
        "delta_cost": cols[0], "delta_utility": cols[1], "delta_mu": cols[2], "delta_sigma": cols[3],
        "eta_mu_s": cols[4], "eta_sigma_s": cols[5],
    })  # fmt: skip
    return Decision(cands, now_s=0.0, reward=RewardConfig(), kernel_beta=beta, wait_action=16)


def test_non_dominated_by_hand() -> None:
    objectives = np.array([[1, 1], [2, 2], [0, 3], [1, 1], [3, 0]], dtype=float)
    # row 1 is dominated by row 0; equal rows 0 and 3 do not dominate each other
    assert non_dominated(objectives).tolist() == [True, False, True, True, True]


def test_greedy_takes_the_best_reward_score_by_hand() -> None:
    """Scores with the default weights (0.01 per minute of ΔC, μ and σ), worked out on paper.

    0: 1 − 0.01 (300 + 900 + 30) / 60 = 0.795;  1: 1 − 0.01 (100 + 500 + 400) / 60 = 0.8333;
    2: 1 − 0.01 (250 + 600 + 60) / 60 = 0.8483.  Candidate 1 has the lowest ΔC and the earliest
    delivery, 0 the smallest σ: only the sum makes 2 the best.
    """
    d = decision([(300, -900, 200, 20, 900, 30), (100, -1200, 80, 10, 500, 400), (250, -600, 150, 40, 600, 60)])
    np.testing.assert_allclose(reward_score(d, d.reward.alpha, d.reward.beta), [0.795, 1 - 10 / 60, 1 - 9.1 / 60])
    assert Greedy().act(d) == 2


def test_pareto_never_picks_a_dominated_candidate() -> None:
    # candidate 0 has the best score but is dominated by 1 on (ΔU, Δμ, Δσ)
    d = decision([(10, -500, 100, 10, 100, 5), (400, -400, 90, 9, 900, 50)])
    assert reward_score(d, d.reward.alpha, d.reward.beta)[0] > reward_score(d, d.reward.alpha, d.reward.beta)[1]
    assert Greedy().act(d) == 0
    assert Pareto().act(d) == 1


def test_ablation_ignores_uncertainty_but_keeps_the_mean() -> None:
    """The Ablation's kernel ranks with β = 0, so ΔC carries no σ; its filter and score drop σ, keep μ."""
    risky = (100, -600, 100, 80, 600, 300)  # ΔC at β = 0: the same for both
    calm = (100, -600, 100, 5, 600, 10)
    d = decision([risky, calm], beta=0.0)
    assert Pareto().act(d) == 1  # Δσ: the calm one dominates
    ablation_scores = reward_score(d, d.reward.alpha, 0.0, risk_in_cost=False)
    assert ablation_scores[0] == pytest.approx(ablation_scores[1])
    assert Ablation().act(d) == 0  # a tie: the first (lowest ΔC order) wins
    late, early = (100, -600, 100, 5, 900, 10), (100, -600, 100, 80, 600, 300)  # only μ (and σ) differ
    assert Ablation().act(decision([late, early], beta=0.0)) == 1  # μ still counts
    assert kernel_beta_of(Ablation()) == 0.0 and kernel_beta_of(Pareto()) is None and kernel_beta_of(Greedy()) is None


def test_eta_greedy_and_fallback() -> None:
    d = decision([(100, -900, 50, 5, 900, 5), (200, -300, 60, 5, 300, 5)])
    assert EtaGreedy().act(d) == 1

    class Broken:
        name = "broken"

        def act(self, decision: Decision) -> int:
            return 7  # a padding slot: not valid with two candidates

    assert Fallback(Broken(), Greedy()).act(d) == Greedy().act(d)
    assert Fallback(Broken(), Wait()).act(d) == 16


def test_every_policy_waits_when_there_is_nothing() -> None:
    empty = Decision(Candidates.empty(), 0.0, RewardConfig(), 0.5, 16)
    for policy in (Greedy(), Pareto(), Ablation(), Admission(), Reopt(), Ortools(), EtaGreedy(), RandomPolicy(seed=1)):
        assert policy.act(empty) == 16, policy.name


def test_pareto_admit_refuses_what_the_yardstick_prices_below_a_refusal() -> None:
    """Order 0 can only be delivered an hour late: −7.4 planned (1 − 0.02·70 min − 0.1·60 min late − 1
    refunded) against −2 for refusing it. Its insertion dominates order 1's, so Pareto takes it; the
    admission rule takes order 1's (1 − 0.02·83.3 min = −0.67) and, with order 1 gone, waits."""
    late_weight, beta = 2.0, 0.5

    def make(rows: list[tuple[int, float, float, float, float]]) -> Decision:  # (order, ΔU, Δμ, Δσ, eta_mu_s)
        cols = np.array(rows, dtype=float).T
        deadline = np.array([600.0, 10_000.0])
        lateness = np.maximum(0.0, cols[4] - deadline[cols[0].astype(int)])
        cands = Candidates.from_columns({
            "rider": np.arange(len(rows)), "order": cols[0], "i": np.ones(len(rows)), "j": np.full(len(rows), 2),
            "delta_cost": cols[2] + beta * cols[3] + late_weight * lateness, "delta_utility": cols[1],
            "delta_mu": cols[2], "delta_sigma": cols[3], "eta_mu_s": cols[4], "eta_sigma_s": np.full(len(rows), 60.0),
        })  # fmt: skip
        return Decision(cands, 0.0, RewardConfig(), beta, 16, late_weight=late_weight, deadline_s=deadline)

    hopeless, fine = (0, -4200.0, 300.0, 20.0, 4200.0), (1, -5000.0, 400.0, 30.0, 5000.0)
    both = make([hopeless, fine])
    np.testing.assert_allclose(both.planned_outcome(), [1 - 1.4 - 6.0 - 1.0, 1 - 0.02 * 5000 / 60])
    assert Pareto().act(both) == 0
    assert Admission().act(both) == 1
    assert Admission().act(make([hopeless])) == 16  # nothing worth more than a refusal: wait
    assert Admission().act(make([fine, hopeless])) == Pareto().act(make([fine])) == 0
