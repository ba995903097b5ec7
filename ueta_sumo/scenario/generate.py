"""Drawing a day's orders and riders from a scale configuration.

Orders arrive as a non-homogeneous Poisson process whose rate follows the
scale's time-of-day profile (Lewis–Shedler thinning). Pickups are a fixed set
of restaurant edges, the same every day of a scale (drawn from ``layout_seed``);
drop-offs are customer edges drawn uniformly per order.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from ueta_sumo.config import ScaleConfig
from ueta_sumo.roadnet import RoadNetwork


def restaurant_edges(config: ScaleConfig, network: RoadNetwork) -> list[str]:
    """The scale's fixed restaurant edges (sorted, reproducible from ``layout_seed``)."""
    count = min(config.orders.restaurants, network.n_edges - 1)
    rng = np.random.default_rng(config.orders.layout_seed)
    picks = rng.choice(network.n_edges, size=count, replace=False)
    return [network.edge_ids[i] for i in sorted(picks)]


def arrival_times(config: ScaleConfig, rng: np.random.Generator, rate_factor: float = 1.0) -> np.ndarray:
    """Order placement times in ``[0, horizon_s)``, seconds, sorted; ``rate_factor`` scales the rate (a busy day)."""
    rate_max = config.orders.orders_per_hour_peak * rate_factor / 3600.0  # per second, the profile's maximum
    times: list[float] = []
    t = 0.0
    while True:
        t += rng.exponential(1.0 / rate_max)
        if t >= config.horizon_s:
            return np.asarray(times, dtype=np.float64)
        if rng.random() < config.profile.multiplier(t):
            times.append(t)


def generate_orders(
    config: ScaleConfig, network: RoadNetwork, rng: np.random.Generator, rate_factor: float = 1.0
) -> pd.DataFrame:
    """A day's orders in the ``orders.csv`` layout, times rounded to 0.1 s."""
    # rounded to 0.1 s, but never up to the horizon itself (a time just below it would round onto it)
    placed = np.minimum(np.round(arrival_times(config, rng, rate_factor), 1), np.floor(config.horizon_s * 10 - 1) / 10)
    n = len(placed)
    shops = restaurant_edges(config, network)
    pickup = rng.integers(0, len(shops), size=n)
    pickup_edges = [shops[i] for i in pickup]
    shop_index = network.edge_index()
    # uniform over every edge but the pickup's own: draw from n_edges - 1 and skip past it
    drop = rng.integers(0, network.n_edges - 1, size=n)
    own = np.array([shop_index[e] for e in pickup_edges], dtype=np.int64)
    drop = drop + (drop >= own)
    lo, hi = config.orders.prep_time_s
    ready = np.round(placed + rng.uniform(lo, hi, size=n), 1)
    return pd.DataFrame(
        {
            "order_id": [f"o{i:05d}" for i in range(n)],
            "t_placed_s": placed,
            "t_ready_s": ready,
            "pickup_edge": pickup_edges,
            "dropoff_edge": [network.edge_ids[i] for i in drop],
            "load": np.full(n, config.orders.load, dtype=np.int64),
            "deadline_s": np.round(placed + config.orders.sla_s, 1),
        }
    )


def fleet_forecast(config: ScaleConfig, orders_factor: float, rng: np.random.Generator) -> float:
    """The demand a platform expected for the day, as a factor on the usual (1 with a ``fixed`` schedule):
    the day's factor on orders (its level and rain) times a lognormal forecast error of mean 1."""
    if config.riders.schedule == "fixed":
        return 1.0
    sigma = config.riders.forecast_sigma
    return float(orders_factor * np.exp(sigma * rng.standard_normal() - 0.5 * sigma**2))


def fleet_size(config: ScaleConfig, forecast: float) -> int:
    """Riders scheduled for a day whose demand was forecast at ``forecast`` × the usual: at least one."""
    return max(1, round(config.riders.count * forecast))


def generate_riders(
    config: ScaleConfig, network: RoadNetwork, rng: np.random.Generator, forecast: float = 1.0
) -> pd.DataFrame:
    """The fleet in the ``riders.csv`` layout: ``fleet_size`` riders, start edges drawn uniformly, one
    shift for all."""
    n = fleet_size(config, forecast)
    starts = rng.choice(network.n_edges, size=n, replace=n > network.n_edges)
    return pd.DataFrame(
        {
            "rider_id": [f"r{i:03d}" for i in range(n)],
            "start_edge": [network.edge_ids[i] for i in starts],
            "capacity": np.full(n, config.riders.capacity, dtype=np.int64),
            "shift_start_s": np.full(n, config.riders.shift_start_s),
            "shift_end_s": np.full(n, config.shift_end_s),
        }
    )
