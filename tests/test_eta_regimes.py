"""Intervals calibrated by regime: each group's factor makes its own 90% interval cover 90%."""

from __future__ import annotations

import numpy as np
from scipy import stats

from ueta_sumo.eta.regimes import MIN_GROUP, N_GROUPS, _fit, group_name
from ueta_sumo.eta.scoring import group_of


def test_groups_are_the_eight_regimes() -> None:
    g = group_of(np.array([True, False]), np.array([True, False]), np.array([False, True]))
    assert list(g) == [6, 1]
    assert group_name(6) == "peak, rain, clear" and group_name(1) == "free, dry, incident"
    assert len({group_name(k) for k in range(N_GROUPS)}) == N_GROUPS


def test_each_group_gets_the_factor_that_covers_it() -> None:
    rng = np.random.default_rng(0)
    spread = np.array([0.5, 1.0, 2.0, 3.0, 0.8, 1.5, 1.2, 0.7])  # the errors' true scale per group
    groups = rng.integers(0, N_GROUPS, size=80_000)
    z = rng.normal(0.0, spread[groups])
    scales = _fit(z, groups)
    np.testing.assert_allclose(scales.factor, spread, rtol=0.05)
    crit = stats.norm.ppf(0.95)
    for g in range(N_GROUPS):
        covered = np.mean(np.abs(z[groups == g] / scales.factor[g]) <= crit)
        assert abs(covered - 0.9) < 0.01
    # one pooled factor leaves the narrow groups over-covered and the wide ones under-covered
    pooled = np.abs(z / scales.pooled) <= crit
    assert pooled[groups == 0].mean() > 0.99 and pooled[groups == 3].mean() < 0.8


def test_a_group_too_rare_keeps_the_pooled_factor_and_says_so() -> None:
    rng = np.random.default_rng(1)
    groups = np.where(np.arange(10_000) < MIN_GROUP - 1, 2, 0)  # group 2 ("free, rain, clear") just too rare
    z = rng.normal(0.0, np.where(groups == 2, 5.0, 1.0))
    scales = _fit(z, groups)
    assert scales.factor[2] == scales.pooled
    assert "free, rain, clear" in scales.fallback and "free, dry, clear" not in scales.fallback
    assert any("pooled: too few" in line for line in scales.table("edge"))
