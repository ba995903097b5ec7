"""DispatchEnv: the dispatch CMDP as a gymnasium environment, ready for MaskablePPO.

One step is one decision: pick one of the top-K insertion candidates or ``wait``
(action ``K``, always valid). Within a decision epoch assignments are made one at a
time; time advances by ``dispatch_period_s`` on ``wait`` or when no candidate is
left. The mask is a pure function of the state: ``action_masks()`` (sb3-contrib's
contract) and ``info["action_mask"]``.

Candidates are kept in a :class:`CandidateCache`: only riders whose route changed
are recomputed, and unchanged riders only against newly placed orders.

A learned policy may *inject* its own ETA head's prediction for the candidate it is
about to choose (:meth:`DispatchEnv.inject`, Algorithm 2, line 12): it is clipped to
[0.5, 1.5] × the planner's, kept for the order, and read by later observations (the
``rider_head_slack`` feature); never by the simulator, the quotes or the yardsticks.

Two rewards are computed at every step and both are in ``info``
(``reward_algorithm1``, ``reward_outcome``); ``EnvConfig.reward_mode`` says which one
``step`` returns. ``outcome`` pays each order's realised outcome at the step in which
it is delivered or rejected (and the undelivered penalty at the last step): the
reward a learned dispatcher should train on. ``algorithm1`` is the thesis's reward
from planned quantities, unchanged.
"""

from __future__ import annotations

import functools
import math
import time
from collections.abc import Callable
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any, NamedTuple

import gymnasium as gym
import numpy as np
import numpy.typing as npt

from ueta_sumo.dispatch.candidates import Candidates
from ueta_sumo.dispatch.domain import Route, StopKind
from ueta_sumo.dispatch.hindsight import HindsightConfig
from ueta_sumo.dispatch.ortools_plan import OrtoolsConfig, solve_epoch
from ueta_sumo.dispatch.outcome import OutcomeConfig
from ueta_sumo.dispatch.params import KernelParams
from ueta_sumo.dispatch.reopt import ReoptConfig, reoptimise
from ueta_sumo.dispatch.route_sim import simulate_route
from ueta_sumo.env.candidate_cache import CandidateCache
from ueta_sumo.env.candidate_rules import admissible, planned_outcome, spread_with_pareto
from ueta_sumo.env.observation import (
    CANDIDATE_FEATURES,
    FEATURE_BOUND,
    GLOBAL_FEATURES,
    NEAR_S,
    SLACK_CAP_S,
    ObsContext,
    encode_candidates,
)
from ueta_sumo.env.reward import RewardConfig
from ueta_sumo.errors import ConfigError
from ueta_sumo.sim.kpis import OPEN
from ueta_sumo.sim.live import WORLDS, make_simulator
from ueta_sumo.sim.realised import RealisedTimes, noise_delta
from ueta_sumo.sim.simulator import AdvanceEvents, DispatchSimulator, SimParams
from ueta_sumo.sim.world import World, load_world, planning_with_leg_overhead, shortened
from ueta_sumo.sumo.live import REVEALS

Obs = dict[str, npt.NDArray[np.float32]]
REWARD_MODES = ("algorithm1", "outcome")
CANDIDATE_RULES = ("best_cost", "spread", "admissible")


