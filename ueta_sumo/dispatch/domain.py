"""The dispatch domain: orders, riders, stops and routes as small frozen types.

Locations are edge indices of the :class:`~ueta_sumo.roadnet.RoadNetwork`; a stop
lies at the end of its edge (see :mod:`ueta_sumo.traffic.paths`). Times are
seconds since the start of the day.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from enum import IntEnum

from ueta_sumo.errors import ScenarioError


class StopKind(IntEnum):
    PICKUP = 0
    DROPOFF = 1


@dataclass(frozen=True)
class Order:
    """A delivery request: fetch ``load`` at ``pickup`` from ``t_ready_s``, bring it to ``dropoff``.

    Raises:
        ScenarioError: pickup equal to drop-off, load < 1, a ready time before the
            order is placed, or a deadline not after the ready time.
    """

    order_id: str
    pickup: int
    dropoff: int
    t_placed_s: float
    t_ready_s: float
    deadline_s: float
    load: int = 1

    def __post_init__(self) -> None:
        where = f"order {self.order_id!r}"
        if self.pickup == self.dropoff:
            raise ScenarioError(f"{where}: field 'dropoff': expected an edge other than the pickup {self.pickup}")
        if self.load < 1:
            raise ScenarioError(f"{where}: field 'load': expected an integer >= 1, got {self.load}")
        if not self.t_ready_s >= self.t_placed_s:
            raise ScenarioError(f"{where}: field 't_ready_s': expected >= t_placed_s {self.t_placed_s}")
        if not self.deadline_s > self.t_ready_s:
            raise ScenarioError(f"{where}: field 'deadline_s': expected a time after t_ready_s {self.t_ready_s}")

    def pickup_stop(self) -> Stop:
        return Stop(self.order_id, StopKind.PICKUP, self.pickup, self.t_ready_s, math.inf, self.load, self.t_placed_s)

    def dropoff_stop(self) -> Stop:
        return Stop(
            self.order_id, StopKind.DROPOFF, self.dropoff, -math.inf, self.deadline_s, -self.load, self.t_placed_s
        )


@dataclass(frozen=True)
class Rider:
    """A courier with a capacity (in load units) and a shift ``[shift_start_s, shift_end_s)``."""

    rider_id: str
    start_edge: int
    capacity: int
    shift_start_s: float
    shift_end_s: float

    def __post_init__(self) -> None:
        if self.capacity < 1:
            raise ScenarioError(f"rider {self.rider_id!r}: field 'capacity': expected >= 1, got {self.capacity}")
        if not self.shift_end_s > self.shift_start_s:
            raise ScenarioError(f"rider {self.rider_id!r}: field 'shift_end_s': expected after shift_start_s")


@dataclass(frozen=True)
class Stop:
    """One planned stop: a pickup (``load > 0``) or a drop-off (``load < 0``) of an order.

    ``ready_s`` is the earliest service start (``-inf`` for drop-offs), ``deadline_s``
    the latest on-time arrival (``inf`` for pickups), ``t_placed_s`` the order's
    placement time (for click-to-door).
    """

    order_id: str
    kind: StopKind
    location: int
    ready_s: float
    deadline_s: float
    load: int
    t_placed_s: float


@dataclass(frozen=True)
class Route:
    """A rider's plan: free at ``location`` at ``t_start_s`` with ``onboard`` load, then ``stops``.

    ``location`` is where the rider is committed to be (its position now, or the end
    of the edge it is on); the thesis's ``v_0``.
    """

    location: int
    t_start_s: float
    onboard: int
    capacity: int
    shift_end_s: float
    stops: tuple[Stop, ...] = ()

    def insert(self, order: Order, i: int, j: int) -> Route:
        """``Insert(π, p@i, d@j)`` with the thesis's 1-based positions, ``1 <= i < j <= L + 2``."""
        n = len(self.stops)
        if not 1 <= i < j <= n + 2:
            raise ValueError(f"insertion positions must satisfy 1 <= i < j <= {n + 2}, got i={i}, j={j}")
        stops = list(self.stops)
        stops.insert(i - 1, order.pickup_stop())
        stops.insert(j - 1, order.dropoff_stop())
        return Route(self.location, self.t_start_s, self.onboard, self.capacity, self.shift_end_s, tuple(stops))
