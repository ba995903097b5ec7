"""The evaluation pipeline on the tiny world: resumable episodes, the report and its paired tests."""

from __future__ import annotations

import json
import math
from dataclasses import replace
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from scipy import stats

from ueta_sumo.dispatch.outcome import OutcomeConfig
from ueta_sumo.env.dispatch_env import EnvConfig
from ueta_sumo.errors import ConfigError, SimulationError, UetaError
from ueta_sumo.experiments.evaluate import check_fingerprint, episode_keys, run_fingerprint
from ueta_sumo.experiments.report import TESTED, paired_test, paired_tests, write_report
from ueta_sumo.experiments.runner import (
    check_outcome,
    play_episode,
    read_episodes,
    run_episode,
    run_episodes,
    setting_world,
)
from ueta_sumo.experiments.spec import (
    EXPERIMENTS,
    FINAL,
    TIGHT,
    Experiment,
    only_methods,
    only_settings,
    parse_scales,
    select,
    with_ueta,
)
from ueta_sumo.sim.kpis import episode_kpis
from ueta_sumo.sim.simulator import OrderStatus
from ueta_sumo.sim.world import World


def test_episodes_are_shared_between_experiments() -> None:
    keys = episode_keys(EXPERIMENTS, ["small"], [0, 1])
    names = {(k.setting.name, k.method, k.seed) for k in keys}
    assert len(names) == len(keys)
    # final: 5 methods x (normal, tight fleet); runtime: 3; noise: 3 noisy settings x 3 (noise-free: final's);
    # routing: only ortools x (normal, tight) is new (pareto and reopt are final's); admission: pareto-admit x 2
    assert len(keys) == 2 * (2 * 5 + 3 + 3 * 3 + 2 + 2)


def test_selection_errors() -> None:
    with pytest.raises(ConfigError, match="field 'experiment'"):
        select("final,bogus")
    with pytest.raises(ConfigError, match="field 'scales'"):
        parse_scales("small,tiny")


def test_a_run_of_some_settings_is_the_same_episodes_as_those_of_the_whole_run() -> None:
    groups = select("final,noise,runtime")
    normal = only_settings(groups, "final")
    assert [(e.name, [s.name for s in e.settings]) for e in normal] == [("final", ["final"]), ("noise", ["final"])]
    keys = set(episode_keys(groups, ["small"], [0, 1]))
    part = set(episode_keys(normal, ["small"], [0, 1]))
    rest = set(episode_keys(only_settings(groups, "tight,noise_low,noise_mid,noise_high,runtime"), ["small"], [0, 1]))
    assert part and rest and not part & rest and part | rest == keys  # the two runs resume into one folder
    with pytest.raises(ConfigError, match=r"field 'setting': expected some of final, tight, .*, got 'tihgt'"):
        only_settings(groups, "final,tihgt")
    with pytest.raises(ConfigError, match=r"field 'setting'.* got 'tight'"):
        only_settings(select("runtime"), "tight")  # a setting of a group not chosen


def test_a_run_of_some_methods_is_the_same_episodes_as_those_of_the_whole_run() -> None:
    groups = select("final")
    some = only_methods(groups, "pareto,ablation")
    assert [e.methods for e in some] == [("pareto", "ablation")]
    assert all(set(c) <= {"pareto", "ablation"} for e in some for c in e.comparisons) and some[0].comparisons
    keys = set(episode_keys(groups, ["small"], [0, 1]))
    part = set(episode_keys(some, ["small"], [0, 1]))
    rest = set(episode_keys(only_methods(groups, "greedy,random"), ["small"], [0, 1]))
    assert part and rest and not part & rest and part | rest <= keys
    with pytest.raises(ConfigError, match=r"field 'method'.* got 'parteo'"):
        only_methods(groups, "pareto,parteo")