@dataclass(frozen=True)
class EnvConfig:
    """Everything that shapes an episode besides the world: one frozen group per concern."""

    top_k: int = 16
    # the K best by ΔC; "spread": Pareto's pick, then several orders' best riders; "admissible": the K best of
    # the insertions priced above a refusal (env/candidate_rules.py)
    candidate_rule: str = "best_cost"
    riders_per_order: int = 3  # with "spread"
    dispatch_period_s: float = 30.0
    kernel: KernelParams = field(default_factory=KernelParams)
    sim: SimParams = field(default_factory=SimParams)
    reward: RewardConfig = field(default_factory=RewardConfig)
    outcome: OutcomeConfig = field(default_factory=OutcomeConfig)
    reward_mode: str = "algorithm1"  # which reward step() returns; both are in info
    reopt: ReoptConfig | None = None  # re-optimise the plans at every epoch (the ``reopt`` method)
    ortools: OrtoolsConfig | None = None  # plan every epoch with OR-Tools (the ``ortools`` method)
    hindsight: HindsightConfig = field(default_factory=HindsightConfig)  # the ``hindsight`` reference's budget
    noise: str = "none"
    world: str = "replay"  # where riders drive: "replay" (drawn from the day's traces) or "sumo" (live in SUMO)
    reveal: str = "placed"  # when an order becomes known: at placement, or ("ready", live world) at its ready time
    gui: bool = False  # the live world in sumo-gui (needs a display)
    # live world: every leg planned this much longer than the tables say, what riders lose at a stop that the
    # background does not (braking into it, pulling out); learned on planning days (scripts/studies/leg_overhead.py)
    leg_overhead_s: float = 0.0
    horizon_s: float = 0.0  # 0: the world's horizon; less: a shorter episode (runtime setting)
    observe: bool = True  # False: step() returns zeros (a caller that reads Decision.observation when it needs it)
    debug: bool = False  # check the order-state invariant after every step

    def __post_init__(self) -> None:
        if self.top_k < 1:
            raise ConfigError("<env>", "top_k", "an integer >= 1", self.top_k)
        if self.dispatch_period_s <= 0:
            raise ConfigError("<env>", "dispatch_period_s", "a period > 0 s", self.dispatch_period_s)
        if self.kernel.nearest_riders:
            # the candidate cache keeps rows across steps; a nearest-rider set that moves with the
            # riders would make them stale, so the environment always evaluates every rider
            raise ConfigError("<env>", "kernel.nearest_riders", "0 (the environment evaluates every rider)",
                              self.kernel.nearest_riders)  # fmt: skip
        if self.horizon_s < 0:
            raise ConfigError("<env>", "horizon_s", "0 (the world's) or a horizon > 0 s", self.horizon_s)
        noise_delta(self.noise)
        if self.candidate_rule not in CANDIDATE_RULES:
            raise ConfigError("<env>", "candidate_rule", f"one of {', '.join(CANDIDATE_RULES)}", self.candidate_rule)
        if self.candidate_rule == "admissible" and self.kernel.late_weight <= 0:
            raise ConfigError("<env>", "kernel.late_weight", "a weight > 0 for the 'admissible' candidates (the "
                              "planned outcome needs it)", self.kernel.late_weight)  # fmt: skip
        if self.riders_per_order < 1:
            raise ConfigError("<env>", "riders_per_order", "an integer >= 1", self.riders_per_order)
        if self.world not in WORLDS:
            raise ConfigError("--world", "world", f"one of {', '.join(WORLDS)}", self.world)
        if self.reveal not in REVEALS or (self.world == "replay" and self.reveal != "placed"):
            raise ConfigError("<env>", "reveal", "'placed', or 'ready' in the live world (--world sumo)", self.reveal)
        if not (0.0 <= self.leg_overhead_s < 3600.0) or (self.leg_overhead_s and self.world != "sumo"):
            raise ConfigError("--leg-overhead", "leg_overhead_s", "seconds in [0, 3600), in the live world only "
                              "(--world sumo)", self.leg_overhead_s)  # fmt: skip
        if self.world == "sumo" and self.noise != "none":
            raise ConfigError("--world", "noise", "no noise in the live world (SUMO makes the travel times)",
                              self.noise)  # fmt: skip
        if self.reward_mode not in REWARD_MODES:
            raise ConfigError("<env>", "reward_mode", f"one of {', '.join(REWARD_MODES)}", self.reward_mode)


class ReoptEpoch(NamedTuple):
    """One epoch's re-optimisation: moves made, planned cost saved [s], cut by the budget, wall time."""

    moves: int
    saved_s: float
    cut_short: bool  # the work budget ended the search
    ms: float


