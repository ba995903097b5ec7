"""ETA on days that differ: anomaly features, the incident regime, and scoring on another folder of days."""

from __future__ import annotations

import dataclasses
import json
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from scipy.sparse.csgraph import shortest_path

from ueta_sumo.config import CONDITION_PRESETS, ConditionsConfig, load_config
from ueta_sumo.eta.dataset import (
    ANOMALY_RATIO,
    DYNAMIC_FEATURES,
    MAX_AGE_SLOTS,
    STATIC_FEATURES,
    Days,
    dynamic_features,
    line_graph_adjacency,
    neighbour_mean,
    snapshots,
)
from ueta_sumo.eta.scoring import incident_zone
from ueta_sumo.roadnet import RoadNetwork
from ueta_sumo.scenario.conditions import DayConditions, Incident
from ueta_sumo.traffic.travel_times import TravelTimes

DATA = Path(__file__).parent / "data"


def _days(network: RoadNetwork, mean: np.ndarray, slot_s: float, conditions: tuple[DayConditions, ...]) -> Days:
    count = np.where(np.isnan(mean), 0.0, 5.0)
    return Days(("d",) * mean.shape[0], count, mean, np.zeros_like(mean), slot_s, (), (), conditions)


def _history(network: RoadNetwork, n_slots: int, slot_s: float) -> TravelTimes:
    ff = network.free_flow_s
    mean = np.repeat((1.2 * ff)[:, None], n_slots, axis=1)
    return TravelTimes(mean, 0.2 * mean, np.full(mean.shape, 5, dtype=np.int64), slot_s, ff)


def test_incident_zone_is_two_hops_around_the_edge_while_it_lasts(grid3: RoadNetwork) -> None:
    n_s, slot = 6, 60.0
    e = 5
    incident = Incident(grid3.edge_ids[e], 60.0, 180.0, "slowdown", 0.1)
    days = _days(grid3, np.full((1, grid3.n_edges, n_s), np.nan), slot, (DayConditions(incidents=(incident,)),))
    zone = incident_zone(days, grid3)
    hops = shortest_path(line_graph_adjacency(grid3), unweighted=True)[e]
    assert zone[0, e, 1] and zone[0, e, 2]  # the incident's own slots, [60, 180)
    assert not zone[0, :, 0].any() and not zone[0, :, 3:].any()  # before and after: nothing
    np.testing.assert_array_equal(zone[0, :, 1], hops <= 2)
    assert (hops > 2).any()  # the grid is large enough for the regime to leave edges out


def test_what_the_platform_is_told_is_a_feature_from_the_moment_it_is_known(grid3: RoadNetwork) -> None:
    """``incident_near`` is 1 on the incident's edge, ½ and ⅓ one and two hops away, from the first slot that
    starts after it began until it is over; ``rain`` is the day's weather."""
    from ueta_sumo.eta.dataset import incident_proximity

    n_s, slot, e = 6, 60.0, 5
    incident = Incident(grid3.edge_ids[e], 70.0, 200.0, "slowdown", 0.1)  # under way at 120 and 180 s
    mean = np.full((1, grid3.n_edges, n_s), np.nan)
    wet = DayConditions(rain=True, incidents=(incident,))
    days = _days(grid3, mean, slot, (wet,))
    near = incident_proximity(days, 0, grid3)
    hops = shortest_path(line_graph_adjacency(grid3), unweighted=True)[e]
    expected = np.where(hops <= 2, 1.0 / (1.0 + hops), 0.0)
    for k in (2, 3):
        np.testing.assert_allclose(near[k], expected)
    assert not near[[0, 1, 4, 5]].any()  # at 60 s it had not begun (a planner at 60 s is not told of it)
    ha = _history(grid3, n_s, slot)
    column = {name: i for i, name in enumerate(DYNAMIC_FEATURES)}
    f = dynamic_features(days, 0, 2, 1, ha, 6, neighbour_mean(grid3), near[2])
    np.testing.assert_allclose(f[:, column["incident_near"]], expected)
    assert (f[:, column["rain"]] == 1.0).all()
    dry = _days(grid3, mean, slot, (DayConditions(),))
    assert (dynamic_features(dry, 0, 2, 1, ha, 6, neighbour_mean(grid3))[:, column["rain"]] == 0.0).all()
    # the snapshots a model is trained and asked on: at decision slot 1 (60 s) nothing is known of the
    # incident, whatever the target slot; from slot 2 on it is, for every target
    snaps = snapshots(days, ha, grid3, horizons=(0, 1, 2), slots=[1, 2])
    at = {key: row for row, key in enumerate(snaps.keys)}
    feature = len(STATIC_FEATURES) + column["incident_near"]
    for h in (0, 1, 2):
        assert not snaps.x[at[(0, 1, h)], :, feature].any()
        np.testing.assert_allclose(snaps.x[at[(0, 2, h)], :, feature], expected)


