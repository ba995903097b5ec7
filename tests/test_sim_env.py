"""The dispatch simulator and the gymnasium environment on the tiny SUMO world."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

from ueta_sumo.dispatch.candidates import Candidates
from ueta_sumo.dispatch.domain import StopKind
from ueta_sumo.dispatch.kernel import fast_candidates
from ueta_sumo.dispatch.outcome import OutcomeConfig
from ueta_sumo.dispatch.params import KernelParams
from ueta_sumo.dispatch.route_sim import simulate_route
from ueta_sumo.env.candidate_rules import pareto_pick, planned_outcome
from ueta_sumo.env.dispatch_env import DispatchEnv, EnvConfig
from ueta_sumo.env.observation import CANDIDATE_FEATURES, TIME_SCALE_S
from ueta_sumo.env.reward import RewardConfig
from ueta_sumo.errors import ConfigError, ScenarioError
from ueta_sumo.policies.base import env_config_for
from ueta_sumo.policies.heuristics import Pareto, RandomPolicy, make_policy
from ueta_sumo.sim.kpis import episode_kpis, eta_metrics, gini
from ueta_sumo.sim.realised import RealisedTimes
from ueta_sumo.sim.simulator import DispatchSimulator, OrderStatus, SimParams
from ueta_sumo.sim.world import World, load_world

pytestmark = pytest.mark.sumo


def rollout(env: DispatchEnv, policy_name: str, seed: int) -> tuple[list[float], list[np.ndarray]]:
    env.reset(seed=seed)
    policy = make_policy(policy_name, seed)
    rewards, observations = [], []
    done = False
    while not done:
        obs, reward, done, truncated, info = env.step(policy.act(env.decision()))
        assert not truncated
        assert info["action_mask"][-1], "wait is always valid"
        np.testing.assert_array_equal(info["action_mask"], env.action_masks())
        rewards.append(reward)
        observations.append(obs["candidates"])
    return rewards, observations


@pytest.mark.parametrize("policy", ["greedy", "pareto", "random", "ablation", "pareto-admit"])
def test_every_order_ends_in_exactly_one_state(tiny_world: World, policy: str) -> None:
    env = DispatchEnv(tiny_world, EnvConfig(debug=True))  # debug: the invariant is checked after every step
    rollout(env, policy, seed=3)
    assert env.sim is not None
    statuses = [r.status for r in env.sim.records]
    assert OrderStatus.FUTURE not in statuses
    assert sum(s == OrderStatus.DELIVERED for s in statuses) > 0
    for order, record in zip(tiny_world.orders, env.sim.records, strict=True):
        if record.status == OrderStatus.DELIVERED:
            assert order.t_placed_s <= record.t_assigned_s <= record.t_picked_up_s < record.t_delivered_s


def test_orders_nobody_can_carry_are_rejected(tiny_world: World) -> None:
    heavy = tuple(replace(o, load=5) for o in tiny_world.orders)  # every rider carries at most 2
    env = DispatchEnv(replace(tiny_world, orders=heavy), EnvConfig(debug=True))
    rollout(env, "greedy", seed=0)
    assert env.sim is not None
    assert all(r.status == OrderStatus.REJECTED for r in env.sim.records)
    kpis = episode_kpis(env.sim)
    assert kpis["rejected"] == len(heavy) and kpis["delivered"] == 0
    assert kpis["on_time_rate"] == 0.0
    assert kpis["outcome_return"] == pytest.approx(-2.0 * len(heavy))


def test_passes_the_gymnasium_checker(tiny_world: World) -> None:
    check_env(DispatchEnv(tiny_world), skip_render_check=True)


def test_registered_with_gymnasium_and_masks_reach_sb3_through_the_wrappers(
    simulated_day: Path, training_day: Path
) -> None:
    pytest.importorskip("sb3_contrib", reason="the rl extra is not installed")
    from sb3_contrib.common.maskable.utils import get_action_masks, is_masking_supported

    import ueta_sumo.env  # noqa: F401 — registers ueta/Dispatch-v0

    env = gym.make("ueta/Dispatch-v0", day=str(simulated_day), training_days=[str(training_day)])
    assert env.unwrapped is not env  # gym.make wraps it (order enforcing, checker)
    obs, info = env.reset(seed=0)
    assert obs["candidates"].shape == (16, len(CANDIDATE_FEATURES))
    assert env.action_space.n == 17  # type: ignore[attr-defined]
    assert is_masking_supported(env)
    for _ in range(20):
        mask = get_action_masks(env)
        np.testing.assert_array_equal(mask, info["action_mask"])
        np.testing.assert_array_equal(mask, env.unwrapped.action_masks())  # type: ignore[attr-defined]
        obs, _, done, _, info = env.step(int(np.flatnonzero(mask)[0]))
        if done:
            break


def test_same_seed_same_rollout_other_seed_other_times(tiny_world: World) -> None:
    a = rollout(DispatchEnv(tiny_world), "random", seed=5)
    b = rollout(DispatchEnv(tiny_world), "random", seed=5)
    assert a[0] == b[0]
    assert all(np.array_equal(x, y) for x, y in zip(a[1], b[1], strict=True))
    env = DispatchEnv(tiny_world)
    rollout(env, "greedy", seed=5)
    first = [r.t_delivered_s for r in env.sim.records]  # type: ignore[union-attr]
    rollout(env, "greedy", seed=6)
    assert first != [r.t_delivered_s for r in env.sim.records]  # type: ignore[union-attr]


def _fresh(env: DispatchEnv, world: World, top_k: int) -> Candidates:
    """The kernel from scratch on every rider and pending order, rows in world indices."""
    sim = env.sim
    assert sim is not None
    pending = sim.pending()
    routes = [sim.route(r) for r in range(len(sim.riders))]
    params = replace(env.config.kernel, service_s=env.world.service_s, top_k=top_k)
    found = fast_candidates(routes, [world.orders[k] for k in pending], world.planning, params)
    return replace(found, order=np.asarray(pending, dtype=np.int64)[found.order])


def test_cached_candidates_equal_a_fresh_computation_row_by_row(tiny_world: World) -> None:
    """After every step the env's rows (rider, order, i, j, ΔC) equal the kernel run from scratch."""
    env = DispatchEnv(tiny_world)
    env.reset(seed=1)
    policy = RandomPolicy(seed=4)  # assignments and waits, so routes, clocks and pending orders all change
    done = False
    checked = 0
    while not done:
        if env.sim is not None and env.sim.pending():
            everything, top = _fresh(env, tiny_world, 0).by_insertion(), _fresh(env, tiny_world, env.config.top_k)
            cached = env._cache.rows.by_insertion()
            assert cached.rows() == everything.rows()
            np.testing.assert_allclose(cached.delta_cost, everything.delta_cost, rtol=1e-12, atol=1e-9)
            mine = env.decision().candidates
            assert mine.rows() == top.rows()
            np.testing.assert_array_equal(mine.delta_cost, top.delta_cost)
            checked += 1
        _, _, done, _, _ = env.step(policy.act(env.decision()))
    assert checked > 5


