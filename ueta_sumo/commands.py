"""What each ``ueta`` command does: thin wrappers over library functions, one ``cmd_<name>`` a command.

``ueta_sumo.cli`` parses the arguments and turns errors into one line; these functions do the work.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path
from typing import TYPE_CHECKING

from ueta_sumo.config import SCALES, ScaleConfig, load_config
from ueta_sumo.errors import UetaError

if TYPE_CHECKING:
    from ueta_sumo.cluster import Backend
    from ueta_sumo.dispatch.hindsight import HindsightConfig


def _network_for(config: ScaleConfig, given: Path | None) -> Path:
    """The network to use: ``--network`` if given, else ``networks/<scale>.net.xml`` (built if missing)."""
    from ueta_sumo.sumo.network import default_network_path, scale_network

    if given is not None:
        return given
    path = default_network_path(config.name)
    if not path.exists():
        print(f"building missing network {path}", file=sys.stderr)
    return scale_network(config)


def cmd_network(args: argparse.Namespace) -> int:
    from ueta_sumo.roadnet import load_network
    from ueta_sumo.sumo.network import build_network, check_network_matches, default_network_path

    config = load_config(args.scale)
    out = args.out or default_network_path(config.name)
    if args.out is None and out.exists():  # a scale named like a committed one must not replace that grid
        check_network_matches(config.network, out, config.name)
    build_network(config.network, out)
    net = load_network(out)
    lights = int(net.tls.sum())
    print(f"wrote {out}: {net.n_edges} edges, {len(net.node_ids)} junctions, {lights} edges into traffic lights")
    return 0


def cmd_scenario(args: argparse.Namespace) -> int:
    from ueta_sumo.days import make_scenario
    from ueta_sumo.scenario.manifest import load_scenario

    config = load_config(args.scale)
    out = make_scenario(config, _network_for(config, args.network), args.seed, args.out, force=args.force)
    m = load_scenario(out).manifest
    print(f"wrote {out}: {m.background_vehicles} background vehicles, {m.orders} orders, {m.riders} riders")
    return 0


def _simulate_one(folder: Path, force: bool) -> int:
    from tqdm import tqdm

    from ueta_sumo.scenario.manifest import load_scenario
    from ueta_sumo.sumo.run import simulate_scenario

    horizon = load_scenario(folder).config.horizon_s
    with tqdm(total=horizon, desc=f"simulating {folder.name}", unit="sim-s") as bar:
        summary = simulate_scenario(folder, progress=bar.update, force=force)
    print(
        f"wrote {folder / 'traces'}: {summary.vehicles_inserted} vehicles, {summary.teleports} teleports, "
        f"{summary.traversals} traversals, SUMO wall time {summary.wall_s:.1f} s"
    )
    return 0


def simulate_days(
    scale: str,
    seeds_text: str,
    out: Path,
    jobs: int,
    network: Path | None,
    seed_limit: int | None,
    backend: Backend | None = None,
) -> int:
    from ueta_sumo.pipeline import make_days, parse_seeds, world_report
    from ueta_sumo.roadnet import load_network

    config = load_config(scale)
    network_path = _network_for(config, network)
    seeds = parse_seeds(seeds_text, limit=seed_limit)
    summaries = make_days(config, network_path, seeds, out, jobs=jobs, backend=backend or _local())
    world_report(out, summaries, load_network(network_path), config)
    print((out / "congestion.md").read_text())
    return 0


def _local() -> Backend:
    from ueta_sumo.cluster import LOCAL

    return LOCAL


def _backend(args: argparse.Namespace) -> Backend:
    from ueta_sumo.cluster import Backend, require_ray

    backend = Backend(args.backend, args.ray_address)
    if backend.is_ray:
        require_ray()  # a clear error now, before any day is made
    return backend


def _seed_limit(args: argparse.Namespace) -> int | None:
    from ueta_sumo.pipeline import MAX_SEEDS

    return None if getattr(args, "many_days", False) else MAX_SEEDS


def cmd_simulate(args: argparse.Namespace) -> int:
    if args.folder is not None:
        if args.scale or args.seeds:
            raise UetaError("ueta simulate: give either a scenario FOLDER or --scale/--seeds/--out, not both")
        if args.backend != "local":
            raise UetaError("ueta simulate FOLDER runs here; --backend ray is for --scale/--seeds/--out")
        return _simulate_one(args.folder, args.force)
    if not (args.scale and args.seeds and args.out):
        raise UetaError("ueta simulate: expected a scenario FOLDER, or all of --scale, --seeds and --out")
    return simulate_days(args.scale, args.seeds, args.out, args.jobs, args.network, _seed_limit(args), _backend(args))


def cmd_evaluate(args: argparse.Namespace) -> int:
    from ueta_sumo.experiments.evaluate import evaluate
    from ueta_sumo.experiments.runner import LearnedModels
    from ueta_sumo.experiments.spec import parse_scales, select
    from ueta_sumo.pipeline import parse_seeds

    experiments = select(args.experiment)
    scales, seeds = parse_scales(args.scales), parse_seeds(args.seeds, limit=_seed_limit(args))
    eta_model = getattr(args, "eta_model", None)
    models = LearnedModels(eta_model=eta_model, rl_model=getattr(args, "rl_model", None),
                           rl_fallback=getattr(args, "rl_fallback", "greedy"))  # fmt: skip
    if eta_model is not None and args.scenario:
        raise UetaError(
            "ueta evaluate: --eta-model with --scenario is not supported yet (the model's training days are "
            "looked up next to the evaluated day); evaluate generated days with --scales/--seeds"
        )
    if eta_model is not None and len(scales) != 1:
        raise UetaError("ueta evaluate: --eta-model is trained for one scale; give exactly one in --scales")
    scenarios = tuple(args.scenario or ())
    from dataclasses import replace

    from ueta_sumo.env.dispatch_env import EnvConfig

    base = EnvConfig()
    if args.beta is not None:  # the planner's risk weight in c = μ + βσ; the yardsticks do not change
        base = replace(base, kernel=replace(base.kernel, beta=args.beta))
    if args.gui and args.world != "sumo":
        raise UetaError("ueta evaluate: --gui watches the live world; add --world sumo")
    if args.gui:
        from ueta_sumo.sumo.live import require_display

        require_display()  # before any day is made
    if args.with_bound:
        if args.world == "sumo":
            raise UetaError("ueta evaluate: --with-bound is a reference of the replay world; leave out --world sumo")
        from ueta_sumo.experiments.spec import with_bound

        experiments = with_bound(experiments)
        base = replace(base, hindsight=_hindsight_config(args))
    if args.leg_overhead and args.world != "sumo":
        raise UetaError(f"--leg-overhead {args.leg_overhead:g}: expected --world sumo (the replay's riders drive "
                        "the tables' times)")  # fmt: skip
    if args.world == "sumo":
        from ueta_sumo.experiments.spec import for_live_world

        experiments = for_live_world(experiments)
        base = replace(base, world="sumo", gui=args.gui, leg_overhead_s=args.leg_overhead)
        if args.gui:
            args.jobs = 1  # one sumo-gui window at a time
    if args.settings is not None:
        from ueta_sumo.experiments.spec import only_settings

        experiments = only_settings(experiments, args.settings)
    if models.rl_model is not None:
        from ueta_sumo.experiments.spec import with_ueta

        experiments = with_ueta(experiments)  # before --methods, which may name ueta
    if args.methods is not None:
        from ueta_sumo.experiments.spec import only_methods

        experiments = only_methods(experiments, args.methods)
    evaluate(experiments, scales, seeds, args.out, args.days, args.train_days, args.jobs, base=base, models=models,
             scenarios=scenarios, backend=_backend(args))  # fmt: skip
    print((args.out / "tables.md").read_text())
    print(f"results in {args.out}: episodes.csv, summary.csv, stats.csv, tables.md, plots/, manifest.json")
    return 0


def _hindsight_config(args: argparse.Namespace) -> HindsightConfig:
    from ueta_sumo.dispatch.hindsight import HindsightConfig

    return HindsightConfig(solutions=args.solutions, time_limit_s=args.time_limit)


def cmd_bound(args: argparse.Namespace) -> int:
    """The hindsight reference on the evaluated days: ``ueta evaluate`` of the ``bound`` group."""
    from ueta_sumo.env.dispatch_env import EnvConfig
    from ueta_sumo.experiments.evaluate import evaluate
    from ueta_sumo.experiments.spec import BOUND, parse_scales
    from ueta_sumo.pipeline import parse_seeds

    scales, seeds = parse_scales(args.scale), parse_seeds(args.seeds, limit=_seed_limit(args))
    base = EnvConfig(hindsight=_hindsight_config(args))
    evaluate((BOUND,), scales, seeds, args.out, args.days, args.train_days, args.jobs, base=base,
             backend=_backend(args))  # fmt: skip
    print((args.out / "tables.md").read_text())
    print(f"results in {args.out}: episodes.csv, summary.csv, tables.md, manifest.json")
    return 0


def cmd_train_eta(args: argparse.Namespace) -> int:
    from ueta_sumo.eta.pipeline import train_eta
    from ueta_sumo.pipeline import parse_seeds

    train_seeds = parse_seeds(args.train_seeds) if args.train_seeds else None
    train_eta(args.scale, args.out, args.days, quick=args.quick, jobs=args.jobs, train_seeds=train_seeds)
    print((args.out / "eta_report.md").read_text())
    return 0


def eval_eta_out(args: argparse.Namespace) -> Path:
    """Where eval-eta writes: --out; else the model folder (its own test days) or ``<model>/eval_<days>``."""
    if args.out is not None:
        return Path(args.out)
    return Path(args.model) / f"eval_{Path(args.days).name}" if args.days is not None else Path(args.model)


def cmd_eval_eta(args: argparse.Namespace) -> int:
    from ueta_sumo.eta.pipeline import evaluate_eta

    out = eval_eta_out(args)
    from ueta_sumo.pipeline import parse_seeds

    calibration = parse_seeds(args.calibration_seeds) if args.calibration_seeds else ()
    evaluate_eta(args.model, args.scale, Path("runs/days"), jobs=args.jobs, test_days=args.days, out=out,
                 calibration_seeds=calibration)  # fmt: skip
    print((out / "eta_report.md").read_text())
    return 0


def cmd_train_rl(args: argparse.Namespace) -> int:
    from ueta_sumo.rl import require_rl

    require_rl()  # before importing the training code, which needs the extra
    from ueta_sumo.rl.train import train_rl

    overrides = {} if args.timesteps is None else {"timesteps": args.timesteps}
    if args.eta_lambda is not None:
        overrides["eta_lambda"] = args.eta_lambda
    if args.teacher is not None:
        overrides["teacher"] = args.teacher
    if args.train_days is not None:
        overrides["train_days"] = args.train_days
    if args.val_days is not None:
        overrides["val_days"] = args.val_days
    backend = _backend(args)
    if args.seeds is None:
        if backend.is_ray:
            raise UetaError("ueta train-rl: --backend ray trains several seeds side by side; add --seeds")
        summary = train_rl(args.scale, args.out, args.days, quick=args.quick, jobs=args.jobs, overrides=overrides)
        print(json.dumps(summary, indent=2))
        print(f"model in {args.out}: policy.pt, policy.json, learning_curve.png, tb/ (TensorBoard)")
        return 0
    from ueta_sumo.pipeline import parse_seeds
    from ueta_sumo.rl.seeds import SELECTED, train_seeds

    seeds = parse_seeds(args.seeds)
    summaries = train_seeds(args.scale, args.out, args.days, seeds, quick=args.quick, jobs=args.jobs,
                            overrides=overrides, backend=backend)  # fmt: skip
    print(json.dumps(summaries, indent=2))
    selected = json.loads((args.out / SELECTED).read_text(encoding="utf-8"))["selected"]
    print(f"models in {args.out}/seed_<k>/: policy.pt, policy.json, learning_curve.png, tb/ (TensorBoard)")
    print(f"seed {selected} did best on the validation days ({args.out / SELECTED}); "
          f"`ueta evaluate --rl-model {args.out}` evaluates it")  # fmt: skip
    return 0


def cmd_calibrate(args: argparse.Namespace) -> int:
    """Measure a scale's world against real operations on calibration days (Pareto only)."""
    from ueta_sumo.experiments.calibrate import calibrate
    from ueta_sumo.pipeline import parse_seeds
    from ueta_sumo.seeds import CALIBRATION_SEED_BASE, TRAINING_SEED_BASE

    config = load_config(args.scale)
    seeds = parse_seeds(args.seeds, limit=_seed_limit(args))
    if any(s < TRAINING_SEED_BASE for s in seeds):  # a world is tuned on days no method is compared on
        raise UetaError(f"--seeds: field 'seeds': expected calibration days ({CALIBRATION_SEED_BASE}… by "
                        f"convention), got {args.seeds}")  # fmt: skip
    calibrate(config, _network_for(config, None), seeds, args.days, args.out, jobs=args.jobs)
    print((args.out / "calibration.md").read_text())
    print(f"one row a day in {args.out / 'calibration.csv'}")
    return 0


