"""Intervals calibrated by regime and lead time (Mondrian split-conformal), at edge and at trip level.

One σ scale for every traversal cannot fit both weathers, both levels of traffic, the
neighbourhood of an incident and every lead time: an interval that covers 90% overall may
cover 94% at the peak and 86% outside it, and more the further ahead it looks. Here each
group — peak or free × rain or dry × near an incident or not, eight regimes, at each of the
lead times scored (0 … 30 min) — gets its own factor on σ, the one that makes the central 90%
interval cover 90% of that group's calibration traversals (trips: of its calibration trips, σ
from the legs with the fitted correlation). A group the calibration days hold too little of
keeps the pooled factor, and the report says which: a regime never seen cannot be
calibrated, only guessed.

A group is what is known when the prediction is made: the target slot's time of day, the day's
weather and the incidents already under way (``incident_near`` of :mod:`ueta_sumo.eta.dataset`),
as the planner of a real platform would know them, so the planner can use the same factors.
The scores by regime (:mod:`ueta_sumo.eta.scoring`) are by what happened instead; an incident
that begins after the prediction is made is in the scored regime but not in the group.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np
import pandas as pd
from scipy import stats

from ueta_sumo.config import ScaleConfig
from ueta_sumo.errors import ScenarioError
from ueta_sumo.eta.dataset import Days, incident_proximity, line_graph_adjacency
from ueta_sumo.eta.scoring import (
    EVAL_HORIZONS,
    Predictions,
    _rain,
    _regime,
    fit_rho,
    standardised_traversals,
    trip_predictions,
    trip_sigma,
)
from ueta_sumo.roadnet import RoadNetwork

BY_REGIME = "gnn_ensemble (by regime)"  # the model name of the ensemble calibrated here
LEVEL = 0.9
MIN_GROUP = 200  # calibration traversals (or trips) below which a group keeps the pooled factor
N_GROUPS = 8
N_LEADS = len(EVAL_HORIZONS)


def group_of(peak: np.ndarray, rain: np.ndarray, incident: np.ndarray) -> np.ndarray:
    """The regime group 0…7 (peak × rain × incident)."""
    return np.asarray(4 * peak.astype(np.int64) + 2 * rain.astype(np.int64) + incident.astype(np.int64))


def group_name(g: int) -> str:
    return (
        ("peak" if g & 4 else "free") + ", " + ("rain" if g & 2 else "dry") + ", " + ("incident" if g & 1 else "clear")
    )


@dataclass(frozen=True)
class RegimeScales:
    """A factor on σ per lead time and group, the pooled one, and the calibration samples of each."""

    factor: np.ndarray  # (N_LEADS, N_GROUPS)
    pooled: float
    count: np.ndarray  # (N_LEADS, N_GROUPS)

    @property
    def fallback(self) -> list[str]:
        """The regimes some lead time of which keeps the pooled factor."""
        return [group_name(g) for g in range(N_GROUPS) if (self.count[:, g] < MIN_GROUP).any()]

    def table(self, level: str, slot_s: float) -> list[str]:
        leads = [f"{h * slot_s / 60:g} min" for h in range(N_LEADS)]
        head = f"| {level} group | calibration n (fewest of a lead) | " + " | ".join(leads) + " |"
        lines = [head, "|---" * (2 + N_LEADS) + "|"]
        for g in range(N_GROUPS):
            cells = [f"{self.factor[h, g]:.2f}" + ("*" if self.count[h, g] < MIN_GROUP else "") for h in range(N_LEADS)]
            lines.append(f"| {group_name(g)} | {int(self.count[:, g].min())} | " + " | ".join(cells) + " |")
        if (self.count < MIN_GROUP).any():
            lines += ["", "\\* too few calibration samples: the pooled factor."]
        return lines

    def to_json(self) -> dict[str, Any]:
        return {"factor": self.factor.round(4).tolist(), "pooled": round(self.pooled, 4), "count": self.count.tolist()}

    @classmethod
    def from_json(cls, raw: Any, path: str, field: str) -> RegimeScales:
        """Read :meth:`to_json`'s form back; ``path`` and ``field`` name where it was, for the errors."""
        where = f"{path}: field '{field}'"
        try:
            factor, count = np.asarray(raw["factor"], dtype=float), np.asarray(raw["count"], dtype=np.int64)
            pooled = float(raw["pooled"])
        except (KeyError, TypeError, ValueError, IndexError):
            raise ScenarioError(f"{where}: expected {{factor, pooled, count}} written by `ueta train-eta`") from None
        if factor.shape != (N_LEADS, N_GROUPS) or count.shape != factor.shape:
            raise ScenarioError(f"{where}: expected {N_LEADS} × {N_GROUPS} factors and counts (lead × regime), "
                                f"got shapes {factor.shape} and {count.shape}")  # fmt: skip
        bad = np.argwhere(~(np.isfinite(factor) & (factor > 0)))
        if bad.size or not (np.isfinite(pooled) and pooled > 0):
            at = f"factor[{bad[0][0]}][{bad[0][1]}] = {factor[tuple(bad[0])]}" if bad.size else f"pooled = {pooled}"
            raise ScenarioError(f"{where}: expected positive finite factors, got {at}")
        return cls(factor, pooled, count)


