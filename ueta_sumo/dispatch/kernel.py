"""The fast insertion kernel: the reference's semantics, compiled with numba.

For a rider's route of L stops and an order there are (L+1)(L+2)/2 insertions. The
kernel avoids re-simulating what an insertion leaves unchanged:

* the stops before the pickup keep their old plan (prefix sums of the old route);
* for a fixed pickup position ``i``, the stops between pickup and drop-off grow by
  one as ``j`` grows, so that shared part is simulated once per ``i``; a capacity or
  hard-deadline violation in it ends the ``j`` loop (every larger ``j`` has it too);
* after the drop-off, once the rider leaves a stop at exactly its old departure time
  (waiting at a pickup absorbed the detour), the rest of the route is the old one
  and its sums are added from the old plan.

Travel times come from :class:`~ueta_sumo.traffic.paths.SlotPaths` tables with the
same interpolation as :meth:`SlotPaths.eta`, so the results equal the reference's.
"""

from __future__ import annotations

from collections.abc import Sequence

import numba
import numpy as np
import numpy.typing as npt

from ueta_sumo.dispatch.candidates import Candidates
from ueta_sumo.dispatch.domain import Order, Route, StopKind
from ueta_sumo.dispatch.params import KernelParams
from ueta_sumo.errors import ScenarioError
from ueta_sumo.traffic.paths import SlotPaths

FloatArray = npt.NDArray[np.float64]
IntArray = npt.NDArray[np.int64]


@numba.njit(cache=True, inline="always")
def _leg(time_s, var_s2, mean_s, std_s, to_node, from_node, slot_s, u, v, t):  # type: ignore[no-untyped-def]
    if u == v:
        return 0.0, 0.0
    n_slots = mean_s.shape[1]
    x = t / slot_s - 0.5
    x = min(max(x, 0.0), n_slots - 1.0)
    k0 = int(np.floor(x))
    k1 = min(k0 + 1, n_slots - 1)
    w = x - k0
    a = to_node[u]
    b = from_node[v]
    m0 = time_s[k0, a, b] + mean_s[v, k0]
    m1 = time_s[k1, a, b] + mean_s[v, k1]
    q0 = var_s2[k0, a, b] + std_s[v, k0] ** 2
    q1 = var_s2[k1, a, b] + std_s[v, k1] ** 2
    return (1.0 - w) * m0 + w * m1, np.sqrt((1.0 - w) * q0 + w * q1)


