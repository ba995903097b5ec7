"""The dispatch simulator and the gymnasium environment on the tiny SUMO world."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

from ueta_sumo.dispatch.domain import Order
from ueta_sumo.dispatch.kernel import fast_candidates
from ueta_sumo.dispatch.params import KernelParams
from ueta_sumo.env.dispatch_env import DispatchEnv, EnvConfig
from ueta_sumo.env.reward import RewardConfig
from ueta_sumo.errors import ConfigError, ScenarioError
from ueta_sumo.policies.heuristics import Greedy, RandomPolicy, make_policy
from ueta_sumo.sim.kpis import episode_kpis, eta_metrics, gini
from ueta_sumo.sim.simulator import OrderStatus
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


@pytest.mark.parametrize("policy", ["greedy", "pareto", "random", "ablation"])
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
    kpis = episode_kpis(env.sim, [])
    assert kpis["rejected"] == len(heavy) and kpis["delivered"] == 0


def test_passes_the_gymnasium_checker(tiny_world: World) -> None:
    check_env(DispatchEnv(tiny_world), skip_render_check=True)


def test_registered_with_gymnasium(simulated_day: Path, training_day: Path) -> None:
    import ueta_sumo.env  # noqa: F401 — registers ueta/Dispatch-v0

    env = gym.make("ueta/Dispatch-v0", day=str(simulated_day), training_days=[str(training_day)])
    obs, info = env.reset(seed=0)
    assert obs["candidates"].shape == (16, 10)
    assert env.action_space.n == 17  # type: ignore[attr-defined]
    assert info["action_mask"].shape == (17,)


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


def test_cached_candidates_equal_a_fresh_computation(tiny_world: World) -> None:
    """After every assignment the env's top-K equal the kernel run from scratch on every rider."""
    env = DispatchEnv(tiny_world)
    env.reset(seed=1)
    policy = Greedy()
    done = False
    checked = 0
    while not done:
        sim = env.sim
        assert sim is not None
        pending = sim.pending()
        if pending:
            routes = [sim.route(r) for r in range(len(sim.riders))]
            params = replace(env.config.kernel, service_s=env.config.sim.service_s, top_k=env.config.top_k)
            fresh = fast_candidates(routes, [tiny_world.orders[k] for k in pending], tiny_world.planning, params)
            mine = env.decision().candidates
            assert len(mine) == len(fresh)
            np.testing.assert_allclose(mine.delta_cost, fresh.delta_cost, rtol=1e-9, atol=1e-9)
            checked += 1
        _, _, done, _, _ = env.step(policy.act(env.decision()))
    assert checked > 2


def test_dispatch_reward_is_algorithm_1(tiny_world: World) -> None:
    config = EnvConfig(reward=RewardConfig(delta_cost_weight=0.01, alpha=0.02, beta=0.03, b_disp=0.5))
    env = DispatchEnv(tiny_world, config)
    env.reset(seed=2)
    decision = env.decision()
    assert len(decision.candidates) > 0
    c = decision.candidates
    expected = 1 - 0.01 * c.delta_cost[0] / 60 - 0.02 * (c.eta_mu_s[0] - decision.now_s) / 60
    expected += -0.03 * c.eta_sigma_s[0] / 60 + 0.5
    pending_before = len(env.sim.pending())  # type: ignore[union-attr]
    _, reward, _, _, info = env.step(0)
    # if the assignment left no candidate, time moved on and the backlog term was charged too
    if info["now_s"] == decision.now_s:
        assert reward == pytest.approx(expected)
        assert info["pending"] == pending_before - 1
    else:
        assert reward <= expected + 1e-9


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
    """High noise moves delivery times and makes the replanned ETA worse, on the same seeds."""
    outcomes = {}
    for noise in ("none", "high"):
        mae, times = [], []
        for seed in range(3):
            env = DispatchEnv(tiny_world, EnvConfig(noise=noise))
            rollout(env, "greedy", seed)
            mae.append(episode_kpis(env.sim, [])["eta_replanned_mae_s"])  # type: ignore[arg-type]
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


def test_random_policy_only_takes_valid_actions(tiny_world: World) -> None:
    env = DispatchEnv(tiny_world)
    env.reset(seed=0)
    policy = RandomPolicy(seed=0)
    seen = set()
    for _ in range(200):
        action = policy.act(env.decision())
        assert env.action_masks()[action]
        seen.add(action)
    assert env.config.top_k in seen and len(seen) > 1


def test_orders_view_matches_world(tiny_world: World) -> None:
    assert all(isinstance(o, Order) for o in tiny_world.orders)
    assert len(tiny_world.riders) == 3


def test_a_shorter_horizon_drops_the_later_orders(tiny_world: World) -> None:
    env = DispatchEnv(tiny_world, EnvConfig(horizon_s=tiny_world.horizon_s / 2))
    rollout(env, "greedy", seed=0)
    assert env.sim is not None
    kept = [o for o in tiny_world.orders if o.t_placed_s < tiny_world.horizon_s / 2]
    assert 0 < len(env.sim.world.orders) == len(kept) < len(tiny_world.orders)
    assert episode_kpis(env.sim, [])["orders"] == len(kept)