def _fit(z: np.ndarray, lead: np.ndarray, groups: np.ndarray) -> RegimeScales:
    crit = float(stats.norm.ppf(0.5 + LEVEL / 2))
    pooled = float(np.quantile(np.abs(z), LEVEL)) / crit if z.size else 1.0
    cell = lead * N_GROUPS + groups
    count = np.bincount(cell, minlength=N_LEADS * N_GROUPS).reshape(N_LEADS, N_GROUPS)
    factor = np.full((N_LEADS, N_GROUPS), pooled)
    for h in range(N_LEADS):
        for g in range(N_GROUPS):
            if count[h, g] >= MIN_GROUP:
                factor[h, g] = float(np.quantile(np.abs(z[cell == h * N_GROUPS + g]), LEVEL)) / crit
    return RegimeScales(factor, pooled, count)


def known_incidents(days: Days, network: RoadNetwork) -> np.ndarray:
    """(D, S, E) bool: at the start of slot k, an incident under way within two hops of the edge."""
    adjacency = line_graph_adjacency(network)
    return np.stack([incident_proximity(days, d, network, adjacency) > 0 for d in range(len(days.names))])


def edge_groups(days: Days, network: RoadNetwork, config: ScaleConfig) -> np.ndarray:
    """(D, H, K, E) group of every prediction: decision slot k, lead h, target slot k + h."""
    known = known_incidents(days, network)  # (D, K, E)
    n_s = days.n_slots
    rain = _rain(days)
    out = np.empty((known.shape[0], N_LEADS, n_s, known.shape[2]), dtype=np.int64)
    for h in range(N_LEADS):
        peak = _regime(np.minimum(np.arange(n_s) + h, n_s - 1), days.slot_s, config)
        out[:, h] = group_of(peak[None, :, None], rain[:, None, None], known)
    return out


def fit_edge_scales(days: Days, preds: Predictions, network: RoadNetwork, config: ScaleConfig,
                    model: str) -> RegimeScales:  # fmt: skip
    """Per lead and group, the factor on ``model``'s σ making its 90% interval cover 90% of the days' traversals."""
    z, d, h, k, e = standardised_traversals(days, preds, network, model)
    return _fit(z, h, edge_groups(days, network, config)[d, h, k, e])


def with_edge_scales(days: Days, preds: Predictions, network: RoadNetwork, config: ScaleConfig, model: str,
                     scales: RegimeScales, name: str) -> None:  # fmt: skip
    """Add model ``name`` to ``preds``: ``model`` with σ times its lead's and group's factor."""
    groups = edge_groups(days, network, config)  # (D, H, K, E), as preds' σ
    lead = np.arange(N_LEADS)[None, :, None, None]
    preds.mu[name] = preds.mu[model]
    preds.sigma[name] = preds.sigma[model] * scales.factor[lead, groups]


def trip_groups(days: Days, g: pd.DataFrame, config: ScaleConfig) -> np.ndarray:
    """Group of each trip of :func:`trip_predictions` (with ``known``): its start's time of day, the day's
    weather, an incident under way near one of its edges when it was predicted."""
    peak = _regime(g.start.to_numpy(), days.slot_s, config)
    return group_of(peak, _rain(days)[g.d.to_numpy()], g.incident_known.to_numpy(dtype=bool))


