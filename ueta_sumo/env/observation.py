"""Observation encoding: fixed-size arrays of the top-K candidates and global features.

Times are divided by ``TIME_SCALE_S`` (10 min) so that features are O(1). Rows past
the number of valid candidates are zero.
"""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

from ueta_sumo.dispatch.candidates import Candidates

TIME_SCALE_S = 600.0
FEATURE_BOUND = 1e4  # features are clipped to ±this (they are O(1); the bound keeps the space finite)
CANDIDATE_FEATURES = (
    "delta_cost", "delta_mu", "delta_sigma", "delta_utility", "eta_to_delivery", "eta_sigma",
    "rider_load", "route_stops", "order_age", "order_slack",
)  # fmt: skip
GLOBAL_FEATURES = ("time_of_day", "pending", "idle_riders", "mean_route_stops", "candidates", "rejected_so_far")


def encode_candidates(
    cands: Candidates,
    k: int,
    now_s: float,
    rider_load: npt.NDArray[np.float64],
    route_stops: npt.NDArray[np.float64],
    placed_s: npt.NDArray[np.float64],
    deadline_s: npt.NDArray[np.float64],
    max_wait_s: float,
) -> npt.NDArray[np.float32]:
    """(K, F) features; ``rider_load`` etc. are per rider / per order of the world, indexed by the candidates."""
    out = np.zeros((k, len(CANDIDATE_FEATURES)), dtype=np.float32)
    n = min(len(cands), k)
    if n == 0:
        return out
    c = cands.take(np.arange(n))
    cols = (
        c.delta_cost / TIME_SCALE_S,
        c.delta_mu / TIME_SCALE_S,
        c.delta_sigma / TIME_SCALE_S,
        c.delta_utility / TIME_SCALE_S,
        (c.eta_mu_s - now_s) / TIME_SCALE_S,
        c.eta_sigma_s / TIME_SCALE_S,
        rider_load[c.rider],
        route_stops[c.rider] / 10.0,
        (now_s - placed_s[c.order]) / max(max_wait_s, 1.0),
        (deadline_s[c.order] - c.eta_mu_s) / TIME_SCALE_S,
    )
    out[:n] = np.clip(np.stack(cols, axis=1), -FEATURE_BOUND, FEATURE_BOUND).astype(np.float32)
    return out
