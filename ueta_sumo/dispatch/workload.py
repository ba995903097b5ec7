"""Random dispatch instances: riders with planned routes and pending orders, for tests and benchmarks.

Routes are valid by construction (precedence, capacity); times are set so that
stops straddle several travel-time slots.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ueta_sumo.dispatch.domain import Order, Route, Stop

HOUR_S = 3600.0


@dataclass(frozen=True)
class Workload:
    """One decision's input: every rider's route and the pending orders."""

    routes: tuple[Route, ...]
    orders: tuple[Order, ...]


def random_order(order_id: str, n_edges: int, t_now_s: float, rng: np.random.Generator, sla_s: float) -> Order:
    pickup, dropoff = (int(e) for e in rng.choice(n_edges, size=2, replace=False))
    placed = t_now_s - float(rng.uniform(0.0, 300.0))
    ready = placed + float(rng.uniform(0.0, min(900.0, 0.5 * sla_s)))
    return Order(order_id, pickup, dropoff, placed, ready, placed + sla_s, int(rng.integers(1, 3)))


def random_route(
    n_edges: int,
    n_stops: int,
    capacity: int,
    t_now_s: float,
    rng: np.random.Generator,
    tag: str,
    sla_s: float,
    shift_left_s: float = 4 * HOUR_S,
) -> Route:
    """A route of about ``n_stops`` stops: some orders on board (drop-off only), some still to pick up."""
    stops: list[Stop] = []
    onboard = 0
    k = 0
    while len(stops) < n_stops:
        order = random_order(f"{tag}-{k}", n_edges, t_now_s, rng, sla_s)
        k += 1
        if order.load + onboard > capacity:
            break
        if len(stops) + 2 <= n_stops and rng.random() < 0.5:
            # picked up later: insert pickup and drop-off at random valid positions
            i = int(rng.integers(0, len(stops) + 1))
            stops.insert(i, order.pickup_stop())
            j = int(rng.integers(i + 1, len(stops) + 1))
            stops.insert(j, order.dropoff_stop())
        else:
            onboard += order.load
            stops.insert(int(rng.integers(0, len(stops) + 1)), order.dropoff_stop())
    # repair capacity: drop pickups (and their drop-offs) while some prefix is over capacity
    while True:
        load, worst = onboard, None
        for s in stops:
            load += s.load
            if load > capacity:
                worst = s.order_id
                break
        if worst is None:
            break
        stops = [s for s in stops if s.order_id != worst]
    location = int(rng.integers(0, n_edges))
    return Route(location, t_now_s, onboard, capacity, t_now_s + shift_left_s, tuple(stops))


def random_workload(
    n_edges: int,
    n_riders: int,
    n_orders: int,
    max_stops: int,
    rng: np.random.Generator,
    t_now_s: float = 1800.0,
    capacity: int = 3,
    sla_s: float = 2400.0,
    max_shift_left_s: float | None = None,
) -> Workload:
    """``n_riders`` routes of 0..``max_stops`` stops and ``n_orders`` pending orders at ``t_now_s``.

    Shifts end 4 h from now, or — with ``max_shift_left_s`` — after a uniform draw in
    ``[0, max_shift_left_s]``, so that shift ends cut some insertions.
    """
    routes = tuple(
        random_route(
            n_edges, int(rng.integers(0, max_stops + 1)), capacity, t_now_s, rng, f"r{r}", sla_s,
            4 * HOUR_S if max_shift_left_s is None else float(rng.uniform(0.0, max_shift_left_s)),
        )
        for r in range(n_riders)
    )  # fmt: skip
    orders = tuple(random_order(f"o{o}", n_edges, t_now_s, rng, sla_s) for o in range(n_orders))
    return Workload(routes, orders)
