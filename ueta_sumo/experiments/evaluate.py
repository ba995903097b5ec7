"""Composition root of an evaluation: days, episodes, report and manifest."""

from __future__ import annotations

import datetime as dt
import importlib.metadata
import json
import subprocess
from collections.abc import Sequence
from dataclasses import asdict, replace
from pathlib import Path

import pandas as pd

from ueta_sumo.cluster import LOCAL, Backend
from ueta_sumo.config import REPO_ROOT, load_config
from ueta_sumo.env.dispatch_env import EnvConfig
from ueta_sumo.errors import ScenarioError, UetaError
from ueta_sumo.experiments.report import write_report
from ueta_sumo.experiments.runner import (
    HINDSIGHT,
    EpisodeKey,
    LearnedModels,
    read_episodes,
    run_episodes,
)
from ueta_sumo.experiments.spec import Experiment, with_ueta
from ueta_sumo.fileio import write_text_atomic
from ueta_sumo.fingerprints import refuse_if_made_otherwise
from ueta_sumo.pipeline import day_folder, make_days, simulate_folders
from ueta_sumo.scenario.manifest import file_sha256, load_scenario
from ueta_sumo.seeds import PLANNING_DAYS, TRAINING_SEED_BASE
from ueta_sumo.sumo.network import scale_network

PACKAGES = ("ueta_sumo", "eclipse-sumo", "libsumo", "numpy", "scipy", "pandas", "numba", "gymnasium")


def episode_keys(experiments: Sequence[Experiment], scales: Sequence[str], seeds: Sequence[int]) -> list[EpisodeKey]:
    """Every distinct episode the experiments need (shared episodes appear once)."""
    keys: dict[tuple[str, str, str, int], EpisodeKey] = {}
    for exp in experiments:
        for setting in exp.settings:
            for scale in scales:
                for method in exp.methods:
                    for seed in seeds:
                        keys.setdefault((setting.name, scale, method, seed), EpisodeKey(setting, scale, method, seed))
    return list(keys.values())


def _git_revision() -> str:
    try:
        proc = subprocess.run(["git", "rev-parse", "HEAD"], cwd=REPO_ROOT, capture_output=True, text=True, check=False)
        return proc.stdout.strip() or "unknown"
    except OSError:
        return "unknown"


def _versions() -> dict[str, str]:
    out = {}
    for name in PACKAGES:
        try:
            out[name] = importlib.metadata.version(name)
        except importlib.metadata.PackageNotFoundError:
            out[name] = "not installed"
    return out


FINGERPRINT = "fingerprint.json"
# where the days and the ETA model lie: recorded, not compared. Any folder holding a day holds the same day
# (make_days checks each against the scale config and seed), and the model is compared by its hash, so
# a results folder moved to another checkout, or kept in the repository, resumes there
_LOCATIONS = ("days_root", "planner")


def run_fingerprint(
    base: EnvConfig, training_seeds: Sequence[int], eta_model: Path | None, days_root: Path
) -> dict[str, object]:
    """What an episode's result depends on besides its key: resumed episodes must share it."""
    env = json.loads(json.dumps(asdict(base), default=str))
    env.pop("gui")  # watching a day does not change it
    env.pop("hindsight")  # only the reference's episodes depend on its budget: it is in their file names
    if env["world"] == "replay":  # the fields of the live world, left off: replay results made before it resume
        env.pop("world")
        env.pop("reveal")
    if not env.get("leg_overhead_s"):  # added later: live results made before it (none) resume
        env.pop("leg_overhead_s", None)
    return {
        "env_config": env,
        "training_seeds": list(training_seeds),
        "days_root": str(days_root.resolve()),
        "planner": "historical average" if eta_model is None else str(eta_model.resolve()),
        "eta_model_sha256": None if eta_model is None else file_sha256(eta_model / "ensemble.pt"),
    }


def check_fingerprint(folder: Path, fingerprint: dict[str, object]) -> None:
    """Refuse to resume into ``folder`` when its episodes were made otherwise; record the fingerprint."""
    path = folder / FINGERPRINT
    if path.exists():
        refuse_if_made_otherwise(path, fingerprint, "the episodes", folder, may_differ=_LOCATIONS)
    elif any(folder.glob("*.json")):
        raise UetaError(f"{folder}: episodes without a {FINGERPRINT}; delete {folder} to start over")
    folder.mkdir(parents=True, exist_ok=True)
    write_text_atomic(path, json.dumps(fingerprint, indent=2, sort_keys=True) + "\n")


def given_days(scenarios: Sequence[Path], jobs: int) -> dict[tuple[str, int], Path]:
    """Scenario folders named on the command line, by (scale, seed), simulated if they have no traces."""
    days: dict[tuple[str, int], Path] = {}
    for folder in scenarios:
        manifest = load_scenario(folder).manifest
        key = (manifest.scale, manifest.seed)
        if key in days:
            raise ScenarioError(
                f"{folder}: --scenario: expected one folder per scale and seed, {days[key]} is also {key}"
            )
        days[key] = folder
    simulate_folders(list(days.values()), jobs)
    return days