@pytest.mark.parametrize("kernel_beta", [0.5, 0.0])
def test_dispatch_reward_is_algorithm_1_at_the_yardsticks_beta(tiny_world: World, kernel_beta: float) -> None:
    """Advance terms off, so the step reward is the dispatch term alone; ΔC is re-priced at cost_beta = 0.5."""
    reward = RewardConfig(delta_cost_weight=0.01, alpha=0.02, beta=0.03, b_disp=0.5, b_backlog=0.0, b_rep=0.0)
    env = DispatchEnv(tiny_world, EnvConfig(reward=reward, kernel=KernelParams(beta=kernel_beta)))
    env.reset(seed=2)
    decision = env.decision()
    assert len(decision.candidates) > 0
    c = decision.candidates
    delta_cost = c.delta_cost[0] + (0.5 - kernel_beta) * c.delta_sigma[0]
    expected = 1 - 0.01 * delta_cost / 60 - 0.02 * (c.eta_mu_s[0] - decision.now_s) / 60
    expected += -0.03 * c.eta_sigma_s[0] / 60 + 0.5
    _, r, _, _, info = env.step(0)
    assert r == pytest.approx(expected, rel=1e-12)
    assert info["reward_algorithm1"] == r


@pytest.mark.parametrize("policy", ["greedy", "random"])
def test_outcome_credit_arrives_when_an_order_is_resolved(tiny_world: World, policy: str) -> None:
    """Each step pays exactly the outcomes of the orders delivered or rejected in it; the sum is the return."""
    outcome = OutcomeConfig()
    env = DispatchEnv(tiny_world, EnvConfig(reward_mode="outcome", outcome=outcome))
    env.reset(seed=3)
    chooser = make_policy(policy, 3)
    total, done = 0.0, False
    resolved = (OrderStatus.DELIVERED, OrderStatus.REJECTED)
    before = [r.status for r in env.sim.records]  # type: ignore[union-attr]
    while not done:
        _, r, done, _, info = env.step(chooser.act(env.decision()))
        assert r == info["reward_outcome"]
        expected = 0.0
        for k, (old, record) in enumerate(zip(before, env.sim.records, strict=True)):  # type: ignore[union-attr]
            if old not in resolved and record.status == OrderStatus.DELIVERED:
                o = tiny_world.orders[k]
                expected += outcome.delivered(record.t_delivered_s - o.t_placed_s, record.t_delivered_s - o.deadline_s)
            elif old not in resolved and record.status == OrderStatus.REJECTED:
                expected -= outcome.rejection
            elif done and record.status not in resolved:
                expected -= outcome.undelivered
        assert r == pytest.approx(expected, abs=1e-12)
        before = [rec.status for rec in env.sim.records]  # type: ignore[union-attr]
        total += r
    kpis = episode_kpis(env.sim)  # type: ignore[arg-type]
    assert kpis["delivered"] > 0
    assert total == pytest.approx(kpis["outcome_return"], abs=1e-9)


