"""Intervals calibrated by regime and lead time: each group's factor makes its own 90% interval cover 90%."""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest
from scipy import stats

from ueta_sumo.errors import ScenarioError
from ueta_sumo.eta.regimes import MIN_GROUP, N_GROUPS, N_LEADS, RegimeScales, _fit, group_name, group_of
from ueta_sumo.roadnet import RoadNetwork


def test_groups_are_the_eight_regimes() -> None:
    g = group_of(np.array([True, False]), np.array([True, False]), np.array([False, True]))
    assert list(g) == [6, 1]
    assert group_name(6) == "peak, rain, clear" and group_name(1) == "free, dry, incident"
    assert len({group_name(k) for k in range(N_GROUPS)}) == N_GROUPS


def test_each_group_gets_the_factor_that_covers_it() -> None:
    rng = np.random.default_rng(0)
    spread = np.array([0.5, 1.0, 2.0, 3.0, 0.8, 1.5, 1.2, 0.7])  # the errors' true scale per group
    lead_spread = 1.0 + 0.1 * np.arange(N_LEADS)  # wider further ahead
    groups = rng.integers(0, N_GROUPS, size=400_000)
    lead = rng.integers(0, N_LEADS, size=groups.size)
    z = rng.normal(0.0, spread[groups] * lead_spread[lead])
    scales = _fit(z, lead, groups)
    np.testing.assert_allclose(scales.factor, lead_spread[:, None] * spread[None, :], rtol=0.06)
    crit = stats.norm.ppf(0.95)
    for h in range(N_LEADS):
        for g in range(N_GROUPS):
            mine = (groups == g) & (lead == h)
            covered = np.mean(np.abs(z[mine] / scales.factor[h, g]) <= crit)
            assert abs(covered - 0.9) < 0.015
    # one pooled factor leaves the narrow groups over-covered and the wide ones under-covered
    pooled = np.abs(z / scales.pooled) <= crit
    assert pooled[groups == 0].mean() > 0.99 and pooled[groups == 3].mean() < 0.8


def test_a_group_too_rare_keeps_the_pooled_factor_and_says_so() -> None:
    rng = np.random.default_rng(1)
    n = 20_000
    groups = np.where(np.arange(n) < MIN_GROUP - 1, 2, 0)  # group 2 ("free, rain, clear") just too rare at lead 0
    lead = np.where(groups == 2, 0, rng.integers(0, N_LEADS, n))  # group 0 is seen at every lead
    z = rng.normal(0.0, np.where(groups == 2, 5.0, 1.0))
    scales = _fit(z, lead, groups)
    assert scales.factor[0, 2] == scales.pooled and scales.factor[0, 0] != scales.pooled
    assert "free, rain, clear" in scales.fallback and "free, dry, clear" not in scales.fallback
    table = scales.table("edge", 300.0)
    assert any(line.startswith("| free, rain, clear | 0 |") for line in table)  # fewest of a lead: none at 5 min
    assert table[-1].endswith("the pooled factor.")
    cell = np.arange(2 * MIN_GROUP * N_LEADS * N_GROUPS) % (N_LEADS * N_GROUPS)  # every lead and group, twice over
    seen = _fit(rng.normal(size=cell.size), cell // N_GROUPS, cell % N_GROUPS)
    assert seen.fallback == [] and not seen.table("edge", 300.0)[-1].endswith("the pooled factor.")


def test_the_factors_survive_the_model_file_and_bad_ones_are_named() -> None:
    from ueta_sumo.eta.regimes import RegimeCalibration

    rng = np.random.default_rng(2)
    scales = _fit(rng.normal(size=5000), rng.integers(0, N_LEADS, 5000), rng.integers(0, N_GROUPS, 5000))
    stored = RegimeCalibration(scales, scales, 0.5, ("day_1010",)).to_json()
    again = RegimeCalibration.from_json(stored, "m/ensemble.json")
    np.testing.assert_allclose(again.edge.factor, scales.factor, atol=1e-4)
    assert again.rho == 0.5 and again.days == ("day_1010",)
    for field, value, message in (
        ("edge", {**stored["edge"], "factor": [[1.0] * N_GROUPS]}, "field 'regime_calibration.edge': expected 7 × 8"),
        ("trip", {**stored["trip"], "pooled": -1.0}, "field 'regime_calibration.trip': expected positive finite"),
        ("edge", {"factor": None}, "field 'regime_calibration.edge': expected {factor, pooled, count}"),
        ("rho", None, "field 'regime_calibration.rho': expected a correlation in [0, 1], got None"),
        ("rho", 7.0, "field 'regime_calibration.rho': expected a correlation in [0, 1], got 7.0"),
        ("days", "day_1", "field 'regime_calibration.days': expected a list of day names"),
    ):
        with pytest.raises(ScenarioError, match=re.escape(f"m/ensemble.json: {message}")):
            RegimeCalibration.from_json({**stored, field: value}, "m/ensemble.json")
    nan = [row[:] for row in stored["edge"]["factor"]]
    nan[3][5] = float("nan")
    with pytest.raises(ScenarioError, match=re.escape("expected positive finite factors, got factor[3][5] = nan")):
        RegimeCalibration.from_json({**stored, "edge": {**stored["edge"], "factor": nan}}, "m/ensemble.json")


def test_each_prediction_gets_the_factor_of_its_lead_and_of_what_was_known(grid3: RoadNetwork) -> None:
    """σ of (day, lead h, decision slot k, edge) is multiplied by the factor of h and of the group known at k:
    the target slot's time of day, the day's rain, an incident under way near the edge at k."""
    from ueta_sumo.config import load_config
    from ueta_sumo.eta.dataset import Days
    from ueta_sumo.eta.regimes import with_edge_scales
    from ueta_sumo.eta.scoring import Predictions
    from ueta_sumo.scenario.conditions import DayConditions, Incident

    config = load_config(Path(__file__).parent / "data" / "tiny.toml")  # peak: slots whose centre is in 90-210 s
    n_s, slot, e = 5, 60.0, 5
    incident = Incident(grid3.edge_ids[e], 100.0, 300.0)  # under way at the start of slots 2, 3, 4
    conditions = (DayConditions(rain=True, incidents=(incident,)), DayConditions())
    nan = np.full((2, grid3.n_edges, n_s), np.nan)
    days = Days(("wet", "dry"), np.zeros_like(nan), nan, np.zeros_like(nan), slot, (), (), conditions)
    shape = (2, N_LEADS, n_s, grid3.n_edges)
    preds = Predictions({"m": np.ones(shape)}, {"m": np.ones(shape)})
    factor = 1.0 + np.arange(N_LEADS)[:, None] * 10.0 + np.arange(N_GROUPS)[None, :]  # every cell its own value
    scales = RegimeScales(factor, 1.0, np.full(factor.shape, 10**6))
    with_edge_scales(days, preds, grid3, config, "m", scales, "m (by regime)")
    sigma = preds.sigma["m (by regime)"]
    # dry day (no incident), decision slot 0, lead 1: target slot 1 (centre 90 s) is peak: group 4
    assert sigma[1, 1, 0, 0] == factor[1, group_of(np.array(True), np.array(False), np.array(False))]
    # wet day, the incident's edge, decision slot 2 (under way), lead 2: target slot 4 (centre 270 s) is free
    assert sigma[0, 2, 2, e] == factor[2, group_of(np.array(False), np.array(True), np.array(True))]
    # decision slot 1 (60 s): the incident has not begun, so it is not in the group, though it is by the target
    assert sigma[0, 1, 1, e] == factor[1, group_of(np.array(True), np.array(True), np.array(False))]