def trip_factors(days: Days, g: pd.DataFrame, config: ScaleConfig, h: int, scales: RegimeScales) -> np.ndarray:
    """The factor on each trip's σ, predicted ``h`` slots before it starts."""
    return np.asarray(scales.factor[min(h, N_LEADS - 1), trip_groups(days, g, config)])


def fit_trip_scales(days: Days, preds: Predictions, network: RoadNetwork, config: ScaleConfig, model: str,
                    rho: float) -> RegimeScales:  # fmt: skip
    """Per lead and group, the factor on trips' σ (from ``model``'s legs with correlation ``rho``) making their
    90% interval cover 90% of the days' trips."""
    known = known_incidents(days, network)
    z, leads, groups = [], [], []
    for h in EVAL_HORIZONS:
        g = trip_predictions(days, preds, network, model, h, known=known)
        z.append(((g.y - g.mu) / trip_sigma(g, rho)).to_numpy())
        leads.append(np.full(len(g), h))
        groups.append(trip_groups(days, g, config))
    return _fit(np.concatenate(z), np.concatenate(leads), np.concatenate(groups))


@dataclass(frozen=True)
class RegimeCalibration:
    """What :func:`calibrate` fits and ``train-eta`` stores with the model: edge and trip factors, the trip
    correlation of the edge-calibrated σ, and the days they were fitted on."""

    edge: RegimeScales
    trip: RegimeScales
    rho: float
    days: tuple[str, ...]

    def to_json(self) -> dict[str, Any]:
        return {"edge": self.edge.to_json(), "trip": self.trip.to_json(), "rho": self.rho, "days": list(self.days)}

    @classmethod
    def from_json(cls, raw: Any, path: str, field: str = "regime_calibration") -> RegimeCalibration:
        """Read :meth:`to_json`'s form back from ``path`` (the model's ensemble.json), naming what is wrong."""
        where = f"{path}: field '{field}'"
        if not isinstance(raw, dict) or not {"edge", "trip", "rho", "days"} <= set(raw):
            raise ScenarioError(f"{where}: expected {{edge, trip, rho, days}} written by `ueta train-eta`")
        rho, days = raw["rho"], raw["days"]
        if isinstance(rho, bool) or not isinstance(rho, int | float) or not 0.0 <= rho <= 1.0:
            raise ScenarioError(f"{path}: field '{field}.rho': expected a correlation in [0, 1], got {rho!r}")
        if not isinstance(days, list) or not all(isinstance(d, str) for d in days):
            raise ScenarioError(f"{path}: field '{field}.days': expected a list of day names, got {days!r}")
        edge = RegimeScales.from_json(raw["edge"], path, f"{field}.edge")
        return cls(edge, RegimeScales.from_json(raw["trip"], path, f"{field}.trip"), float(rho), tuple(days))

    def apply(self, days: Days, preds: Predictions, network: RoadNetwork, config: ScaleConfig,
              model: str = "gnn_ensemble") -> None:  # fmt: skip
        """Add :data:`BY_REGIME` to ``preds``: ``model`` with the edge factors."""
        with_edge_scales(days, preds, network, config, model, self.edge, BY_REGIME)

    def trip_factor(self, days: Days, config: ScaleConfig) -> Callable[[pd.DataFrame, int], np.ndarray]:
        """The factor on the trips' σ of ``days`` (for :func:`~ueta_sumo.eta.scoring.trip_rows`)."""
        return lambda g, h: trip_factors(days, g, config, h, self.trip)


def calibrate(days: Days, preds: Predictions, val: Days, val_preds: Predictions, network: RoadNetwork,
              config: ScaleConfig, model: str = "gnn_ensemble") -> RegimeCalibration:  # fmt: skip
    """Fit the factors on ``days`` (the calibration days, the validation days among them) and ρ on ``val``;
    adds :data:`BY_REGIME` to both predictions."""
    edge = fit_edge_scales(days, preds, network, config, model)
    for d, p in ((days, preds), (val, val_preds)):
        with_edge_scales(d, p, network, config, model, edge, BY_REGIME)
    rho = fit_rho(trip_predictions(val, val_preds, network, BY_REGIME, 2))
    trip = fit_trip_scales(days, preds, network, config, BY_REGIME, rho)
    return RegimeCalibration(edge, trip, rho, days.names)
