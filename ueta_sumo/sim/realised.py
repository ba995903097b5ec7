"""Realised edge traversal times: the truth's cell distribution, times (1 + ε) noise.

For a rider entering edge ``e`` at ``t``: ``τ ~ LogNormal`` with the mean and std of
the truth's (e, slot(t)) cell (interpolated like every τ lookup), then
``τ̃ = τ (1 + ε)`` with ``ε ~ N(0, δ²)`` clipped to ``[-0.5, 2]`` (experiment C; δ = 0
without noise).

The draws of one traversal come from a generator keyed by (episode key, rider,
edge, entry time in 0.1 s): *common random numbers*. Two methods whose riders make
the same traversal see the same time, which makes paired comparisons sharper, and
the same episode key gives the same episode bit for bit.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ueta_sumo.errors import ConfigError
from ueta_sumo.sim.world import lognormal_params
from ueta_sumo.traffic.travel_times import TravelTimes

NOISE_LEVELS: dict[str, float] = {"none": 0.0, "low": 0.1, "mid": 0.25, "high": 0.5}


@dataclass(frozen=True)
class RealisedTimes:
    """Draws traversal times from the truth; ``noise_delta`` is δ, the spread of ε."""

    truth: TravelTimes
    noise_delta: float = 0.0

    def __post_init__(self) -> None:
        if not 0.0 <= self.noise_delta <= 1.0:
            raise ConfigError("<noise>", "noise_delta", "a spread δ in [0, 1]", self.noise_delta)

    def draw(self, edge: int, t_enter_s: float, rng: np.random.Generator) -> float:
        """One traversal time in seconds, from ``rng``'s next two normal draws."""
        mean = self.truth.mean_at(edge, t_enter_s)
        std = self.truth.std_at(edge, t_enter_s)
        mu_log, sigma_log = lognormal_params(np.asarray(mean), np.asarray(std))
        tau = float(np.exp(mu_log + sigma_log * rng.standard_normal()))
        if self.noise_delta > 0.0:
            tau *= 1.0 + float(np.clip(self.noise_delta * rng.standard_normal(), -0.5, 2.0))
        return tau


def traversal_rng(episode_key: int, rider: int, edge: int, t_enter_s: float) -> np.random.Generator:
    """The generator of one traversal (see the module docstring)."""
    return np.random.default_rng((episode_key, rider, edge, round(t_enter_s * 10)))


def noise_delta(level: str) -> float:
    """δ of a named noise level (``none``, ``low``, ``mid``, ``high``)."""
    if level not in NOISE_LEVELS:
        raise ConfigError("--noise", "noise", f"one of {', '.join(NOISE_LEVELS)}", level)
    return NOISE_LEVELS[level]