def test_invalid_action_costs_r_inv_and_waits(tiny_world: World) -> None:
    env = DispatchEnv(tiny_world, EnvConfig(reward=RewardConfig(r_inv=-3.0, b_backlog=0.0, b_rep=0.0)))
    env.reset(seed=0)
    n = int(env.action_masks()[:-1].sum())
    assert n < env.config.top_k, "the tiny world must leave a padding slot to test"
    before = env.decision().now_s
    _, reward, _, _, info = env.step(env.config.top_k - 1)  # a padding slot
    assert reward == pytest.approx(-3.0)
    assert info["now_s"] > before


def test_noise_changes_realised_outcomes(tiny_world: World) -> None:
    """High noise moves delivery times and makes the leg ETA worse, on the same seeds."""
    outcomes = {}
    for noise in ("none", "high"):
        mae, times = [], []
        for seed in range(3):
            env = DispatchEnv(tiny_world, EnvConfig(noise=noise))
            rollout(env, "greedy", seed)
            mae.append(episode_kpis(env.sim)["eta_mae_s"])  # type: ignore[arg-type]
            times.append([r.t_delivered_s for r in env.sim.records])  # type: ignore[union-attr]
        outcomes[noise] = (float(np.mean(mae)), times)
    assert outcomes["high"][1] != outcomes["none"][1]
    assert outcomes["high"][0] > outcomes["none"][0]


def test_bad_env_config_and_world(simulated_day: Path) -> None:
    with pytest.raises(ConfigError, match="field 'noise'"):
        EnvConfig(noise="loud")
    with pytest.raises(ConfigError, match="field 'top_k'"):
        EnvConfig(top_k=0)
    with pytest.raises(ConfigError, match=r"field 'kernel\.nearest_riders'"):
        EnvConfig(kernel=KernelParams(nearest_riders=3))
    with pytest.raises(ScenarioError, match="its own training days"):
        load_world(simulated_day, [simulated_day])


def test_eta_metrics_by_hand() -> None:
    m = eta_metrics(np.array([100.0, 100.0]), np.array([10.0, 10.0]), np.array([110.0, 70.0]))
    assert m["eta_mae_s"] == pytest.approx(20.0)
    assert m["eta_rmse_s"] == pytest.approx(np.sqrt((100 + 900) / 2))  # RMSE is not MAE
    assert m["eta_bias_s"] == pytest.approx(-10.0)
    assert m["eta_picp90"] == pytest.approx(0.5)
    nll = np.mean([0.5 * np.log(2 * np.pi * 100) + e**2 / 200 for e in (10.0, -30.0)])
    assert m["eta_nll"] == pytest.approx(nll)


def test_gini() -> None:
    assert gini([3, 3, 3]) == 0.0
    assert gini([0, 0, 9]) == pytest.approx(2 / 3)


