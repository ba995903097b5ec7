"""The ``ueta`` command line: thin wrappers over library functions.

Every :class:`~ueta_sumo.errors.UetaError` becomes one line on stderr and exit
status 2, and so does an OS error on a folder the user named (not writable, a file in
the way); anything else is a bug and keeps its traceback.
"""

from __future__ import annotations

import argparse
import errno
import json
import math
import os
import sys
import time
from collections.abc import Sequence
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


def add_backend(p: argparse.ArgumentParser) -> None:
    p.add_argument("--backend", choices=("local", "ray"), default="local",
                   help="local processes (default), or Ray: a cluster, or a local Ray (the 'ray' extra)")  # fmt: skip
    p.add_argument("--ray-address", help="with --backend ray: the cluster to join (default: start a local Ray)")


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
    if args.world == "sumo":
        from ueta_sumo.experiments.spec import for_live_world

        experiments = for_live_world(experiments)
        base = replace(base, world="sumo", gui=args.gui)
        if args.gui:
            args.jobs = 1  # one sumo-gui window at a time
    if args.settings is not None:
        from ueta_sumo.experiments.spec import only_settings

        experiments = only_settings(experiments, args.settings)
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
    evaluate_eta(args.model, args.scale, Path("runs/days"), jobs=args.jobs, test_days=args.days, out=out)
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
    metrics = train_eta(args.scale, root / "eta", days, jobs=args.jobs, test_seeds=seeds, ensemble_config=small)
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


def add_many_days(p: argparse.ArgumentParser) -> None:
    p.add_argument("--many-days", action="store_true", help="allow more than 10,000 days in --seeds")


