"""Playing the hindsight reference in the replay world, scored by the same code as every method.

The day's plans come from :func:`ueta_sumo.dispatch.hindsight.solve_day`. They are played
in the replay simulator with two differences, both the perfect information the reference
stands for: every order is known from the start of the day (:class:`HindsightSimulator`),
and the riders plan and route on the day's own tables (the world's planning tables are
its truth). The realised times are drawn as for every method, from the same common
random numbers of the same seed; an order the plans leave out waits and is rejected as
any other. The KPIs and the outcome return are :func:`~ueta_sumo.sim.kpis.episode_kpis`'.
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np

from ueta_sumo.dispatch.hindsight import HindsightConfig, solve_day
from ueta_sumo.dispatch.outcome import OutcomeConfig
from ueta_sumo.sim.kpis import episode_kpis
from ueta_sumo.sim.realised import RealisedTimes
from ueta_sumo.sim.simulator import DispatchSimulator, SimParams
from ueta_sumo.sim.world import World, shortened
from ueta_sumo.traffic.paths import EdgeGraph, SlotPaths


class HindsightSimulator(DispatchSimulator):
    """The replay simulator with every order known at the start of the day (its ready time still binds)."""

    def _reveal_times(self) -> np.ndarray:
        return np.zeros(len(self.world.orders))


def episode_key_of(seed: int) -> int:
    """The key of the common random numbers that the environment draws for an episode of ``seed``."""
    # gymnasium's Env.reset(seed) seeds np_random as Generator(PCG64(SeedSequence(seed))), which is
    # numpy's default_rng(seed): the same key, without importing gymnasium into the core (a test holds it)
    return int(np.random.default_rng(seed).integers(0, 2**63 - 1))


def truth_world(world: World) -> World:
    """``world`` with its truth as the planning tables: the dispatcher knows the day's travel times."""
    return replace(world, planning=SlotPaths.build(EdgeGraph.from_network(world.network), world.truth), planner=None)


def play_hindsight(
    world: World,
    params: SimParams,
    seed: int,
    noise_delta: float = 0.0,
    config: HindsightConfig | None = None,
    outcome: OutcomeConfig | None = None,
    horizon_s: float = 0.0,
    period_s: float = 30.0,
) -> dict[str, float]:
    """One episode of the hindsight reference on ``world``; the KPIs, with the solve's wall time."""
    config, outcome = config or HindsightConfig(), outcome or OutcomeConfig()
    known = truth_world(shortened(world, horizon_s))
    sim = HindsightSimulator(known, RealisedTimes(world.truth, noise_delta), params, episode_key_of(seed))
    routes = [sim.route(r) for r in range(len(sim.riders))]
    plan = solve_day(routes, known.orders, known.planning, world.service_s, config, outcome)
    sim.replan(plan.routes)
    while not sim.done():
        sim.advance(min(sim.now + period_s, sim.end_s))
        sim.check_invariants()
    kpis = episode_kpis(sim, [1e3 * plan.wall_s], (), outcome)
    return {"reward": math.nan, "steps": 0.0, "fallbacks": 0.0, **kpis,
            "hindsight_planned_outcome": plan.planned_outcome, "hindsight_solves": float(plan.solves),
            "hindsight_source": float(plan.source), "hindsight_solutions": float(plan.solutions),
            "hindsight_cut": float(plan.cut)}  # fmt: skip
