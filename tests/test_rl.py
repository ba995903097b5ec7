"""UETA: the candidate-scoring network, its checkpoints, cloning a teacher and the training environment."""

from __future__ import annotations

import json
from dataclasses import replace
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

pytest.importorskip("sb3_contrib", reason="the rl extra is not installed")

import gymnasium as gym
import torch
from gymnasium.utils.env_checker import check_env

from ueta_sumo.env.dispatch_env import EnvConfig
from ueta_sumo.env.observation import CANDIDATE_FEATURES, GLOBAL_FEATURES, TIME_SCALE_S
from ueta_sumo.errors import UetaError
from ueta_sumo.methods import make_method
from ueta_sumo.policies.heuristics import make_policy
from ueta_sumo.rl.cloning import agreement, clone
from ueta_sumo.rl.demos import collect_demos
from ueta_sumo.rl.gate import Gate
from ueta_sumo.rl.model import ModelMeta, UetaModel, make_policy_net, save_model, spaces
from ueta_sumo.rl.training_env import DayPoolEnv
from ueta_sumo.sim.simulator import OrderStatus
from ueta_sumo.sim.world import World, with_fleet

K = 16
F, G = len(CANDIDATE_FEATURES), len(GLOBAL_FEATURES)


def meta(top_k: int = K) -> ModelMeta:
    return ModelMeta(top_k, "spread", 3, 32, (0.0,) * G, (1.0,) * G, {})


def random_obs(rng: np.random.Generator, n_valid: int) -> dict[str, np.ndarray]:
    cands = np.zeros((K, F), dtype=np.float32)
    cands[:n_valid, 0] = 1.0
    cands[:n_valid, 1:] = rng.normal(size=(n_valid, F - 1))
    return {"candidates": cands, "global": rng.normal(size=G).astype(np.float32)}


def test_masked_candidates_are_never_chosen_and_get_zero_probability() -> None:
    rng = np.random.default_rng(0)
    model = UetaModel(make_policy_net(K, 32), meta())
    for _ in range(50):
        n = int(rng.integers(0, K + 1))
        obs = random_obs(rng, n)
        mask = np.zeros(K + 1, dtype=bool)
        mask[: int(rng.integers(0, n + 1))] = True
        mask[-1] = True
        assert mask[model.act(obs, mask)]
        batch = {"candidates": torch.as_tensor(obs["candidates"][None]), "global": torch.as_tensor(obs["global"][None])}
        probs = model.policy.get_distribution(batch, action_masks=mask[None]).distribution.probs[0].detach().numpy()
        assert probs.shape == (K + 1,)
        assert np.all(probs[~mask] == 0.0) and probs.sum() == pytest.approx(1.0, abs=1e-5)


def test_scores_are_permutation_equivariant_in_the_candidates() -> None:
    rng = np.random.default_rng(1)
    model = UetaModel(make_policy_net(K, 32), meta())
    obs = random_obs(rng, 9)
    perm = np.r_[rng.permutation(9), np.arange(9, K)]
    shuffled = {"candidates": obs["candidates"][perm], "global": obs["global"]}
    a, b = model.logits(obs), model.logits(shuffled)
    np.testing.assert_allclose(b[:K], a[:K][perm], rtol=1e-5, atol=1e-6)
    assert b[K] == pytest.approx(a[K], abs=1e-6)  # wait reads the pooled context only


def test_the_numpy_forward_pass_is_the_torch_networks() -> None:
    """UetaModel acts with FrozenPolicy (numpy); its logits and ETA head equal the torch network's, for any
    number of valid candidates, with weights far from their small initial values."""
    from ueta_sumo.rl.network import FrozenPolicy

    rng = np.random.default_rng(4)
    policy = make_policy_net(K, 32).eval()
    with torch.no_grad():
        for p in policy.parameters():
            p.copy_(torch.as_tensor(rng.normal(scale=0.5, size=tuple(p.shape)), dtype=torch.float32))
    frozen = FrozenPolicy(policy)
    for n in (0, 1, 7, K):
        obs = random_obs(rng, n)
        batch = {key: torch.as_tensor(value[None]) for key, value in obs.items()}
        with torch.no_grad():
            features = policy.features_extractor(batch)
            logits = policy.mlp_extractor.forward_actor(features)[0].numpy()
            mu, log_sigma = (x[0].numpy() for x in policy.eta_from(batch, features))
        got, eta = frozen(obs["candidates"], obs["global"], with_eta=True)
        assert eta is not None and np.ptp(logits) > 0.1  # the weights make the scores differ
        np.testing.assert_allclose(got, logits, rtol=1e-4, atol=1e-5)
        np.testing.assert_allclose(eta[0], mu, rtol=1e-4, atol=1e-5)
        np.testing.assert_allclose(eta[1], log_sigma, rtol=1e-4, atol=1e-5)
        assert frozen(obs["candidates"], obs["global"], with_eta=False)[1] is None


