"""Realised edge traversal times: the truth's cell distribution, times (1 + ε) noise.

For a rider entering edge ``e`` at ``t``: ``τ ~ LogNormal`` with the mean and std of
the truth's (e, slot(t)) cell (interpolated like every τ lookup), then
``τ̃ = τ (1 + ε)`` with ``ε ~ N(0, δ²)`` clipped to ``[-0.5, 2]`` (experiment C; δ = 0
without noise).

**Common random numbers.** The standard normals behind a traversal come from
:class:`CommonDraws`: the n-th traversal of edge ``e`` whose entry falls in bucket
``k`` (``bucket_s`` wide, the truth's slot) takes the n-th pair of a counter-based
stream keyed on (day key, e, k) — whichever rider makes it, at whatever second of
the bucket. Two methods evaluated on the same day therefore see the same draw
whenever their riders cross the same edge in the same bucket the same number of
times before, which is what makes paired comparisons pair (the earlier key, on
rider and entry time to 0.1 s, matched about 5% of traversals between two methods).
The same day key gives the same episode bit for bit.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from ueta_sumo.errors import ConfigError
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

    def draw(self, edge: int, t_enter_s: float, z: tuple[float, float]) -> float:
        """One traversal time in seconds from two standard normals ``z`` (see :class:`CommonDraws`)."""
        tt = self.truth
        k0, k1, w = tt.slot_weights_one(t_enter_s)
        mean = (1.0 - w) * float(tt.mean_s[edge, k0]) + w * float(tt.mean_s[edge, k1])
        std = (1.0 - w) * float(tt.std_s[edge, k0]) + w * float(tt.std_s[edge, k1])
        s2 = math.log1p((std / max(mean, 1e-9)) ** 2)
        tau = math.exp(math.log(max(mean, 1e-9)) - s2 / 2 + math.sqrt(s2) * z[0])
        if self.noise_delta > 0.0:
            tau *= 1.0 + min(max(self.noise_delta * z[1], -0.5), 2.0)
        return tau


_MASK64 = (1 << 64) - 1


def _splitmix64(x: int) -> int:
    x = (x + 0x9E3779B97F4A7C15) & _MASK64
    x = ((x ^ (x >> 30)) * 0xBF58476D1CE4E5B9) & _MASK64
    x = ((x ^ (x >> 27)) * 0x94D049BB133111EB) & _MASK64
    return x ^ (x >> 31)


def stream_normals(day_key: int, edge: int, bucket: int, n: int) -> tuple[float, float]:
    """The n-th pair of independent standard normals of the stream (day key, edge, bucket).

    A counter-based generator (SplitMix64 over the key, then Box–Muller): any element
    of any stream in O(1), without state shared between streams.
    """
    return _keyed_normals(_splitmix64(day_key & _MASK64), edge, bucket, n)


def _keyed_normals(h: int, edge: int, bucket: int, n: int) -> tuple[float, float]:
    """:func:`stream_normals` from the day key's hash ``h`` (computed once per episode)."""
    for part in (edge, bucket, n):
        h = _splitmix64(h ^ (part & _MASK64))
    h2 = _splitmix64(h)
    u1 = ((h >> 11) + 0.5) / 2**53  # in (0, 1)
    u2 = ((h2 >> 11) + 0.5) / 2**53
    r = math.sqrt(-2.0 * math.log(u1))
    return r * math.cos(2 * math.pi * u2), r * math.sin(2 * math.pi * u2)


@dataclass
class CommonDraws:
    """The per-episode counters of the common-random-number streams (see the module docstring)."""

    day_key: int
    bucket_s: float
    _seen: dict[tuple[int, int], int] = field(default_factory=dict)

    def __post_init__(self) -> None:
        if not self.bucket_s > 0:
            raise ConfigError("<realised>", "bucket_s", "a bucket width > 0 s", self.bucket_s)
        self._day_hash = _splitmix64(self.day_key & _MASK64)

    def next(self, edge: int, t_enter_s: float) -> tuple[float, float, int]:
        """The normals of the next traversal of ``edge`` entered at ``t_enter_s``, and its index n in its cell."""
        cell = (edge, int(t_enter_s // self.bucket_s))
        n = self._seen.get(cell, 0)
        self._seen[cell] = n + 1
        z0, z1 = _keyed_normals(self._day_hash, edge, cell[1], n)
        return z0, z1, n


def noise_delta(level: str) -> float:
    """δ of a named noise level (``none``, ``low``, ``mid``, ``high``)."""
    if level not in NOISE_LEVELS:
        raise ConfigError("--noise", "noise", f"one of {', '.join(NOISE_LEVELS)}", level)
    return NOISE_LEVELS[level]
