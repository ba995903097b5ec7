"""Episode KPIs and ETA metrics, computed from the simulator's order records.

ETA metrics compare, for every delivered order, the delivery time predicted at
assignment (μ = the candidate's planned drop-off arrival, σ its std) with the
realised delivery time; the same for every method, Random included. MAE and RMSE
are computed separately (they differ unless every error has the same size).

The prediction at assignment is a *promise*: orders inserted later into the same
route delay it, so its error mixes travel-time error with the dispatcher's own later
decisions. ``eta_replanned_*`` uses the prediction as of the last change of the
order's route instead, which isolates the travel-time prediction.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from ueta_sumo.sim.simulator import DispatchSimulator, OrderStatus

SIGMA_FLOOR_S = 1.0  # σ below this is treated as this in the NLL and the intervals
Z90 = 1.6448536269514722


def gini(values: Sequence[float]) -> float:
    """Gini coefficient of non-negative values (0: all equal; → 1: one takes all)."""
    x = np.sort(np.asarray(values, dtype=np.float64))
    if x.size == 0 or x.sum() == 0:
        return 0.0
    n = x.size
    return float((2 * np.arange(1, n + 1) - n - 1) @ x / (n * x.sum()))


def eta_metrics(
    predicted_s: np.ndarray, sigma_s: np.ndarray, realised_s: np.ndarray, prefix: str = "eta"
) -> dict[str, float]:
    """MAE, RMSE, Gaussian NLL, mean bias and 90% interval coverage of delivery-time predictions."""
    names = [f"{prefix}_{m}" for m in ("mae_s", "rmse_s", "nll", "picp90", "bias_s")]
    if predicted_s.size == 0:
        return dict.fromkeys(names, math.nan)
    err = realised_s - predicted_s
    sigma = np.maximum(sigma_s, SIGMA_FLOOR_S)
    nll = 0.5 * np.log(2 * np.pi * sigma**2) + err**2 / (2 * sigma**2)
    values = (
        np.mean(np.abs(err)),
        np.sqrt(np.mean(err**2)),
        np.mean(nll),
        np.mean(np.abs(err) <= Z90 * sigma),
        np.mean(err),
    )
    return {name: float(v) for name, v in zip(names, values, strict=True)}


def episode_kpis(sim: DispatchSimulator, decision_ms: Sequence[float]) -> dict[str, float]:
    """The KPIs of a finished episode (see ``episodes.csv`` in DESIGN.md)."""
    orders, records = sim.world.orders, sim.records
    placed = [k for k, r in enumerate(records) if r.status != OrderStatus.FUTURE]
    delivered = [k for k in placed if records[k].status == OrderStatus.DELIVERED]
    t_del = np.array([records[k].t_delivered_s for k in delivered])
    deadline = np.array([orders[k].deadline_s for k in delivered])
    lateness = np.maximum(0.0, t_del - deadline)
    on_time = int(np.sum(t_del <= deadline))
    click_to_door = t_del - np.array([orders[k].t_placed_s for k in delivered])
    # available time: the shift plus the overtime riders may use to finish, up to the episode's end —
    # the last delivery when every order is resolved (the simulator may have jumped past it)
    open_orders = any(r.status in (OrderStatus.ASSIGNED, OrderStatus.PICKED_UP) for r in records)
    end = sim.now if open_orders or not delivered else max(sim.world.horizon_s, float(t_del.max()))
    shift = sum(
        max(0.0, min(rs.shift_end_s, end) - r.shift_start_s) for r, rs in zip(sim.world.riders, sim.riders, strict=True)
    )
    busy = sum(rs.busy_s for rs in sim.riders)
    ms = np.asarray(decision_ms, dtype=np.float64)
    kpis = {
        "orders": float(len(placed)),
        "delivered": float(len(delivered)),
        "on_time_rate": on_time / max(1, len(placed)),
        "mean_click_to_door_s": float(click_to_door.mean()) if delivered else math.nan,
        "p95_lateness_s": float(np.percentile(lateness, 95)) if delivered else math.nan,
        "rejected": float(sum(records[k].status == OrderStatus.REJECTED for k in placed)),
        "undelivered": float(sum(records[k].status in (OrderStatus.ASSIGNED, OrderStatus.PICKED_UP) for k in placed)),
        "utilisation": busy / shift if shift > 0 else math.nan,
        "workload_gini": gini(sim.rider_orders()),
        "decision_ms_p50": float(np.percentile(ms, 50)) if ms.size else math.nan,
        "decision_ms_p99": float(np.percentile(ms, 99)) if ms.size else math.nan,
        "decisions": float(ms.size),
    }
    for prefix, mu, sigma in (("eta", "predicted_delivery_s", "predicted_sigma_s"),
                              ("eta_replanned", "replanned_delivery_s", "replanned_sigma_s")):  # fmt: skip
        mus = np.array([getattr(records[k], mu) for k in delivered])
        sigmas = np.array([getattr(records[k], sigma) for k in delivered])
        kpis.update(eta_metrics(mus, sigmas, t_del, prefix))
    return kpis
