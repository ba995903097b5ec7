"""The dispatch simulator: order states, riders moving on realised times, assignments, rejections.

Time advances only through :meth:`DispatchSimulator.advance`. A rider is always
*anchored*: it is (or will be) at the end of edge ``edge`` at ``t_free_s`` and free
to act from there; an edge once entered, or a stop once reached, is finished
(so a rider's anchor may lie a little in the future). Riders follow the planning
tables' shortest path of each leg, edge by edge, each edge's time drawn from the
truth when the rider enters it (common random numbers: :class:`CommonDraws`).

What the dispatcher predicted is kept next to what happened, so that ETA metrics
mean the same for every method:

* the **quote** — the order's delivery time promised at assignment (a product KPI:
  later insertions into the same route move the delivery, by the method's choice);
* **leg forecasts** — every leg of a route as planned at an assignment (from where,
  after which stop, to which stop, departing when, μ and σ), scored against the
  leg's realised time when the rider drives that leg as planned (same stop before
  it). No later insertion can move a leg's realised time: an insertion into the leg
  breaks it, and a broken leg is not scored.

A rider works until its shift end plus the overtime (``SimParams.overtime_s``): it
serves a stop it reaches by then and enters no edge after it; what it still has
planned stays undelivered (as in the live world, where SUMO removes the taxi).

Invariant (checked by :meth:`check_invariants`, and after every step in debug
mode): every order is in exactly one state, and the state agrees with where the
order is — in no rider's stops (future, pending, delivered, rejected), a pickup and
a drop-off in one rider's stops (assigned), or only a drop-off, on board (picked up).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from enum import IntEnum
from typing import NamedTuple

import numpy as np

from ueta_sumo.dispatch.domain import Route, Stop, StopKind
from ueta_sumo.dispatch.params import KernelParams
from ueta_sumo.dispatch.route_sim import simulate_route
from ueta_sumo.errors import ConfigError
from ueta_sumo.sim.realised import CommonDraws, RealisedTimes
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
    """Operational rules of the simulator (seconds). The time at each stop is the day's
    (:attr:`World.service_s`, from its scale's ``orders.service_s``), not a rule of the simulator."""

    max_wait_s: float = 600.0
    overtime_s: float = 1800.0  # riders may finish deliveries this long after their shift
    drain_s: float = 3600.0  # after the horizon, keep going this long for open orders

    def __post_init__(self) -> None:
        for name in ("max_wait_s", "overtime_s", "drain_s"):
            if getattr(self, name) < 0:
                raise ConfigError("<sim>", name, "a time >= 0 s", getattr(self, name))


@dataclass
class OrderRecord:
    """What happened to one order, filled in as it happens (times in seconds)."""

    status: OrderStatus = OrderStatus.FUTURE
    rider: int = -1
    t_assigned_s: float = float("nan")
    quote_s: float = float("nan")  # the delivery time promised at assignment
    quote_sigma_s: float = float("nan")
    t_picked_up_s: float = float("nan")
    t_delivered_s: float = float("nan")


StopKey = tuple[str, StopKind]  # (order id, pickup or drop-off)


@dataclass(frozen=True)
class LegForecast:
    """One leg of a route as planned at an assignment (seconds)."""

    origin: int  # the edge the leg starts from (a stop's location, or the rider's anchor)
    after: StopKey | None  # the stop served before the leg (None: none yet this episode)
    stop: StopKey  # the stop the leg ends at
    t_forecast_s: float
    t_depart_s: float  # planned departure
    mu_s: float
    sigma_s: float


class LegOutcome(NamedTuple):
    lead_s: float  # planned departure minus the time of the forecast
    mu_s: float
    sigma_s: float
    realised_s: float


class Traversal(NamedTuple):
    rider: int
    edge: int
    t_enter_s: float
    tau_s: float
    draw: int  # n: the traversal's index in its (edge, bucket) stream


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
    last_stop: StopKey | None = None
    left_at: dict[int, float] = field(default_factory=dict)  # edge -> when the rider last left its end
    forecasts: list[LegForecast] = field(default_factory=list)  # legs planned, not yet driven


@dataclass(frozen=True)
class AdvanceEvents:
    """Orders delivered and rejected during one advance (order indices)."""

    delivered: tuple[int, ...]
    rejected: tuple[int, ...]


class DispatchSimulator:
    """One episode of one world. Construct anew (or :meth:`reset`) for each episode."""

    def __init__(self, world: World, realised: RealisedTimes, params: SimParams, episode_key: int) -> None:
        self.world = world
        self.realised = realised
        self.params = params
        self.episode_key = episode_key
        self.draws = CommonDraws(episode_key, world.truth.slot_s)
        self.traversals: list[Traversal] = []
        self.legs: list[LegOutcome] = []  # leg forecasts scored against what happened
        self.legs_broken = 0  # leg forecasts whose leg was not driven as planned
        self.service_s = world.service_s
        self._plan_params = KernelParams(service_s=world.service_s)
        self.paths = world.paths_at(0.0)  # the dispatcher's tables now; refreshed as time advances
        self._order_index = {o.order_id: k for k, o in enumerate(world.orders)}
        self._placed = self._reveal_times()  # when each order becomes known to the dispatcher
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

    def _reveal_times(self) -> np.ndarray:
        """When each order becomes known (and its wait for an assignment starts): its placement."""
        return np.array([o.t_placed_s for o in self.world.orders])

    # --- views for the kernel and the policies ------------------------------------------------

    @property
    def end_s(self) -> float:
        return self.world.horizon_s + self.params.drain_s

    def pending(self) -> list[int]:
        """Indices of placed, unassigned orders, oldest first."""
        return list(self._pending)

    def revealed(self) -> int:
        """How many orders the dispatcher knows of so far (placed by now, whatever became of them)."""
        return self._next_reveal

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
        """Insert ``order`` into ``rider``'s plan at positions (i, j); record its quote and the plan's legs."""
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
        record.quote_s = eta_mu_s
        record.quote_sigma_s = eta_sigma_s
        self._forecast_legs(rs, new)

    def replan(self, routes: Sequence[Route]) -> list[int]:
        """Adopt new plans (one route per rider); returns the riders whose plan changed.

        The order of stops and which rider serves a not-yet-picked-up order may change, and
        pending orders may join a plan (they are assigned, and quoted from it). Every planned
        order stays planned and keeps its quote, and a picked-up order stays with its rider.
        A plan that breaks this is refused before anything changes.
        """
        if len(routes) != len(self.riders):
            raise ValueError(f"a plan needs one route per rider ({len(self.riders)}), got {len(routes)}")
        for r, route in enumerate(routes):
            now = self.route(r)
            if (route.location, route.t_start_s, route.onboard, route.capacity, route.shift_end_s) != (
                now.location, now.t_start_s, now.onboard, now.capacity, now.shift_end_s):  # fmt: skip
                raise ValueError(f"rider {r}: a plan must start where and when the rider is, with what it carries")
        stops: dict[str, list[tuple[int, StopKind]]] = {}
        for r, route in enumerate(routes):
            for stop in route.stops:
                stops.setdefault(stop.order_id, []).append((r, stop.kind))
        planned = {stop.order_id: r for r, rs in enumerate(self.riders) for stop in rs.stops}
        if not set(planned) <= set(stops):
            raise ValueError(f"a plan must keep the planned orders; it drops {sorted(set(planned) - set(stops))}")
        for order_id, seen in stops.items():
            k = self._order_index[order_id]
            status = self.records[k].status
            on_board = status == OrderStatus.PICKED_UP
            if on_board and seen != [(planned.get(order_id, -1), StopKind.DROPOFF)]:
                raise ValueError(f"order {order_id} is on board rider {planned.get(order_id)}; a plan may not move it")
            if not on_board and (len({r for r, _ in seen}) != 1 or [kind for _, kind in seen] != [
                    StopKind.PICKUP, StopKind.DROPOFF]):  # fmt: skip
                raise ValueError(f"order {order_id}: a plan needs its pickup, then its drop-off, on one rider")
            if order_id not in planned and status != OrderStatus.PENDING:
                raise ValueError(f"only pending orders may join a plan; order {order_id} is {status.name}")
        for r, route in enumerate(routes):
            load = route.onboard
            for stop in route.stops:
                load += stop.load
                if not 0 <= load <= route.capacity:
                    raise ValueError(f"rider {r}: a plan must keep the load within [0, {route.capacity}], got {load}")
        joining = [self._order_index[o] for o in stops if o not in planned]
        changed = []
        for r, (rs, route) in enumerate(zip(self.riders, routes, strict=True)):
            if tuple(rs.stops) == route.stops:
                continue
            if not rs.stops or not route.stops or route.stops[0] != rs.stops[0]:
                rs.path = []  # the next stop changed: plan the leg anew
            keys = {(st.order_id, st.kind) for st in route.stops}
            kept = [f for f in rs.forecasts if f.stop in keys]
            self.legs_broken += len(rs.forecasts) - len(kept)  # legs that will not be driven
            rs.forecasts = kept
            rs.stops = list(route.stops)
            rs.t_free_s = route.t_start_s
            for stop in route.stops:
                self.records[self._order_index[stop.order_id]].rider = r
            self._quote_joining(route, set(joining))
            self._forecast_legs(rs, route)
            changed.append(r)
        return changed

    def _quote_joining(self, route: Route, joining: set[int]) -> None:
        """Assign the pending orders a new plan takes on, each quoted from that plan."""
        plan = None
        for m, stop in enumerate(route.stops):
            k = self._order_index[stop.order_id]
            if k not in joining or stop.kind != StopKind.DROPOFF:
                continue
            plan = plan or simulate_route(route, self.paths, self._plan_params)
            record = self.records[k]
            record.status = OrderStatus.ASSIGNED
            record.t_assigned_s = self.now
            record.quote_s = plan.arrival_s[m]
            record.quote_sigma_s = plan.arrival_sigma_s[m]
            self._pending.remove(k)

    def _forecast_legs(self, rs: RiderState, route: Route) -> None:
        """Record every leg of the new plan, as the dispatcher's tables predict it now."""
        plan = simulate_route(route, self.paths, self._plan_params)
        origin, after, depart = route.location, rs.last_stop, route.t_start_s
        for m, stop in enumerate(route.stops):
            key = (stop.order_id, stop.kind)
            if origin != stop.location:  # a zero-length leg has nothing to predict
                rs.forecasts.append(
                    LegForecast(origin, after, key, self.now, depart, plan.leg_mu_s[m], plan.leg_sigma_s[m])
                )
            origin, after, depart = stop.location, key, plan.depart_s[m]

    def advance(self, t_to_s: float) -> AdvanceEvents:
        """Move every rider to ``t_to_s``, reveal new orders and reject those that waited too long."""
        delivered: list[int] = []
        for r, rs in enumerate(self.riders):
            self._move(r, rs, t_to_s, delivered)
        return self._advance_clock(t_to_s, delivered)

    def _advance_clock(self, t_to_s: float, delivered: list[int]) -> AdvanceEvents:
        """The riders have moved to ``t_to_s``: reveal new orders, reject those that waited too long."""
        self.now = t_to_s
        self.paths = self.world.paths_at(self.now)
        self._reveal()
        expired = [k for k in self._pending if self.now - self._placed[k] > self.params.max_wait_s]
        for k in expired:
            self._reject(k)
        return AdvanceEvents(delivered=tuple(delivered), rejected=tuple(expired))

    def _reject(self, order: int) -> None:
        self.records[order].status = OrderStatus.REJECTED
        self._pending.remove(order)

    def _reveal(self) -> None:
        while self._next_reveal < len(self._placed):
            k = int(self._order_by_time[self._next_reveal])
            if self._placed[k] > self.now:
                return
            self.records[k].status = OrderStatus.PENDING
            self._pending.append(k)
            self._next_reveal += 1

    def _move(self, rider: int, rs: RiderState, t_to_s: float, delivered: list[int]) -> None:
        planning = self.paths
        while rs.stops and rs.t_free_s < t_to_s:
            if rs.t_free_s > rs.shift_end_s:
                # the shift and its overtime are over: the rider goes home, as the live world removes it
                # (device.taxi.end), and what it still carries or was to collect stays undelivered
                break
            stop = rs.stops[0]
            if rs.edge == stop.location:
                arrive = rs.t_free_s
                done = max(arrive, stop.ready_s) + self.service_s
                k = self._order_index[stop.order_id]
                record = self.records[k]
                if stop.kind == StopKind.PICKUP:
                    record.status = OrderStatus.PICKED_UP
                    record.t_picked_up_s = arrive
                else:
                    record.status = OrderStatus.DELIVERED
                    record.t_delivered_s = arrive
                    rs.delivered += 1
                    self.delivered += 1
                    delivered.append(k)
                self._score_legs(rs, (stop.order_id, stop.kind), arrive)
                rs.onboard += stop.load
                rs.busy_s += done - arrive
                rs.t_free_s = done
                rs.stops.pop(0)
                rs.path = []
                continue
            if not rs.path:
                rs.path = planning.path(rs.edge, stop.location, rs.t_free_s)
                rs.left_at[rs.edge] = rs.t_free_s  # the leg (re)starts here, now
            edge = rs.path.pop(0)
            z0, z1, n = self.draws.next(edge, rs.t_free_s)
            tau = self.realised.draw(edge, rs.t_free_s, (z0, z1))
            self.traversals.append(Traversal(rider, edge, rs.t_free_s, tau, n))
            rs.busy_s += tau
            rs.t_free_s += tau
            rs.edge = edge
            rs.left_at[edge] = rs.t_free_s
        if not rs.stops:
            rs.t_free_s = max(rs.t_free_s, t_to_s)  # idle: waiting where it is

    def _score_legs(self, rs: RiderState, stop: StopKey, arrive_s: float) -> None:
        """The rider reached ``stop``: score the forecasts of legs that end there and were driven as planned."""
        keep = []
        for f in rs.forecasts:
            if f.stop != stop:
                keep.append(f)
            elif f.after == rs.last_stop and f.origin in rs.left_at:
                realised = arrive_s - rs.left_at[f.origin]
                self.legs.append(LegOutcome(f.t_depart_s - f.t_forecast_s, f.mu_s, f.sigma_s, realised))
            else:
                self.legs_broken += 1
        rs.forecasts = keep
        rs.last_stop = stop
        rs.left_at = {}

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
                assert self._placed[k] > self.now, f"order {k} known from {self._placed[k]} still FUTURE"

    def rider_orders(self) -> Sequence[int]:
        """Orders delivered per rider (for workload fairness)."""
        return [rs.delivered for rs in self.riders]
