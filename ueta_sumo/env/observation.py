"""Observation encoding: fixed-size arrays of the K candidates and global features.

Times are divided by ``TIME_SCALE_S`` (10 min) so that features are O(1). Rows past
the number of valid candidates are zero, and the ``valid`` column says which rows
are candidates (a network that pools over candidates needs it).

Besides the kernel's objective vector, each row carries what a heuristic does not use:
the rider's slack (its tightest planned drop-off before the insertion), the lateness
the insertion adds to the rider's *other* orders, the number of pending orders whose
pickup is within 5 min of this one, the order's age and slack, and the rider's slack as
the policy's own ETA head predicted it (the *injected* predictions of Algorithm 2, line
12: each order's delivery time as the head foresaw it when the order was assigned; the
planner's where the head made none). And what Pareto
would make of the set — whether the row is on the front of (ΔU, Δμ, Δσ), the rank of
its reward-shaped score, whether it is Pareto's choice — so that a learned policy
starts from the heuristic's judgement and learns when to depart from it.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from ueta_sumo.dispatch.candidates import Candidates
from ueta_sumo.dispatch.pareto import best_on_front, non_dominated
from ueta_sumo.env.candidate_rules import reward_scores
from ueta_sumo.env.reward import RewardConfig

TIME_SCALE_S = 600.0
FEATURE_BOUND = 1e4  # features are clipped to ±this (they are O(1); the bound keeps the space finite)
SLACK_CAP_S = 3600.0  # a rider with no drop-off planned has this much slack
NEAR_S = 300.0  # "near": within 5 min of planned travel
CANDIDATE_FEATURES = (
    "valid", "delta_cost", "delta_mu", "delta_sigma", "delta_utility", "eta_to_delivery", "eta_sigma",
    "rider_load", "route_stops", "order_age", "order_slack", "rider_slack", "rider_head_slack", "added_lateness_others",
    "pending_near_pickup", "on_pareto_front", "score_rank", "pareto_choice",
)  # fmt: skip
GLOBAL_FEATURES = (
    "time_of_day", "pending", "idle_riders", "mean_route_stops", "candidates", "rejected_so_far",
    "congestion_next_15min",
)  # fmt: skip

FloatArray = npt.NDArray[np.float64]


@dataclass(frozen=True)
class ObsContext:
    """Per-rider and per-order quantities the candidate rows index into (world indices, seconds)."""

    now_s: float
    rider_load: FloatArray  # onboard / capacity
    route_stops: FloatArray
    rider_slack_s: FloatArray  # min over planned drop-offs of deadline − arrival (SLACK_CAP_S when none)
    rider_head_slack_s: FloatArray  # the same, with arrivals as injected by the ETA head (see the module doc)
    placed_s: FloatArray
    deadline_s: FloatArray
    pending_near: FloatArray  # per order: other pending orders with a pickup within NEAR_S
    max_wait_s: float
    kernel_beta: float
    late_weight: float
    reward: RewardConfig
    spread: bool  # the rows are a spread set: row 0 is Pareto's pick


def encode_candidates(cands: Candidates, k: int, ctx: ObsContext) -> npt.NDArray[np.float32]:
    """(K, F) features of the first ``k`` candidates."""
    out = np.zeros((k, len(CANDIDATE_FEATURES)), dtype=np.float32)
    n = min(len(cands), k)
    if n == 0:
        return out
    c = cands.take(np.arange(n))
    own_late = np.maximum(0.0, c.eta_mu_s - ctx.deadline_s[c.order])
    added_late = c.added_lateness_s(ctx.kernel_beta, ctx.late_weight)
    # Pareto's view of the set; its choice is that of the Pareto policy (on the ΔC top-K, see candidate_rules)
    front = non_dominated(np.stack([-c.delta_utility, c.delta_mu, c.delta_sigma], axis=1))
    score = reward_scores(c, ctx.reward, ctx.now_s)
    rank = np.argsort(np.argsort(-score, kind="stable"), kind="stable")
    choice = np.zeros(n)
    choice[0 if ctx.spread else best_on_front(front, score)] = 1.0
    cols = (
        np.ones(n),
        c.delta_cost / TIME_SCALE_S,
        c.delta_mu / TIME_SCALE_S,
        c.delta_sigma / TIME_SCALE_S,
        c.delta_utility / TIME_SCALE_S,
        (c.eta_mu_s - ctx.now_s) / TIME_SCALE_S,
        c.eta_sigma_s / TIME_SCALE_S,
        ctx.rider_load[c.rider],
        ctx.route_stops[c.rider] / 10.0,
        (ctx.now_s - ctx.placed_s[c.order]) / max(ctx.max_wait_s, 1.0),
        (ctx.deadline_s[c.order] - c.eta_mu_s) / TIME_SCALE_S,
        ctx.rider_slack_s[c.rider] / TIME_SCALE_S,
        ctx.rider_head_slack_s[c.rider] / TIME_SCALE_S,
        np.maximum(0.0, added_late - own_late) / TIME_SCALE_S,
        ctx.pending_near[c.order] / 5.0,
        front.astype(np.float64),
        rank / max(k - 1, 1),
        choice,
    )
    out[:n] = np.clip(np.stack(cols, axis=1), -FEATURE_BOUND, FEATURE_BOUND).astype(np.float32)
    return out