def test_paired_test_matches_scipy() -> None:
    rng = np.random.default_rng(0)
    d = rng.normal(1.0, 1.0, 8)
    out = paired_test(d)
    assert out["ttest_p"] == pytest.approx(stats.ttest_1samp(d, 0.0).pvalue)
    assert out["wilcoxon_p"] == pytest.approx(stats.wilcoxon(d).pvalue)
    assert out["effect_size_dz"] == pytest.approx(d.mean() / d.std(ddof=1))


def test_a_metric_a_method_does_not_have_is_no_test_and_does_not_widen_the_holm_family() -> None:
    # SUMO's own dispatchers have no Alg. 1 reward: their reward "tests" used to enter the family as p = 1
    rng = np.random.default_rng(1)
    rows = []
    for seed in range(8):
        for method, shift in (("greedy", 0.0), ("pareto", 2.0), ("sumo-greedy", 1.0)):
            row = {"experiment": "final", "setting": "final", "scale": "small", "method": method, "seed": seed}
            row.update({m: float(rng.normal(shift, 1.0)) for m in TESTED})
            if method.startswith("sumo-"):
                row["reward"] = float("nan")
            rows.append(row)
    exp = Experiment("final", (FINAL,), ("greedy", "pareto", "sumo-greedy"),
                     (("pareto", "greedy"), ("sumo-greedy", "pareto")))  # fmt: skip
    tests = paired_tests(pd.DataFrame(rows), [exp])
    reward = tests[tests.metric == "reward"]
    assert list(reward.method) == ["pareto"]  # the SUMO dispatcher's row is left out, not given p = 1
    assert reward.wilcoxon_p_holm.iloc[0] == pytest.approx(reward.wilcoxon_p.iloc[0])  # a family of one
    outcome = tests[tests.metric == "outcome_return"]
    assert len(outcome) == 2 and (outcome.wilcoxon_p_holm >= outcome.wilcoxon_p).all()
    assert math.isnan(paired_test(np.array([]))["wilcoxon_p"])


@pytest.mark.sumo
def test_run_is_resumable_and_the_report_is_complete(tmp_path: Path, simulated_day: Path, training_day: Path) -> None:
    experiments = select("final,noise")
    keys = [k for k in episode_keys(experiments, ["tiny"], [0, 1]) if k.method in ("greedy", "pareto")]
    days = {("tiny", 0): simulated_day, ("tiny", 1): simulated_day}
    out = tmp_path / "episodes"
    run_episodes(keys, days, {"tiny": [training_day]}, EnvConfig(), out, jobs=1, show_progress=False)
    files = sorted(out.glob("*.json"))
    assert len(files) == len(keys)
    stamps = {f.name: f.stat().st_mtime_ns for f in files}
    files[0].unlink()
    run_episodes(keys, days, {"tiny": [training_day]}, EnvConfig(), out, jobs=1, show_progress=False)
    again = {f.name: f.stat().st_mtime_ns for f in out.glob("*.json")}
    assert set(again) == set(stamps)
    assert [n for n in again if again[n] != stamps[n]] == [files[0].name]  # only the missing one was redone

    summary = write_report(tmp_path, read_episodes(out, keys), experiments)
    episodes = pd.read_csv(tmp_path / "episodes.csv")
    for column in ("experiment", "setting", "scale", "method", "seed", "outcome_return", "reward", "delivered",
                   "on_time_rate", "mean_click_to_door_s", "p95_lateness_s", "rejected", "promise_kept_rate",
                   "eta_mae_s", "eta_rmse_s", "eta_nll", "eta_picp90", "eta_mae_s_lead_0_10",
                   "decision_ms_p50", "decision_ms_p99", "env_step_ms_p50"):  # fmt: skip
        assert column in episodes.columns, column
    assert (summary.n == 2).all()
    assert {"reward_mean", "reward_std", "n"} <= set(summary.columns)
    tests = pd.read_csv(tmp_path / "stats.csv")
    assert {"wilcoxon_p", "ttest_p", "wilcoxon_p_holm", "ttest_p_holm", "effect_size_dz", "mean_diff"} <= set(
        tests.columns
    )
    valid = tests.dropna(subset=["ttest_p"])
    assert (valid.ttest_p_holm >= valid.ttest_p - 1e-15).all()  # correction never lowers a p value
    assert "noise_effect" in set(tests.experiment)
    tables = (tmp_path / "tables.md").read_text()
    assert "Table I" in tables and "Table III" in tables and "±" in tables
    assert "Outcome return" in tables and "primary yardstick" in tables
    assert "cannot reach p < 0.05" in tables  # two seeds
    assert (tmp_path / "plots" / "final.png").exists()