def add_time_limit(p: argparse.ArgumentParser) -> None:
    p.add_argument("--solutions", type=int, default=100,
                   help="the hindsight reference's budget: OR-Tools solutions per solve, the same plan on any "
                   "machine (default 100)")  # fmt: skip
    p.add_argument("--time-limit", type=float, default=600.0,
                   help="a guard on the hindsight reference's wall time per day, seconds (default 600); a solve "
                   "it ends is counted in hindsight_cut")  # fmt: skip


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="ueta", description="ETA-aware dispatch on SUMO-simulated traffic.")
    sub = parser.add_subparsers(dest="command", required=True)
    scale_help = f"one of {', '.join(SCALES)}, or a path to a scale .toml"

    p = sub.add_parser("network", help="generate a grid network with netgenerate")
    p.add_argument("--scale", required=True, help=scale_help)
    p.add_argument("--out", type=Path, help="output .net.xml (default networks/<scale>.net.xml)")
    p.set_defaults(func=cmd_network)

    p = sub.add_parser("scenario", help="write a scenario folder (background demand, orders, riders)")
    p.add_argument("--scale", required=True, help=scale_help)
    p.add_argument("--seed", type=int, required=True, help="the day's seed; same seed, same scenario")
    p.add_argument("--out", type=Path, required=True, help="scenario folder to write")
    p.add_argument("--network", type=Path, help="network to use (default networks/<scale>.net.xml)")
    p.add_argument("--force", action="store_true", help="replace an existing scenario")
    p.set_defaults(func=cmd_scenario)

    p = sub.add_parser("simulate", help="run SUMO headless and write travel-time traces")
    p.add_argument("folder", type=Path, nargs="?", help="a scenario folder (or use --scale/--seeds/--out)")
    p.add_argument("--scale", help=scale_help)
    p.add_argument("--seeds", help="days to make, e.g. 0-11")
    add_many_days(p)
    p.add_argument("--out", type=Path, help="folder of days (day_<seed>/)")
    p.add_argument("--jobs", type=int, default=2, help="SUMO runs in parallel (default 2)")
    p.add_argument("--network", type=Path, help="network to use (default networks/<scale>.net.xml)")
    p.add_argument("--force", action="store_true", help="re-simulate a folder that has traces")
    add_backend(p)
    p.set_defaults(func=cmd_simulate)

    p = sub.add_parser("evaluate", help="run experiment groups A-E and write tables, tests and plots")
    p.add_argument(
        "--experiment", default="all", help="all, or some of final,runtime,noise,ablation,random,routing,admission"
    )
    p.add_argument(
        "--settings",
        help="only these settings of the groups (e.g. final: the final group's normal fleet, not its tight one); "
        "the rest can follow into the same --out later (default: all)",
    )
    p.add_argument("--scales", default="small", help="comma-separated scales (default small)")
    p.add_argument("--seeds", default="0-9", help="evaluated days (default 0-9; never train on these)")
    add_many_days(p)
    p.add_argument("--out", type=Path, required=True, help="results folder")
    p.add_argument("--days", type=Path, default=Path("runs/days"), help="where days are made (default runs/days)")
    p.add_argument(
        "--train-days",
        type=int,
        default=10,
        help="days behind the planning tables, seeds 1000… (default 10, the ETA model's training days)",
    )
    p.add_argument("--jobs", type=int, default=2, help="processes (default 2)")
    p.add_argument("--eta-model", type=Path, help="plan on this trained ETA model (a train-eta folder)")
    p.add_argument("--beta", type=float, help="risk weight β of the planned cost μ + βσ (default 0.5)")
    p.add_argument("--rl-model", type=Path, help="add the UETA method with this model (a train-rl folder; of "
                   "train-rl --seeds output, the seed selected on the validation days)")  # fmt: skip
    p.add_argument(
        "--rl-fallback",
        choices=("greedy", "eta-greedy", "wait"),
        default="greedy",
        help="what UETA does when its model cannot act (Algorithm 2, line 19; counted in 'fallbacks'): greedy "
        "(default), eta-greedy (the soonest delivery by its ETA head) or wait",
    )
    p.add_argument(
        "--world",
        choices=("replay", "sumo"),
        default="replay",
        help="replay: riders on the day's SUMO traces (default); sumo: riders drive live in SUMO, next to "
        "SUMO's own taxi dispatchers",
    )
    p.add_argument("--gui", action="store_true", help="with --world sumo: watch the day in sumo-gui (a display)")
    p.add_argument(
        "--scenario",
        type=Path,
        nargs="+",
        metavar="DIR",
        help="evaluate these scenario folders (e.g. scenarios/main) instead of --scales/--seeds",
    )
    p.add_argument("--with-bound", action="store_true",
                   help="add the hindsight reference to the final and routing groups: a gap column in Table I "
                   "(needs the 'ortools' extra)")  # fmt: skip
    add_time_limit(p)
    add_backend(p)
    p.set_defaults(func=cmd_evaluate)

    p = sub.add_parser("bound", help="the hindsight reference: each day routed at once with perfect information")
    p.add_argument("--scale", "--scales", dest="scale", default="small", help="comma-separated scales (default small)")
    p.add_argument("--seeds", default="0-9", help="evaluated days (default 0-9)")
    add_many_days(p)
    p.add_argument("--out", type=Path, required=True, help="results folder")
    p.add_argument("--days", type=Path, default=Path("runs/days"), help="where days are made (default runs/days)")
    p.add_argument("--train-days", type=int, default=10, help="days behind the planning tables (default 10)")
    p.add_argument("--jobs", type=int, default=2, help="processes (default 2)")
    add_time_limit(p)
    add_backend(p)
    p.set_defaults(func=cmd_bound)

    p = sub.add_parser("train-eta", help="train the GNN ETA ensemble and score it against the baselines")
    p.add_argument("--scale", required=True, help=scale_help)
    p.add_argument("--out", type=Path, required=True, help="model folder (checkpoint, metrics, report)")
    p.add_argument("--days", type=Path, default=Path("runs/days"), help="where days are made (default runs/days)")
    p.add_argument("--quick", action="store_true", help="a small, fast configuration (3 days, 2 members)")
    p.add_argument("--train-seeds", help="training days instead of 1000-1009 (e.g. 1000-1009,1012-1031)")
    p.add_argument("--jobs", type=int, default=2, help="processes and threads (default 2)")
    p.set_defaults(func=cmd_train_eta)

    p = sub.add_parser("eval-eta", help="score a trained ETA ensemble on its test days or any folder of days")
    p.add_argument("--model", type=Path, required=True, help="a folder written by train-eta")
    p.add_argument("--days", type=Path, help="a folder of simulated days (day_<seed>/) to score; default: the "
                   "model's own test days")  # fmt: skip
    p.add_argument("--scale", help="the model's scale (default: the one it was trained for)")
    p.add_argument("--out", type=Path, help="report folder (default: the model folder, or <model>/eval_<days>)")
    p.add_argument("--jobs", type=int, default=2, help="processes and threads (default 2)")
    p.set_defaults(func=cmd_eval_eta)

    p = sub.add_parser("train-rl", help="train UETA (MaskablePPO, warm-started from Pareto) on training days")
    p.add_argument("--scale", required=True, help=scale_help)
    p.add_argument("--out", type=Path, required=True, help="model folder (weights, curves, TensorBoard, checkpoints)")
    p.add_argument("--days", type=Path, default=Path("runs/days"), help="where days are made (default runs/days)")
    p.add_argument("--quick", action="store_true", help="a small, fast configuration (2 days, 2k steps)")
    p.add_argument("--timesteps", type=int, help="PPO steps after cloning (default 200000)")
    p.add_argument("--eta-lambda", type=float, help="weight of the joint ETA head's loss (default 0.1; 0: ablation)")
    p.add_argument("--teacher", help="the heuristic cloned before PPO: pareto (default) or pareto-admit (Pareto that "
                   "refuses what the yardstick prices below a rejection)")  # fmt: skip
    p.add_argument("--train-days", type=int, help="training days an episode draws from, seeds 2000… (default 12)")
    p.add_argument("--val-days", type=int, help="validation days the model kept is chosen on, seeds 2100… (default 2; "
                   "more resolve smaller differences between checkpoints)")  # fmt: skip
    p.add_argument("--jobs", type=int, default=2, help="SUMO runs in parallel when days are made (default 2)")
    p.add_argument("--seeds", help="train one model per seed into OUT/seed_<k>/ (e.g. 0-2; with --backend ray "
                   "side by side)")  # fmt: skip
    add_backend(p)
    p.set_defaults(func=cmd_train_rl)

    p = sub.add_parser("calibrate", help="measure a scale's world against real operations (Pareto only)")
    p.add_argument("--scale", required=True, help=scale_help)
    p.add_argument("--seeds", default="4000-4019", help="calibration days (default 4000-4019; never 0-999)")
    add_many_days(p)
    p.add_argument("--days", type=Path, default=Path("runs/days"), help="where days are made (default runs/days)")
    p.add_argument("--out", type=Path, required=True, help="folder for calibration.csv and calibration.md")
    p.add_argument("--jobs", type=int, default=2, help="SUMO runs in parallel (default 2)")
    p.set_defaults(func=cmd_calibrate)

    p = sub.add_parser("mdrp", help="Grubhub's MDRP instances: solve, check, score (the field's shared yardstick)")
    p.add_argument("instances", nargs="+", type=Path,
                   help="instance folders, or folders of them (a clone's public_instances)")  # fmt: skip
    p.add_argument("--methods", default="greedy,pareto,reopt", help="comma-separated (default greedy,pareto,reopt)")
    p.add_argument("--out", type=Path, required=True, help="folder for the solutions and results.csv")
    p.add_argument("--evaluator", type=Path,
                   help="the official evaluator, MDRP_code/compute_performance_summary.py of a clone of "
                   "grubhub/mdrplib: every solution is checked with it too, and its figures must agree")  # fmt: skip
    p.set_defaults(func=cmd_mdrp)

    p = sub.add_parser("run", help="the main job for one scale, end to end")
    p.add_argument("--scale", default="small", help=scale_help)
    p.add_argument("--seeds", help=f"evaluated days (default 0-9; {DEMO_SEEDS} with --demo)")
    p.add_argument("--demo", action="store_true",
                   help="a first look in minutes: five days, the final group only, a small GNN ensemble")  # fmt: skip
    add_many_days(p)
    p.add_argument(
        "--train-days",
        type=int,
        default=10,
        help="days behind the planning tables, seeds 1000… (default 10, the ETA model's training days)",
    )
    p.add_argument("--out", type=Path, default=Path("runs/small"), help="output folder (default runs/small)")
    p.add_argument("--jobs", type=int, default=2, help="processes (default 2)")
    p.set_defaults(func=cmd_run)
    return parser


