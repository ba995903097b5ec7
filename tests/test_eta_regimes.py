"""Intervals calibrated by regime and lead time: each group's factor makes its own 90% interval cover 90%."""

from __future__ import annotations

import numpy as np
import pytest
from scipy import stats

from ueta_sumo.errors import ScenarioError

from ueta_sumo.eta.regimes import MIN_GROUP, N_GROUPS, N_LEADS, RegimeScales, _fit, group_name, group_of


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
    groups = np.where(np.arange(10_000) < MIN_GROUP - 1, 2, 0)  # group 2 ("free, rain, clear") just too rare
    lead = np.zeros_like(groups)
    z = rng.normal(0.0, np.where(groups == 2, 5.0, 1.0))
    scales = _fit(z, lead, groups)
    assert scales.factor[0, 2] == scales.pooled and scales.factor[0, 0] != scales.pooled
    assert "free, rain, clear" in scales.fallback and "free, dry, clear" in scales.fallback  # only lead 0 seen
    assert scales.count[0, 0] == 10_000 - (MIN_GROUP - 1)
    assert any("pooled" in line for line in scales.table("edge", 300.0))


def test_the_factors_survive_the_model_file_and_bad_ones_are_named() -> None:
    rng = np.random.default_rng(2)
    scales = _fit(rng.normal(size=5000), rng.integers(0, N_LEADS, 5000), rng.integers(0, N_GROUPS, 5000))
    again = RegimeScales.from_json(scales.to_json(), "ensemble.json: field 'regime_calibration.edge'")
    np.testing.assert_allclose(again.factor, scales.factor, atol=1e-4)
    bad = {**scales.to_json(), "factor": [[1.0] * N_GROUPS]}
    with pytest.raises(ScenarioError, match=r"regime_calibration.edge': expected 7 × 8 positive factors"):
        RegimeScales.from_json(bad, "ensemble.json: field 'regime_calibration.edge'")