def evaluate(
    experiments: Sequence[Experiment],
    scales: Sequence[str],
    seeds: Sequence[int],
    out: Path,
    days_root: Path,
    train_days: int = PLANNING_DAYS,
    jobs: int = 2,
    base: EnvConfig | None = None,
    models: LearnedModels | None = None,
    scenarios: Sequence[Path] = (),
    backend: Backend = LOCAL,
) -> pd.DataFrame:
    """Make the days, run every episode not yet done, and write the results into ``out``.

    Evaluated days are the scenario seeds ``seeds`` of ``scales``, or, when ``scenarios``
    is given, those scenario folders (each on its own scale and network, simulated in
    place if it has no traces; ``scales`` and ``seeds`` are then taken from them). The
    planning tables of each scale come from ``train_days`` other days (seeds 1000,
    1001, ...) under ``days_root``. With ``models.rl_model``
    every experiment group gains the ``ueta`` method (its episodes are stored under the
    model's hash, so another model's results are never taken for these). ``backend`` runs
    the days and episodes on Ray (:mod:`ueta_sumo.cluster`); the output is the same.
    """
    base = base or EnvConfig()
    models = models or LearnedModels()
    eta_model, rl_model = models.eta_model, models.rl_model
    variant = ""
    if rl_model is not None:
        from ueta_sumo.rl import require_rl

        require_rl()
        from ueta_sumo.rl.model import WEIGHTS, UetaModel
        from ueta_sumo.rl.seeds import resolve_model

        rl_model = resolve_model(rl_model)  # train-rl --seeds output: the seed chosen on validation days
        models = replace(models, rl_model=rl_model)
        UetaModel.load(rl_model)  # a clear error now, not in a worker later
        variant = file_sha256(rl_model / WEIGHTS)[:12]
        if models.rl_fallback != "greedy":  # another fall-back, other results: their own files
            variant += "-" + models.rl_fallback
        if not any("ueta" in e.methods for e in experiments):  # (`ueta evaluate` adds it before --methods)
            experiments = with_ueta(experiments)
    if any({"ortools", HINDSIGHT} & set(e.methods) for e in experiments):
        from ueta_sumo.dispatch.ortools_plan import require_ortools

        require_ortools()  # a clear error now, not in a worker later
    if eta_model is not None:
        for name in ("ensemble.pt", "ensemble.json"):
            if not (eta_model / name).is_file():
                raise ScenarioError(f"{eta_model / name}: --eta-model: expected a folder written by `ueta train-eta`")
    started = dt.datetime.now(dt.UTC).isoformat(timespec="seconds")
    training_seeds = [TRAINING_SEED_BASE + k for k in range(train_days)]
    # before any day is made: results of another planner or configuration must not be resumed as these
    fingerprint = run_fingerprint(base, training_seeds, eta_model, days_root)
    if scenarios:
        fingerprint["scenarios"] = [str(p.resolve()) for p in scenarios]
    check_fingerprint(out / "episodes", fingerprint)
    days: dict[tuple[str, int], Path] = {}
    training: dict[str, list[Path]] = {}
    if scenarios:
        days = given_days(scenarios, jobs)
        planning = f"{training_seeds[0]}-{training_seeds[-1]}"
        for (_, seed), folder in days.items():
            if seed in training_seeds:
                raise ScenarioError(f"{folder}: field 'seed': expected a day other than the planning days {planning}")
        scales = list(dict.fromkeys(scale for scale, _ in days))
        seeds = sorted({seed for _, seed in days})
        for scale in scales:
            first = load_scenario(next(folder for (sc, _), folder in days.items() if sc == scale))
            make_days(first.config, first.network_path, training_seeds, days_root / scale, jobs=jobs,
                      backend=backend)  # fmt: skip
            training[scale] = [day_folder(days_root / scale, s) for s in training_seeds]
    for scale in [] if scenarios else scales:
        config = load_config(scale)
        network = scale_network(config)
        folder = days_root / scale
        make_days(config, network, [*seeds, *training_seeds], folder, jobs=jobs, backend=backend)
        days.update({(scale, s): day_folder(folder, s) for s in seeds})
        training[scale] = [day_folder(folder, s) for s in training_seeds]
    bound = base.hindsight.variant  # the reference's budget is in its file names: another budget, other files
    keys = [
        replace(k, variant=variant)
        if k.method == "ueta"
        else replace(k, variant=bound)
        if k.method == "hindsight"
        else k
        for scale in scales
        for k in episode_keys(experiments, [scale], sorted(s for sc, s in days if sc == scale))
    ]
    run_episodes(keys, days, training, base, out / "episodes", jobs=jobs, models=models, backend=backend)
    summary = write_report(out, read_episodes(out / "episodes", keys), experiments)
    manifest = {
        "started_utc": started,
        "finished_utc": dt.datetime.now(dt.UTC).isoformat(timespec="seconds"),
        "experiments": [e.name for e in experiments],
        "settings": {e.name: [s.name for s in e.settings] for e in experiments},  # all, or those of --settings
        "scales": list(scales),
        "seeds": list(seeds),
        "scenarios": [str(p) for p in scenarios],
        "training_seeds": training_seeds,
        "days_root": str(days_root),
        "env_config": asdict(base),
        "planner": f"GNN ensemble {eta_model}" if eta_model else "historical average of the training days",
        "rl_model": None
        if rl_model is None
        else {"path": str(rl_model), "sha256_12": variant[:12], "fallback": models.rl_fallback},
        "episodes": len(keys),
        "versions": _versions(),
        "git_revision": _git_revision(),
    }
    write_text_atomic(out / "manifest.json", json.dumps(manifest, indent=2, default=str) + "\n")
    return summary