def test_random_policy_only_takes_valid_actions_as_the_state_changes(tiny_world: World) -> None:
    env = DispatchEnv(tiny_world)
    env.reset(seed=0)
    policy = RandomPolicy(seed=0)
    seen, valid_counts, done = set(), set(), False
    while not done:
        mask = env.action_masks()
        action = policy.act(env.decision())
        assert mask[action]
        seen.add(action)
        valid_counts.add(int(mask.sum()))
        _, _, done, _, _ = env.step(action)
    assert env.config.top_k in seen and len(seen) > 2
    assert len(valid_counts) > 2  # it saw states with different numbers of candidates


def test_a_shorter_horizon_drops_the_later_orders(tiny_world: World) -> None:
    env = DispatchEnv(tiny_world, EnvConfig(horizon_s=tiny_world.horizon_s / 2))
    rollout(env, "greedy", seed=0)
    assert env.sim is not None
    kept = [o for o in tiny_world.orders if o.t_placed_s < tiny_world.horizon_s / 2]
    assert 0 < len(env.sim.world.orders) == len(kept) < len(tiny_world.orders)
    assert episode_kpis(env.sim)["orders"] == len(kept)


def test_observation_rows_say_what_the_insertion_does(tiny_world: World) -> None:
    """``valid`` marks the rows, ``pareto_choice`` is Pareto's pick, ``added_lateness_others`` a re-simulation."""
    env = DispatchEnv(tiny_world, EnvConfig(candidate_rule="spread"))
    env.reset(seed=0)
    col = {name: k for k, name in enumerate(CANDIDATE_FEATURES)}
    checked = 0
    policy = make_policy("greedy", 0)
    done = False
    while not done and checked < 30:
        decision = env.decision()
        obs = decision.observation
        assert obs is not None
        n = min(len(decision.candidates), env.config.top_k)
        assert obs["candidates"][:n, col["valid"]].tolist() == [1.0] * n
        assert not obs["candidates"][n:].any()
        if n:  # row 0 is the Pareto policy's choice among the ΔC top-K, and marked so
            assert obs["candidates"][:n, col["pareto_choice"]].tolist() == [1.0] + [0.0] * (n - 1)
            top = env._cache.rows.best(env.config.top_k)
            pick = pareto_pick(top, env.config.reward, decision.now_s)
            assert decision.candidates.rows()[0] == top.rows()[pick]
        sim = env.sim
        assert sim is not None
        for row in range(n):
            c = decision.candidates.take(np.array([row]))
            route, order = sim.route(int(c.rider[0])), tiny_world.orders[int(c.order[0])]
            params = env._kernel
            before, after_route = (
                simulate_route(route, sim.paths, params),
                route.insert(order, int(c.i[0]), int(c.j[0])),
            )
            after = simulate_route(after_route, sim.paths, params)
            others = [
                late
                for st, late in zip(after_route.stops, after.lateness_s, strict=True)
                if st.order_id != order.order_id
            ]
            expected = sum(others) - before.total_lateness_s
            got = obs["candidates"][row, col["added_lateness_others"]] * TIME_SCALE_S
            assert got == pytest.approx(max(0.0, expected), abs=1e-2)
            checked += 1
        _, _, done, _, _ = env.step(policy.act(decision))
    assert checked >= 10


def test_spread_candidates_cover_several_orders_with_their_best_riders(tiny_world: World) -> None:
    """Row 0 is Pareto's pick; the rest are, per order, its best insertion for each of its two best riders."""
    env = DispatchEnv(tiny_world, EnvConfig(candidate_rule="spread", riders_per_order=2))
    env.reset(seed=0)
    done, seen_multi = False, False
    policy = make_policy("random", 0)
    while not done:
        offered = env.decision().candidates
        rest = offered.take(np.arange(1, len(offered)))
        everything = env._cache.rows
        pairs = list(zip(rest.order.tolist(), rest.rider.tolist(), strict=True))
        assert len(set(pairs)) == len(pairs)  # one insertion per (order, rider)
        assert np.all(np.diff(rest.delta_cost) >= 0)
        if len(offered) < env.config.top_k:  # nothing cut by K: every order's two best riders are offered
            for o in set(everything.order.tolist()):
                mine = everything.take(np.flatnonzero(everything.order == o))
                best = sorted({r: mine.delta_cost[mine.rider == r].min() for r in set(mine.rider.tolist())}.values())
                got = offered.delta_cost[offered.order == o]
                assert all(np.isclose(got, b).any() for b in best[:2])
        seen_multi |= len(set(offered.order.tolist())) > 1
        _, _, done, _, _ = env.step(policy.act(env.decision()))
    assert seen_multi