def test_validation_days_are_chosen_to_show_rain_and_surges(grid3: RoadNetwork) -> None:
    from ueta_sumo.eta.split import VALIDATION_FROM, choose_validation, drawn_conditions

    calm = load_config(DATA / "tiny.toml")
    varied = dataclasses.replace(calm, conditions=ConditionsConfig(preset="varied", **CONDITION_PRESETS["varied"]))
    chosen = choose_validation(varied, grid3, exclude=(VALIDATION_FROM + 1,))
    days = [drawn_conditions(varied, grid3, s) for s in chosen]
    assert sum(d.rain for d in days) >= 2 and sum(bool(d.surges) for d in days) >= 2
    assert VALIDATION_FROM + 1 not in chosen and min(chosen) >= VALIDATION_FROM
    assert all(d.rain or d.surges for d in days[2:])  # beyond the first two, a day is taken for what it adds
    # a scale without rain or surges asks for neither: the first two days
    assert choose_validation(calm, grid3, exclude=()) == (VALIDATION_FROM, VALIDATION_FROM + 1)


def test_anomaly_features_see_how_long_an_edge_has_run_slow_and_its_neighbours(grid3: RoadNetwork) -> None:
    n_s, slot = 8, 60.0
    ha = _history(grid3, n_s, slot)
    mean = np.repeat(ha.mean_s[None], 1, axis=0).copy()
    slow = 3
    mean[0, slow, 2:6] = ha.mean_s[slow, 2:6] * (ANOMALY_RATIO + 1.0)  # slow in slots 2..5
    days = _days(grid3, mean, slot, (DayConditions(),))
    column = {name: i for i, name in enumerate(DYNAMIC_FEATURES)}
    f = dynamic_features(days, 0, 6, 0, ha, 6, neighbour_mean(grid3))
    assert f[slow, column["anomaly_age"]] == pytest.approx(4 / MAX_AGE_SLOTS)
    assert f[slow, column["log_anomaly1"]] == pytest.approx(np.log(ANOMALY_RATIO + 1.0))
    others = np.delete(np.arange(grid3.n_edges), slow)
    assert (f[others, column["anomaly_age"]] == 0).all()
    near = line_graph_adjacency(grid3)[slow].toarray().ravel() > 0
    assert (f[near, column["nbr_log_anomaly1"]] > 0).all()
    assert (f[~near & (np.arange(grid3.n_edges) != slow), column["nbr_log_anomaly1"]] == 0).all()
    # the day's level: rain slows every edge, and the median over edges shows it
    rainy = _days(grid3, ha.mean_s[None] * 1.3, slot, (DayConditions(rain=True),))
    level = dynamic_features(rainy, 0, 4, 0, ha, 6, neighbour_mean(grid3))[:, column["day_level"]]
    np.testing.assert_allclose(level, np.log(1.3))