@pytest.mark.sumo
@pytest.mark.parametrize("method", ["greedy", "pareto", "random", "ablation"])
def test_every_method_is_scored_with_both_yardsticks(tiny_world: World, method: str) -> None:
    """The outcome return reported is the yardstick's formula applied to what happened, order by order."""
    env, row = play_episode(tiny_world, EnvConfig(), method, seed=0)
    assert env is not None and env.sim is not None and row["delivered"] > 0
    w, by_hand = OutcomeConfig(), 0.0
    for order, record in zip(tiny_world.orders, env.sim.records, strict=True):
        if record.status == OrderStatus.DELIVERED:
            late_min = (record.t_delivered_s - order.deadline_s) / 60.0
            by_hand += w.delivery - w.click_to_door_per_min * (record.t_delivered_s - order.t_placed_s) / 60.0
            by_hand -= (w.late_order + w.lateness_per_min * late_min) if late_min > 0 else 0.0
        elif record.status == OrderStatus.REJECTED:
            by_hand -= w.rejection
        else:  # still open when the episode ended
            by_hand -= w.undelivered
    assert row["outcome_return"] == pytest.approx(by_hand, abs=1e-9)
    # on time: delivered by the deadline, over every order placed (rejected and undelivered ones are not)
    on_time = sum(r.status == OrderStatus.DELIVERED and r.t_delivered_s <= o.deadline_s
                  for o, r in zip(tiny_world.orders, env.sim.records, strict=True))  # fmt: skip
    assert row["on_time_rate"] == on_time / len(tiny_world.orders)
    late = [r.t_delivered_s - o.deadline_s for o, r in zip(tiny_world.orders, env.sim.records, strict=True)
            if r.status == OrderStatus.DELIVERED]  # fmt: skip
    assert row["mean_lateness_s"] == pytest.approx(np.mean(np.maximum(0.0, late)))
    # the same records against deadlines that every other delivery misses by 30 s: on time drops exactly so
    delivered = [k for k, r in enumerate(env.sim.records) if r.status == OrderStatus.DELIVERED]
    missed = set(delivered[::2])
    env.sim.world = replace(tiny_world, orders=tuple(
        replace(o, deadline_s=env.sim.records[k].t_delivered_s - 30.0) if k in missed else o
        for k, o in enumerate(tiny_world.orders)))  # fmt: skip
    kept = sum(
        env.sim.records[k].t_delivered_s <= tiny_world.orders[k].deadline_s for k in delivered if k not in missed
    )
    assert episode_kpis(env.sim)["on_time_rate"] == pytest.approx(kept / len(tiny_world.orders))
    assert row["decision_ms_p50"] > 0 and row["env_step_ms_p50"] >= 0
    assert row["decisions"] == row["steps"]


def test_step_credits_that_disagree_with_the_records_are_an_error() -> None:
    check_outcome(3.0, 3.0 + 1e-9, "day_000")
    with pytest.raises(SimulationError, match="day_000: the outcome return paid as step rewards"):
        check_outcome(3.0, 2.5, "day_000")