# The one function of the package over 120 lines, on purpose: its loops share the old plan's prefix
# arrays and break out of each other (see the module docstring); split into numba functions, every
# piece would take and return those arrays, which is harder to read than the loops themselves.
@numba.njit(cache=True)
def _kernel(  # type: ignore[no-untyped-def]
    time_s, var_s2, mean_s, std_s, to_node, from_node, slot_s,
    r_loc, r_t0, r_onboard, r_cap, r_shift_end, r_ptr,
    s_loc, s_ready, s_deadline, s_load, s_placed, s_isdrop,
    o_pick, o_drop, o_ready, o_deadline, o_load, o_placed,
    allowed, beta, service, late_w, hard,
    out_int, out_float,
):  # fmt: skip
    count = 0
    n_riders = r_loc.shape[0]
    n_orders = o_pick.shape[0]
    for r in range(n_riders):
        base = r_ptr[r]
        n = r_ptr[r + 1] - base
        # the old plan, index 0 = the start state, m = after old stop m (1-based)
        dep = np.empty(n + 1)
        loc = np.empty(n + 1, dtype=np.int64)
        load = np.empty(n + 1, dtype=np.int64)
        late = np.zeros(n + 1)
        arr_old = np.empty(n + 1)
        c_mu = np.zeros(n + 1)
        c_sig = np.zeros(n + 1)
        c_late = np.zeros(n + 1)
        c_ctd = np.zeros(n + 1)
        c_var = np.zeros(n + 1)
        dep[0] = r_t0[r]
        loc[0] = r_loc[r]
        load[0] = r_onboard[r]
        arr_old[0] = r_t0[r]
        for m in range(1, n + 1):
            s = base + m - 1
            mu, sig = _leg(time_s, var_s2, mean_s, std_s, to_node, from_node, slot_s, loc[m - 1], s_loc[s], dep[m - 1])
            a = dep[m - 1] + mu
            arr_old[m] = a
            dep[m] = max(a, s_ready[s]) + service
            loc[m] = s_loc[s]
            load[m] = load[m - 1] + s_load[s]
            lt = max(0.0, a - s_deadline[s]) if s_isdrop[s] else 0.0
            late[m] = lt
            c_mu[m] = c_mu[m - 1] + mu
            c_sig[m] = c_sig[m - 1] + sig
            c_late[m] = c_late[m - 1] + lt
            c_ctd[m] = c_ctd[m - 1] + ((a - s_placed[s]) if s_isdrop[s] else 0.0)
            c_var[m] = c_var[m - 1] + sig * sig
        cost0 = c_mu[n] + beta * c_sig[n] + late_w * c_late[n]
        cap = r_cap[r]
        for o in range(n_orders):
            if not allowed[r, o] or o_load[o] > cap:
                continue
            ld = o_load[o]
            for i in range(1, n + 2):
                # pickup at new position i, after old stops 1..i-1
                if load[i - 1] + ld > cap:
                    continue
                t = dep[i - 1]
                mu, sig = _leg(time_s, var_s2, mean_s, std_s, to_node, from_node, slot_s, loc[i - 1], o_pick[o], t)
                t = max(t + mu, o_ready[o]) + service
                here = o_pick[o]
                p_mu = c_mu[i - 1] + mu
                p_sig = c_sig[i - 1] + sig
                p_var = c_var[i - 1] + sig * sig
                p_late = c_late[i - 1]
                p_ctd = c_ctd[i - 1]
                for j in range(i + 1, n + 3):
                    if j > i + 1:
                        # old stop m = j - 2 joins the shared part, carrying the new load
                        m = j - 2
                        s = base + m - 1
                        if load[m] + ld > cap:
                            break
                        mu, sig = _leg(time_s, var_s2, mean_s, std_s, to_node, from_node, slot_s, here, s_loc[s], t)
                        a = t + mu
                        lt = max(0.0, a - s_deadline[s]) if s_isdrop[s] else 0.0
                        if hard and lt > late[m] + 1e-9:
                            break
                        p_mu += mu
                        p_sig += sig
                        p_var += sig * sig
                        p_late += lt
                        if s_isdrop[s]:
                            p_ctd += a - s_placed[s]
                        t = max(a, s_ready[s]) + service
                        here = s_loc[s]
                    # drop-off at new position j
                    mu, sig = _leg(time_s, var_s2, mean_s, std_s, to_node, from_node, slot_s, here, o_drop[o], t)
                    arr_d = t + mu
                    late_d = max(0.0, arr_d - o_deadline[o])
                    if hard and late_d > 0.0:
                        continue
                    q_mu = p_mu + mu
                    q_sig = p_sig + sig
                    q_late = p_late + late_d
                    q_ctd = p_ctd + (arr_d - o_placed[o])
                    var_d = p_var + sig * sig
                    tt = arr_d + service
                    h = o_drop[o]
                    last = arr_d
                    ok = True
                    for m in range(j - 1, n + 1):  # the old stops after the drop-off
                        s = base + m - 1
                        mu, sig = _leg(time_s, var_s2, mean_s, std_s, to_node, from_node, slot_s, h, s_loc[s], tt)
                        a = tt + mu
                        lt = max(0.0, a - s_deadline[s]) if s_isdrop[s] else 0.0
                        if hard and lt > late[m] + 1e-9:
                            ok = False
                            break
                        q_mu += mu
                        q_sig += sig
                        q_late += lt
                        if s_isdrop[s]:
                            q_ctd += a - s_placed[s]
                        tt = max(a, s_ready[s]) + service
                        h = s_loc[s]
                        last = a
                        if tt == dep[m]:  # back on the old schedule: the rest is the old plan
                            q_mu += c_mu[n] - c_mu[m]
                            q_sig += c_sig[n] - c_sig[m]
                            q_late += c_late[n] - c_late[m]
                            q_ctd += c_ctd[n] - c_ctd[m]
                            if m < n:
                                last = arr_old[n]
                            break
                    if not ok or last > r_shift_end[r]:
                        continue
                    out_int[count, 0] = r
                    out_int[count, 1] = o
                    out_int[count, 2] = i
                    out_int[count, 3] = j
                    out_float[count, 0] = (q_mu + beta * q_sig + late_w * q_late) - cost0
                    out_float[count, 1] = c_ctd[n] - q_ctd
                    out_float[count, 2] = q_mu - c_mu[n]
                    out_float[count, 3] = q_sig - c_sig[n]
                    out_float[count, 4] = arr_d
                    out_float[count, 5] = np.sqrt(var_d)
                    count += 1
    return count


