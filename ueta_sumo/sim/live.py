"""The live world: the dispatch simulator with riders that drive in SUMO.

:class:`LiveSimulator` is a :class:`~ueta_sumo.sim.simulator.DispatchSimulator` whose
riders do not move on drawn travel times: every ``advance`` runs the day's SUMO
(:class:`~ueta_sumo.sumo.live.LiveRun`) to the new time and takes what happened there —
who boarded, who was delivered, where each rider is. Order states, quotes, rejections
and every KPI are the base class's, so the replay and the live world are scored by the
same code. The kernel keeps planning on the planner's tables; a plan is sent to SUMO
when it changes (``assign``, ``replan``).

With a SUMO dispatcher (``dispatcher`` one of ``BUILTIN_DISPATCHERS``) the simulator is
*passive*: SUMO assigns and routes, nobody here plans, and an order goes from pending
to picked up to delivered as SUMO reports it. Such an order is never rejected (SUMO's
algorithms keep every request); one still open at the end counts as undelivered.

A rider's work ends at its shift end plus the overtime, as in the replay: SUMO's taxi
device would finish the customers on board after ``device.taxi.end``, but a pickup or
delivery past that time is not counted (the order stays undelivered).

What differs from the replay, by construction: a rider's position is the edge SUMO
has it on (its anchor is "now", or the end of the stop it is serving); a leg's realised
time runs from when the rider left its previous stop (or was sent from where it was)
to when the person boarded or alighted.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import replace

import numpy as np

from ueta_sumo.dispatch.domain import Route, StopKind
from ueta_sumo.errors import ConfigError, SimulationError
from ueta_sumo.sim.realised import RealisedTimes
from ueta_sumo.sim.simulator import AdvanceEvents, DispatchSimulator, OrderStatus, SimParams
from ueta_sumo.sim.world import World
from ueta_sumo.sumo.live import BUILTIN_DISPATCHERS, REVEALS, LiveEvent, LiveOrder, LiveRider, LiveRun

WORLDS = ("replay", "sumo")
# methods that move assigned orders between riders, which SUMO's taxi dispatch cannot express
REPLAY_ONLY_METHODS = ("reopt", "ortools")
_CHUNK_S = 30.0  # past the horizon, how often a live advance checks whether the day is over
_STEP_S = 1.0  # SUMO's step: an event is dated to the step it happened in


class LiveSimulator(DispatchSimulator):
    """One live episode; ``close()`` ends its SUMO run (``done()`` does not)."""

    def __init__(
        self,
        world: World,
        realised: RealisedTimes,
        params: SimParams,
        episode_key: int,
        *,
        dispatcher: str = "traci",
        reveal: str = "placed",
        dispatch_period_s: float = 30.0,
        gui: bool = False,
    ) -> None:
        if reveal not in REVEALS:
            raise ConfigError("<live>", "reveal", f"one of {', '.join(REVEALS)}", reveal)
        if world.folder is None:
            raise ConfigError("<live>", "world", "a world loaded from a scenario folder", world.name)
        self.passive = dispatcher in BUILTIN_DISPATCHERS
        self.reveal = "ready" if self.passive else reveal
        if self.passive:  # SUMO keeps every request: nothing is rejected (an open order is undelivered at the end)
            params = replace(params, max_wait_s=math.inf)
        super().__init__(world, realised, params, episode_key)
        edge_ids = world.network.edge_ids
        self._edge_index = world.network.edge_index()
        self._rider_index = {r.rider_id: k for k, r in enumerate(world.riders)}
        self._stop_done_s = [0.0] * len(world.riders)  # when the rider finishes the stop it serves
        self.run = LiveRun(
            folder=world.folder,
            riders=[
                LiveRider(
                    r.rider_id, edge_ids[r.start_edge], r.capacity, r.shift_start_s, r.shift_end_s + params.overtime_s
                )
                for r in world.riders
            ],
            orders=[
                LiveOrder(
                    o.order_id,
                    edge_ids[o.pickup],
                    edge_ids[o.dropoff],
                    float(t),
                    o.t_ready_s,
                    max(0.0, float(world.network.length_m[o.pickup]) - 1.0),
                )
                for o, t in zip(world.orders, self._placed, strict=True)
            ],
            end_s=self.end_s,
            service_s=world.service_s,
            dispatcher=dispatcher,
            dispatch_period_s=dispatch_period_s,
            gui=gui,
        )
        self.run.start()

    def _reveal_times(self) -> np.ndarray:
        if self.reveal == "ready":
            return np.array([o.t_ready_s for o in self.world.orders])
        return super()._reveal_times()

    # --- plans go to SUMO ---------------------------------------------------------------------

    def assign(self, rider: int, order: int, i: int, j: int, eta_mu_s: float, eta_sigma_s: float) -> None:
        rs = self.riders[rider]
        if not rs.stops:
            rs.left_at = {rs.edge: max(self.now, rs.t_free_s)}  # the leg starts where the rider is
        super().assign(rider, order, i, j, eta_mu_s, eta_sigma_s)
        self._send(rider)

    def replan(self, routes: Sequence[Route]) -> list[int]:
        planned = {st.order_id: r for r, rs in enumerate(self.riders) for st in rs.stops}
        moved = [st.order_id for r, route in enumerate(routes) for st in route.stops
                 if planned.get(st.order_id, r) != r]  # fmt: skip
        if moved:
            raise SimulationError(
                f"the live world cannot move order {moved[0]!r} to another rider: SUMO's taxi dispatch "
                "(vehicle.dispatchTaxi) never takes an assigned reservation back from a taxi"
            )
        idle = {r for r, rs in enumerate(self.riders) if not rs.stops}
        changed = super().replan(routes)
        for r in changed:
            rs = self.riders[r]
            if r in idle:
                rs.left_at = {rs.edge: max(self.now, rs.t_free_s)}
            self._send(r)
        return changed

    def _send(self, rider: int) -> None:
        stops = self.riders[rider].stops
        self.run.dispatch(self.world.riders[rider].rider_id, [(s.order_id, s.kind == StopKind.PICKUP) for s in stops])

    # --- time runs in SUMO --------------------------------------------------------------------

    def advance(self, t_to_s: float) -> AdvanceEvents:
        """Run SUMO to ``t_to_s`` — or, past the horizon, only until every order is resolved (the
        replay jumps to the end for free; here every second is simulated)."""
        delivered: list[int] = []
        before = self.run.now
        had_stops = [bool(rs.stops) for rs in self.riders]
        while self.run.now < t_to_s - 1e-9:
            for event in self.run.step_to(min(t_to_s, self.run.now + _CHUNK_S)):
                self.now = max(self.now, event.t_s)  # a delivery is dated back to the rider's arrival
                self._reveal()  # an order SUMO's dispatcher saw and served within this advance is known first
                self._apply(event, delivered)
            if self.run.now >= self.world.horizon_s and self._all_resolved():
                t_to_s = self.run.now
        views = self.run.riders_now()
        for r, rs in enumerate(self.riders):
            view = views[self.world.riders[r].rider_id]
            if self.passive:
                rs.busy_s += (self.run.now - before) * view.busy
            elif rs.stops:
                rs.busy_s += self.run.now - before
            elif had_stops[r]:  # the last stop was served in this advance
                rs.busy_s += max(0.0, min(self.run.now, self._stop_done_s[r]) - before)
            if self.world.riders[r].rider_id in self.run.left:  # gone from SUMO: no new work for it
                rs.shift_end_s = min(rs.shift_end_s, self.run.now)
            rs.edge = self._edge_index.get(view.edge, rs.edge)
            rs.t_free_s = max(t_to_s, self._stop_done_s[r])
            if not rs.stops:
                rs.path = []
        events = self._advance_clock(t_to_s, delivered)
        for k in events.rejected:
            self.run.give_up(self.world.orders[k].order_id)
        return events

    def _all_resolved(self) -> bool:
        return self._next_reveal == len(self.records) and all(
            r.status in (OrderStatus.DELIVERED, OrderStatus.REJECTED) for r in self.records
        )

    def _apply(self, event: LiveEvent, delivered: list[int]) -> None:
        k = self._order_index[event.order_id]
        r = self._rider_index[event.rider_id]
        rs, record, order = self.riders[r], self.records[k], self.world.orders[k]
        kind = StopKind.PICKUP if event.kind == "pickup" else StopKind.DROPOFF
        if event.t_s > self.world.riders[r].shift_end_s + self.params.overtime_s + _STEP_S:
            # SUMO's taxi device lets a taxi finish what it carries past its end time; the replay's rider
            # goes home at shift end + overtime: past it, nothing a rider does counts (it stays undelivered)
            return
        if self.passive:
            self._apply_passive(event, k, r, delivered)
            return
        if record.rider != r or record.status not in (OrderStatus.ASSIGNED, OrderStatus.PICKED_UP):
            raise AssertionError(f"SUMO reports {event}; order {k} is {record.status.name} with rider {record.rider}")
        rs.stops = [s for s in rs.stops if (s.order_id, s.kind) != (event.order_id, kind)]
        self._score_legs(rs, (event.order_id, kind), event.t_s)
        if kind == StopKind.PICKUP:
            record.status, record.t_picked_up_s = OrderStatus.PICKED_UP, event.t_s
            done = max(event.t_s, order.t_ready_s) + self.service_s
        else:
            record.status, record.t_delivered_s = OrderStatus.DELIVERED, event.t_s
            rs.delivered += 1
            self.delivered += 1
            delivered.append(k)
            done = event.t_s + self.service_s
        rs.onboard += order.load if kind == StopKind.PICKUP else -order.load
        self._stop_done_s[r] = max(self._stop_done_s[r], done)
        rs.left_at = {self.world.orders[k].pickup if kind == StopKind.PICKUP else order.dropoff: done}

    def _apply_passive(self, event: LiveEvent, k: int, r: int, delivered: list[int]) -> None:
        rs, record, order = self.riders[r], self.records[k], self.world.orders[k]
        if event.kind == "pickup":
            if k in self._pending:
                self._pending.remove(k)
            record.status, record.rider = OrderStatus.PICKED_UP, r
            record.t_assigned_s = record.t_picked_up_s = event.t_s
            rs.onboard += order.load
        else:
            record.status, record.t_delivered_s = OrderStatus.DELIVERED, event.t_s
            rs.onboard -= order.load
            rs.delivered += 1
            self.delivered += 1
            delivered.append(k)

    def close(self) -> None:
        self.run.close()

    def traffic_change(self) -> float:
        """The riders' effect on traffic: the background's mean edge traversal time in this run against the
        day's own run without riders, as a relative change (+0.02: 2% slower).

        Both sides are the day's trace definition (interior edges, per trace interval); cells
        are compared where both have traversals, weighted by the fewer, before the horizon.
        SUMO's randomness differs between the two runs once riders are in, so part of the
        change is noise. NaN when the run or the day's traces give nothing to compare.
        """
        import pandas as pd

        live, folder = self.run.background, self.world.folder
        if live is None or folder is None or live.empty:
            return math.nan
        day = pd.read_parquet(folder / "traces" / "edges.parquet", columns=["edge_id", "t_begin_s", "mean_tt_s", "n"])
        slot_s = float(day.t_begin_s[day.t_begin_s > 0].min())
        done = live[live.t_exit_s <= self.world.horizon_s]
        ours = (done.assign(t_begin_s=(done.t_enter_s // slot_s) * slot_s, tt=done.t_exit_s - done.t_enter_s)
                .groupby(["edge_id", "t_begin_s"]).tt.agg(live_tt_s="mean", live_n="count").reset_index())  # fmt: skip
        both = day[day.n > 0].merge(ours, on=["edge_id", "t_begin_s"])
        weight = both[["n", "live_n"]].min(axis=1)
        base = float((weight * both.mean_tt_s).sum())
        return float((weight * (both.live_tt_s - both.mean_tt_s)).sum()) / base if base > 0 else math.nan


def make_simulator(
    world: World,
    realised: RealisedTimes,
    params: SimParams,
    episode_key: int,
    *,
    kind: str = "replay",
    dispatcher: str = "traci",
    reveal: str = "placed",
    dispatch_period_s: float = 30.0,
    gui: bool = False,
) -> DispatchSimulator:
    """The simulator of a world kind: ``replay`` (riders on drawn times) or ``sumo`` (riders in SUMO)."""
    if kind not in WORLDS:
        raise ConfigError("--world", "world", f"one of {', '.join(WORLDS)}", kind)
    if kind == "replay":
        if reveal != "placed":
            raise ConfigError("<env>", "reveal", "'placed' in the replay world", reveal)
        return DispatchSimulator(world, realised, params, episode_key)
    return LiveSimulator(world, realised, params, episode_key, dispatcher=dispatcher, reveal=reveal,
                         dispatch_period_s=dispatch_period_s, gui=gui)  # fmt: skip
