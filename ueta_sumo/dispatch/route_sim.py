"""Forward simulation of a route (thesis §3.2): arrival times, loads, slack and lateness.

This is the *definition* of a route's plan and cost; the fast kernel must agree
with it. The rider leaves ``route.location`` at ``route.t_start_s``; at each stop
it waits for the stop's ready time, serves for ``service_s`` and leaves.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from ueta_sumo.dispatch.domain import Route, StopKind
from ueta_sumo.dispatch.eta import LegEta
from ueta_sumo.dispatch.params import KernelParams


@dataclass(frozen=True)
class RoutePlan:
    """A route's planned times, per stop, in seconds (arrival uncertainty from independent legs)."""

    arrival_s: tuple[float, ...]
    depart_s: tuple[float, ...]
    load_after: tuple[int, ...]
    lateness_s: tuple[float, ...]
    slack_s: tuple[float, ...]  # deadline - arrival at drop-offs (inf at pickups)
    leg_mu_s: tuple[float, ...]
    leg_sigma_s: tuple[float, ...]
    arrival_sigma_s: tuple[float, ...]

    @property
    def total_mu_s(self) -> float:
        return math.fsum(self.leg_mu_s)

    @property
    def total_sigma_s(self) -> float:
        return math.fsum(self.leg_sigma_s)

    @property
    def total_lateness_s(self) -> float:
        return math.fsum(self.lateness_s)


def simulate_route(route: Route, eta: LegEta, params: KernelParams) -> RoutePlan:
    """Plan ``route`` with expected leg times μ; loads start from ``route.onboard``."""
    t = route.t_start_s
    here = route.location
    load = route.onboard
    var = 0.0
    service_s, eta_one, dropoff = params.service_s, eta.eta_one, StopKind.DROPOFF
    arr: list[float] = []
    dep: list[float] = []
    late: list[float] = []
    slack: list[float] = []
    mus: list[float] = []
    sigs: list[float] = []
    asig: list[float] = []
    loads: list[int] = []
    for stop in route.stops:  # runs for every rider at every refresh: plain locals, no lookups
        mu, sig = eta_one(here, stop.location, t)
        arrive = t + mu
        var += sig * sig
        t = max(arrive, stop.ready_s) + service_s
        load += stop.load
        is_drop = stop.kind == dropoff
        arr.append(arrive)
        dep.append(t)
        late.append(max(0.0, arrive - stop.deadline_s) if is_drop else 0.0)
        slack.append(stop.deadline_s - arrive if is_drop else math.inf)
        mus.append(mu)
        sigs.append(sig)
        asig.append(math.sqrt(var))
        loads.append(load)
        here = stop.location
    return RoutePlan(tuple(arr), tuple(dep), tuple(loads), tuple(late), tuple(slack), tuple(mus), tuple(sigs),
                     tuple(asig))  # fmt: skip


def route_cost(plan: RoutePlan, params: KernelParams) -> float:
    """``C(π; t0) = Σ (μ + β σ) + Ψ`` with ``Ψ = late_weight × Σ lateness`` (thesis §3.2)."""
    return plan.total_mu_s + params.beta * plan.total_sigma_s + params.late_weight * plan.total_lateness_s


def route_utility(route: Route, plan: RoutePlan) -> float:
    """Service utility: minus the planned click-to-door time summed over the route's drop-offs."""
    return -math.fsum(
        a - s.t_placed_s for s, a in zip(route.stops, plan.arrival_s, strict=True) if s.kind == StopKind.DROPOFF
    )


def precedence_ok(route: Route) -> bool:
    """Every order picked up in the route is dropped off later in it; no order is served twice."""
    seen_pickup: set[str] = set()
    seen_drop: set[str] = set()
    for stop in route.stops:
        if stop.kind == StopKind.PICKUP:
            if stop.order_id in seen_pickup or stop.order_id in seen_drop:
                return False
            seen_pickup.add(stop.order_id)
        else:
            if stop.order_id in seen_drop:
                return False
            seen_drop.add(stop.order_id)
    return seen_pickup <= seen_drop


def insertion_feasible(
    before: RoutePlan, after_route: Route, after: RoutePlan, new_order: str, params: KernelParams
) -> bool:
    """Constraints of an insertion, checked on the re-simulated route.

    Precedence; capacity at every stop; the last arrival within the shift; with hard
    deadlines, the new order on time and no other drop-off later than it was late before.
    (Ready times hold by construction: service never starts before ``ready_s``.)
    """
    if not precedence_ok(after_route):
        return False
    if min(after.load_after, default=0) < 0 or max(after.load_after, default=0) > after_route.capacity:
        return False
    if after.arrival_s and after.arrival_s[-1] > after_route.shift_end_s:
        return False
    if params.hard_deadlines:
        old_late = iter(before.lateness_s)
        for stop, late in zip(after_route.stops, after.lateness_s, strict=True):
            if stop.order_id == new_order:
                if late > 0.0:
                    return False
            elif late > next(old_late) + 1e-9:
                return False
    return True
