"""The dispatch simulator: order states, riders moving on realised times, assignments, rejections.

Time advances only through :meth:`DispatchSimulator.advance`. A rider is always
*anchored*: it is (or will be) at the end of edge ``edge`` at ``t_free_s`` and free
to act from there; an edge once entered, or a stop once reached, is finished
(so a rider's anchor may lie a little in the future). Riders follow the planning
tables' shortest path of each leg, edge by edge, each edge's time drawn from the
truth when the rider enters it.

Invariant (checked by :meth:`check_invariants`, and after every step in debug
mode): every order is in exactly one state, and the state agrees with where the
order is — in no rider's stops (future, pending, delivered, rejected), a pickup and
a drop-off in one rider's stops (assigned), or only a drop-off, on board (picked up).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from enum import IntEnum

import numpy as np

from ueta_sumo.dispatch.domain import Route, Stop, StopKind
from ueta_sumo.dispatch.params import KernelParams
from ueta_sumo.dispatch.route_sim import simulate_route
from ueta_sumo.errors import ConfigError
from ueta_sumo.sim.realised import RealisedTimes, traversal_normals
from ueta_sumo.sim.world import World


class OrderStatus(IntEnum):
    FUTURE = 0  # not placed yet
    PENDING = 1  # placed, not assigned
    ASSIGNED = 2  # in a rider's plan, not picked up
    PICKED_UP = 3
    DELIVERED = 4
    REJECTED = 5  # waited longer than max_wait_s unassigned


@dataclass(frozen=True)
class SimParams:
    """Operational rules of the simulator (seconds)."""

    service_s: float = 60.0
    max_wait_s: float = 600.0
    overtime_s: float = 1800.0  # riders may finish deliveries this long after their shift
    drain_s: float = 3600.0  # after the horizon, keep going this long for open orders

    def __post_init__(self) -> None:
        for name in ("service_s", "max_wait_s", "overtime_s", "drain_s"):
            if getattr(self, name) < 0:
                raise ConfigError("<sim>", name, "a time >= 0 s", getattr(self, name))


@dataclass
class OrderRecord:
    """What happened to one order, filled in as it happens (times in seconds)."""

    status: OrderStatus = OrderStatus.FUTURE
    rider: int = -1
    t_assigned_s: float = float("nan")
    predicted_delivery_s: float = float("nan")  # promised at assignment
    predicted_sigma_s: float = float("nan")
    replanned_delivery_s: float = float("nan")  # as of the last change of its rider's plan
    replanned_sigma_s: float = float("nan")
    t_picked_up_s: float = float("nan")
    t_delivered_s: float = float("nan")


@dataclass
class RiderState:
    edge: int
    t_free_s: float
    capacity: int
    shift_end_s: float
    onboard: int = 0
    stops: list[Stop] = field(default_factory=list)
    path: list[int] = field(default_factory=list)  # remaining edges of the current leg
    busy_s: float = 0.0
    delivered: int = 0


@dataclass(frozen=True)
class AdvanceEvents:
    delivered: int
    rejected: int


class DispatchSimulator:
    """One episode of one world. Construct anew (or :meth:`reset`) for each episode."""

    def __init__(self, world: World, realised: RealisedTimes, params: SimParams, episode_key: int) -> None:
        self.world = world
        self.realised = realised
        self.params = params
        self.episode_key = episode_key
        self._plan_params = KernelParams(service_s=params.service_s)
        self.paths = world.paths_at(0.0)  # the dispatcher's tables now; refreshed as time advances
        self._order_index = {o.order_id: k for k, o in enumerate(world.orders)}
        self._placed = np.array([o.t_placed_s for o in world.orders])
        self._order_by_time = np.argsort(self._placed, kind="stable")
        self.now = 0.0
        self.records = [OrderRecord() for _ in world.orders]
        self._pending: list[int] = []  # placed, unassigned orders, oldest first
        self._next_reveal = 0  # orders are sorted by placement: the first not yet revealed
        self.delivered = 0
        self.riders = [
            RiderState(
                edge=r.start_edge,
                t_free_s=r.shift_start_s,
                capacity=r.capacity,
                shift_end_s=r.shift_end_s + params.overtime_s,
            )
            for r in world.riders
        ]
        self._reveal()

    # --- views for the kernel and the policies ------------------------------------------------

    @property
    def end_s(self) -> float:
        return self.world.horizon_s + self.params.drain_s

    def pending(self) -> list[int]:
        """Indices of placed, unassigned orders, oldest first."""
        return list(self._pending)

    def next_placement_s(self) -> float:
        """When the next order will be placed (inf when none is left)."""
        if self._next_reveal < len(self._placed):
            return float(self._placed[self._order_by_time[self._next_reveal]])
        return float("inf")

    def idle(self) -> bool:
        """No pending order: nothing can be decided until the next placement."""
        return not self._pending

    def route(self, rider: int) -> Route:
        """The rider's plan as the kernel sees it, starting from its anchor (not before now)."""
        rs = self.riders[rider]
        return Route(rs.edge, max(rs.t_free_s, self.now), rs.onboard, rs.capacity, rs.shift_end_s, tuple(rs.stops))

    def done(self) -> bool:
        """The episode is over: past the drain time, or every order delivered or rejected."""
        if self.now >= self.end_s:
            return True
        return self.now >= self.world.horizon_s and all(
            r.status in (OrderStatus.DELIVERED, OrderStatus.REJECTED) for r in self.records
        )

    # --- transitions --------------------------------------------------------------------------

    def assign(self, rider: int, order: int, i: int, j: int, eta_mu_s: float, eta_sigma_s: float) -> None:
        """Insert ``order`` into ``rider``'s plan at positions (i, j) and record its predicted delivery."""
        record = self.records[order]
        if record.status != OrderStatus.PENDING:
            raise ValueError(f"order {order} is {record.status.name}, not PENDING")
        rs = self.riders[rider]
        new = self.route(rider).insert(self.world.orders[order], i, j)
        rs.t_free_s = new.t_start_s  # an idle rider starts from now, not from when it fell idle
        if not rs.stops or new.stops[0] != rs.stops[0]:
            rs.path = []  # the next stop changed: plan the leg anew
        rs.stops = list(new.stops)
        record.status = OrderStatus.ASSIGNED
        self._pending.remove(order)
        record.rider = rider
        record.t_assigned_s = self.now
        record.predicted_delivery_s = eta_mu_s
        record.predicted_sigma_s = eta_sigma_s
        self._replan(new)

    def _replan(self, route: Route) -> None:
        """Update the predicted delivery of every order in a changed plan (the latest promise)."""
        plan = simulate_route(route, self.paths, self._plan_params)
        for stop, arrive, sigma in zip(route.stops, plan.arrival_s, plan.arrival_sigma_s, strict=True):
            if stop.kind == StopKind.DROPOFF:
                record = self.records[self._order_index[stop.order_id]]
                record.replanned_delivery_s = arrive
                record.replanned_sigma_s = sigma

    def advance(self, t_to_s: float) -> AdvanceEvents:
        """Move every rider to ``t_to_s``, reveal new orders and reject those that waited too long."""
        delivered_before = self.delivered
        for r, rs in enumerate(self.riders):
            self._move(r, rs, t_to_s)
        self.now = t_to_s
        self.paths = self.world.paths_at(self.now)
        self._reveal()
        expired = [k for k in self._pending if self.now - self._placed[k] > self.params.max_wait_s]
        for k in expired:
            self.records[k].status = OrderStatus.REJECTED
            self._pending.remove(k)
        rejected = len(expired)
        return AdvanceEvents(delivered=self.delivered - delivered_before, rejected=rejected)

    def _reveal(self) -> None:
        while self._next_reveal < len(self._placed):
            k = int(self._order_by_time[self._next_reveal])
            if self._placed[k] > self.now:
                return
            self.records[k].status = OrderStatus.PENDING
            self._pending.append(k)
            self._next_reveal += 1

    def _move(self, rider: int, rs: RiderState, t_to_s: float) -> None:
        planning = self.paths
        while rs.stops and rs.t_free_s < t_to_s:
            stop = rs.stops[0]
            if rs.edge == stop.location:
                arrive = rs.t_free_s
                done = max(arrive, stop.ready_s) + self.params.service_s
                record = self.records[self._order_index[stop.order_id]]
                if stop.kind == StopKind.PICKUP:
                    record.status = OrderStatus.PICKED_UP
                    record.t_picked_up_s = arrive
                else:
                    record.status = OrderStatus.DELIVERED
                    record.t_delivered_s = arrive
                    rs.delivered += 1
                    self.delivered += 1
                rs.onboard += stop.load
                rs.busy_s += done - arrive
                rs.t_free_s = done
                rs.stops.pop(0)
                rs.path = []
                continue
            if not rs.path:
                rs.path = planning.path(rs.edge, stop.location, rs.t_free_s)
            edge = rs.path.pop(0)
            z = traversal_normals(self.episode_key, rider, edge, rs.t_free_s)
            tau = self.realised.draw(edge, rs.t_free_s, z)
            rs.busy_s += tau
            rs.t_free_s += tau
            rs.edge = edge
        if not rs.stops:
            rs.t_free_s = max(rs.t_free_s, t_to_s)  # idle: waiting where it is

    # --- checks -------------------------------------------------------------------------------

    def check_invariants(self) -> None:
        """Raise AssertionError if any order's state disagrees with the riders' plans."""
        where: dict[str, list[tuple[int, StopKind]]] = {}
        for r, rs in enumerate(self.riders):
            for stop in rs.stops:
                where.setdefault(stop.order_id, []).append((r, stop.kind))
            load = rs.onboard
            assert 0 <= load <= rs.capacity, f"rider {r}: load {load} outside [0, {rs.capacity}]"
        for k, (order, record) in enumerate(zip(self.world.orders, self.records, strict=True)):
            seen = where.get(order.order_id, [])
            status = record.status
            if status in (OrderStatus.FUTURE, OrderStatus.PENDING, OrderStatus.DELIVERED, OrderStatus.REJECTED):
                assert not seen, f"order {k} is {status.name} but planned in {seen}"
            elif status == OrderStatus.ASSIGNED:
                assert [s for _, s in seen] == [StopKind.PICKUP, StopKind.DROPOFF], f"order {k}: {seen}"
                assert {r for r, _ in seen} == {record.rider}, f"order {k} split over riders {seen}"
            else:
                assert [s for _, s in seen] == [StopKind.DROPOFF], f"order {k} picked up but planned {seen}"
            if status == OrderStatus.FUTURE:
                assert order.t_placed_s > self.now, f"order {k} placed at {order.t_placed_s} still FUTURE"

    def rider_orders(self) -> Sequence[int]:
        """Orders delivered per rider (for workload fairness)."""
        return [rs.delivered for rs in self.riders]
