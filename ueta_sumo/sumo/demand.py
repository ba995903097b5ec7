"""Background traffic: SUMO's ``randomTrips.py`` with a time-varying rate, routes validated."""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from pathlib import Path

from ueta_sumo.config import ScaleConfig
from ueta_sumo.errors import SimulationError
from ueta_sumo.sumo.tools import python_tool, tool_script


def insertion_rates(config: ScaleConfig, demand_factor: float = 1.0) -> list[float]:
    """Vehicles per hour in each profile bin over the horizon (randomTrips' ``--insertion-rate``),
    scaled by the day's demand level."""
    bins = max(1, math.ceil(config.horizon_s / config.profile.bin_s))
    width = config.horizon_s / bins
    peak = config.traffic.vehicles_per_hour_peak * demand_factor
    return [round(peak * config.profile.multiplier((k + 0.5) * width), 1) for k in range(bins)]


def binomial_trials(config: ScaleConfig, demand_factor: float = 1.0) -> int:
    """Trials per second for ``--binomial``: enough that ``rate / n`` stays well below 1."""
    return max(4, math.ceil(4 * config.traffic.vehicles_per_hour_peak * max(1.0, demand_factor) / 3600.0))


def generate_background(config: ScaleConfig, net_path: Path, out: Path, seed: int, demand_factor: float = 1.0) -> int:
    """Write validated background routes to ``out`` (a ``.rou.xml``); return the vehicle count.

    ``--validate`` routes every trip with ``duarouter`` and drops the unroutable ones,
    so every vehicle in the file has a connected route.
    """
    trips = out.with_name(out.name.replace(".rou.xml", ".trips.xml"))
    args = [
        "--net-file", str(net_path),
        "--output-trip-file", str(trips),
        "--route-file", str(out),
        "--validate",
        "--begin", "0",
        "--end", f"{config.horizon_s:g}",
        "--insertion-rate", *[f"{r:g}" for r in insertion_rates(config, demand_factor)],
        # departures per second drawn from Binomial(n, rate/n): Poisson-like counts, so days differ
        "--binomial", str(binomial_trials(config, demand_factor)),
        "--seed", str(seed),
        "--fringe-factor", f"{config.traffic.fringe_factor:g}",
        "--min-distance", f"{config.traffic.min_distance_m:g}",
        "--prefix", "bg",
    ]  # fmt: skip
    python_tool(tool_script("randomTrips.py"), args, f"randomTrips for {out}")
    trips.unlink(missing_ok=True)
    for extra in out.parent.glob(out.name.replace(".rou.xml", ".rou.alt.xml")):
        extra.unlink()
    try:
        count = sum(1 for _, el in ET.iterparse(out) if el.tag == "vehicle")
    except (ET.ParseError, FileNotFoundError) as exc:
        raise SimulationError(f"{out}: randomTrips wrote no readable routes: {exc}") from None
    if count == 0:
        raise SimulationError(f"{out}: randomTrips produced no routable vehicle; check [traffic] in the config")
    return count
