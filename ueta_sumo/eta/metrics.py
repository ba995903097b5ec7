"""Accuracy and calibration of Gaussian predictions (numpy/scipy only).

CRPS is the closed form for a Gaussian (Gneiting & Raftery, 2007). PICP_p is the share
of observations inside the central p-interval; ``width90_s`` its mean width.
"""

from __future__ import annotations

import numpy as np
from scipy import stats

LEVELS = (0.5, 0.9, 0.95)
SIGMA_FLOOR_S = 0.5  # no model may claim a traversal time is known better than this


def gaussian_metrics(y: np.ndarray, mu: np.ndarray, sigma: np.ndarray) -> dict[str, float]:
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
        q = stats.norm.ppf(0.5 + p / 2)
        out[f"picp{round(p * 100)}"] = float(np.mean(np.abs(z) <= q))
    out["width90_s"] = float(np.mean(2 * stats.norm.ppf(0.95) * sigma))
    return out


def reliability(y: np.ndarray, mu: np.ndarray, sigma: np.ndarray, levels: np.ndarray) -> np.ndarray:
    """Observed coverage of the central interval at each nominal level (the reliability diagram)."""
    z = np.abs(y - mu) / np.maximum(sigma, 1e-6)
    return np.array([np.mean(z <= stats.norm.ppf(0.5 + p / 2)) for p in levels])