def check_common(args: argparse.Namespace) -> None:
    """Options shared by several commands, checked before any work starts."""
    from ueta_sumo.errors import ConfigError

    for name in ("jobs", "train_days", "val_days", "timesteps"):
        value = getattr(args, name, None)
        if value is not None and value < 1:
            raise ConfigError(f"--{name.replace('_', '-')}", name, "an integer >= 1", value)
    from ueta_sumo.pipeline import MAX_SEEDS

    for name in ("train_days", "val_days"):  # each is that many days to make, as --seeds is
        value = getattr(args, name, None)
        if value is not None and value > MAX_SEEDS and not getattr(args, "many_days", False):
            raise ConfigError(f"--{name.replace('_', '-')}", name,
                              f"at most {MAX_SEEDS} days (--many-days lifts the cap)", value)  # fmt: skip
    cores = os.cpu_count() or 1
    jobs = getattr(args, "jobs", None)
    if jobs is not None and jobs > cores and getattr(args, "backend", "local") != "ray":
        # a process per job: more than the cores only share them, and each holds its own worlds in memory
        print(f"--jobs {jobs}: this machine has {cores} cores; running {cores} processes (--backend ray for more)",
              file=sys.stderr)  # fmt: skip
        args.jobs = cores
    # weights: beyond these a term swamps every other (1e300 overflowed the loss after a minute of training)
    for name, top in (("eta_lambda", 1e3), ("beta", 100.0)):
        value = getattr(args, name, None)
        if value is not None and not (math.isfinite(value) and 0 <= value <= top):
            raise ConfigError(f"--{name.replace('_', '-')}", name, f"a finite number in [0, {top:g}]", value)
    for option in ("out", "days", "folder", "model"):
        value = getattr(args, option, None)
        if value is None:
            continue
        path = Path(value)
        writes_a_file = args.command == "network" and option == "out"
        if writes_a_file and path.is_dir():
            raise UetaError(f"{path}: --out: expected a .net.xml file, found a folder")
        above = path.parents if writes_a_file else [path, *path.parents]
        blocker = next((p for p in above if p.exists() and not p.is_dir()), None)
        if blocker is not None:
            label = "FOLDER" if option == "folder" else f"--{option}"
            found = "found a file" if blocker == path else f"{blocker} is a file"
            raise UetaError(f"{path}: {label}: expected a folder, {found}")


