"""Shared pieces of the benchmarks: a scale's network and a time-dependent travel-time table."""

from __future__ import annotations

import json
import time
from collections.abc import Callable
from pathlib import Path

import numpy as np

from ueta_sumo.config import ScaleConfig, load_config
from ueta_sumo.roadnet import RoadNetwork, load_network
from ueta_sumo.sumo.network import build_network, default_network_path
from ueta_sumo.traffic.paths import EdgeGraph, SlotPaths
from ueta_sumo.traffic.travel_times import TravelTimes, enforce_fifo


def scale_network(scale: str) -> tuple[ScaleConfig, RoadNetwork]:
    config = load_config(scale)
    path = default_network_path(config.name)
    if not path.exists():
        build_network(config.network, path, only_if_missing=True)
    return config, load_network(path)


def synthetic_table(config: ScaleConfig, network: RoadNetwork, seed: int = 0) -> TravelTimes:
    """τ shaped like the scale's rush hour: free flow × (1.4 + 0.6 profile(t)) × per-edge noise.

    The benchmarks measure speed, which does not depend on where τ comes from; a
    synthetic table keeps them free of a SUMO run.
    """
    rng = np.random.default_rng(seed)
    slot_s = config.traces.interval_s
    n_slots = int(np.ceil(config.horizon_s / slot_s))
    centres = (np.arange(n_slots) + 0.5) * slot_s
    shape = 1.4 + 0.6 * np.array([config.profile.multiplier(t) for t in centres])
    noise = rng.lognormal(0.0, 0.2, (network.n_edges, n_slots))
    mean = enforce_fifo(network.free_flow_s[:, None] * shape[None, :] * noise, slot_s)
    return TravelTimes(mean, 0.25 * mean, np.ones(mean.shape, np.int64), slot_s, network.free_flow_s)


def synthetic_paths(scale: str, seed: int) -> tuple[RoadNetwork, SlotPaths]:
    """The scale's network and path tables on its :func:`synthetic_table` (no SUMO run)."""
    config, network = scale_network(scale)
    return network, SlotPaths.build(EdgeGraph.from_network(network), synthetic_table(config, network, seed))


def timed(fn: Callable[[], object]) -> float:
    """Wall seconds of one call (perf_counter)."""
    start = time.perf_counter()
    fn()
    return time.perf_counter() - start


def emit(result: dict[str, object], out: Path | None) -> None:
    """Print the result as the last line (JSON) and optionally store it."""
    line = json.dumps(result, sort_keys=True)
    if out is not None:
        out.parent.mkdir(parents=True, exist_ok=True)
        out.write_text(line + "\n")
    print(line)