def test_pareto_choice_marks_the_pareto_policys_pick_in_the_cost_ranked_set(tiny_world: World) -> None:
    env = DispatchEnv(tiny_world)
    env.reset(seed=1)
    col = CANDIDATE_FEATURES.index("pareto_choice")
    checked, done = 0, False
    while not done:
        decision = env.decision()
        n = min(len(decision.candidates), env.config.top_k)
        if n:
            assert decision.observation is not None
            assert int(np.argmax(decision.observation["candidates"][:n, col])) == Pareto().act(decision)
            checked += 1
        _, _, done, _, _ = env.step(Pareto().act(decision))
    assert checked > 5


def test_stepping_past_the_end_is_refused(tiny_world: World) -> None:
    env = DispatchEnv(tiny_world)
    rollout(env, "greedy", seed=0)
    with pytest.raises(gym.error.ResetNeeded, match="episode is over"):
        env.step(env.config.top_k)


def test_the_planned_outcome_of_an_insertion_is_the_yardstick_on_the_planned_routes(tiny_world: World) -> None:
    """Decision.planned_outcome against the outcome yardstick summed over the rider's planned drop-offs,
    after minus before the insertion: equal, but for the refund of another order the insertion makes late
    (which ΔC does not tell)."""
    env = DispatchEnv(tiny_world)
    env.reset(seed=2)
    params = replace(env.config.kernel, service_s=env.world.service_s)
    outcome = env.config.outcome

    def credit(route, plan) -> tuple[float, set[str]]:  # type: ignore[no-untyped-def]
        drops = [(s, a, late) for s, a, late in zip(route.stops, plan.arrival_s, plan.lateness_s, strict=True)
                 if s.kind == StopKind.DROPOFF]  # fmt: skip
        return sum(outcome.delivered(a - s.t_placed_s, late) for s, a, late in drops), {
            s.order_id for s, _, late in drops if late > 0
        }

    policy, done, checked = Pareto(), False, 0
    while not done:
        decision = env.decision()
        if decision.n_choices:
            assert env.sim is not None
            planned = decision.planned_outcome()
            c = decision.candidates
            for x in range(decision.n_choices):
                order = tiny_world.orders[int(c.order[x])]
                route = env.sim.route(int(c.rider[x]))
                before, late_before = credit(route, simulate_route(route, tiny_world.planning, params))
                grown = route.insert(order, int(c.i[x]), int(c.j[x]))
                after, late_after = credit(grown, simulate_route(grown, tiny_world.planning, params))
                made_late = len(late_after - late_before - {order.order_id})
                assert planned[x] == pytest.approx(after - before + outcome.late_order * made_late, abs=1e-6)
                checked += 1
        _, _, done, _, _ = env.step(policy.act(decision))
    assert checked > 20


@pytest.mark.parametrize(("end_s", "overtime_s"), [(150.0, 0.0), (100.0, 60.0)])
def test_no_rider_acts_after_its_shift_and_overtime(tiny_world: World, end_s: float, overtime_s: float) -> None:
    # every order given to rider 0 as it is placed, whatever its shift says: the simulator, not the
    # kernel's planning, must stop the rider at its shift end plus the overtime
    world = replace(tiny_world, riders=tuple(replace(r, shift_end_s=end_s) for r in tiny_world.riders))
    sim = DispatchSimulator(world, RealisedTimes(world.truth, 0.0), SimParams(overtime_s=overtime_s), 0)
    last = end_s + overtime_s
    while not sim.done():
        for k in sim.pending():
            n = len(sim.riders[0].stops)
            sim.assign(0, k, n + 1, n + 2, 0.0, 0.0)  # at the end of its plan (1-based positions)
        sim.advance(min(sim.now + 30.0, sim.end_s))
        sim.check_invariants()
    assert sim.traversals and all(t.t_enter_s <= last for t in sim.traversals)
    for record in sim.records:
        for t in (record.t_picked_up_s, record.t_delivered_s):
            assert np.isnan(t) or t <= last, f"rider {record.rider} acted at {t:.0f} s, after {last:.0f} s"
    cut = sum(r.status in (OrderStatus.ASSIGNED, OrderStatus.PICKED_UP) for r in sim.records)
    assert cut > 0  # the plan reached past the shift: those orders are undelivered
    kpis = episode_kpis(sim)
    assert kpis["undelivered"] == cut
    assert kpis["outcome_undelivered"] == pytest.approx(-OutcomeConfig().undelivered * cut)  # each costs its price
    assert 0 < kpis["utilisation"] <= 1.0


