"""Which insertion candidates a decision offers: the K best by ΔC, or a spread over orders led by Pareto's pick.

* ``best_cost`` — the K cheapest insertions (what the heuristics choose among; mostly
  one order's insertions at different positions).
* ``admissible`` — the K cheapest among the insertions the outcome yardstick prices above
  refusing their order (``pareto-admit``'s): an order it refuses drops out and the others
  are ranked without it, so one hopeless order does not hold every other back an epoch.
* ``spread`` — Pareto's pick among the ``best_cost`` set first, then each pending order's
  best insertion for its ``riders_per_order`` best riders, best ΔC first, up to K. A
  learned policy then has a real choice between orders, riders and waiting, and the
  heuristic's choice is always among its options (the warm start clones it).
"""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

from ueta_sumo.dispatch.candidates import Candidates
from ueta_sumo.dispatch.outcome import MINUTE_S, OutcomeConfig
from ueta_sumo.dispatch.pareto import best_on_front, non_dominated
from ueta_sumo.env.reward import RewardConfig


def planned_outcome(
    cands: Candidates,
    outcome: OutcomeConfig,
    kernel_beta: float,
    late_weight: float,
    deadline_s: npt.NDArray[np.float64],
) -> npt.NDArray[np.float64]:
    """Each candidate's planned change of the outcome return if it is chosen, on the planner's μ.

    The order's own credit (delivery, click-to-door, lateness and the refund if late) plus
    what the insertion costs the rider's other orders in click-to-door (from ΔU) and in
    lateness (from ΔC = Δμ + β Δσ + Ψ Δlateness). Not counted: the refund of another order
    that the insertion makes late, which ΔC does not tell (the figure is then too high).
    """
    if late_weight <= 0:
        raise ValueError("the planned outcome needs a kernel lateness weight > 0")
    added_late_s = cands.added_lateness_s(kernel_beta, late_weight)
    own_late = cands.eta_mu_s > deadline_s[cands.order]
    return (
        outcome.delivery
        + outcome.click_to_door_per_min * cands.delta_utility / MINUTE_S  # ΔU: minus the added click-to-door
        - outcome.lateness_per_min * np.maximum(0.0, added_late_s) / MINUTE_S
        - outcome.late_order * own_late
    )


def admissible(
    rows: Candidates,
    k: int,
    outcome: OutcomeConfig,
    kernel_beta: float,
    late_weight: float,
    deadline_s: npt.NDArray[np.float64],
) -> Candidates:
    """The ``admissible`` set (see the module docstring): the ``k`` best of the rows worth more than a refusal."""
    worth = planned_outcome(rows, outcome, kernel_beta, late_weight, deadline_s) > -outcome.rejection
    return rows.take(np.flatnonzero(worth)).best(k)


def reward_scores(cands: Candidates, reward: RewardConfig, now_s: float) -> npt.NDArray[np.float64]:
    """Algorithm 1's dispatch reward of each candidate (its kernel's ΔC, the reward's α and β)."""
    return reward.dispatch(cands.delta_cost, cands.eta_mu_s - now_s, cands.eta_sigma_s)


def pareto_pick(cands: Candidates, reward: RewardConfig, now_s: float) -> int:
    """The Pareto policy's choice: the front on (ΔU ↑, Δμ ↓, Δσ ↓), then the best reward-shaped score."""
    front = non_dominated(np.stack([-cands.delta_utility, cands.delta_mu, cands.delta_sigma], axis=1))
    return best_on_front(front, reward_scores(cands, reward, now_s))


def spread_with_pareto(
    rows: Candidates, k: int, riders_per_order: int, reward: RewardConfig, now_s: float
) -> Candidates:
    """The ``spread`` set (see the module docstring); row 0 is Pareto's pick."""
    top = rows.best(k)
    if len(top) == 0:
        return top
    pick = top.take(np.array([pareto_pick(top, reward, now_s)]))
    spread = rows.spread(0, riders_per_order)
    same = (
        (spread.rider == pick.rider[0])
        & (spread.order == pick.order[0])
        & (spread.i == pick.i[0])
        & (spread.j == pick.j[0])
    )
    rest = spread.take(np.flatnonzero(~same)[: k - 1])
    return Candidates.concat([pick, rest])