@pytest.mark.sumo
@pytest.mark.slow
def test_eval_eta_scores_days_made_with_another_scale_file(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    pytest.importorskip("torch", reason="the learn extra is not installed")
    from ueta_sumo.cli import main
    from ueta_sumo.eta.pipeline import train_eta
    from ueta_sumo.pipeline import make_days
    from ueta_sumo.sumo.network import default_network_path

    train_eta(str(DATA / "tiny.toml"), tmp_path / "model", tmp_path / "days", quick=True, jobs=1)
    calm = load_config(DATA / "tiny.toml")
    fields = {**CONDITION_PRESETS["varied"], "incidents_per_hour": 40.0, "rain_probability": 1.0}
    stormy = dataclasses.replace(calm, conditions=ConditionsConfig(preset="varied", **fields))
    make_days(stormy, default_network_path("tiny"), [5, 6], tmp_path / "stormy", jobs=1, show_progress=False)
    assert main(["eval-eta", "--model", str(tmp_path / "model"), "--days", str(tmp_path / "stormy")]) == 0
    report = tmp_path / "model" / "eval_stormy"
    metrics = pd.read_csv(report / "eta_metrics.csv")
    assert {"incident", "rain"} <= set(metrics.regime)  # the unseen conditions are scored as regimes
    assert "dry" not in set(metrics.regime)  # every stormy day rains
    assert set(metrics.model) >= {"free_flow", "historical_average", "gnn_ensemble"}
    assert "day_005, day_006" in (report / "eta_report.md").read_text()
    assert "gnn_ensemble (by regime)" in set(metrics.model)  # intervals calibrated per regime, beside the pooled
    assert "## Intervals by regime" in (report / "eta_report.md").read_text()
    assert "Factors as stored with the model" in (report / "eta_report.md").read_text()
    # the factors travel with the model; a damaged entry is named, in one line
    meta_path = tmp_path / "model" / "ensemble.json"
    kept = meta_path.read_text()
    meta = json.loads(kept)
    assert set(meta["regime_calibration"]) == {"edge", "trip", "rho", "days"}
    meta["regime_calibration"]["edge"]["factor"] = [[1.0]]
    meta_path.write_text(json.dumps(meta))
    capsys.readouterr()
    assert main(["eval-eta", "--model", str(tmp_path / "model"), "--days", str(tmp_path / "stormy")]) == 2
    err = capsys.readouterr().err
    assert "ensemble.json: field 'regime_calibration.edge': expected 7 × 8 factors" in err
    assert len([line for line in err.splitlines() if line.startswith("ueta: error")]) == 1
    meta_path.write_text(kept)
    # calibrating on a day the model is tested on is refused, in one line
    assert main(["eval-eta", "--model", str(tmp_path / "model"), "--calibration-seeds", "0"]) == 2
    assert "--calibration-seeds" in capsys.readouterr().err
    # a folder that holds no days, or days of another length, is a one-line error
    assert main(["eval-eta", "--model", str(tmp_path / "model"), "--days", str(tmp_path)]) == 2
    assert "expected a folder of days" in capsys.readouterr().err
    longer = dataclasses.replace(calm, horizon_s=420.0)
    make_days(longer, default_network_path("tiny"), [7], tmp_path / "longer", jobs=1, show_progress=False)
    assert main(["eval-eta", "--model", str(tmp_path / "model"), "--days", str(tmp_path / "longer")]) == 2
    assert "expected days of 5 slots of 60 s" in capsys.readouterr().err


def test_training_days_may_not_be_test_or_validation_days(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    pytest.importorskip("torch", reason="the learn extra is not installed")
    from ueta_sumo.cli import main

    argv = ["train-eta", "--scale", str(DATA / "tiny.toml"), "--out", str(tmp_path / "m"), "--days", str(tmp_path)]
    assert main([*argv, "--train-seeds", "1000-1009,5"]) == 2
    err = capsys.readouterr().err
    assert "--train-seeds" in err and "test days" in err and "[5]" in err
    assert not (tmp_path / "tiny").exists()  # refused before any day was made


def test_what_is_known_of_a_slot_is_cut_at_its_end() -> None:
    """A traversal still on its edge when its slot ends counts with the time spent so far: no exit time
    from after the decision leaks into the features."""
    from ueta_sumo.eta.dataset import censored_means

    trav = pd.DataFrame({"vehicle_id": ["a", "b", "c"], "edge_id": ["e0", "e0", "e1"],
                         "t_enter_s": [10.0, 50.0, 70.0], "t_exit_s": [30.0, 90.0, 400.0]})  # fmt: skip
    known = censored_means(trav, {"e0": 0, "e1": 1}, 60.0, (2, 3))
    assert known[0, 0] == pytest.approx((20.0 + 10.0) / 2)  # b left at 90, after its slot ended at 60
    assert known[1, 1] == pytest.approx(120.0 - 70.0)
    assert np.isnan(known[0, 1]) and np.isnan(known[1, 0])
    later = trav.assign(t_exit_s=[30.0, 500.0, 900.0])  # whatever happens after the slots end
    np.testing.assert_array_equal(censored_means(later, {"e0": 0, "e1": 1}, 60.0, (2, 3)), known)