def test_demonstrations_survive_a_round_trip_and_hold_out_the_last_day_in_every_fleet(tmp_path: Path) -> None:
    from ueta_sumo.rl.demos import Demos

    rng = np.random.default_rng(5)
    n = 12  # 3 days × 2 fleets, 2 decisions each: world index = fleet × 3 + day
    demos = Demos(rng.normal(size=(n, K, F)).astype(np.float32), rng.normal(size=(n, G)).astype(np.float32),
                  rng.random((n, K + 1)) < 0.5, rng.integers(0, K + 1, n), rng.normal(size=n), rng.normal(size=n),
                  np.repeat(np.arange(6), 2), np.where(rng.random(n) < 0.5, np.nan, rng.normal(size=n)))  # fmt: skip
    demos.save(tmp_path / "demos.npz")
    again = Demos.load(tmp_path / "demos.npz")
    for name in Demos.__dataclass_fields__:
        np.testing.assert_array_equal(getattr(again, name), getattr(demos, name))
    # a play written by a teacher since removed (the deviation teachers kept their labels' gains) still loads
    older = {name: getattr(demos, name) for name in Demos.__dataclass_fields__}
    np.savez(tmp_path / "older.npz", **older, gains=np.full(n, np.nan), deviated_to=np.full(n, -1))
    np.testing.assert_array_equal(Demos.load(tmp_path / "older.npz").actions, demos.actions)
    # the play is reused only by a run of the settings it was made with (another training seed may share it)
    from ueta_sumo.rl.demos import DEMOS, DEMOS_MADE, reused_demos

    made = {"scale": "main", "teacher": "pareto-admit", "fleets": [1.0, 0.5]}
    assert reused_demos(tmp_path, made) is None  # none there
    demos.save(tmp_path / DEMOS)
    (tmp_path / DEMOS_MADE).write_text(json.dumps(made))
    reused = reused_demos(tmp_path, made)
    assert reused is not None and np.array_equal(reused.actions, demos.actions)
    assert reused_demos(tmp_path, {**made, "teacher": "pareto"}) is None
    # the record: the scale's configuration, the settings the play depends on, the features and the code version
    from ueta_sumo.config import load_config
    from ueta_sumo.rl.config import rl_config, run_settings
    from ueta_sumo.rl.demos import DEMOS_VERSION, demos_made

    settings = run_settings("main", rl_config(False, {}))
    record = demos_made(load_config("main"), settings)
    assert record["version"] == DEMOS_VERSION and "pareto_choice" in record["features"]
    assert demos_made(load_config("main"), {**settings, "seed": 7}) == record  # the teachers are deterministic
    assert demos_made(load_config("main"), {**settings, "teacher": "pareto-admit"}) != record
    assert demos_made(load_config("large"), {**settings, "scale": "large"})["scale_sha256"] != record["scale_sha256"]
    assert np.flatnonzero(demos.held_out(3)).tolist() == [4, 5, 10, 11]  # day 2 of each fleet
    assert not demos.held_out(1).any()
    with pytest.raises(UetaError, match=r"missing\.npz: the teacher's demonstrations are missing"):
        Demos.load(tmp_path / "missing.npz")


