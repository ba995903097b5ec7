"""Accuracy and calibration of Gaussian predictions (numpy/scipy only).

CRPS is the closed form for a Gaussian (Gneiting & Raftery, 2007). PICP_p is the share
of observations inside the central p-interval; ``width90_s`` its mean width.

Intervals may be *recalibrated* (Kuleshov et al., 2018): given the quantiles of the
validation PIT values ``Φ((y − μ)/σ)``, the central p-interval runs between the PIT
quantiles ``(1 − p)/2`` and ``(1 + p)/2`` mapped back through ``μ + σ Φ⁻¹``. That fixes
the Gaussian's shape (traversal times are skewed) at every level at once; NLL and
CRPS stay those of the Gaussian.
"""

from __future__ import annotations

import numpy as np
from scipy import stats

LEVELS = (0.5, 0.9, 0.95)
SIGMA_FLOOR_S = 0.5  # no model may claim a traversal time is known better than this


def pit_quantiles(z: np.ndarray, k: int = 201) -> np.ndarray:
    """Quantiles (at k evenly spaced levels) of the PIT values of standardised errors ``z``."""
    return np.asarray(np.quantile(stats.norm.cdf(z), np.linspace(0.0, 1.0, k)), dtype=np.float64)


def interval_z(p: float, pit: np.ndarray | None = None) -> tuple[float, float]:
    """Standardised bounds of the central ``p``-interval: Gaussian, or recalibrated by ``pit``."""
    if pit is None:
        q = float(stats.norm.ppf(0.5 + p / 2))
        return -q, q
    grid = np.linspace(0.0, 1.0, len(pit))
    lo, hi = (float(np.clip(np.interp(u, grid, pit), 1e-6, 1 - 1e-6)) for u in ((1 - p) / 2, (1 + p) / 2))
    return float(stats.norm.ppf(lo)), float(stats.norm.ppf(hi))


def gaussian_metrics(
    y: np.ndarray, mu: np.ndarray, sigma: np.ndarray, pit: np.ndarray | None = None
) -> dict[str, float]:
    """MAE, RMSE, MAPE, NLL, CRPS, PICP50/90/95 and the 90% width, over all observations."""
    if y.size == 0:
        return {}
    sigma = np.maximum(sigma, 1e-6)
    err = y - mu
    z = err / sigma
    crps = sigma * (z * (2 * stats.norm.cdf(z) - 1) + 2 * stats.norm.pdf(z) - 1 / np.sqrt(np.pi))
    out = {
        "n": float(y.size),
        "mae_s": float(np.mean(np.abs(err))),
        "rmse_s": float(np.sqrt(np.mean(err**2))),
        "mape": float(np.mean(np.abs(err) / np.maximum(y, 1e-6))),
        "nll": float(np.mean(0.5 * np.log(2 * np.pi * sigma**2) + 0.5 * z**2)),
        "crps": float(np.mean(crps)),
    }
    for p in LEVELS:
        lo, hi = interval_z(p, pit)
        out[f"picp{round(p * 100)}"] = float(np.mean((z >= lo) & (z <= hi)))
    lo, hi = interval_z(0.9, pit)
    out["width90_s"] = float(np.mean((hi - lo) * sigma))
    return out


def reliability(
    y: np.ndarray, mu: np.ndarray, sigma: np.ndarray, levels: np.ndarray, pit: np.ndarray | None = None
) -> np.ndarray:
    """Observed coverage of the central interval at each nominal level (the reliability diagram)."""
    z = (y - mu) / np.maximum(sigma, 1e-6)
    bounds = [interval_z(float(p), pit) for p in levels]
    return np.array([np.mean((z >= lo) & (z <= hi)) for lo, hi in bounds])
