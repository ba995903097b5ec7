"""Episode KPIs, the outcome return and ETA metrics, from the simulator's records.

ETA metrics mean the same for every method, Random included:

* ``eta_*`` — **travel-time accuracy**: every leg of a route as planned at an
  assignment (μ, σ from the dispatcher's tables), scored against the leg's realised
  time when it was driven as planned, overall and by lead time (planned departure
  minus the time of the forecast: 0–10, 10–20, 20–40 min). MAE and RMSE are
  computed separately (they differ unless every error has the same size).
* ``quote_*`` and ``promise_kept_rate`` — the **quote**, the delivery time promised
  at assignment, against the realised delivery; a product KPI that depends on the
  method by design (its later insertions move the delivery). An order counts as a
  kept promise when delivered no later than quote + 5 min; the denominator is every
  quoted (assigned) order.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from ueta_sumo.dispatch.outcome import OUTCOME_TERMS, OutcomeConfig
from ueta_sumo.sim.simulator import DispatchSimulator, OrderStatus

SIGMA_FLOOR_S = 1.0  # σ below this is treated as this in the NLL and the intervals
Z90 = 1.6448536269514722
PROMISE_GRACE_S = 300.0
LEAD_BINS_MIN = ((0, 10), (10, 20), (20, 40))
OPEN = (OrderStatus.PENDING, OrderStatus.ASSIGNED, OrderStatus.PICKED_UP)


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
    """MAE, RMSE, Gaussian NLL, mean bias and 90% interval coverage of time predictions."""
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


def outcome_terms(sim: DispatchSimulator, config: OutcomeConfig) -> dict[str, float]:
    """The outcome return of a finished episode and its terms (``outcome_<term>``), from the records."""
    orders = sim.world.orders
    parts = dict.fromkeys(OUTCOME_TERMS, 0.0)
    for order, record in zip(orders, sim.records, strict=True):
        if record.status == OrderStatus.DELIVERED:
            terms = config.delivered_terms(
                record.t_delivered_s - order.t_placed_s, record.t_delivered_s - order.deadline_s
            )
            for name, value in zip(("delivery", "lateness", "delay"), terms, strict=True):
                parts[name] += value
        elif record.status == OrderStatus.REJECTED:
            parts["rejection"] -= config.rejection
        elif record.status in OPEN:
            parts["undelivered"] -= config.undelivered
    mass = sum(abs(v) for v in parts.values())
    out = {f"outcome_{k}": v for k, v in parts.items()}
    out["outcome_return"] = math.fsum(parts.values())
    for name in ("lateness", "delay", "rejection"):
        out[f"outcome_share_{name}"] = abs(parts[name]) / mass if mass else 0.0
    return out


def _leg_metrics(sim: DispatchSimulator) -> dict[str, float]:
    legs = np.array(sim.legs, dtype=np.float64).reshape(-1, 4)  # lead, mu, sigma, realised
    out = eta_metrics(legs[:, 1], legs[:, 2], legs[:, 3])
    out["eta_legs"] = float(len(legs))
    out["eta_legs_broken"] = float(sim.legs_broken)
    for lo, hi in LEAD_BINS_MIN:
        part = legs[(legs[:, 0] >= lo * 60) & (legs[:, 0] < hi * 60)]
        m = eta_metrics(part[:, 1], part[:, 2], part[:, 3])
        tag = f"lead_{lo}_{hi}"
        out[f"eta_mae_s_{tag}"] = m["eta_mae_s"]
        out[f"eta_picp90_{tag}"] = m["eta_picp90"]
        out[f"eta_legs_{tag}"] = float(len(part))
    return out


def _quote_metrics(sim: DispatchSimulator) -> dict[str, float]:
    quoted = [(o, r) for o, r in zip(sim.world.orders, sim.records, strict=True) if not math.isnan(r.quote_s)]
    done = [(o, r) for o, r in quoted if r.status == OrderStatus.DELIVERED]
    err = np.array([r.t_delivered_s - r.quote_s for _, r in done])
    kept = sum(r.t_delivered_s <= r.quote_s + PROMISE_GRACE_S for _, r in done)
    return {
        "quote_mae_s": float(np.mean(np.abs(err))) if err.size else math.nan,
        "quote_bias_s": float(np.mean(err)) if err.size else math.nan,
        "promise_kept_rate": kept / len(quoted) if quoted else math.nan,
    }


def _percentiles(name: str, ms: Sequence[float]) -> dict[str, float]:
    a = np.asarray(ms, dtype=np.float64)
    p50, p99 = (float(np.percentile(a, q)) for q in (50, 99)) if a.size else (math.nan, math.nan)
    return {f"{name}_p50": p50, f"{name}_p99": p99}


def episode_kpis(
    sim: DispatchSimulator,
    decision_ms: Sequence[float] = (),
    env_step_ms: Sequence[float] = (),
    outcome: OutcomeConfig | None = None,
) -> dict[str, float]:
    """The KPIs of a finished episode (see ``episodes.csv`` in the README).

    ``decision_ms``: per decision, the policy's time alone (its candidates plus its
    choice); ``env_step_ms``: per step, the environment's own time (simulation,
    observation), reported separately.
    """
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
    available = [
        max(0.0, min(rs.shift_end_s, end) - r.shift_start_s) for r, rs in zip(sim.world.riders, sim.riders, strict=True)
    ]
    shift = sum(available)
    # a stop reached just before the shift's end is served after it: busy time counts only within the shift
    busy = sum(min(rs.busy_s, a) for rs, a in zip(sim.riders, available, strict=True))
    kpis = {
        "orders": float(len(placed)),
        "delivered": float(len(delivered)),
        "on_time_rate": on_time / max(1, len(placed)),  # rejected and undelivered orders are not on time
        "mean_click_to_door_s": float(click_to_door.mean()) if delivered else math.nan,
        "mean_lateness_s": float(lateness.mean()) if delivered else math.nan,
        "p95_lateness_s": float(np.percentile(lateness, 95)) if delivered else math.nan,
        "rejected": float(sum(records[k].status == OrderStatus.REJECTED for k in placed)),
        "undelivered": float(sum(records[k].status in OPEN for k in placed)),
        "utilisation": busy / shift if shift > 0 else math.nan,
        "workload_gini": gini(sim.rider_orders()),
        **outcome_terms(sim, outcome or OutcomeConfig()),
        **_quote_metrics(sim),
        **_leg_metrics(sim),
        **_percentiles("decision_ms", decision_ms),
        **_percentiles("env_step_ms", env_step_ms),
        "decisions": float(len(decision_ms)),
    }
    return kpis
