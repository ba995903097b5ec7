"""Intervals calibrated by regime (Mondrian split-conformal), at edge and at trip level.

One σ scale for every traversal cannot fit both weathers, both levels of traffic and the
neighbourhood of an incident: an interval that covers 90% overall may cover 94% at the peak and
86% outside it. Here each regime — peak or free × rain or dry × near an incident or not, eight
groups — gets its own factor on σ, the one that makes the central 90% interval cover 90% of that
group's validation traversals (trips: of its validation trips, σ from the legs with the fitted
correlation). A group the validation days hold too little of keeps the pooled factor, and the
report says which (a regime never seen cannot be calibrated, only guessed).

Only where the regime of a prediction is known when it is made: the slot's time of day, the day's
weather and the incidents announced so far, as the planner of a real platform would know them.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd
from scipy import stats

from ueta_sumo.config import ScaleConfig
from ueta_sumo.eta.dataset import Days
from ueta_sumo.eta.scoring import (
    EVAL_HORIZONS,
    Predictions,
    _rain,
    _regime,
    group_of,
    incident_zone,
    standardised_traversals,
    trip_predictions,
    trip_sigma,
)
from ueta_sumo.roadnet import RoadNetwork

BY_REGIME = "gnn_ensemble (by regime)"  # the model name of the ensemble calibrated here
LEVEL = 0.9
MIN_GROUP = 200  # validation traversals (or trips) below which a group keeps the pooled factor
N_GROUPS = 8


def group_name(g: int) -> str:
    return (
        ("peak" if g & 4 else "free") + ", " + ("rain" if g & 2 else "dry") + ", " + ("incident" if g & 1 else "clear")
    )


@dataclass(frozen=True)
class RegimeScales:
    """A factor on σ per group, the pooled one, and how many validation samples each group had."""

    factor: np.ndarray  # (N_GROUPS,)
    pooled: float
    count: np.ndarray  # (N_GROUPS,)

    @property
    def fallback(self) -> list[str]:
        return [group_name(g) for g in range(N_GROUPS) if self.count[g] < MIN_GROUP]

    def table(self, level: str) -> list[str]:
        lines = [f"| {level} group | validation n | factor on σ |", "|---|---|---|"]
        for g in range(N_GROUPS):
            how = f"{self.factor[g]:.3f}" if self.count[g] >= MIN_GROUP else f"{self.pooled:.3f} (pooled: too few)"
            lines.append(f"| {group_name(g)} | {int(self.count[g])} | {how} |")
        return lines


def _fit(z: np.ndarray, groups: np.ndarray) -> RegimeScales:
    crit = float(stats.norm.ppf(0.5 + LEVEL / 2))
    pooled = float(np.quantile(np.abs(z), LEVEL)) / crit if z.size else 1.0
    count = np.bincount(groups, minlength=N_GROUPS)
    factor = np.full(N_GROUPS, pooled)
    for g in range(N_GROUPS):
        if count[g] >= MIN_GROUP:
            factor[g] = float(np.quantile(np.abs(z[groups == g]), LEVEL)) / crit
    return RegimeScales(factor, pooled, count)


def edge_groups(days: Days, network: RoadNetwork, config: ScaleConfig) -> np.ndarray:
    """(D, S, E) group of every edge and (target) slot."""
    zone = incident_zone(days, network)  # (D, E, S)
    peak = _regime(np.arange(zone.shape[2]), days.slot_s, config)
    rain = _rain(days)
    return group_of(peak[None, :, None], rain[:, None, None], zone.transpose(0, 2, 1))


def fit_edge_scales(days: Days, preds: Predictions, network: RoadNetwork, config: ScaleConfig,
                    model: str) -> RegimeScales:  # fmt: skip
    """Per group, the factor on ``model``'s σ making its 90% interval cover 90% of the days' traversals."""
    z, d, s, e = standardised_traversals(days, preds, network, model)
    return _fit(z, edge_groups(days, network, config)[d, s, e])


def with_edge_scales(days: Days, preds: Predictions, network: RoadNetwork, config: ScaleConfig, model: str,
                     scales: RegimeScales, name: str) -> None:  # fmt: skip
    """Add model ``name`` to ``preds``: ``model`` with σ times its regime's factor (by the target slot)."""
    groups = edge_groups(days, network, config)  # (D, S, E)
    sigma = preds.sigma[model].copy()  # (D, H, S, E): decision slot k, horizon h, target slot k + h
    n_s = sigma.shape[2]
    for h in EVAL_HORIZONS:
        target = np.minimum(np.arange(n_s) + h, n_s - 1)
        sigma[:, h] *= scales.factor[groups[:, target, :]]
    preds.mu[name] = preds.mu[model]
    preds.sigma[name] = sigma


def trip_groups(days: Days, g: pd.DataFrame, config: ScaleConfig) -> np.ndarray:
    peak = _regime(g.start.to_numpy(), days.slot_s, config)
    return group_of(peak, _rain(days)[g.d.to_numpy()], g.incident.to_numpy(dtype=bool))


def fit_trip_scales(days: Days, preds: Predictions, network: RoadNetwork, config: ScaleConfig, model: str,
                    rho: float) -> RegimeScales:  # fmt: skip
    """Per group, the factor on trips' σ (from ``model``'s legs with correlation ``rho``) making their 90%
    interval cover 90% of the days' trips, pooled over horizons."""
    zone = incident_zone(days, network)
    z, groups = [], []
    for h in EVAL_HORIZONS:
        g = trip_predictions(days, preds, network, model, h, zone)
        z.append(((g.y - g.mu) / trip_sigma(g, rho)).to_numpy())
        groups.append(trip_groups(days, g, config))
    return _fit(np.concatenate(z), np.concatenate(groups))
