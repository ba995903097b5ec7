"""Hand-made road networks small enough to check by hand, and random travel-time tables on them."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ueta_sumo.dispatch.domain import Order, Route
from ueta_sumo.roadnet import RoadNetwork
from ueta_sumo.traffic.travel_times import TravelTimes, enforce_fifo


def network(edges: list[tuple[str, int, int, float]], n_nodes: int, speed_mps: float = 10.0) -> RoadNetwork:
    """A RoadNetwork from ``(edge_id, from, to, length_m)`` rows; nodes on a line."""
    return RoadNetwork(
        path=Path("hand-made"),
        edge_ids=tuple(e[0] for e in edges),
        from_node=np.array([e[1] for e in edges], dtype=np.int64),
        to_node=np.array([e[2] for e in edges], dtype=np.int64),
        length_m=np.array([e[3] for e in edges], dtype=np.float64),
        speed_mps=np.full(len(edges), speed_mps),
        lanes=np.ones(len(edges), dtype=np.int64),
        tls=np.zeros(len(edges), dtype=np.bool_),
        node_ids=tuple(f"n{i}" for i in range(n_nodes)),
        node_xy=np.stack([np.arange(n_nodes) * 100.0, np.zeros(n_nodes)], axis=1),
    )


def square() -> RoadNetwork:
    """Four junctions 0→1→2→3→0 around a square (100 m sides, 10 s each) plus a diagonal 0→2 (150 m).

    Edge ``in0`` (3→0) is where a trip from node 0 starts; ``s12``/``s23`` etc. are sides.
    Every edge has its reverse, so the graph is strongly connected.
    """
    sides = [("s01", 0, 1, 100.0), ("s12", 1, 2, 100.0), ("s23", 2, 3, 100.0), ("in0", 3, 0, 100.0)]
    back = [(f"r{n[1:]}", b, a, length) for n, a, b, length in sides]
    return network([*sides, *back, ("d02", 0, 2, 150.0), ("d20", 2, 0, 150.0)], 4)


def random_table(net: RoadNetwork, rng: np.random.Generator, n_slots: int = 10, slot_s: float = 60.0) -> TravelTimes:
    ff = net.free_flow_s
    mean = enforce_fifo(ff[:, None] * rng.uniform(1.0, 3.0, (net.n_edges, n_slots)), slot_s)
    return TravelTimes(mean, mean * rng.uniform(0.0, 0.3, mean.shape), np.ones(mean.shape, np.int64), slot_s, ff)


def hand_sized_instance(
    net: RoadNetwork, seed: int, ready_max_s: float, deadline_after_s: tuple[float, float], capacity: int
) -> tuple[list[Order], list[Route]]:
    """Three random orders (placed at 0, ready within ``ready_max_s``) and two idle riders on ``net``:
    small enough for brute force over every plan."""
    rng = np.random.default_rng(seed)
    orders = []
    for k in range(3):
        pickup, dropoff = (int(e) for e in rng.choice(net.n_edges, 2, replace=False))
        ready = float(rng.uniform(0, ready_max_s))
        orders.append(Order(f"o{k}", pickup, dropoff, 0.0, ready, ready + float(rng.uniform(*deadline_after_s))))
    riders = [Route(int(rng.integers(net.n_edges)), 0.0, 0, capacity, 1e5) for _ in range(2)]
    return orders, riders