@numba.njit(cache=True)
def _route_costs(  # type: ignore[no-untyped-def]
    time_s, var_s2, mean_s, std_s, to_node, from_node, slot_s,
    r_loc, r_t0, r_onboard, r_cap, r_shift_end, r_ptr,
    s_loc, s_ready, s_deadline, s_load, s_placed, s_isdrop,
    beta, service, late_w, cost_out, last_arrival_out,
):  # fmt: skip
    for r in range(r_loc.shape[0]):
        t = r_t0[r]
        here = r_loc[r]
        c = 0.0
        a = t
        for s in range(r_ptr[r], r_ptr[r + 1]):
            mu, sig = _leg(time_s, var_s2, mean_s, std_s, to_node, from_node, slot_s, here, s_loc[s], t)
            a = t + mu
            c += mu + beta * sig
            if s_isdrop[s]:
                c += late_w * max(0.0, a - s_deadline[s])
            t = max(a, s_ready[s]) + service
            here = s_loc[s]
        cost_out[r] = c
        last_arrival_out[r] = a if r_ptr[r + 1] > r_ptr[r] else -np.inf


def route_costs(routes: Sequence[Route], paths: SlotPaths, params: KernelParams) -> tuple[FloatArray, FloatArray]:
    """Per route, its planned cost C(π) (as :func:`~ueta_sumo.dispatch.route_sim.route_cost`) and its
    last planned arrival (``-inf`` for an empty route), for many routes in one compiled pass."""
    cost = np.zeros(len(routes))
    last = np.full(len(routes), -np.inf)
    if routes:
        tt = paths.tt
        _route_costs(  # type: ignore[call-arg]
            paths.time_s, paths.var_s2, tt.mean_s, tt.std_s, paths.graph.to_node, paths.graph.from_node, tt.slot_s,
            *_pack_routes(routes), params.beta, params.service_s, params.late_weight, cost, last,
        )  # fmt: skip
    return cost, last


def _pack_routes(routes: Sequence[Route]) -> tuple[npt.NDArray[np.generic], ...]:
    ptr = np.zeros(len(routes) + 1, dtype=np.int64)
    ptr[1:] = np.cumsum([len(r.stops) for r in routes])
    stops = [s for r in routes for s in r.stops]
    return (
        np.array([r.location for r in routes], dtype=np.int64),
        np.array([r.t_start_s for r in routes], dtype=np.float64),
        np.array([r.onboard for r in routes], dtype=np.int64),
        np.array([r.capacity for r in routes], dtype=np.int64),
        np.array([r.shift_end_s for r in routes], dtype=np.float64),
        ptr,
        np.array([s.location for s in stops], dtype=np.int64),
        np.array([s.ready_s for s in stops], dtype=np.float64),
        np.array([s.deadline_s for s in stops], dtype=np.float64),
        np.array([s.load for s in stops], dtype=np.int64),
        np.array([s.t_placed_s for s in stops], dtype=np.float64),
        np.array([s.kind == StopKind.DROPOFF for s in stops], dtype=np.bool_),
    )


def _pack_orders(orders: Sequence[Order]) -> tuple[npt.NDArray[np.generic], ...]:
    return (
        np.array([o.pickup for o in orders], dtype=np.int64),
        np.array([o.dropoff for o in orders], dtype=np.int64),
        np.array([o.t_ready_s for o in orders], dtype=np.float64),
        np.array([o.deadline_s for o in orders], dtype=np.float64),
        np.array([o.load for o in orders], dtype=np.int64),
        np.array([o.t_placed_s for o in orders], dtype=np.float64),
    )


def fast_candidates(
    routes: Sequence[Route],
    orders: Sequence[Order],
    paths: SlotPaths,
    params: KernelParams,
    allowed: npt.NDArray[np.bool_] | None = None,
) -> Candidates:
    """Every feasible insertion, best ``params.top_k`` first — equal to :func:`reference_candidates`."""
    return all_insertions(routes, orders, paths, params, allowed).best(params.top_k)