def test_a_saved_model_loads_with_weights_only_and_a_corrupt_one_is_a_clear_error(tmp_path: Path) -> None:
    rng = np.random.default_rng(2)
    model = UetaModel(make_policy_net(K, 32), meta())
    save_model(tmp_path, model.policy, meta())
    loaded = UetaModel.load(tmp_path)
    obs = random_obs(rng, 5)
    np.testing.assert_allclose(loaded.logits(obs), model.logits(obs))
    # the same weights saved again are the same bytes (an evaluation tells a model by its file's sha256)
    save_model(tmp_path / "again", loaded.policy, meta())
    assert (tmp_path / "again" / "policy.pt").read_bytes() == (tmp_path / "policy.pt").read_bytes()
    weights = tmp_path / "policy.pt"
    flipped = bytearray(weights.read_bytes())
    flipped[len(flipped) // 2] ^= 0x01  # one bit: torch would load it, with one weight changed
    weights.write_bytes(bytes(flipped))
    with pytest.raises(UetaError, match=r"policy\.pt: --rl-model: not the file that was written"):
        UetaModel.load(tmp_path)
    described = json.loads((tmp_path / "policy.json").read_text())
    described.pop("weights_sha256")  # a model written before the checksum: the file itself is read
    (tmp_path / "policy.json").write_text(json.dumps(described))
    weights.write_bytes(b"not a checkpoint")
    with pytest.raises(UetaError, match=r"policy\.pt: corrupt"):
        UetaModel.load(tmp_path)
    with pytest.raises(UetaError, match="expected a folder written by `ueta train-rl`"):
        UetaModel.load(tmp_path / "missing")
    with pytest.raises(UetaError, match="expected 16 candidates"):
        loaded.logits({"candidates": np.zeros((8, F), np.float32), "global": np.zeros(G, np.float32)})


@pytest.mark.sumo
def test_the_training_env_draws_days_and_labels_deliveries(simulated_day: Path, training_day: Path) -> None:
    config = EnvConfig(candidate_rule="spread", reward_mode="outcome")
    env = DayPoolEnv([simulated_day], [training_day], config)
    check_env(env, skip_render_check=True)
    obs, _ = env.reset(seed=0)
    policy = make_policy("greedy", 0)
    labels, done, chosen = [], False, {}
    while not done:
        decision = env.decision()
        action = policy.act(decision)
        if action < decision.n_choices:  # what the label of this order must say, once it is delivered
            chosen[int(decision.candidates.order[action])] = (obs, action, decision.now_s)
        obs, _, done, _, info = env.step(action)
        labels += info["eta_labels"]
    sim = env.env.sim
    assert sim is not None and sim.delivered > 0 and len(labels) == sim.delivered
    expected = []
    for order, (seen, action, t_decided) in chosen.items():
        if sim.records[order].status == OrderStatus.DELIVERED:  # the time from the decision to the door [10 min]
            expected.append((seen, action, (sim.records[order].t_delivered_s - t_decided) / TIME_SCALE_S))
    assert sorted(t for *_, t in labels) == pytest.approx(sorted(t for *_, t in expected))
    by_target = {round(t, 9): (seen, a) for seen, a, t in expected}
    for seen, action, target in labels:  # each label carries the observation and action of its decision
        want_seen, want_action = by_target[round(target, 9)]
        assert action == want_action and 0 <= action < K
        for name in seen:
            np.testing.assert_array_equal(seen[name], want_seen[name])


@pytest.mark.sumo
@pytest.mark.slow
@pytest.mark.parametrize(("teacher", "fleet"), [("pareto", 1.0), ("pareto-admit", 0.25)])
def test_cloning_agrees_with_the_teacher_on_a_held_out_day(tiny_world: World, teacher: str, fleet: float) -> None:
    """Cloned on the teacher's play of the tiny day under several random-number keys, tested on keys never seen.

    pareto-admit plays a quarter of the riders: with all of them it never refuses here (it is Pareto), with
    a quarter it waits on most steps, and the clone must learn when."""
    config = EnvConfig(candidate_rule="spread", reward_mode="outcome")
    world = with_fleet(tiny_world, fleet)
    train = collect_demos([world] * 6, config, 0.999, teacher)  # keys 0-5 (collect_demos seeds by position)
    test = collect_demos([world] * 12, config, 0.999, teacher)
    held_out = test.day >= 6  # keys 6 to 11
    waits = test.actions[held_out] == K
    if teacher == "pareto-admit":  # neither always nor never waiting: agreement is not won by one answer
        assert 0.2 < waits.mean() < 0.9, waits.mean()
    torch.manual_seed(0)
    policy = make_policy_net(K, 64)
    m = ModelMeta(K, "spread", 3, 64, tuple(train.globals_.mean(0)), tuple(train.globals_.var(0) + 1e-6), {})
    clone(policy, train, np.ones(len(train.day), bool), m, return_scale=10.0, epochs=60, lr=1e-3, seed=0)
    share = agreement(UetaModel(policy, m), test, held_out)
    assert int(held_out.sum()) >= 40
    assert share >= 0.9, share


def test_the_teacher_is_one_of_those_offered() -> None:
    """The teachers are the two heuristics; one that left the code is refused in one line naming them."""
    from ueta_sumo.errors import ConfigError
    from ueta_sumo.rl.config import rl_config

    assert rl_config(True, {"teacher": "pareto-admit"}).teacher == "pareto-admit"
    for removed in ("greedy", "pareto-admit-rollout", "pareto-admit-deviation", "ueta-deviation"):
        with pytest.raises(ConfigError, match=rf"field 'teacher': expected one of pareto, pareto-admit \(.*"
                           rf"12c0d19.*\), got '{removed}'"):  # fmt: skip
            rl_config(True, {"teacher": removed})
    with pytest.raises(ConfigError, match=r"--train-days: field 'train_days': expected at most 100, got 101"):
        rl_config(False, {"train_days": 101})  # seeds 2000-2100: the last would be a validation day


def test_the_training_env_draws_the_fleet_too(simulated_day: Path, training_day: Path) -> None:
    config = EnvConfig(candidate_rule="spread", reward_mode="outcome")
    env = DayPoolEnv([simulated_day], [training_day], config, fleets=(1.0, 0.5))
    full = len(env.env.world.riders)
    seen = {}
    for seed in range(12):
        _, info = env.reset(seed=seed)
        seen[info["fleet"]] = len(env.env.world.riders)
    assert seen == {1.0: full, 0.5: max(1, -(-full // 2))}
    with pytest.raises(ValueError, match="fractions of the riders"):
        DayPoolEnv([simulated_day], [training_day], config, fleets=(0.0,))


@pytest.mark.sumo
def test_a_contested_only_model_is_asked_only_the_contested_decisions(tiny_world: World) -> None:
    from ueta_sumo.env.dispatch_env import DispatchEnv
    from ueta_sumo.rl.policy import UetaPolicy

    calls = []

    class Counted(UetaModel):
        def evaluate(self, obs, with_eta=True):  # type: ignore[no-untyped-def,override]
            calls.append(1)
            return super().evaluate(obs, with_eta)

    m = ModelMeta(K, "spread", 3, 32, (0.0,) * G, (1.0,) * G, {}, contested_only=True)
    policy = UetaPolicy(Counted(make_policy_net(K, 32), m))
    env = DispatchEnv(with_fleet(tiny_world, 0.25), EnvConfig(candidate_rule="spread", reward_mode="outcome"))
    env.reset(seed=0)
    done, contested, agreed_taken = False, 0, True
    while not done:
        decision = env.decision()
        agreed = Gate().agreed(decision)
        action = policy.act(decision)
        contested += agreed is None and len(decision.candidates) > 0
        agreed_taken &= agreed is None or action == agreed
        _, _, done, _, _ = env.step(action)
    assert contested > 0 and len(calls) == contested
    assert agreed_taken


def test_the_load_coverage_counts_the_validation_days_heavier_than_every_training_day(tiny_world: World) -> None:

    from ueta_sumo.rl.validation import load_coverage

    def with_orders(n: int) -> World:
        return replace(tiny_world, orders=tiny_world.orders[:n])

    n = len(tiny_world.orders)
    assert n >= 4
    coverage = load_coverage(
        [with_orders(n - 2), with_orders(n - 3)], [with_orders(n), with_orders(n - 3), with_orders(n - 1)]
    )
    assert coverage == {"train_orders": [n - 3, n - 2], "val_orders": [n - 3, n],
                        "val_days_heavier_than_every_train_day": 2}  # fmt: skip


def test_a_setting_added_later_left_at_its_default_does_not_block_a_resume(tmp_path: Path) -> None:
    """A run folder written before ``contested_only`` existed resumes when the setting is left at its default,
    and refuses one that sets it."""
    from ueta_sumo.fingerprints import refuse_if_made_otherwise

    recorded = tmp_path / "rl_config.json"
    recorded.write_text('{"scale": "main", "seed": 0}')
    defaults = {"seed": 0, "contested_only": False}
    same = {"scale": "main", "seed": 0, "contested_only": False}
    assert refuse_if_made_otherwise(recorded, same, "the checkpoints", tmp_path, defaults=defaults)["seed"] == 0
    with pytest.raises(UetaError, match="field 'contested_only': the checkpoints there were made with 'nothing'"):
        refuse_if_made_otherwise(recorded, {**same, "contested_only": True}, "the checkpoints", tmp_path,
                                 defaults=defaults)  # fmt: skip
    with pytest.raises(UetaError, match="field 'contested_only'"):  # without the defaults, as before
        refuse_if_made_otherwise(recorded, same, "the checkpoints", tmp_path)


def test_a_run_folder_recorded_with_the_removed_settings_resumes_only_at_the_recipe_kept(tmp_path: Path) -> None:
    """rl_config.json of a run before the anchor, contested-only training, the model teacher and the paired
    selection left the code holds them: at the values of the recipe kept it resumes, otherwise it is refused."""
    from ueta_sumo.rl.config import made_as, rl_config, run_settings

    settings = run_settings("small", rl_config(True, {}))
    recorded = tmp_path / "rl_config.json"
    before = {**settings, "anchor": 0.0, "anchor_steps": 20, "teacher_model": None, "contested_only": False,
              "selection": "best"}  # fmt: skip
    recorded.write_text(json.dumps(before))
    assert made_as(recorded, settings, "the checkpoints", tmp_path)["anchor"] == 0.0
    recorded.write_text(json.dumps(settings))  # (and a folder made after)
    made_as(recorded, settings, "the checkpoints", tmp_path)
    for name, value in (("anchor", 0.5), ("contested_only", True), ("selection", "paired"),
                        ("teacher", "pareto-admit-rollout")):  # fmt: skip
        recorded.write_text(json.dumps({**before, name: value}))
        with pytest.raises(UetaError, match=rf"field '{name}': the checkpoints there were made with"):
            made_as(recorded, settings, "the checkpoints", tmp_path)


@pytest.mark.sumo
def test_the_teachers_play_is_the_same_in_parallel(tiny_world: World) -> None:
    config = EnvConfig(candidate_rule="spread", reward_mode="outcome")
    worlds = [with_fleet(tiny_world, f) for f in (1.0, 0.25, 0.25)]
    one = collect_demos(worlds, config, 0.999, "pareto-admit")
    two = collect_demos(worlds, config, 0.999, "pareto-admit", jobs=2)
    assert set(one.day) == {0, 1, 2}
    for name in one.__dataclass_fields__:
        assert np.array_equal(getattr(one, name), getattr(two, name), equal_nan=True), name


def _rider_head_slack(obs: dict[str, np.ndarray], row: int) -> float:
    return float(obs["candidates"][row, CANDIDATE_FEATURES.index("rider_head_slack")])


@pytest.mark.sumo
def test_an_injected_eta_is_clipped_to_the_planners_range_and_read_by_the_next_observation(tiny_world: World) -> None:
    """Algorithm 1, l. 17: the head's Ê is clipped to [0.5, 1.5] × the planner's; later rows of the
    same rider see deadline − (Ê + Σ̂) as its slack; the simulator's quote is the planner's."""
    from ueta_sumo.env.dispatch_env import DispatchEnv
    from ueta_sumo.env.observation import SLACK_CAP_S, TIME_SCALE_S

    config = EnvConfig(candidate_rule="spread", reward_mode="outcome")
    for injected in (None, 1e6, 0.0):
        env = DispatchEnv(tiny_world, config)
        env.reset(seed=0)
        decision = env.decision()
        c = decision.candidates
        rider, order = int(c.rider[0]), int(c.order[0])
        planner_s = float(c.eta_mu_s[0]) - decision.now_s
        if injected is not None:
            assert decision.inject is not None
            decision.inject(0, injected, 0.0)
        env.step(0)
        quote = env.sim.records[order]  # type: ignore[union-attr]
        sigma = 0.0 if injected is not None else float(c.eta_sigma_s[0])
        expected = {None: planner_s + sigma, 1e6: 1.5 * planner_s, 0.0: 0.5 * planner_s}[injected]
        deadline = tiny_world.orders[order].deadline_s
        # the rider carries only this order (the first decision of the day): its head slack is this one's
        want = min(deadline - (decision.now_s + expected), SLACK_CAP_S)
        assert env._rider_head_slack(np.array([rider]))[rider] == pytest.approx(want)
        obs = env._obs()  # and the next observation's rows for this rider carry it
        top = env.decision().candidates
        for i in [i for i in range(min(len(top), config.top_k)) if int(top.rider[i]) == rider]:
            assert _rider_head_slack(obs, i) == pytest.approx(want / TIME_SCALE_S, abs=1e-4)
        assert env._foreseen_s[order] == pytest.approx(decision.now_s + expected)
        assert quote.quote_s == pytest.approx(float(c.eta_mu_s[0]))  # the simulator keeps the planner's quote


def test_eta_greedy_falls_back_to_the_heads_soonest_delivery() -> None:
    from ueta_sumo.errors import ConfigError
    from ueta_sumo.rl.policy import HeadEtaGreedy, UetaPolicy, make_fallback

    class Broken(UetaModel):
        def evaluate(self, obs, with_eta=True):  # type: ignore[no-untyped-def,override]
            logits, mu, sigma = super().evaluate(obs, with_eta)
            assert mu is not None
            mu[:] = np.arange(K, 0, -1) * 60.0  # the last candidate is the soonest
            return np.full_like(logits, np.nan), mu, sigma

    rng = np.random.default_rng(3)
    obs = random_obs(rng, K)

    class FakeDecision:
        candidates = np.zeros(K)
        wait_action = K
        n_choices = K
        observation = obs
        inject = None

        def action_mask(self) -> np.ndarray:
            return np.ones(K + 1, bool)

    policy = UetaPolicy(Broken(make_policy_net(K, 32), meta()), make_fallback("eta-greedy"))
    assert isinstance(policy.fallback, HeadEtaGreedy)
    assert policy.act(FakeDecision()) == K - 1  # type: ignore[arg-type]
    assert policy.fallbacks == 1
    with pytest.raises(ConfigError, match="one of greedy, eta-greedy, wait"):
        make_fallback("smart")


class WaitPays(gym.Env[dict[str, np.ndarray], int]):
    """A toy decision in the dispatch observation's layout, where waiting is optimal.

    SUMO cannot make a day small enough for waiting to be provably optimal, so this is a fake:
    at the first step one candidate is offered whose dispatch pays −1 (it ends the episode);
    ``wait`` pays 0 and brings, at the second step, a candidate worth +1. Only a policy that
    learns to wait first and dispatch second earns the best return (+1).
    """

    K = 4

    def __init__(self) -> None:
        self.observation_space, self.action_space = spaces(self.K)
        self.t = 0

    def _obs(self) -> dict[str, np.ndarray]:
        cands = np.zeros((self.K, F), dtype=np.float32)
        cands[0, 0] = 1.0  # one valid candidate
        cands[0, 1] = 1.0 if self.t == 0 else -1.0  # its ΔC: costly now, cheap after waiting
        glob = np.zeros(G, dtype=np.float32)
        glob[0] = float(self.t)
        return {"candidates": cands, "global": glob}

    def reset(self, *, seed: int | None = None, options: dict | None = None):  # type: ignore[no-untyped-def,override]
        super().reset(seed=seed)
        self.t = 0
        return self._obs(), {}

    def step(self, action: int):  # type: ignore[no-untyped-def,override]
        if int(action) == self.K:  # wait
            self.t += 1
            return self._obs(), 0.0, self.t > 1, False, {}
        return self._obs(), (-1.0 if self.t == 0 else 1.0), True, False, {}

    def action_masks(self) -> np.ndarray:
        mask = np.zeros(self.K + 1, dtype=bool)
        mask[[0, self.K]] = True
        return mask


@pytest.mark.slow
def test_training_learns_to_wait_where_waiting_is_optimal(tmp_path: Path) -> None:
    from sb3_contrib import MaskablePPO

    from ueta_sumo.rl.network import CandidatePolicy

    env = WaitPays()
    # (its logs in tmp_path: without a folder, SB3 leaves an empty SB3-<time> folder in /tmp at every run)
    model = MaskablePPO(CandidatePolicy, env, learning_rate=3e-3, n_steps=256, batch_size=64, gamma=1.0,
                        seed=0, policy_kwargs={"hidden": 16}, verbose=0, tensorboard_log=str(tmp_path))  # fmt: skip
    model.learn(6_000)
    env.reset(seed=0)
    first = env._obs()
    assert model.predict(first, action_masks=env.action_masks(), deterministic=True)[0] == WaitPays.K
    env.t = 1
    assert model.predict(env._obs(), action_masks=env.action_masks(), deterministic=True)[0] == 0
    batch = {name: torch.as_tensor(value[None]) for name, value in first.items()}
    probs = model.policy.get_distribution(batch, action_masks=env.action_masks()[None]).distribution.probs[0]
    assert float(probs[WaitPays.K].detach()) >= 0.9  # not a coin that happened to land on wait


class RecordsInjections(gym.Env[dict[str, np.ndarray], int]):
    """Episodes of ``length`` steps with one valid candidate; it records every injection it is given."""

    def __init__(self, length: int) -> None:
        self.observation_space, self.action_space = spaces(WaitPays.K)
        self.length, self.t, self.episode = length, 0, -1
        self.calls: list[tuple[int, int, int, float, float]] = []  # (episode, step, action, μ, σ)

    def _obs(self) -> dict[str, np.ndarray]:
        cands = np.zeros((WaitPays.K, F), dtype=np.float32)
        cands[0, 0] = 1.0
        cands[0, CANDIDATE_FEATURES.index("eta_to_delivery")] = 1.0 + self.t  # the planner's forecast [10 min]
        return {"candidates": cands, "global": np.full(G, float(self.t), dtype=np.float32)}

    def reset(self, *, seed: int | None = None, options: dict | None = None):  # type: ignore[no-untyped-def,override]
        super().reset(seed=seed)
        self.t, self.episode = 0, self.episode + 1
        return self._obs(), {}

    def step(self, action: int):  # type: ignore[no-untyped-def,override]
        self.t += 1
        return self._obs(), 0.0, self.t >= self.length, False, {}

    def inject(self, action: int, delivery_in_s: float, sigma_s: float) -> None:
        self.calls.append((self.episode, self.t, int(action), delivery_in_s, sigma_s))

    def action_masks(self) -> np.ndarray:
        mask = np.zeros(WaitPays.K + 1, dtype=bool)
        mask[[0, WaitPays.K]] = True
        return mask


def test_rollouts_inject_the_heads_forecast_into_the_env_that_takes_the_action() -> None:
    """Each env gets the forecast of the observation its action was chosen from (also right after an
    automatic reset), and only for candidate actions, never for wait."""
    from stable_baselines3.common.vec_env import DummyVecEnv, VecNormalize

    from ueta_sumo.env.observation import TIME_SCALE_S
    from ueta_sumo.rl.inject import InjectVecEnv

    envs = [RecordsInjections(3), RecordsInjections(5)]
    venv = InjectVecEnv(VecNormalize(DummyVecEnv([lambda e=e: e for e in envs]), norm_obs_keys=["global"]))
    policy = make_policy_net(WaitPays.K, 16)
    venv.policy = policy
    obs = venv.reset()
    plan = [np.array([0, WaitPays.K]), np.array([WaitPays.K, 0])] * 4  # 8 steps: both envs reset on the way
    expected: list[list[tuple[int, int, float]]] = [[], []]
    for actions in plan:
        batch = {name: torch.as_tensor(value) for name, value in obs.items()}
        with torch.no_grad():
            mu, _ = policy.eta(batch)
        for i, env in enumerate(envs):
            if actions[i] == 0:
                expected[i].append((env.episode, env.t, float(mu[i, 0]) * TIME_SCALE_S))
        obs, _, _, _ = venv.step(actions)
    for i, env in enumerate(envs):
        assert [(e, t, a) for e, t, a, _, _ in env.calls] == [(e, t, 0) for e, t, _ in expected[i]]
        np.testing.assert_allclose([c[3] for c in env.calls], [m for _, _, m in expected[i]], rtol=1e-5)
        assert all(c[4] > 0 for c in env.calls)
    assert envs[0].episode >= 2 and envs[1].episode >= 1  # the plan crossed automatic resets
    assert venv.injected == sum(len(e) for e in expected)
    # an untrained head forecasts about what the planner does (its correction starts near zero)
    assert all(abs(c[3] / TIME_SCALE_S - (1.0 + c[1])) < 1.0 for env in envs for c in env.calls)


class Killed(Exception):
    """What the test's kill raises."""


@pytest.mark.sumo
def test_a_run_killed_or_given_more_steps_is_the_run_never_stopped(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    """A short run on the tiny grid (two envs), killed as it wrote its last checkpoint (the checkpoint's files
    and curve point are there, not its record) and run again, then given more steps, has the policy bytes and
    the learning curve (but its clock) of one run of those steps, and nothing is unpickled on the way. The
    model kept is the curve's best point: playing it again gives that point's value exactly."""
    import pickle

    import cloudpickle

    from ueta_sumo.config import load_config
    from ueta_sumo.pipeline import day_folder
    from ueta_sumo.rl import ppo
    from ueta_sumo.rl.checkpoints import checkpoint_steps, record_checkpoint
    from ueta_sumo.rl.config import rl_config
    from ueta_sumo.rl.train import train_rl
    from ueta_sumo.rl.validation import acting, play
    from ueta_sumo.seeds import RL_VAL_SEED_BASE
    from ueta_sumo.sim.world import load_world

    from .conftest import TINY_TOML

    small = {"planning_days": 1, "train_days": 1, "val_days": 1, "timesteps": 256, "n_envs": 2, "n_steps": 32,
             "batch_size": 32, "bc_epochs": 2, "eval_every": 128, "learning_rate": 3e-3}  # fmt: skip
    longer = {**small, "timesteps": 384}
    days, whole, out = tmp_path / "days", tmp_path / "whole", tmp_path / "stopped"
    summary = train_rl(str(TINY_TOML), whole, days, quick=True, jobs=1, overrides=longer)
    curve = pd.read_csv(whole / "learning_curve.csv")
    assert curve.timesteps.tolist() == [0, 128, 256, 384]  # a checkpoint between rollouts, one at the end

    def killed_at_256(zipped: Path) -> None:
        if checkpoint_steps(zipped) == 256:
            raise Killed
        record_checkpoint(zipped)

    with monkeypatch.context() as patched:
        patched.setattr(ppo, "record_checkpoint", killed_at_256)
        with pytest.raises(Killed):
            train_rl(str(TINY_TOML), out, days, quick=True, jobs=1, overrides=small)
    assert pd.read_csv(out / "learning_curve.csv").timesteps.tolist() == [0, 128, 256]

    def unpickled(*args: object, **kwargs: object) -> None:
        raise AssertionError("a resume unpickled something")

    with monkeypatch.context() as patched:
        for module, name in ((pickle, "load"), (pickle, "loads"), (cloudpickle, "loads")):
            patched.setattr(module, name, unpickled)
        capsys.readouterr()
        train_rl(str(TINY_TOML), out, days, quick=True, jobs=1, overrides=small)
        printed = capsys.readouterr().out
        assert f"resuming from {out / 'checkpoints' / 'ppo_128_steps.zip'}" in printed
        assert "behaviour cloning" not in printed
        train_rl(str(TINY_TOML), out, days, quick=True, jobs=1, overrides=longer)
        assert "ppo_256_steps.zip" in capsys.readouterr().out
    for name in ("policy.pt", "last/policy.pt"):  # the model kept, and the last policy (trained on after the kill)
        assert (out / name).read_bytes() == (whole / name).read_bytes(), name
    resumed = pd.read_csv(out / "learning_curve.csv")
    pd.testing.assert_frame_equal(resumed.drop(columns="wall_s"), curve.drop(columns="wall_s"))
    assert resumed.wall_s.is_monotonic_increasing  # the clock goes on from the checkpoint's point

    kept = summary["kept"]
    assert kept["validation_outcome_return"] == pytest.approx(curve.outcome_return.max())
    folder = days / load_config(str(TINY_TOML)).name
    val = [load_world(day_folder(folder, RL_VAL_SEED_BASE), [day_folder(folder, 1000)])]
    again = play(val, rl_config(True, small).env_config(), acting(UetaModel.load(whole)))
    assert again["outcome_return"] == pytest.approx(kept["validation_outcome_return"], abs=1e-9)
    assert summary["teacher_validation"] is None  # the teacher is Pareto: no other line on the curve

    # the finished run asked again is kept as it is; asked for fewer steps than it was made for, refused
    again_summary = train_rl(str(TINY_TOML), whole, days, quick=True, jobs=1, overrides=longer)
    assert json.dumps(again_summary, sort_keys=True) == json.dumps(summary, sort_keys=True)  # (NaN is not NaN)
    assert pd.read_csv(whole / "learning_curve.csv").equals(curve)
    with pytest.raises(UetaError, match="field 'timesteps': the checkpoints there are of a run of 384 steps"):
        train_rl(str(TINY_TOML), whole, days, quick=True, jobs=1, overrides=small)
    # a checkpoint file that is not the one written is refused in one line naming it, before it is read
    state = out / "checkpoints" / "ppo_resume_384_steps.npz"
    state.write_bytes(state.read_bytes()[:-1] + b"!")
    with pytest.raises(UetaError, match=r"ppo_resume_384_steps\.npz: not the file this run wrote") as refused:
        train_rl(str(TINY_TOML), out, days, quick=True, jobs=1, overrides={**small, "timesteps": 512})
    assert "\n" not in str(refused.value)
    assert json.loads((out / "rl_config.json").read_text())["timesteps"] == 384  # the folder is as it was


def test_the_fall_back_is_chosen_by_name(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    from ueta_sumo.cli import main
    from ueta_sumo.policies.heuristics import Greedy, Wait
    from ueta_sumo.rl.policy import HeadEtaGreedy

    save_model(tmp_path, make_policy_net(K, 32), meta())
    kinds = {name: type(make_method("ueta", 0, tmp_path, name).fallback) for name in ("greedy", "eta-greedy", "wait")}
    assert kinds == {"greedy": Greedy, "eta-greedy": HeadEtaGreedy, "wait": Wait}
    with pytest.raises(SystemExit):
        main(["evaluate", "--scales", "small", "--out", str(tmp_path / "e"), "--rl-model", str(tmp_path),
              "--rl-fallback", "smart"])  # fmt: skip
    assert "--rl-fallback: invalid choice: 'smart'" in capsys.readouterr().err


def test_methods_may_name_ueta_beside_a_model(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """`ueta evaluate --rl-model M --methods pareto,ueta` runs UETA and Pareto, tested against each other
    (the learned method joins the groups before --methods chooses among them), in either world."""
    import ueta_sumo.experiments.evaluate as evaluate_module
    from ueta_sumo.cli import main

    save_model(tmp_path / "m", make_policy_net(K, 32), meta())
    asked = []

    def fake_evaluate(experiments, scales, seeds, out, *args, **kwargs):  # type: ignore[no-untyped-def]
        asked.append(experiments)
        out.mkdir(parents=True, exist_ok=True)
        (out / "tables.md").write_text("")

    monkeypatch.setattr(evaluate_module, "evaluate", fake_evaluate)
    for world in ("replay", "sumo"):
        command = ["evaluate", "--experiment", "final", "--scales", "small", "--world", world, "--out",
                   str(tmp_path / world), "--rl-model", str(tmp_path / "m"), "--methods", "pareto,ueta"]  # fmt: skip
        assert main(command) == 0
        (group,) = asked.pop()
        assert set(group.methods) == {"pareto", "ueta"} and ("ueta", "pareto") in group.comparisons


def test_the_seed_evaluated_is_the_best_on_validation_days_and_a_bad_record_is_a_clear_error(tmp_path: Path) -> None:
    from ueta_sumo.rl.seeds import SELECTED, resolve_model, seed_folder, select_seed

    values = {0: -918.0, 1: -812.0, 2: -849.0, 3: -812.0}  # seeds 1 and 3 tie: the lower is kept
    for seed in values:
        save_model(seed_folder(tmp_path, seed), make_policy_net(K, 32), meta())
    record = select_seed(tmp_path, {s: {"kept": {"validation_outcome_return": v}} for s, v in values.items()})
    assert record["selected"] == 1
    assert resolve_model(tmp_path) == seed_folder(tmp_path, 1)
    assert resolve_model(seed_folder(tmp_path, 2)) == seed_folder(tmp_path, 2)  # a model folder is itself
    (tmp_path / SELECTED).write_text('{"model": "seed_7"}')
    with pytest.raises(UetaError, match=r"selected.json: field 'model': expected a seed_<k> folder.*'seed_7'"):
        resolve_model(tmp_path)
    (tmp_path / SELECTED).write_text("{")
    with pytest.raises(UetaError, match=r"selected.json: field 'model'"):
        resolve_model(tmp_path)


def test_a_checkpoint_is_read_only_if_it_is_the_one_the_run_wrote(tmp_path: Path) -> None:
    from ueta_sumo.rl.checkpoints import (
        check_checkpoint,
        checkpoint_state,
        checkpoint_stats,
        record_checkpoint,
        resumable_checkpoint,
    )

    zipped = tmp_path / "checkpoints" / "ppo_256_steps.zip"
    stats, state = checkpoint_stats(zipped), checkpoint_state(zipped)
    zipped.parent.mkdir()
    for path in (zipped, stats, state):
        path.write_bytes(path.name.encode() * 100)
    assert resumable_checkpoint(tmp_path) is None  # its writing was cut before the record: the run starts over
    with pytest.raises(UetaError, match=r"ppo_256_steps\.sha256\.json: missing"):
        check_checkpoint(zipped, stats, state)  # a checkpoint nothing vouches for (an older run, a copied one)
    record_checkpoint(zipped)
    check_checkpoint(zipped, stats, state)
    assert resumable_checkpoint(tmp_path) == zipped
    stats.write_bytes(stats.read_bytes()[:-1] + b"!")  # statistics that are not the ones written
    with pytest.raises(UetaError, match=r"ppo_vecnormalize_256_steps\.npz: not the file this run wrote \(its sha256"):
        check_checkpoint(zipped, stats, state)
    state.unlink()
    with pytest.raises(UetaError, match=r"ppo_resume_256_steps\.npz: not the file this run wrote \(missing\)"):
        check_checkpoint(zipped, state)
    with pytest.raises(UetaError, match=r"checkpoints: no checkpoint there has its resume state"):
        resumable_checkpoint(tmp_path)  # (an older ueta's checkpoints: their statistics are a pickle)
