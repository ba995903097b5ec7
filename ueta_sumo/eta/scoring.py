"""Scoring ETA models on held-out days: predictions per (day, horizon, slot, edge), edge and trip metrics.

Models are free flow (σ: its RMS relative error on training traversals), the
historical average (σ: the cell's traversal std, floored like the GNN's) and the GNN
ensemble. Trip σ adds a common correlation ρ between a trip's edges, fitted on the
validation days; with ρ = 0 (independent edges) trips under-cover.

Regimes: ``all``; ``peak`` and ``free`` (inside or outside the profile's rush hour);
``incident`` (a traversal of an edge within two hops of an incident active in the
slot it was entered; a trip is an incident trip when one of its traversals is); and
the weather of the day, ``rain`` or ``dry``.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np
import numpy.typing as npt
import pandas as pd

from ueta_sumo.config import ScaleConfig
from ueta_sumo.eta.dataset import Days, hops_from, line_graph_adjacency, snapshots
from ueta_sumo.eta.metrics import SIGMA_FLOOR_S, gaussian_metrics
from ueta_sumo.roadnet import RoadNetwork
from ueta_sumo.traffic.travel_times import TravelTimes

EVAL_HORIZONS = tuple(range(7))  # slots ahead scored (0 … 30 min at 5-min slots)
TripFactor = Callable[[pd.DataFrame, int], np.ndarray]  # (trips of trip_predictions, lead) → factor on their σ


@dataclass(frozen=True)
class Predictions:
    """μ, σ of every model for (day, horizon, decision slot, edge)."""

    mu: dict[str, np.ndarray]  # model → (D, H, S, E)
    sigma: dict[str, np.ndarray]
    pit: dict[str, np.ndarray] = field(default_factory=dict)  # model → recalibrated intervals (edge level)


def predict_days(
    days: Days, ha: TravelTimes, network: RoadNetwork, ensemble: object | None, ff_cv: float
) -> Predictions:
    """Predictions of free flow, the historical average and (if given) the GNN ensemble."""
    n_d, n_e, n_s = days.count.shape
    shape = (n_d, len(EVAL_HORIZONS), n_s, n_e)
    mu = {m: np.full(shape, np.nan) for m in ("free_flow", "historical_average")}
    sigma = {m: np.full(shape, np.nan) for m in mu}
    if ensemble is not None:
        mu["gnn_ensemble"], sigma["gnn_ensemble"] = np.full(shape, np.nan), np.full(shape, np.nan)
    snaps = snapshots(days, ha, network, EVAL_HORIZONS)
    keys = np.array(snaps.keys)
    d, k, h = keys[:, 0], keys[:, 1], keys[:, 2]
    ff = network.free_flow_s
    mu["free_flow"][d, h, k] = ff
    sigma["free_flow"][d, h, k] = ff * ff_cv
    mu["historical_average"][d, h, k] = snaps.ha_mean
    sigma["historical_average"][d, h, k] = np.maximum(snaps.ha_std, SIGMA_FLOOR_S)  # the GNN's floor too
    if ensemble is not None:
        m, s = ensemble.predict(snaps)  # type: ignore[attr-defined]
        mu["gnn_ensemble"][d, h, k] = m
        sigma["gnn_ensemble"][d, h, k] = s
    return Predictions(mu, sigma)


def _regime(slot: np.ndarray, slot_s: float, config: ScaleConfig) -> npt.NDArray[np.bool_]:
    """True where the slot's centre lies within the peak's half-width of its centre."""
    centre = (slot + 0.5) * slot_s
    return np.asarray(np.abs(centre - config.profile.peak_center_s) <= config.profile.peak_width_s, dtype=np.bool_)


def incident_zone(days: Days, network: RoadNetwork, hops: int = 2) -> np.ndarray:
    """(D, E, S) bool: the edge is within ``hops`` line-graph hops of an incident active in the slot."""
    n_d, n_e, n_s = days.count.shape
    zone = np.zeros((n_d, n_e, n_s), dtype=bool)
    if not any(c.incidents for c in days.conditions):
        return zone
    a = line_graph_adjacency(network)
    index = network.edge_index()
    for d, conditions in enumerate(days.conditions):
        for incident in conditions.incidents:
            first = int(incident.t_start_s // days.slot_s)
            last = int(np.ceil(incident.t_end_s / days.slot_s))  # slots overlapping [t_start, t_end)
            near = hops_from(a, index[incident.edge_id], hops) <= hops
            zone[d, near, first : min(last, n_s)] = True
    return zone


def _regimes(peak: np.ndarray, incident: np.ndarray, rain: np.ndarray) -> tuple[tuple[str, np.ndarray], ...]:
    every = np.ones_like(peak)
    return (("all", every), ("peak", peak), ("free", ~peak), ("incident", incident), ("rain", rain), ("dry", ~rain))


def _rain(days: Days) -> np.ndarray:
    return np.array([c.rain for c in days.conditions] or [False] * days.count.shape[0], dtype=bool)


def edge_rows(days: Days, preds: Predictions, network: RoadNetwork, config: ScaleConfig) -> list[dict[str, object]]:
    """Edge-level metrics per model, horizon and regime over the days' traversals."""
    index = network.edge_index()
    rows = []
    for d, trav in enumerate(days.traversals):
        trav = trav.assign(e=trav.edge_id.map(index), s=(trav.t_enter_s // days.slot_s).astype(np.int64))
        trav = trav[trav.s < days.n_slots]
        days_rows = trav.assign(d=d, y=trav.t_exit_s - trav.t_enter_s)
        rows.append(days_rows[["d", "e", "s", "y"]])
    table = pd.concat(rows, ignore_index=True)
    zone, rain = incident_zone(days, network), _rain(days)
    out = []
    for h in EVAL_HORIZONS:
        t = table[table.s - h >= 0]
        d, e, s, y = (t[c].to_numpy() for c in ("d", "e", "s", "y"))  # type: ignore[assignment]
        peak = _regime(s, days.slot_s, config)
        for model in preds.mu:
            mu, sig = preds.mu[model][d, h, s - h, e], preds.sigma[model][d, h, s - h, e]
            for regime, mask in _regimes(peak, zone[d, e, s], rain[d]):
                if not mask.any():
                    continue
                out.append({"model": model, "level": "edge", "regime": regime, "horizon_min": h * days.slot_s / 60,
                            **gaussian_metrics(y[mask], mu[mask], sig[mask], preds.pit.get(model))})  # fmt: skip
    return out


def trips(days: Days, network: RoadNetwork, min_edges: int = 3) -> pd.DataFrame:
    """Vehicles' runs of consecutive interior edges as trips: (d, vehicle, e, s, y) rows with a trip id."""
    index = network.edge_index()
    parts = []
    for d, trav in enumerate(days.traversals):
        t = trav.sort_values(["vehicle_id", "t_enter_s"]).assign(d=d)
        t = t.assign(
            e=t.edge_id.map(index), s=(t.t_enter_s // days.slot_s).astype(np.int64), y=t.t_exit_s - t.t_enter_s
        )
        sizes = t.groupby("vehicle_id").size()
        t = t[t.vehicle_id.map(sizes) >= min_edges]
        parts.append(t.assign(trip=t.vehicle_id.astype(str) + f"@{d}"))
    return pd.concat(parts, ignore_index=True)


def trip_predictions(
    days: Days,
    preds: Predictions,
    network: RoadNetwork,
    model: str,
    h: int,
    zone: np.ndarray | None = None,
    known: np.ndarray | None = None,
) -> pd.DataFrame:
    """Per trip: realised time, Σμ, Σσ², Σσ and the start slot, predicted ``h`` slots before it starts;
    ``zone`` is :func:`incident_zone` of the days (computed here when not given). With ``known`` ((D, K, E):
    an incident under way near the edge at the start of slot k), also ``incident_known``: one was near one
    of the trip's edges when the prediction was made."""
    t = trips(days, network)
    start = t.groupby("trip").s.transform("min")
    k = start - h
    hi = (t.s - k).clip(upper=max(EVAL_HORIZONS))
    ok = k >= 0
    t, k, hi = t[ok], k[ok], hi[ok]
    d, e, s = t.d.to_numpy(), t.e.to_numpy(), k.to_numpy()
    mu = preds.mu[model][d, hi.to_numpy(), s, e]
    sig = preds.sigma[model][d, hi.to_numpy(), s, e]
    slot = np.minimum(t.s.to_numpy(), days.n_slots - 1)
    zone = incident_zone(days, network) if zone is None else zone
    frame = pd.DataFrame({"trip": t.trip.to_numpy(), "y": t.y.to_numpy(), "mu": mu, "s2": sig**2, "s1": sig,
                          "start": start[ok].to_numpy(), "d": d, "incident": zone[d, e, slot],
                          "incident_known": False if known is None else known[d, s, e]})  # fmt: skip
    return frame.groupby("trip").agg(
        y=("y", "sum"), mu=("mu", "sum"), s2=("s2", "sum"), s1=("s1", "sum"), start=("start", "first"),
        d=("d", "first"), incident=("incident", "max"), incident_known=("incident_known", "max"),
    )  # fmt: skip


def trip_sigma(g: pd.DataFrame, rho: float) -> pd.Series:
    """Trip σ with a common correlation ρ between its edges: Σσ² + ρ((Σσ)² − Σσ²)."""
    return pd.Series(np.sqrt(g.s2 + rho * (g.s1**2 - g.s2)), index=g.index)


def fit_rho(g: pd.DataFrame) -> float:
    """The ρ in [0, 1] with the lowest Gaussian NLL on validation trips."""
    grid = np.linspace(0.0, 1.0, 51)
    nll = [gaussian_metrics(g.y.to_numpy(), g.mu.to_numpy(), trip_sigma(g, r).to_numpy())["nll"] for r in grid]
    return float(grid[int(np.argmin(nll))])


def trip_rows(
    days: Days,
    preds: Predictions,
    network: RoadNetwork,
    config: ScaleConfig,
    rho: dict[str, float],
    trip_factor: dict[str, TripFactor] | None = None,
    known: np.ndarray | None = None,
) -> list[dict[str, object]]:
    """Trip-level metrics per model, horizon and regime; ``trip_factor`` (model: the factor on each trip's σ,
    from the trips and the lead) for the models calibrated by regime, ``known`` as :func:`trip_predictions`."""
    out = []
    zone, rain_of_day = incident_zone(days, network), _rain(days)  # once, not per model and horizon
    for h in EVAL_HORIZONS:
        for model in preds.mu:
            g = trip_predictions(days, preds, network, model, h, zone, known)
            peak = _regime(g.start.to_numpy(), days.slot_s, config)
            rain = rain_of_day[g.d.to_numpy()]
            for label, r in ((model, rho.get(model, 0.0)), (f"{model} (independent σ)", 0.0)):
                if label != model and rho.get(model, 0.0) == 0.0:
                    continue
                sig = trip_sigma(g, r).to_numpy()
                if trip_factor and model in trip_factor and label == model:
                    sig = sig * trip_factor[model](g, h)
                for regime, mask in _regimes(peak, g.incident.to_numpy(dtype=bool), rain):
                    if not mask.any():
                        continue
                    scores = gaussian_metrics(g.y.to_numpy()[mask], g.mu.to_numpy()[mask], sig[mask])
                    out.append({"model": label, "level": "trip", "regime": regime,
                                "horizon_min": h * days.slot_s / 60, **scores})  # fmt: skip
    return out


def standardised_traversals(
    days: Days, preds: Predictions, network: RoadNetwork, model: str
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """(y − μ)/σ of ``model`` over every traversal of ``days`` and horizon, with each one's day, horizon h,
    decision slot k (its entry slot less h) and edge: z, d, h, k, e."""
    index = network.edge_index()
    z, ds, hs, ks, es = [], [], [], [], []
    for d, trav in enumerate(days.traversals):
        s = (trav.t_enter_s // days.slot_s).astype(np.int64).to_numpy()
        e = trav.edge_id.map(index).to_numpy()
        y = (trav.t_exit_s - trav.t_enter_s).to_numpy()
        for h in EVAL_HORIZONS:
            ok = (s - h >= 0) & (s < days.n_slots)
            k, e_ok = s[ok] - h, e[ok]
            z.append((y[ok] - preds.mu[model][d, h, k, e_ok]) / preds.sigma[model][d, h, k, e_ok])
            ds.append(np.full(k.size, d))
            hs.append(np.full(k.size, h))
            ks.append(k)
            es.append(e_ok)
    return tuple(np.concatenate(a) for a in (z, ds, hs, ks, es))  # type: ignore[return-value]


def standardised_errors(days: Days, preds: Predictions, network: RoadNetwork, model: str) -> np.ndarray:
    """(y − μ)/σ of ``model`` over every traversal of ``days``, pooled over horizons."""
    return standardised_traversals(days, preds, network, model)[0]


def conformal_scale(days: Days, preds: Predictions, network: RoadNetwork, level: float = 0.9) -> float:
    """σ scale that makes the central ``level`` interval cover exactly ``level`` of the validation traversals.

    Split-conformal on the standardised error |y − μ| / σ of the ensemble, pooled over
    horizons. Traversal times are skewed and heavy-tailed (traffic lights), so the
    NLL-optimal scale over-covers at 90%; this one targets the coverage instead.
    """
    from scipy import stats

    q = float(np.quantile(np.abs(standardised_errors(days, preds, network, "gnn_ensemble")), level))
    return q / float(stats.norm.ppf(0.5 + level / 2))


def free_flow_cv(days: Days, network: RoadNetwork) -> float:
    """Free flow's σ as a fraction of free flow: the RMS relative error of free flow on training traversals."""
    index = network.edge_index()
    t = pd.concat(days.traversals)
    ff = network.free_flow_s[t.edge_id.map(index).to_numpy()]
    rel = ((t.t_exit_s - t.t_enter_s).to_numpy() - ff) / ff
    return float(np.sqrt(np.mean(rel**2)))
