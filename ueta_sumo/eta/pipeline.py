"""Composition root of ETA learning: days → baselines and GNN ensemble → metrics, report, checkpoint.

Days are split by whole day (:mod:`ueta_sumo.eta.split`): training days (1000–1009),
validation days chosen by their conditions, calibration days for the intervals by regime
(4000…) and test days (0–9, the days dispatch is evaluated on); the days missing are made.
``ueta eval-eta --days
DIR`` scores a model on any other folder of days of its network (days made with
another scale file: conditions it never saw), against the historical average of its
own training days.
Training snapshots take their historical-average features *leave-one-day-out*, so the
model never sees a day's own traces in its "history".
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from dataclasses import replace
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
import pandas as pd

from ueta_sumo.config import ScaleConfig, load_config
from ueta_sumo.errors import ConfigError, ScenarioError
from ueta_sumo.eta.dataset import Days, Snapshots, historical, load_days, snapshots
from ueta_sumo.eta.metrics import pit_quantiles, reliability
from ueta_sumo.eta.regimes import BY_REGIME, MIN_GROUP, RegimeCalibration, calibrate, known_incidents
from ueta_sumo.eta.scoring import (
    EVAL_HORIZONS,
    Predictions,
    conformal_scale,
    edge_rows,
    fit_rho,
    free_flow_cv,
    predict_days,
    standardised_errors,
    trip_predictions,
    trip_rows,
)
from ueta_sumo.eta.split import CALIBRATION_SEEDS, Split
from ueta_sumo.fileio import atomic_path, write_csv_atomic, write_text_atomic
from ueta_sumo.pipeline import day_folder, make_days
from ueta_sumo.roadnet import RoadNetwork, load_network
from ueta_sumo.seeds import TRAINING_SEED_BASE
from ueta_sumo.sumo.network import scale_network
from ueta_sumo.traffic.travel_times import travel_times_from_traces

if TYPE_CHECKING:  # the ensemble's module imports torch (the learn extra): only where it trains
    from ueta_sumo.eta.ensemble import EnsembleConfig


def _concat(parts: Sequence[Snapshots]) -> Snapshots:
    def cat(name: str) -> np.ndarray:
        return np.concatenate([getattr(p, name) for p in parts])

    keys = tuple(k for p in parts for k in p.keys)
    return Snapshots(cat("x"), cat("count"), cat("mean"), cat("var"), cat("ha_mean"), cat("ha_std"), keys)


def training_snapshots(days: Days, network: RoadNetwork, horizons: Sequence[int]) -> Snapshots:
    """Snapshots of every training day with a leave-that-day-out historical average."""
    parts = []
    for d in range(len(days.names)):
        others = [e for k, e in enumerate(days.edges) if k != d] or list(days.edges)
        ha = travel_times_from_traces(others, network)
        one = replace(days, names=(days.names[d],), count=days.count[d : d + 1], mean=days.mean[d : d + 1],
                      var=days.var[d : d + 1], edges=(days.edges[d],), traversals=(days.traversals[d],),
                      conditions=days.conditions[d : d + 1],
                      known=None if days.known is None else days.known[d : d + 1])  # fmt: skip
        parts.append(snapshots(one, ha, network, horizons))
    return _concat(parts)


def prepare_days(
    config: ScaleConfig, split: Split, days_root: Path, jobs: int, folder: Path | None = None
) -> tuple[RoadNetwork, Days, Days, Days | None]:
    """Make (if needed) and load the split's days, in ``folder`` (default ``days_root/<scale>``); no test
    days (None) when the split has none."""
    network_path = scale_network(config)
    folder = folder or days_root / config.name
    seeds = [*split.train, *split.val, *split.test]
    make_days(config, network_path, seeds, folder, jobs=jobs)
    network = load_network(network_path)

    def load(seeds: Sequence[int]) -> Days:
        return load_days([day_folder(folder, s) for s in seeds], network)

    return network, load(split.train), load(split.val), load(split.test) if split.test else None


def train_eta(
    scale: str,
    out: Path,
    days_root: Path,
    quick: bool = False,
    jobs: int = 2,
    train_seeds: Sequence[int] | None = None,
    test_seeds: Sequence[int] | None = None,
    ensemble_config: EnsembleConfig | None = None,
    calibration_seeds: Sequence[int] | None = None,
) -> pd.DataFrame:
    """Train the ensemble of ``scale``, evaluate every model on the test days, write everything to ``out``.

    ``train_seeds`` replaces the default training days (1000–1009), e.g. to learn from more days;
    ``test_seeds`` the test days (0–9; ``ueta run --demo`` scores its own few); ``ensemble_config``
    the ensemble's size and training budget (the default's, or the quick one's with ``quick``);
    ``calibration_seeds`` the days beside the validation days that the intervals by regime are fitted on
    (default 4000–4009; none with ``quick``).
    """
    from ueta_sumo.eta import require_learn

    require_learn()
    import torch
    from tqdm import tqdm

    from ueta_sumo.eta.dataset import DYNAMIC_FEATURES
    from ueta_sumo.eta.ensemble import Ensemble, EnsembleConfig, train_member
    from ueta_sumo.eta.model import line_graph

    torch.set_num_threads(max(1, jobs))
    config = load_config(scale)
    split = Split.default(quick)
    if test_seeds is not None:
        split = replace(split, test=tuple(sorted(set(test_seeds))))
    if train_seeds is not None:
        split = split.with_train(train_seeds)
    split = split.with_validation(config, load_network(scale_network(config)))
    eta_config = ensemble_config or (EnsembleConfig.quick() if quick else EnsembleConfig())
    loaded = prepare_days(config, split, days_root, jobs)
    network, train, val, _ = loaded
    ha = historical(train, network)
    started = time.perf_counter()
    train_snaps = training_snapshots(train, network, eta_config.horizons)
    val_snaps = snapshots(val, ha, network, eta_config.horizons)
    edge_index = line_graph(network)
    members, histories = [], []
    bar = tqdm(total=eta_config.members * eta_config.epochs, desc=f"training {eta_config.members} GNNs", unit="epoch")

    def tick(epoch: int, train_loss: float, val_nll: float) -> None:
        bar.update()
        bar.set_postfix(val_nll=f"{val_nll:.3f}")

    for m in range(eta_config.members):
        model, history = train_member(train_snaps, val_snaps, edge_index, eta_config, eta_config.seed + m, tick)
        bar.update(eta_config.epochs - len(history.val_nll))
        members.append(model)
        histories.append(history)
    bar.close()
    ensemble = Ensemble(members, edge_index, eta_config)
    ff_cv = free_flow_cv(train, network)
    nll_scale = ensemble.calibrate(val_snaps)
    ensemble.scale = 1.0
    val_preds = predict_days(val, ha, network, ensemble, ff_cv)
    scale_c = conformal_scale(val, val_preds, network)
    ensemble.scale = scale_c
    val_preds.sigma["gnn_ensemble"] *= scale_c  # as the ensemble now predicts
    if calibration_seeds is None:  # the default: the calibration family's first days, unless trained on
        calibration_seeds = () if quick else [s for s in CALIBRATION_SEEDS if s not in split.train]
    extra_days = tuple(calibration_seeds)
    calib, calib_preds = val, val_preds
    if extra_days:
        calib = _calibration_days(config, split, days_root / config.name, network, extra_days, jobs)
        calib_preds = predict_days(calib, ha, network, ensemble, ff_cv)
    regimes = calibrate(calib, calib_preds, val, val_preds, network, config)
    train_s = time.perf_counter() - started
    extra = {"scale": scale, "split": split.__dict__, "train_wall_s": train_s, "sigma_scale": scale_c,
             "validation_conditions": {name: c.label for name, c in zip(val.names, val.conditions, strict=True)},
             "regime_calibration": regimes.to_json(),
             "days_folder": str((days_root / config.name).resolve()), "features": list(DYNAMIC_FEATURES),
             "sigma_scale_nll_optimal": nll_scale,
             "free_flow_cv": ff_cv, "history": [h.__dict__ for h in histories]}  # fmt: skip
    ensemble.save(out, extra)
    return evaluate_eta(out, scale, days_root, jobs=jobs, loaded=loaded)


def evaluate_eta(
    model_dir: Path,
    scale: str | None,
    days_root: Path,
    jobs: int = 2,
    loaded: tuple[RoadNetwork, Days, Days, Days | None] | None = None,
    test_days: Path | None = None,
    out: Path | None = None,
    calibration_seeds: Sequence[int] = (),
) -> pd.DataFrame:
    """Score free flow, the historical average and the saved ensemble; write the report to ``out``.

    The test days are the model's own (its split, in its days folder) unless ``test_days``
    names a folder of days (``day_<seed>/`` with traces) to score instead. The baselines'
    history and the calibration always come from the model's training and validation days.
    ``loaded`` (network, train, val, test days) saves reading the days again right after training.
    ``calibration_seeds``: more days (1000…, neither training nor test days; made if missing) that the
    intervals by regime are calibrated on, with the validation days, so that every regime is seen.
    """
    from ueta_sumo.eta import require_learn

    require_learn()
    from ueta_sumo.eta.dataset import DYNAMIC_FEATURES, STATIC_FEATURES
    from ueta_sumo.eta.ensemble import Ensemble, read_ensemble_meta
    from ueta_sumo.eta.model import line_graph

    for name in ("ensemble.pt", "ensemble.json"):
        if not (model_dir / name).is_file():
            raise ScenarioError(f"{model_dir / name}: --model: expected a folder written by `ueta train-eta`")
    meta = read_ensemble_meta(model_dir)
    trained_for = meta.get("scale")
    if scale is not None and trained_for not in (None, scale):
        raise ScenarioError(f"{model_dir / 'ensemble.json'}: field 'scale': expected {scale!r} (--scale), "
                            f"got {trained_for!r}")  # fmt: skip
    config = load_config(scale or str(trained_for))
    split = Split(*(tuple(meta["split"][k]) for k in ("train", "val", "test")))
    own = Path(str(meta["days_folder"])) if meta.get("days_folder") else days_root / config.name
    if loaded is None:  # the model's own test days only when they are the ones scored
        needed = replace(split, test=()) if test_days is not None else split
        network, train, val, test = prepare_days(config, needed, own.parent, jobs, folder=own)
    else:
        network, train, val, test = loaded
    if test_days is not None:
        test = load_day_folder(test_days, network)
        if (test.slot_s, test.n_slots) != (train.slot_s, train.n_slots):
            raise ScenarioError(
                f"{test_days}: --days: expected days of {train.n_slots} slots of {train.slot_s:g} s like the model's "
                f"training days, got {test.n_slots} of {test.slot_s:g} s (another horizon or traces.interval_s)"
            )
    assert test is not None  # the split always has test days
    out = out or model_dir
    ha = historical(train, network)
    ensemble = Ensemble.load(model_dir, line_graph(network), len(STATIC_FEATURES) + len(DYNAMIC_FEATURES))
    ff_cv = free_flow_cv(train, network)
    started = time.perf_counter()
    test_preds = predict_days(test, ha, network, ensemble, ff_cv)
    infer_s = time.perf_counter() - started
    val_preds = predict_days(val, ha, network, ensemble, ff_cv)
    # edge intervals recalibrated on the validation days' PIT values (NLL and CRPS stay Gaussian)
    test_preds.pit["gnn_ensemble"] = pit_quantiles(standardised_errors(val, val_preds, network, "gnn_ensemble"))
    # the same ensemble with intervals calibrated by regime and lead time (eta/regimes.py): as trained, or
    # again on the days asked for
    if calibration_seeds:
        calib = _calibration_days(config, split, own, network, calibration_seeds, jobs)
        regimes = calibrate(calib, predict_days(calib, ha, network, ensemble, ff_cv), val, val_preds, network, config)
        how = "calibrated again, as asked"
    elif "regime_calibration" in meta:
        regimes = RegimeCalibration.from_json(meta["regime_calibration"], str(model_dir / "ensemble.json"))
        regimes.apply(val, val_preds, network, config)
        how = "as stored with the model"
    else:  # a model trained before the factors were stored: its validation days
        regimes = calibrate(val, val_preds, val, val_preds, network, config)
        how = "on the validation days (the model stores no factors)"
    regimes.apply(test, test_preds, network, config)
    rho = {m: fit_rho(trip_predictions(val, val_preds, network, m, 2)) for m in test_preds.mu if m != BY_REGIME}
    rho[BY_REGIME] = regimes.rho
    rows = edge_rows(test, test_preds, network, config) + trip_rows(
        test,
        test_preds,
        network,
        config,
        rho,
        {BY_REGIME: regimes.trip_factor(test, config)},
        known_incidents(test, network),
    )
    metrics = pd.DataFrame(rows)
    write_csv_atomic(out / "eta_metrics.csv", metrics)
    n_snap = test.count.shape[0] * test.n_slots * len(EVAL_HORIZONS)
    latency = {"inference_ms_per_network_snapshot": 1e3 * infer_s / max(1, n_snap), "rho": rho}
    tested = list(test.names) if test_days is not None else split.test
    text = report_markdown(metrics, meta, latency, config.name, tested, test_days)
    covered = meta.get("validation_conditions")
    seen = (
        ("Validation days, chosen by their conditions: " + ", ".join(f"{k} ({v})" for k, v in covered.items()) + ". ")
        if isinstance(covered, dict)
        else ""
    )
    edge, trip = regimes.edge, regimes.trip
    text += "\n".join(["", "## Intervals by regime and lead time: the factors on σ", "",
                        f"{seen}Factors {how}, fitted on {', '.join(regimes.days)}. A group (regime and lead "
                        f"time) with fewer than {MIN_GROUP} calibration samples keeps the pooled factor: it "
                        "cannot be calibrated on days that do not show it. Regimes with such a group: edge level "
                        f"{', '.join(edge.fallback) or 'none'}; trip level {', '.join(trip.fallback) or 'none'}.",
                        "", *edge.table("edge", test.slot_s), "", *trip.table("trip", test.slot_s), ""])  # fmt: skip
    write_text_atomic(out / "eta_report.md", text)
    plot_reliability(test, test_preds, network, out / "plots" / "reliability.png")
    return metrics


def _calibration_days(config: ScaleConfig, split: Split, folder: Path, network: RoadNetwork,
                      seeds: Sequence[int], jobs: int) -> Days:  # fmt: skip
    """The validation days and ``seeds`` (made if missing), refused where a seed is trained or tested on."""
    clash = sorted(s for s in seeds if s < TRAINING_SEED_BASE or s in {*split.train, *split.test})
    if clash:
        raise ConfigError("--calibration-seeds", "calibration_seeds", f"days {TRAINING_SEED_BASE}… other than the "
                          f"training days {list(split.train)} and the test days", clash)  # fmt: skip
    make_days(config, scale_network(config), list(seeds), folder, jobs=jobs)
    extra = [s for s in seeds if s not in split.val]
    return load_days([day_folder(folder, s) for s in (*split.val, *extra)], network)


def load_day_folder(folder: Path, network: RoadNetwork) -> Days:
    """Every simulated day (``day_*/`` with traces) of ``folder``, checked to be on ``network``."""
    from ueta_sumo.scenario.manifest import MANIFEST, load_scenario

    days = sorted(p for p in folder.glob("day_*") if (p / MANIFEST).is_file()) if folder.is_dir() else []
    if not days:
        raise ScenarioError(f"{folder}: --days: expected a folder of days (day_<seed>/ made by `ueta simulate`)")
    for day in days:
        scenario = load_scenario(day)
        if scenario.network_path != network.path.resolve():
            raise ScenarioError(f"{day / MANIFEST}: field 'network': expected the model's network {network.path}, "
                                f"got {scenario.network_path}")  # fmt: skip
        if not (scenario.traces_dir / "edges.parquet").is_file():
            raise ScenarioError(f"{day}: no traces; run `ueta simulate {day}` first")
    return load_days(days, network)


def report_markdown(
    metrics: pd.DataFrame,
    meta: dict[str, object],
    latency: dict[str, object],
    scale: str,
    tested: Sequence[object] = (),
    folder: Path | None = None,
) -> str:
    cols = ["model", "level", "regime", "horizon_min", "mae_s", "rmse_s", "mape", "nll", "crps", "picp50", "picp90",
            "picp95", "width90_s", "n"]  # fmt: skip
    infer = latency["inference_ms_per_network_snapshot"]
    where = f" in {folder}" if folder is not None else ""
    lines = [f"# ETA models on {scale}: test days {', '.join(map(str, tested))}{where}", "",
             f"Training wall time {meta.get('train_wall_s', float('nan')):.1f} s; σ calibration factor "
             f"{meta.get('sigma_scale', float('nan')):.3f}; inference {infer:.2f} ms per network snapshot "
             f"(all edges, one horizon); trip correlation ρ {latency['rho']}. The ensemble's edge-level intervals "
             "are recalibrated on the validation days' PIT values; NLL and CRPS are those of its Gaussian. "
             "Regimes: peak (rush hour), incident (within two hops of an active incident), rain and dry days.", "",
             "## At 10 min ahead, by regime", "", *regime_table(metrics), "",
             "## Every model, all and peak, 0–30 min ahead", "",
             "| " + " | ".join(cols) + " |", "|" + "---|" * len(cols)]  # fmt: skip
    pick = metrics[metrics.regime.isin(["all", "peak"]) & metrics.horizon_min.isin([0.0, 10.0, 20.0, 30.0])]
    for r in pick[cols].to_dict("records"):
        lines.append("| " + " | ".join(f"{v:.3f}" if isinstance(v, float) else str(v) for v in r.values()) + " |")
    lines += ["", "Full table: `eta_metrics.csv`; reliability diagram: `plots/reliability.png`.", ""]
    return "\n".join(lines)


def regime_table(metrics: pd.DataFrame, horizon_min: float = 10.0) -> list[str]:
    """MAE of each model and the GNN's gain over the historical average, PICP90, per level and regime."""
    at = metrics[(metrics.horizon_min == horizon_min) & ~metrics.model.str.contains("independent")]
    lines = ["| level | regime | n | MAE free flow [s] | MAE history [s] | MAE GNN [s] | GNN vs history | "
             "PICP90 history | PICP90 GNN | PICP90 GNN by regime |", "|" + "---|" * 10]  # fmt: skip
    for (level, regime), g in at.groupby(["level", "regime"], sort=False):
        by = g.set_index("model")
        if "gnn_ensemble" not in by.index:
            continue
        ha, gnn = by.loc["historical_average"], by.loc["gnn_ensemble"]
        by_regime = f"{by.loc[BY_REGIME].picp90:.3f}" if BY_REGIME in by.index else "—"
        gain = 1.0 - gnn.mae_s / ha.mae_s
        lines.append(f"| {level} | {regime} | {gnn.n:.0f} | {by.loc['free_flow'].mae_s:.2f} | {ha.mae_s:.2f} | "
                     f"{gnn.mae_s:.2f} | {gain:+.1%} | {ha.picp90:.3f} | {gnn.picp90:.3f} | {by_regime} |")  # fmt: skip
    return lines