@dataclass(frozen=True)
class Decision:
    """What a policy sees: the valid candidates (best ΔC first), the yardstick, and the observation."""

    candidates: Candidates
    now_s: float
    reward: RewardConfig
    kernel_beta: float
    wait_action: int
    observe: Callable[[], Obs] | None = None
    inject: Callable[[int, float, float], None] | None = None  # DispatchEnv.inject, for a policy with an ETA head
    # to price a candidate in the outcome yardstick (planned_outcome): its weights, the kernel's lateness
    # weight Ψ and every order's deadline
    outcome: OutcomeConfig = field(default_factory=OutcomeConfig)
    late_weight: float = 0.0
    deadline_s: npt.NDArray[np.float64] | None = None

    @property
    def n_choices(self) -> int:
        """How many candidates can be chosen: actions ``0 … n_choices − 1`` (at most K)."""
        return min(len(self.candidates), self.wait_action)

    def action_mask(self) -> npt.NDArray[np.bool_]:
        """Valid actions: the first ``n_choices`` candidate slots and ``wait`` (always)."""
        mask = np.zeros(self.wait_action + 1, dtype=np.bool_)
        mask[: self.n_choices] = True
        mask[-1] = True
        return mask

    def planned_outcome(self) -> npt.NDArray[np.float64]:
        """Each valid candidate's planned change of the outcome return if it is chosen
        (:func:`~ueta_sumo.env.candidate_rules.planned_outcome`)."""
        if self.deadline_s is None or self.late_weight <= 0:
            raise ValueError("planned_outcome needs the orders' deadlines and a kernel lateness weight > 0")
        valid = self.candidates.take(np.arange(self.n_choices))
        return planned_outcome(valid, self.outcome, self.kernel_beta, self.late_weight, self.deadline_s)

    @functools.cached_property
    def observation(self) -> Obs | None:
        """The encoded state (for learned policies), computed only when asked for."""
        return None if self.observe is None else self.observe()


