"""The GNN ETA model: shapes, learning, determinism, checkpoints, and beating free flow on the 3x3 grid."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from scipy import integrate, stats

torch = pytest.importorskip("torch", reason="the learn extra (torch, torch-geometric) is not installed")

from tests.hand_graphs import square  # noqa: E402
from ueta_sumo.config import ScaleConfig  # noqa: E402
from ueta_sumo.days import make_scenario  # noqa: E402
from ueta_sumo.errors import ScenarioError  # noqa: E402
from ueta_sumo.eta.dataset import DYNAMIC_FEATURES, STATIC_FEATURES, Snapshots, historical, load_days, snapshots  # noqa: E402
from ueta_sumo.eta.ensemble import Ensemble, EnsembleConfig, train_member  # noqa: E402
from ueta_sumo.eta.metrics import gaussian_metrics  # noqa: E402
from ueta_sumo.eta.model import SIGMA_FLOOR_S, EdgeGNN, batched_edge_index, cell_beta_nll, line_graph  # noqa: E402
from ueta_sumo.eta.scoring import edge_rows, predict_days, trip_sigma  # noqa: E402
from ueta_sumo.roadnet import RoadNetwork  # noqa: E402
from ueta_sumo.sumo.run import simulate_scenario  # noqa: E402

N_FEATURES = len(STATIC_FEATURES) + len(DYNAMIC_FEATURES)


def test_line_graph_of_the_square() -> None:
    net = square()
    idx = net.edge_index()
    links = {(net.edge_ids[a], net.edge_ids[b]) for a, b in line_graph(net).t().tolist()}
    assert ("s01", "s12") in links and ("s12", "s01") in links  # s01 feeds s12; messages go both ways
    assert ("s01", "s23") not in links  # not adjacent
    assert ("d02", "s23") in links
    assert len(idx) == 10


def test_shapes_and_the_starting_point() -> None:
    net = square()
    ei = line_graph(net)
    model = EdgeGNN(N_FEATURES, hidden=16)
    b, e = 3, net.n_edges
    x = torch.randn(b * e, N_FEATURES)
    ha = torch.full((b * e,), 12.0)
    mu, sigma = model(x, batched_edge_index(ei, b, e), ha)
    assert mu.shape == sigma.shape == (b * e,)
    assert (sigma >= SIGMA_FLOOR_S).all()
    torch.testing.assert_close(mu, ha)  # the head starts at zero: μ is the historical average


def test_overfits_one_batch() -> None:
    """Half of the edges run 30% slower than history, told by one feature: the model must learn it."""
    net = square()
    ei = batched_edge_index(line_graph(net), 4, net.n_edges)
    torch.manual_seed(0)
    x = torch.randn(4 * net.n_edges, N_FEATURES)
    slow = (torch.arange(4 * net.n_edges) % 2 == 0).float()
    x[:, 0] = slow
    ha = torch.full((4 * net.n_edges,), 20.0)
    target = ha * (1 + 0.3 * slow)
    count, var = torch.full_like(ha, 5.0), torch.full_like(ha, 1.0)
    model = EdgeGNN(N_FEATURES, hidden=32)
    opt = torch.optim.Adam(model.parameters(), lr=1e-2)
    for _ in range(300):
        opt.zero_grad()
        mu, sigma = model(x, ei, ha)
        loss = cell_beta_nll(mu, sigma, count, target, var, beta=0.5)
        loss.backward()
        opt.step()
    mu, _ = model(x, ei, ha)
    assert torch.allclose(mu, target, rtol=0.05)


@pytest.fixture(scope="module")
def tiny_days(tmp_path_factory: pytest.TempPathFactory, tiny_config: ScaleConfig, grid3_path: Path) -> list[Path]:
    """Five simulated 5-minute days on the 3x3 grid: three to train, one to validate, one to test."""
    root = tmp_path_factory.mktemp("eta_days")
    folders = []
    for seed in range(5):
        folder = make_scenario(tiny_config, grid3_path, 100 + seed, root / f"day_{seed}")
        simulate_scenario(folder)
        folders.append(folder)
    return folders


def _data(tiny_days: list[Path], grid3: RoadNetwork) -> tuple[Snapshots, Snapshots, object, object]:
    train, val = load_days(tiny_days[:3], grid3), load_days(tiny_days[3:4], grid3)
    ha = historical(train, grid3)
    return snapshots(train, ha, grid3, (0, 1)), snapshots(val, ha, grid3, (0, 1)), train, ha


@pytest.mark.sumo
def test_training_is_deterministic_under_a_seed(tiny_days: list[Path], grid3: RoadNetwork) -> None:
    train, val, _, _ = _data(tiny_days, grid3)
    config = EnsembleConfig(members=1, hidden=16, epochs=3, batch=4)
    a, _ = train_member(train, val, line_graph(grid3), config, seed=4)
    b, _ = train_member(train, val, line_graph(grid3), config, seed=4)
    for (name, pa), (_, pb) in zip(a.state_dict().items(), b.state_dict().items(), strict=True):
        assert torch.equal(pa, pb), name


@pytest.mark.sumo
def test_small_end_to_end_beats_free_flow_and_round_trips(
    tiny_days: list[Path], grid3: RoadNetwork, tiny_config: ScaleConfig, tmp_path: Path
) -> None:
    train_snaps, val_snaps, _, ha = _data(tiny_days, grid3)
    config = EnsembleConfig(members=2, hidden=16, epochs=15, batch=4, horizons=(0, 1))
    members = [train_member(train_snaps, val_snaps, line_graph(grid3), config, seed=s)[0] for s in range(2)]
    ensemble = Ensemble(members, line_graph(grid3), config)
    assert ensemble.calibrate(val_snaps) > 0
    test = load_days(tiny_days[4:], grid3)
    preds = predict_days(test, ha, grid3, ensemble, ff_cv=0.3)  # type: ignore[arg-type]
    rows = pd.DataFrame(edge_rows(test, preds, grid3, tiny_config))
    at = rows[(rows.regime == "all") & (rows.horizon_min == 1.0)].set_index("model")
    assert at.loc["gnn_ensemble", "mae_s"] < at.loc["free_flow", "mae_s"]

    ensemble.save(tmp_path / "model", {"note": "test"})
    again = Ensemble.load(tmp_path / "model", line_graph(grid3), N_FEATURES)
    np.testing.assert_allclose(again.predict(val_snaps)[0], ensemble.predict(val_snaps)[0])
    with pytest.raises(ScenarioError, match="expected a model for this network"):
        Ensemble.load(tmp_path / "model", line_graph(square()), N_FEATURES)
    checkpoint = tmp_path / "model" / "ensemble.pt"
    flipped = bytearray(checkpoint.read_bytes())
    flipped[len(flipped) // 2] ^= 0x01
    checkpoint.write_bytes(bytes(flipped))
    with pytest.raises(ScenarioError, match=r"ensemble\.pt: not the file that was written"):
        Ensemble.load(tmp_path / "model", line_graph(grid3), N_FEATURES)
    described = json.loads((tmp_path / "model" / "ensemble.json").read_text())
    described.pop("weights_sha256")  # written before the checksum: the file itself is read
    (tmp_path / "model" / "ensemble.json").write_text(json.dumps(described))
    checkpoint.write_bytes(b"not a checkpoint")
    with pytest.raises(ScenarioError, match="not a weights file written by `ueta train-eta`"):
        Ensemble.load(tmp_path / "model", line_graph(grid3), N_FEATURES)
    with pytest.raises(ScenarioError, match="checkpoint not found"):
        Ensemble.load(tmp_path / "nowhere", line_graph(grid3), N_FEATURES)


def test_gaussian_metrics_by_hand() -> None:
    y, mu, sigma = np.array([10.0, 14.0]), np.array([12.0, 12.0]), np.array([2.0, 2.0])
    m = gaussian_metrics(y, mu, sigma)
    assert m["mae_s"] == pytest.approx(2.0) and m["rmse_s"] == pytest.approx(2.0)
    assert m["picp50"] == 0.0 and m["picp90"] == 1.0  # |z| = 1: outside ±0.674, inside ±1.645
    crps = integrate.quad(lambda x: (stats.norm.cdf(x, 12, 2) - (x >= 10)) ** 2, -40, 60, points=[10])[0]
    assert m["crps"] == pytest.approx(crps, rel=1e-4)
    assert m["width90_s"] == pytest.approx(2 * 1.6448536 * 2.0, rel=1e-6)


def test_trip_sigma_between_independent_and_fully_correlated() -> None:
    g = pd.DataFrame({"s1": [3.0 + 4.0], "s2": [9.0 + 16.0]})
    assert trip_sigma(g, 0.0).iloc[0] == pytest.approx(5.0)
    assert trip_sigma(g, 1.0).iloc[0] == pytest.approx(7.0)


@pytest.mark.sumo
def test_learned_planner_drives_the_dispatcher(tiny_days: list[Path], grid3: RoadNetwork, training_day: Path) -> None:
    """Tables re-predicted per slot, clipped to [0.5, 1.5] x history (Algorithm 1 l.17), and an episode on them."""
    from dataclasses import replace

    from ueta_sumo.env.dispatch_env import DispatchEnv, EnvConfig
    from ueta_sumo.eta.provider import GnnPlanner
    from ueta_sumo.policies.heuristics import Greedy
    from ueta_sumo.sim.world import load_world

    train_snaps, val_snaps, _, ha = _data(tiny_days, grid3)
    config = EnsembleConfig(members=1, hidden=16, epochs=2, batch=4, horizons=(0, 1))
    ensemble = Ensemble(
        [train_member(train_snaps, val_snaps, line_graph(grid3), config, seed=0)[0]], line_graph(grid3), config
    )
    planner = GnnPlanner(ensemble, ha, load_days(tiny_days[4:], grid3), grid3)  # type: ignore[arg-type]
    assert planner.paths_at(130.0) is planner.paths_at(170.0)  # one build per slot
    assert planner.paths_at(130.0) is not planner.paths_at(190.0)

    world = replace(load_world(tiny_days[4], [training_day]), planner=planner)
    env = DispatchEnv(world, EnvConfig(debug=True))
    env.reset(seed=0)
    done, policy = False, Greedy()
    while not done:
        _, _, done, _, _ = env.step(policy.act(env.decision()))
    assert env.sim is not None and env.sim.delivered > 0


class _Scaled:
    """A real ensemble whose μ is multiplied by ``factor``: drives predictions to the clip on both sides."""

    def __init__(self, ensemble: Ensemble, factor: float) -> None:
        self.ensemble, self.factor, self.config = ensemble, factor, ensemble.config

    def predict_raw(self, snaps: Snapshots) -> tuple[np.ndarray, np.ndarray]:
        mu, sigma = self.ensemble.predict_raw(snaps)
        return self.factor * mu, sigma


def _small_ensemble(tiny_days: list[Path], grid3: RoadNetwork) -> tuple[Ensemble, object]:
    train_snaps, val_snaps, _, ha = _data(tiny_days, grid3)
    config = EnsembleConfig(members=1, hidden=16, epochs=2, batch=4, horizons=(0, 1))
    member = train_member(train_snaps, val_snaps, line_graph(grid3), config, seed=0)[0]
    return Ensemble([member], line_graph(grid3), config), ha


@pytest.mark.sumo
@pytest.mark.parametrize("factor", [0.01, 100.0])
def test_learned_tables_are_clipped_to_the_history_or_what_was_seen_today(
    tiny_days: list[Path], grid3: RoadNetwork, factor: float
) -> None:
    """Algorithm 1 l.17 per edge: μ within [0.5 × history, 1.5 × max(history, the last slot seen today)]."""
    from ueta_sumo.eta.provider import GnnPlanner

    ensemble, ha = _small_ensemble(tiny_days, grid3)
    day = load_days(tiny_days[4:], grid3)
    k = 2
    tables = GnnPlanner(_Scaled(ensemble, factor), ha, day, grid3).tables_at(k)  # type: ignore[arg-type]
    history = ha.mean_s[:, k : k + 2]  # type: ignore[attr-defined]
    seen = day.observed[0, :, k - 1][:, None]
    if factor < 1:  # every prediction far below: the lower clip, the history's half
        np.testing.assert_allclose(tables.mean_s[:, k : k + 2], 0.5 * history, rtol=1e-9)
    else:  # far above: the upper clip, lifted where today ran slower than the history (an incident)
        incident = seen[:, 0] > history[:, 0]
        assert incident.any(), "no edge ran above its history in the last slot: the incident branch is untested"
        np.testing.assert_allclose(tables.mean_s[:, k], 1.5 * np.fmax(history[:, 0], seen[:, 0]), rtol=1e-9)
        assert np.all(tables.mean_s[incident, k] > 1.5 * history[incident, 0])


def _future_scrambled(days: object, t_s: float, network: RoadNetwork) -> object:
    """``days`` (one day) with everything not known at ``t_s`` changed: traversals that end after it,
    every cell of a slot that has a traversal still running at ``t_s`` (its mean, count, variance), and an
    incident that begins just after it."""
    from dataclasses import replace

    from ueta_sumo.eta.dataset import censored_means
    from ueta_sumo.scenario.conditions import DayConditions, Incident

    slot_s = days.slot_s  # type: ignore[attr-defined]
    k = int(t_s // slot_s)
    trav = days.traversals[0].copy()  # type: ignore[attr-defined]
    later = trav.t_exit_s > t_s
    assert later.any()
    trav.loc[later, "t_exit_s"] += 500.0
    mean, var, count = days.mean.copy(), days.var.copy(), days.count.copy()  # type: ignore[attr-defined]
    mean[:, :, k - 1 :] = 999.0
    var[:, :, k - 1 :] = 50.0
    count[:, :, k - 1 :] = 7.0
    edges = days.edges[0].copy()  # type: ignore[attr-defined]
    edges.loc[edges.t_begin_s >= (k - 1) * slot_s, "mean_tt_s"] = 999.0
    known = censored_means(trav, network.edge_index(), slot_s, mean.shape[1:])[None]
    assert not np.array_equal(known[:, :, k - 1 :], days.observed[:, :, k - 1 :], equal_nan=True)  # type: ignore[attr-defined]
    today = days.conditions[0] if days.conditions else DayConditions()  # type: ignore[attr-defined]
    coming = Incident(network.edge_ids[0], t_s + 1.0, t_s + 3600.0)
    conditions = (replace(today, incidents=(*today.incidents, coming)),)
    return replace(days, mean=mean, var=var, count=count, edges=(edges,), traversals=(trav,), known=known,  # type: ignore[type-var]
                   conditions=conditions)  # fmt: skip


@pytest.mark.sumo
def test_no_planner_reads_a_traversal_that_ends_after_the_decision(
    tiny_days: list[Path], grid3: RoadNetwork, training_day: Path
) -> None:
    """Tables believed at t are the same whatever happens after t: for the GNN (its features and its clip)
    and for the history (which reads no trace of the evaluated day at all)."""
    from ueta_sumo.eta.provider import GnnPlanner
    from ueta_sumo.sim.world import load_world

    ensemble, ha = _small_ensemble(tiny_days, grid3)
    day = load_days(tiny_days[4:], grid3)
    for k in (1, 2, 3):
        t = k * day.slot_s
        for model in (ensemble, _Scaled(ensemble, 100.0)):  # the clip's branch reads today's last slot too
            a = GnnPlanner(model, ha, day, grid3).tables_at(k)  # type: ignore[arg-type]
            b = GnnPlanner(model, ha, _future_scrambled(day, t, grid3), grid3).tables_at(k)  # type: ignore[arg-type]
            np.testing.assert_array_equal(a.mean_s, b.mean_s, err_msg=f"μ believed at {t:.0f} s")
            np.testing.assert_array_equal(a.std_s, b.std_s, err_msg=f"σ believed at {t:.0f} s")
    one, other = (load_world(d, [training_day]) for d in tiny_days[3:5])
    np.testing.assert_array_equal(one.planning.tt.mean_s, other.planning.tt.mean_s)


def test_conformal_scale_hits_the_coverage_on_its_own_data() -> None:
    """Errors twice as wide as σ claims: the scale comes out near 2 and makes 90% intervals cover 90%."""
    from ueta_sumo.eta.dataset import Days
    from ueta_sumo.eta.scoring import EVAL_HORIZONS, Predictions, conformal_scale

    net = square()
    rng = np.random.default_rng(0)
    n_slots, n = 8, 4000
    edge = rng.integers(0, net.n_edges, n)
    enter = rng.uniform(0, n_slots * 60.0, n)
    y = 20.0 + 2.0 * 3.0 * rng.standard_normal(n)  # true spread 6 s, claimed σ 3 s
    trav = pd.DataFrame({"vehicle_id": "v", "edge_id": [net.edge_ids[e] for e in edge], "t_enter_s": enter,
                         "t_exit_s": enter + y})  # fmt: skip
    shape = (1, net.n_edges, n_slots)
    days = Days(("d",), np.ones(shape), np.ones(shape), np.zeros(shape), 60.0, (), (trav,))
    full = (1, len(EVAL_HORIZONS), n_slots, net.n_edges)
    preds = Predictions({"gnn_ensemble": np.full(full, 20.0)}, {"gnn_ensemble": np.full(full, 3.0)})
    c = conformal_scale(days, preds, net)
    assert c == pytest.approx(2.0, rel=0.05)
    z = np.abs(y - 20.0) / (3.0 * c)
    assert np.mean(z <= stats.norm.ppf(0.95)) == pytest.approx(0.9, abs=0.01)


def test_recalibrated_intervals_cover_every_level() -> None:
    """Skewed errors (a shifted exponential): Gaussian intervals miss, PIT-recalibrated ones hit every level."""
    from ueta_sumo.eta.metrics import pit_quantiles

    rng = np.random.default_rng(1)
    val, test = (rng.exponential(4.0, 20000) - 4.0 for _ in range(2))  # mean 0, std 4, skewed
    mu, sigma = np.zeros_like(test), np.full_like(test, 4.0)
    plain = gaussian_metrics(test, mu, sigma)
    fixed = gaussian_metrics(test, mu, sigma, pit_quantiles(val / 4.0))
    assert max(abs(plain[f"picp{level}"] - level / 100) for level in (50, 90, 95)) > 0.02  # the premise
    for level in (50, 90, 95):
        assert fixed[f"picp{level}"] == pytest.approx(level / 100, abs=0.01)


def test_a_model_of_other_features_is_refused_by_name(tmp_path: Path) -> None:
    """A model trained before a feature was added cannot be read by this code: one line names the field."""
    from ueta_sumo.eta.ensemble import read_ensemble_meta

    (tmp_path / "ensemble.json").write_text(json.dumps({"config": {}, "features": ["log_ha_ratio"]}))
    with pytest.raises(ScenarioError, match=r"ensemble\.json: field 'features': the model was trained on"):
        read_ensemble_meta(tmp_path, with_split=False)