@pytest.mark.sumo
def test_episodes_made_on_other_inputs_are_made_again(
    tmp_path: Path, fresh_scenario: Path, training_day: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    from ueta_sumo.sumo.run import simulate_scenario

    simulate_scenario(fresh_scenario)
    keys = [k for k in episode_keys(select("final"), ["tiny"], [0]) if k.method in ("greedy", "pareto")]
    days, planning, out = {("tiny", 0): fresh_scenario}, {"tiny": [training_day]}, tmp_path / "episodes"
    run_episodes(keys, days, planning, EnvConfig(), out, jobs=1, show_progress=False)
    before = {k.file_name: json.loads((out / k.file_name).read_text()) for k in keys}
    run_episodes(keys, days, planning, EnvConfig(), out, jobs=1, show_progress=False)  # nothing changed: kept
    assert {k.file_name: json.loads((out / k.file_name).read_text()) for k in keys} == before
    assert "made again" not in capsys.readouterr().out
    # every order due a minute after it is ready: the day's results cannot stay what they were
    orders = pd.read_csv(fresh_scenario / "orders.csv")
    orders["deadline_s"] = orders.t_ready_s + 60.0
    orders.to_csv(fresh_scenario / "orders.csv", index=False)
    run_episodes(keys, days, planning, EnvConfig(), out, jobs=1, show_progress=False)
    assert f"{len(keys)} episode(s) made on other inputs than now are made again" in capsys.readouterr().out
    after = {k.file_name: json.loads((out / k.file_name).read_text()) for k in keys}
    assert all(after[n]["on_time_rate"] < before[n]["on_time_rate"] for n in after)
    assert all(after[n]["inputs"]["day/orders.csv"] != before[n]["inputs"]["day/orders.csv"] for n in after)


def test_resuming_refuses_episodes_made_with_another_planner(tmp_path: Path) -> None:
    folder = tmp_path / "episodes"
    made = run_fingerprint(EnvConfig(), [1000, 1001, 1002], None, tmp_path)
    check_fingerprint(folder, made)
    (folder / "final__small__greedy__0.json").write_text("{}")
    check_fingerprint(folder, made)  # the same run resumes
    with pytest.raises(UetaError, match="field 'training_seeds'"):
        check_fingerprint(folder, run_fingerprint(EnvConfig(), [1000], None, tmp_path))
    with pytest.raises(UetaError, match=r"field 'env_config\.noise': .* made with 'none', this run has 'high'"):
        check_fingerprint(folder, run_fingerprint(EnvConfig(noise="high"), [1000, 1001, 1002], None, tmp_path))
    # a setting added to the code later, left off (None), resumes; switched on, it does not
    older = json.loads((folder / "fingerprint.json").read_text())
    del older["env_config"]["reopt"]
    (folder / "fingerprint.json").write_text(json.dumps(older))
    check_fingerprint(folder, made)
    older["env_config"]["debug"] = True
    (folder / "fingerprint.json").write_text(json.dumps(older))
    with pytest.raises(UetaError, match=r"field 'env_config\.debug'"):
        check_fingerprint(folder, made)
    (folder / "fingerprint.json").unlink()
    with pytest.raises(UetaError, match="without a fingerprint"):
        check_fingerprint(folder, made)


def test_results_moved_to_another_checkout_resume_there_but_not_with_another_model(tmp_path: Path) -> None:
    """Where the days and the ETA model lie is no input: the same days (checked against the config and
    seed when made) and the same model bytes (its hash) give the same episodes."""
    models = []
    for name, weights in (("here", b"weights"), ("there", b"weights"), ("other", b"other weights")):
        (tmp_path / name).mkdir()
        (tmp_path / name / "ensemble.pt").write_bytes(weights)
        models.append(tmp_path / name)
    folder = tmp_path / "episodes"
    check_fingerprint(folder, run_fingerprint(EnvConfig(), [1000], models[0], tmp_path / "a" / "days"))
    (folder / "final__small__greedy__0.json").write_text("{}")
    check_fingerprint(folder, run_fingerprint(EnvConfig(), [1000], models[1], tmp_path / "b" / "days"))
    with pytest.raises(UetaError, match="field 'eta_model_sha256'"):
        check_fingerprint(folder, run_fingerprint(EnvConfig(), [1000], models[2], tmp_path / "b" / "days"))
    with pytest.raises(UetaError, match="field 'eta_model_sha256'"):  # the historical average instead
        check_fingerprint(folder, run_fingerprint(EnvConfig(), [1000], None, tmp_path / "b" / "days"))


@pytest.mark.sumo
def test_the_tight_fleet_keeps_two_thirds_of_the_riders(tiny_world: World) -> None:
    tight = setting_world(tiny_world, TIGHT)
    assert tight.riders == tiny_world.riders[:2]  # ceil(2/3 × 3)
    assert setting_world(tiny_world, FINAL) is tiny_world
    row = run_episode(tight, EnvConfig(), "greedy", seed=0)
    assert row["delivered"] > 0


def test_ueta_joins_every_group_and_is_tested_against_pareto_and_pareto_admit_where_it_runs() -> None:
    groups = with_ueta(EXPERIMENTS)
    assert all("ueta" in g.methods and ("ueta", "pareto") in g.comparisons for g in groups)
    final = next(g for g in groups if g.name == "final")
    assert ("ueta", "greedy") in final.comparisons
    random = next(g for g in groups if g.name == "random")
    assert "pareto" in random.methods  # the baseline it is tested against must run too
    admission = next(g for g in groups if g.name == "admission")
    assert ("ueta", "pareto-admit") in admission.comparisons
    assert ("ueta", "pareto-admit") not in final.comparisons  # not where pareto-admit does not run
    assert with_ueta(groups) == groups  # idempotent


@pytest.mark.sumo
def test_calibrate_measures_each_day_and_says_which_bands_hold(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    from ueta_sumo.cli import main
    from ueta_sumo.config import load_config
    from ueta_sumo.experiments.calibrate import BANDS
    from ueta_sumo.scenario.tables import read_orders

    from .conftest import TINY_TOML

    config = load_config(TINY_TOML)
    out, days = tmp_path / "cal", tmp_path / "days"
    assert main(["calibrate", "--scale", str(TINY_TOML), "--seeds", "4000-4002", "--days", str(days),
                 "--out", str(out), "--jobs", "1"]) == 0  # fmt: skip
    table = pd.read_csv(out / "calibration.csv")
    assert table.seed.tolist() == [4000, 4001, 4002]
    for row in table.itertuples():
        orders = read_orders(days / "tiny" / f"day_{row.seed}" / "orders.csv")
        assert row.orders == len(orders)
        assert row.median_prep_s == pytest.approx((orders.t_ready_s - orders.t_placed_s).median())
        riders = pd.read_csv(days / "tiny" / f"day_{row.seed}" / "riders.csv")
        hours = float((riders.shift_end_s - riders.shift_start_s).sum()) / 3600
        assert row.riders == len(riders) and row.orders_per_rider_hour == pytest.approx(len(orders) / hours)
        assert 0 <= row.pareto_rejected_share <= 1 and 0 <= row.pareto_on_time <= 1
        assert row.service_s == config.orders.service_s  # the day's own, not a constant of the simulator
        assert row.fleet_forecast == 1.0  # tiny's fleet is fixed
    # the tiny grid is no delivery world: its trips are a few hundred metres, so that band is out
    md = (out / "calibration.md").read_text()
    assert md.count("\n| ") == len(BANDS) + 1  # the header and a row per band
    assert "`median_pickup_dropoff_m` | " in md and "| ≥ 1500 | **out** |" in md
    assert main(["calibrate", "--scale", str(TINY_TOML), "--seeds", "0-2", "--days", str(days),
                 "--out", str(out)]) == 2  # fmt: skip
    assert "expected calibration days" in capsys.readouterr().err