class DispatchEnv(gym.Env[Obs, int]):
    metadata = {"render_modes": []}  # noqa: RUF012 — gymnasium's convention

    def __init__(self, world: World, config: EnvConfig | None = None) -> None:
        self.world = world
        self.config = config or EnvConfig()
        k = self.config.top_k
        self.action_space = gym.spaces.Discrete(k + 1)  # type: ignore[assignment]
        self.observation_space = gym.spaces.Dict(  # type: ignore[assignment]
            {
                "candidates": gym.spaces.Box(-FEATURE_BOUND, FEATURE_BOUND, (k, len(CANDIDATE_FEATURES)), np.float32),
                "global": gym.spaces.Box(-FEATURE_BOUND, FEATURE_BOUND, (len(GLOBAL_FEATURES),), np.float32),
            }
        )
        self._kernel = replace(self.config.kernel, service_s=world.service_s, top_k=0)
        world = shortened(world, self.config.horizon_s)  # a shorter day: its orders, then the usual drain
        world = planning_with_leg_overhead(world, self.config.leg_overhead_s)
        self._world = world
        self._placed = np.array([o.t_placed_s for o in world.orders])
        self._deadline = np.array([o.deadline_s for o in world.orders])
        self.sim: DispatchSimulator | None = None
        self._cache = CandidateCache(world.planning, self._kernel)
        self._top = Candidates.empty()
        self._rejected = 0
        self.candidates_ms = 0.0  # the refresh that produced the current decision's candidates
        self.step_candidates_ms = 0.0  # every refresh during the last step (not the env's own time)
        self.step_plan_ms = 0.0  # every epoch re-plan during the last step
        self._outcome = 0.0  # outcome credit earned since the last step returned
        self._finished = False
        self._slack: dict[int, tuple[Route, float]] = {}  # rider -> (route, its tightest slack), cached
        self._ff_mean = float(np.mean(world.network.free_flow_s))
        self._orders_by_id = {o.order_id: o for o in world.orders}
        self._order_index = {o.order_id: k for k, o in enumerate(world.orders)}
        self._foreseen_s = np.full(len(world.orders), np.nan)  # per order: delivery time, μ + σ, when assigned
        self._injection: tuple[int, float, float] | None = None  # (action, μ, σ) for the next step
        self._congestion_at: tuple[float, float] | None = None  # (now, the congestion feature then)
        self.reopt_stats: list[ReoptEpoch] = []
        self.epoch_plan_ms: list[float] = []  # per epoch that a method re-planned (reopt, ortools): its time
        self._blank: Obs = {name: np.zeros(space.shape, np.float32) for name, space in self.observation_space.items()}  # type: ignore[attr-defined]

    # --- gymnasium API ------------------------------------------------------------------------

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None) -> tuple[Obs, dict[str, Any]]:
        super().reset(seed=seed)
        self.close()  # a live episode before this one ends its SUMO run
        realised = RealisedTimes(self._world.truth, noise_delta(self.config.noise))
        episode_key = int(self.np_random.integers(0, 2**63 - 1))
        self.sim = make_simulator(self._world, realised, self.config.sim, episode_key, kind=self.config.world,
                                  reveal=self.config.reveal, dispatch_period_s=self.config.dispatch_period_s,
                                  gui=self.config.gui)  # fmt: skip
        self._cache = CandidateCache(self._world.planning, self._kernel)
        self._rejected = 0
        self._outcome = 0.0
        self._finished = False  # the last step returned done (an episode may also end during reset)
        self._slack = {}
        self._foreseen_s = np.full(len(self._world.orders), np.nan)
        self._injection = None
        self._congestion_at = None
        self.reopt_stats = []
        self.epoch_plan_ms = []
        self._plan_epoch()
        self._to_next_decision()
        return self._obs() if self.config.observe else self._blank, self._info()

    def step(self, action: int) -> tuple[Obs, float, bool, bool, dict[str, Any]]:
        sim = self._require_sim()
        if self._finished:  # stepping on would charge the end-of-episode penalty again
            raise gym.error.ResetNeeded("the episode is over: call reset() before step()")
        k = self.config.top_k
        yardstick = self.config.reward
        reward = 0.0
        self.step_candidates_ms = 0.0
        self.step_plan_ms = 0.0
        action = int(action)
        injection, self._injection = self._injection, None
        if action == k:
            reward += yardstick.r_wait + self._advance_epoch()
        elif not 0 <= action < min(len(self._top), k):
            reward += yardstick.r_inv + self._advance_epoch()
        else:
            c = self._top.take(np.array([action]))
            rider, order = int(c.rider[0]), int(c.order[0])
            # ΔC re-priced at the yardstick's β, whatever β the kernel ranked with
            delta_cost = float(c.delta_cost[0]) + (yardstick.cost_beta - self._kernel.beta) * float(c.delta_sigma[0])
            mu_s, sigma_s = float(c.eta_mu_s[0]) - sim.now, float(c.eta_sigma_s[0])  # the planner's, from now
            reward += yardstick.dispatch(delta_cost, mu_s, sigma_s)
            if injection is not None and injection[0] == action:  # injected (Alg. 2, l. 12), clipped (Alg. 1, l. 17)
                mu_s, sigma_s = float(np.clip(injection[1], 0.5 * mu_s, 1.5 * mu_s)), min(injection[2], mu_s)
            self._foreseen_s[order] = sim.now + mu_s + sigma_s
            sim.assign(rider, order, int(c.i[0]), int(c.j[0]), float(c.eta_mu_s[0]), float(c.eta_sigma_s[0]))
        reward += self._to_next_decision()
        done = sim.done()
        self._finished = done
        if done:  # what is still open when the episode ends will not be delivered
            self._outcome -= self.config.outcome.undelivered * sum(r.status in OPEN for r in sim.records)
        if self.config.debug:
            sim.check_invariants()
        # outcome credit earned before the first decision (rejections during reset) is paid here too
        outcome, self._outcome = self._outcome, 0.0
        info = {**self._info(), "reward_algorithm1": reward, "reward_outcome": outcome}
        returned = outcome if self.config.reward_mode == "outcome" else reward
        return self._obs() if self.config.observe else self._blank, returned, done, False, info

    def close(self) -> None:
        """End the episode's SUMO run, if it has one (the live world)."""
        close = getattr(self.sim, "close", None)
        if close is not None:
            close()

    def inject(self, action: int, delivery_in_s: float, sigma_s: float) -> None:
        """The policy's own forecast for the candidate ``action`` it is about to take: delivery in
        ``delivery_in_s`` from now, uncertainty ``sigma_s`` (Algorithm 2, line 12). Read by the next
        observations only; it lapses if the next step takes another action."""
        if not (math.isfinite(delivery_in_s) and math.isfinite(sigma_s)):
            return  # a prediction that is not a number is no prediction: the planner's stands
        self._injection = (int(action), float(delivery_in_s), max(0.0, float(sigma_s)))

    def action_masks(self) -> npt.NDArray[np.bool_]:
        """Valid actions: the first ``n`` candidate slots and ``wait`` (always); sb3-contrib's contract."""
        return self.decision().action_mask()

    def decision(self) -> Decision:
        sim = self._require_sim()
        return Decision(self._top, sim.now, self.config.reward, self._kernel.beta, self.config.top_k, self._obs,
                        self.inject, self.config.outcome, self._kernel.late_weight, self._deadline)  # fmt: skip

    # --- internals ----------------------------------------------------------------------------

    def _require_sim(self) -> DispatchSimulator:
        if self.sim is None:
            raise gym.error.ResetNeeded("call reset() before step()")
        return self.sim

    def _advance_epoch(self) -> float:
        """Let time run to the next decision epoch — or, with nothing pending, straight to the
        epoch of the next order placement (or the end): no decision is possible before it, and
        the skipped epochs would carry no reward (no rejection, no backlog)."""
        sim = self._require_sim()
        period = self.config.dispatch_period_s
        t_next = sim.now + period
        if sim.idle():
            upcoming = sim.next_placement_s()
            t_next = sim.end_s if upcoming == float("inf") else max(t_next, math.ceil(upcoming / period) * period)
        events = sim.advance(min(t_next, sim.end_s))
        self._rejected += len(events.rejected)
        self._outcome += self._outcome_credit(events)
        self._plan_epoch()
        return self.config.reward.advance(len(events.rejected), len(sim.pending()))

    def _plan_epoch(self) -> None:
        """A new epoch: the method's re-planning of the riders' plans, if it has one (reopt, ortools)."""
        sim = self._require_sim()
        if sim.done() or (self.config.reopt is None and self.config.ortools is None):
            return
        started = time.perf_counter()
        routes = [sim.route(r) for r in range(len(sim.riders))]
        if self.config.reopt is not None and any(route.stops for route in routes):
            result = reoptimise(routes, self._orders_by_id, sim.paths, self._kernel, self.config.reopt)
            if result.moves:
                sim.replan(result.routes)
            saved = result.cost_before_s - result.cost_after_s
            ms = 1e3 * (time.perf_counter() - started)
            self.reopt_stats.append(ReoptEpoch(len(result.moves), saved, result.cut_short, ms))
        if self.config.ortools is not None and (sim.pending() or any(route.stops for route in routes)):
            routes = [sim.route(r) for r in range(len(sim.riders))]  # as re-optimised, if reopt ran too
            pending = [self._world.orders[k] for k in sim.pending()]
            planned = solve_epoch(routes, pending, self._orders_by_id, sim.paths, sim.now, self._kernel,
                                  self.config.ortools)  # fmt: skip
            if planned is not None:
                sim.replan(planned)
        ms = 1e3 * (time.perf_counter() - started)
        self.epoch_plan_ms.append(ms)  # a decision of its own
        self.step_plan_ms += ms

    def _outcome_credit(self, events: AdvanceEvents) -> float:
        """The outcome terms of the orders delivered or rejected in one advance."""
        sim = self._require_sim()
        credit = -self.config.outcome.rejection * len(events.rejected)
        for k in events.delivered:
            order, record = self._world.orders[k], sim.records[k]
            credit += self.config.outcome.delivered(
                record.t_delivered_s - order.t_placed_s, record.t_delivered_s - order.deadline_s
            )
        return credit

    def _to_next_decision(self) -> float:
        """Refresh candidates; while there are none, let time run on. Returns the advance rewards."""
        sim = self._require_sim()
        reward = 0.0
        while True:
            self._top = self._candidates()
            if len(self._top) or sim.done():
                return reward
            reward += self._advance_epoch()

    def _candidates(self) -> Candidates:
        sim = self._require_sim()
        pending = sim.pending()
        self.candidates_ms = 0.0
        if not pending or sim.now >= sim.end_s:
            return Candidates.empty()
        started = time.perf_counter()
        routes = [sim.route(r) for r in range(len(sim.riders))]
        rows = self._cache.refresh(routes, pending, self._world.orders, sim.paths)
        if self.config.candidate_rule == "spread":
            best = spread_with_pareto(
                rows, self.config.top_k, self.config.riders_per_order, self.config.reward, sim.now
            )
        elif self.config.candidate_rule == "admissible":
            best = admissible(rows, self.config.top_k, self.config.outcome, self._kernel.beta,
                              self._kernel.late_weight, self._deadline)  # fmt: skip
        else:
            best = rows.best(self.config.top_k)
        self.candidates_ms = 1e3 * (time.perf_counter() - started)
        self.step_candidates_ms += self.candidates_ms
        return best

    # The per-rider and per-order context below is computed only for the riders and orders of the
    # encoded rows (at most K of each), not the whole fleet and backlog: the rows index nothing else.

    def _rider_slack(self, riders: npt.NDArray[np.int64]) -> npt.NDArray[np.float64]:
        """Per rider, the tightest planned drop-off (deadline − arrival), recomputed only for changed routes."""
        sim = self._require_sim()
        out = np.full(len(sim.riders), SLACK_CAP_S)
        for r in riders.tolist():
            rs = sim.riders[r]
            if not rs.stops:
                continue  # nothing planned: the cap
            route = sim.route(r)
            cached = self._slack.get(r)
            if cached is None or cached[0] != route:
                plan = simulate_route(route, sim.paths, self._kernel)
                drops = [sl for sl, st in zip(plan.slack_s, route.stops, strict=True) if st.kind == StopKind.DROPOFF]
                cached = (route, min(min(drops, default=SLACK_CAP_S), SLACK_CAP_S))
                self._slack[r] = cached
            out[r] = cached[1]
        return out

    def _rider_head_slack(self, riders: npt.NDArray[np.int64]) -> npt.NDArray[np.float64]:
        """Per rider, the tightest of its drop-offs by the delivery times foreseen at assignment
        (deadline − (μ + σ), the injected head's where there was one); SLACK_CAP_S with none."""
        sim = self._require_sim()
        out = np.full(len(sim.riders), SLACK_CAP_S)
        for r in riders.tolist():
            rs = sim.riders[r]
            slack = [st.deadline_s - self._foreseen_s[self._order_index[st.order_id]]
                     for st in rs.stops if st.kind == StopKind.DROPOFF]  # fmt: skip
            slack = [s for s in slack if not math.isnan(s)]  # NaN: an order an epoch planner placed
            if slack:
                out[r] = min(min(slack), SLACK_CAP_S)
        return out

    def _pending_near(self, orders: npt.NDArray[np.int64]) -> npt.NDArray[np.float64]:
        """Per (pending) order, how many other pending orders have a pickup within NEAR_S of its pickup."""
        sim = self._require_sim()
        out = np.zeros(len(self._world.orders))
        pending = np.array(sim.pending(), dtype=np.int64)
        if pending.size > 1 and orders.size:
            pick = np.array([self._world.orders[k].pickup for k in pending], dtype=np.int64)
            own = np.array([self._world.orders[k].pickup for k in orders.tolist()], dtype=np.int64)
            eta, _ = sim.paths.eta(own[:, None], pick[None, :], np.full((own.size, pick.size), sim.now))
            eta = eta - self.config.leg_overhead_s  # the distance between pickups, not what a stop costs
            out[orders] = (eta <= NEAR_S).sum(axis=1) - 1  # minus itself (a candidate's order is pending)
        return out

    def _congestion(self) -> float:
        """Mean τ over the network 15 min ahead, against free flow (cached: decisions share their epoch's now)."""
        sim = self._require_sim()
        if self._congestion_at is None or self._congestion_at[0] != sim.now:
            tt = sim.paths.tt
            # the live world's leg overhead sits on every edge's τ (a stop's cost, once a leg: with_leg_overhead);
            # it is not traffic, and a policy trained without it would read it as twice the congestion
            mean = float(np.mean(tt.mean_at(np.arange(tt.n_edges), sim.now + 900.0))) - self.config.leg_overhead_s
            ratio = mean / self._ff_mean
            self._congestion_at = (sim.now, ratio)
        return self._congestion_at[1]

    def _obs(self) -> Obs:
        sim = self._require_sim()
        load = np.array([rs.onboard / rs.capacity for rs in sim.riders])
        stops = np.array([len(rs.stops) for rs in sim.riders], dtype=np.float64)
        rows = np.arange(min(len(self._top), self.config.top_k))
        riders, orders = np.unique(self._top.rider[rows]), np.unique(self._top.order[rows])
        ctx = ObsContext(
            now_s=sim.now,
            rider_load=load,
            route_stops=stops,
            rider_slack_s=self._rider_slack(riders),
            rider_head_slack_s=self._rider_head_slack(riders),
            placed_s=self._placed,
            deadline_s=self._deadline,
            pending_near=self._pending_near(orders),
            max_wait_s=self.config.sim.max_wait_s,
            kernel_beta=self._kernel.beta,
            late_weight=self._kernel.late_weight,
            reward=self.config.reward,
            spread=self.config.candidate_rule == "spread",
        )
        cands = encode_candidates(self._top, self.config.top_k, ctx)
        congestion = self._congestion()
        idle = np.mean([not rs.stops for rs in sim.riders])
        g = np.array(
            [
                sim.now / self._world.horizon_s,
                len(sim.pending()) / self.config.top_k,
                idle,
                stops.mean() / 10.0,
                min(len(self._top), self.config.top_k) / self.config.top_k,
                self._rejected / max(1, sim.revealed()),  # of the orders known so far: no look at the day's total
                congestion,
            ],
            dtype=np.float32,
        )
        return {"candidates": cands, "global": np.clip(g, -FEATURE_BOUND, FEATURE_BOUND)}

    def _info(self) -> dict[str, Any]:
        sim = self._require_sim()
        return {
            "action_mask": self.action_masks(),
            "now_s": sim.now,
            "n_candidates": min(len(self._top), self.config.top_k),
            "pending": len(sim.pending()),
            "delivered": sim.delivered,
        }


def make_dispatch_env(day: str | Path, training_days: list[str | Path], config: EnvConfig | None = None) -> DispatchEnv:
    """Entry point of ``gymnasium.make("ueta/Dispatch-v0", day=..., training_days=[...])``."""
    return DispatchEnv(load_world(Path(day), [Path(t) for t in training_days]), config)