def cmd_mdrp(args: argparse.Namespace) -> int:
    """Grubhub's MDRP instances: each method's solution written, checked and scored (officially with --evaluator)."""
    from ueta_sumo.mdrp.run import RESULTS, run_mdrp

    methods = [m.strip() for m in args.methods.split(",") if m.strip()]
    rows = run_mdrp(args.instances, methods, args.out, evaluator=args.evaluator)
    means = rows.groupby("method", sort=False)[["click_to_door_mean_min", "undelivered_share", "cost_per_order"]].mean()
    for method, m in means.iterrows():
        print(f"{method}: click-to-door {m.click_to_door_mean_min:.2f} min, undelivered {m.undelivered_share:.2%}, "
              f"${m.cost_per_order:.2f} an order (mean of {rows.instance.nunique()} instances)")  # fmt: skip
    print(f"one row per instance and method in {args.out / RESULTS}")
    return 0


DEMO_SEEDS = "0-4"  # ueta run --demo: five evaluated days, enough to see every stage and its tables


def cmd_run(args: argparse.Namespace) -> int:
    """The main job on one scale: the world, UETA, every experiment, the ETA model, and dispatch on it.

    ``--demo`` is the first look (``make demo``): every stage end to end, on five days, the final
    group only and a small ensemble; without it the full job (every group, ten days)."""
    from ueta_sumo.eta.pipeline import train_eta
    from ueta_sumo.experiments.evaluate import evaluate
    from ueta_sumo.experiments.runner import LearnedModels
    from ueta_sumo.experiments.spec import select
    from ueta_sumo.pipeline import day_folder, parse_seeds
    from ueta_sumo.rl import require_rl

    require_rl()
    from ueta_sumo.eta.ensemble import EnsembleConfig
    from ueta_sumo.rl.train import train_rl

    root, days = args.out, args.out / "days"
    # a scale by name or by file: its days are kept under its name (as train-rl and train-eta keep them)
    scale_days = days / load_config(args.scale).name
    seeds_text = args.seeds or (DEMO_SEEDS if args.demo else "0-9")
    groups = "final" if args.demo else "all"
    seeds = parse_seeds(seeds_text, limit=_seed_limit(args))
    stages: list[tuple[str, float]] = []
    clock = time.perf_counter()

    def done(stage: str) -> None:
        nonlocal clock
        stages.append((stage, time.perf_counter() - clock))
        clock = time.perf_counter()

    simulate_days(args.scale, seeds_text, scale_days, args.jobs, None, _seed_limit(args))
    # evaluate() looks a scale up by its name; a scale file's evaluated days are handed to it as scenarios
    by_name = args.scale in SCALES
    scales = [args.scale] if by_name else []
    scenarios = () if by_name else tuple(day_folder(scale_days, s) for s in seeds)
    done(f"the evaluated days ({seeds_text}), made or reused")
    print("1/4 UETA: clone Pareto, then MaskablePPO on the outcome reward (a short run: --quick budget)")
    train_rl(args.scale, root / "ueta", days, quick=True, jobs=args.jobs)
    done("1/4 UETA (its training and planning days included)")
    print(f"2/4 dispatch on the historical average: experiment group(s) {groups}, UETA included")
    evaluate(select(groups), scales, seeds, root / "eval", days, args.train_days, args.jobs,
             models=LearnedModels(rl_model=root / "ueta"), scenarios=scenarios)  # fmt: skip
    print((root / "eval" / "tables.md").read_text())
    done(f"2/4 experiments ({groups}) on the historical average")
    print("3/4 the GNN ETA ensemble against free flow and the historical average")
    small = EnsembleConfig.quick() if args.demo else None
    calibration = () if args.demo else None  # the demo's intervals by regime: on its validation days only
    metrics = train_eta(args.scale, root / "eta", days, jobs=args.jobs, test_seeds=seeds, ensemble_config=small,
                        calibration_seeds=calibration)  # fmt: skip
    at = metrics[(metrics.regime == "peak") & (metrics.horizon_min == 10.0) & ~metrics.model.str.contains("indep")]
    print(at[["model", "level", "mae_s", "rmse_s", "nll", "picp90"]].to_string(index=False))
    done("3/4 GNN ensemble: training and scoring")
    print("4/4 dispatch planning on the GNN ensemble: experiment A")
    evaluate(select("final"), scales, seeds, root / "eval_gnn", days, args.train_days, args.jobs,
             models=LearnedModels(eta_model=root / "eta"), scenarios=scenarios)  # fmt: skip
    print((root / "eval_gnn" / "tables.md").read_text())
    done("4/4 experiment A on the GNN ensemble")
    print(
        f"results in {root}: ueta/ (UETA model), eval/ (HA planner), eta/ (ETA model report), eval_gnn/ (GNN planner)"
    )
    print("wall time by stage: " + "; ".join(f"{name} {s:.0f} s" for name, s in stages))
    if args.demo:
        print("this was the demo (five days, the final group, a small ensemble); the full job: "
              "ueta run --scale small (make demo-full)")  # fmt: skip
    return 0