def test_no_observation_depends_on_an_order_not_yet_placed(tiny_world: World) -> None:
    # the first orders too heavy for any rider: they are rejected early, and rejected_so_far moves
    heavy = tuple(replace(o, load=5) if k < 2 else o for k, o in enumerate(tiny_world.orders))
    base = replace(tiny_world, orders=heavy)
    last = max(base.orders, key=lambda o: o.t_placed_s)
    t_cut = 0.8 * base.horizon_s
    extra = replace(last, order_id="late", t_placed_s=t_cut, t_ready_s=t_cut + 60.0, deadline_s=t_cut + 600.0)
    later = replace(base, orders=(*base.orders, extra))
    config = EnvConfig(sim=SimParams(max_wait_s=30.0))

    def before_cut(world: World) -> list[tuple[float, dict[str, np.ndarray]]]:
        env = DispatchEnv(world, config)
        obs, _ = env.reset(seed=0)
        seen, done, policy = [], False, make_policy("greedy", 0)
        while not done and env.decision().now_s < t_cut:
            seen.append((env.decision().now_s, obs))
            obs, _, done, _, _ = env.step(policy.act(env.decision()))
        assert env._rejected > 0, "rejections before the cut, or rejected_so_far is never tested"
        return seen

    a, b = before_cut(base), before_cut(later)
    assert len(a) == len(b) > 0
    for (t_a, obs_a), (t_b, obs_b) in zip(a, b, strict=True):
        assert t_a == t_b
        for name in obs_a:
            np.testing.assert_array_equal(obs_a[name], obs_b[name], err_msg=f"{name} at t = {t_a:.0f} s")


@pytest.mark.parametrize("top_k", [1, 2, 16])
def test_pareto_admit_waits_only_when_no_pending_order_is_worth_taking(tiny_world: World, top_k: int) -> None:
    # a small K makes the old rule's stall likely: its top K are one hopeless order's insertions while
    # another pending order has a good one further down; an order refused must not hold the others back
    # every other order hopeless (due 30 s after it is ready, at a dear minute of lateness): the tiny day has
    # orders worth refusing next to orders worth taking
    tight = replace(tiny_world, orders=tuple(replace(o, deadline_s=o.t_ready_s + 30.0) if k % 2 == 0 else o
                                             for k, o in enumerate(tiny_world.orders)))  # fmt: skip
    config = EnvConfig(top_k=top_k, noise="high", outcome=OutcomeConfig(lateness_per_min=50.0))
    policy = make_policy("pareto-admit", 0)
    env = DispatchEnv(tight, env_config_for(policy, config))
    hopeless = 0
    for seed in range(3):
        env.reset(seed=seed)
        done = False
        while not done:
            decision = env.decision()
            rows = _fresh(env, tight, 0)  # every insertion of every pending order, not only the K offered
            worth = planned_outcome(rows, decision.outcome, decision.kernel_beta, decision.late_weight,
                                    decision.deadline_s) > -decision.outcome.rejection  # fmt: skip
            hopeless += bool((~worth).any())
            action = policy.act(decision)
            if action == decision.wait_action:
                assert not worth.any(), f"it waited at {decision.now_s:.0f} s with a good insertion left"
            _, _, done, _, _ = env.step(action)
    assert hopeless > 0, "no insertion was worse than a refusal: the test checks nothing"


@pytest.mark.parametrize("max_wait_s", [60.0, 150.0])
def test_an_unassigned_order_is_rejected_in_the_first_epoch_after_its_wait(
    tiny_world: World, max_wait_s: float
) -> None:
    heavy = replace(tiny_world, orders=tuple(replace(o, load=5) for o in tiny_world.orders))  # nobody can carry them
    sim = DispatchSimulator(heavy, RealisedTimes(heavy.truth, 0.0), SimParams(max_wait_s=max_wait_s), 0)
    period, rejected_at = 30.0, {}
    while not sim.done():
        events = sim.advance(min(sim.now + period, sim.end_s))
        rejected_at.update(dict.fromkeys(events.rejected, sim.now))
    assert set(rejected_at) == set(range(len(heavy.orders)))
    for k, order in enumerate(heavy.orders):
        assert order.t_placed_s + max_wait_s < rejected_at[k] <= order.t_placed_s + max_wait_s + period, k