def output_folder(args: argparse.Namespace) -> Path | None:
    """The folder a command writes into, locked for the length of the run (``network`` writes one file)."""
    if args.command == "network":
        return None
    if args.command == "eval-eta":
        return eval_eta_out(args)
    folder = getattr(args, "folder", None) or getattr(args, "out", None)
    return None if folder is None else Path(folder)


# OS errors a user fixes by naming another folder: no permission, a read-only file system, a file in the way
UNWRITABLE = (errno.EACCES, errno.EPERM, errno.EROFS, errno.ENOTDIR, errno.EEXIST)


def unwritable(args: argparse.Namespace, exc: OSError) -> str | None:
    """The one line for an OS error on a folder the user named (or on a path it could not touch at all);
    None: another error, a bug's, which keeps its traceback."""
    from ueta_sumo.fileio import lock_path

    if exc.errno not in UNWRITABLE or exc.filename is None:
        return None
    failed = Path(os.fsdecode(exc.filename)).absolute()
    named = {"--out": output_folder(args) if args.command != "network" else None}
    named |= {"--days": getattr(args, "days", None), "FOLDER": getattr(args, "folder", None)}  # both written into
    for label, value in named.items():
        if value is None:
            continue
        path = Path(value).absolute()
        # the folder itself, a file in it, a folder above it that mkdir made, or its lock file beside it
        if failed == path or path in failed.parents or failed in path.parents or failed == lock_path(path):
            where = "" if failed == path else f" on {failed}"
            return f"{value}: {label}: not writable ({exc.strerror}{where}); expected a folder this user can write"
    if exc.errno in (errno.EACCES, errno.EPERM, errno.EROFS):
        return f"{failed}: {exc.strerror}"
    return None


def main(argv: Sequence[str] | None = None) -> int:
    from ueta_sumo.fileio import folder_lock

    args = build_parser().parse_args(argv)
    try:
        check_common(args)
        folder = output_folder(args)
        if folder is None:
            return int(args.func(args))
        with folder_lock(folder):
            return int(args.func(args))
    except UetaError as exc:
        print(f"ueta: error: {exc}", file=sys.stderr)
        return 2
    except OSError as exc:
        line = unwritable(args, exc)
        if line is None:
            raise
        print(f"ueta: error: {line}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("ueta: interrupted; finished files are complete, rerun to resume", file=sys.stderr, flush=True)
        sys.stdout.flush()
        # leave now: waiting at exit on a worker pool's threads could hang (its workers were stopped)
        os._exit(130)


if __name__ == "__main__":
    sys.exit(main())