def plot_reliability(days: Days, preds: Predictions, network: RoadNetwork, out: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    index = network.edge_index()
    t = pd.concat([tr.assign(d=d) for d, tr in enumerate(days.traversals)])
    s = (t.t_enter_s // days.slot_s).astype(np.int64).to_numpy()
    keep = (s - 2 >= 0) & (s < days.n_slots)
    d, e, s = t.d.to_numpy()[keep], t.edge_id.map(index).to_numpy()[keep], s[keep]
    y = (t.t_exit_s - t.t_enter_s).to_numpy()[keep]
    levels = np.linspace(0.05, 0.95, 19)
    fig, ax = plt.subplots(figsize=(4.6, 4.4))
    ax.plot([0, 1], [0, 1], color="grey", ls="--", lw=0.8)
    for model in preds.mu:
        mu, sigma = preds.mu[model][d, 2, s - 2, e], preds.sigma[model][d, 2, s - 2, e]
        cover = reliability(y, mu, sigma, levels, preds.pit.get(model))
        ax.plot(levels, cover, marker=".", label=model)
    ax.set_xlabel("nominal central-interval level")
    ax.set_ylabel("observed coverage")
    ax.set_title("edge level, 10 min ahead (test days)", fontsize=9)
    ax.legend(fontsize=7)
    fig.tight_layout()
    with atomic_path(out) as tmp:
        fig.savefig(tmp, dpi=110)
    plt.close(fig)