def all_insertions(
    routes: Sequence[Route],
    orders: Sequence[Order],
    paths: SlotPaths,
    params: KernelParams,
    allowed: npt.NDArray[np.bool_] | None = None,
) -> Candidates:
    """Every feasible insertion, unsorted: rider by rider, then order, ``i``, ``j`` (the kernel's loop order)."""
    n_r, n_o = len(routes), len(orders)
    if n_r == 0 or n_o == 0:
        return Candidates.empty()
    mask = np.ones((n_r, n_o), dtype=np.bool_) if allowed is None else np.asarray(allowed, dtype=np.bool_)
    lengths = np.array([len(r.stops) for r in routes], dtype=np.int64)
    capacity = int(((lengths + 1) * (lengths + 2) // 2 * mask.sum(axis=1)).sum())
    out_int = np.empty((capacity, 4), dtype=np.int64)
    out_float = np.empty((capacity, 6), dtype=np.float64)
    tt = paths.tt
    count = _kernel(  # type: ignore[call-arg]
        paths.time_s, paths.var_s2, tt.mean_s, tt.std_s, paths.graph.to_node, paths.graph.from_node, tt.slot_s,
        *_pack_routes(routes), *_pack_orders(orders),
        mask, params.beta, params.service_s, params.late_weight, params.hard_deadlines,
        out_int, out_float,
    )  # fmt: skip
    ints, floats = out_int[:count], out_float[:count]
    return Candidates(
        rider=ints[:, 0].copy(), order=ints[:, 1].copy(), i=ints[:, 2].copy(), j=ints[:, 3].copy(),
        delta_cost=floats[:, 0].copy(), delta_utility=floats[:, 1].copy(), delta_mu=floats[:, 2].copy(),
        delta_sigma=floats[:, 3].copy(), eta_mu_s=floats[:, 4].copy(), eta_sigma_s=floats[:, 5].copy(),
    )  # fmt: skip


def check_locations(routes: Sequence[Route], orders: Sequence[Order], n_edges: int) -> None:
    """Every location must be an edge index of the network; raise ScenarioError naming the first that is not."""
    for order in orders:
        for field, edge in (("pickup", order.pickup), ("dropoff", order.dropoff)):
            if not 0 <= edge < n_edges:
                raise ScenarioError(
                    f"order {order.order_id!r}: field '{field}': expected an edge index < {n_edges}, got {edge}"
                )
    for k, route in enumerate(routes):
        for edge in (route.location, *(s.location for s in route.stops)):
            if not 0 <= edge < n_edges:
                raise ScenarioError(f"route {k}: field 'location': expected an edge index < {n_edges}, got {edge}")


def nearest_rider_mask(
    routes: Sequence[Route], orders: Sequence[Order], paths: SlotPaths, n: int
) -> npt.NDArray[np.bool_]:
    """Pruning: ``mask[r, o]`` is true for the ``n`` riders closest (in η from their start) to each pickup.

    Closeness is η from the route's start location and time, not from its last stop:
    a cheap proxy, and the pruning is off (``n = 0``) in correctness tests.
    """
    n_r, n_o = len(routes), len(orders)
    if n == 0 or n >= n_r:
        return np.ones((n_r, n_o), dtype=np.bool_)
    loc = np.array([r.location for r in routes], dtype=np.int64)
    t0 = np.array([r.t_start_s for r in routes], dtype=np.float64)
    pick = np.array([o.pickup for o in orders], dtype=np.int64)
    eta, _ = paths.eta(loc[:, None], pick[None, :], t0[:, None])
    order = np.argsort(eta, axis=0, kind="stable")[:n]
    mask = np.zeros((n_r, n_o), dtype=np.bool_)
    mask[order, np.arange(n_o)[None, :]] = True
    return mask


def insertion_candidates(
    routes: Sequence[Route], orders: Sequence[Order], paths: SlotPaths, params: KernelParams
) -> Candidates:
    """The kernel as the dispatcher uses it: inputs checked, pruning from ``params``, top-K best first.

    An order whose load exceeds every rider's capacity, or that no rider can take in
    time under hard deadlines, simply has no candidate (a documented rejection).
    """
    check_locations(routes, orders, paths.tt.n_edges)
    mask = nearest_rider_mask(routes, orders, paths, params.nearest_riders)
    return fast_candidates(routes, orders, paths, params, mask)
