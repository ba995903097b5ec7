"""The ``ueta`` command line: its arguments, checked, and each command's errors as one line.

What each command does is in :mod:`ueta_sumo.commands`.

Every :class:`~ueta_sumo.errors.UetaError` becomes one line on stderr and exit
status 2, and so does an OS error on a folder the user named (not writable, a file in
the way); anything else is a bug and keeps its traceback.
"""

from __future__ import annotations

import argparse
import errno
import math
import os
import sys
from collections.abc import Sequence
from pathlib import Path
from typing import TypeAlias

from ueta_sumo.commands import (
    DEMO_SEEDS,
    cmd_bound,
    cmd_calibrate,
    cmd_eval_eta,
    cmd_evaluate,
    cmd_mdrp,
    cmd_network,
    cmd_run,
    cmd_scenario,
    cmd_simulate,
    cmd_train_eta,
    cmd_train_rl,
    eval_eta_out,
)
from ueta_sumo.config import SCALES
from ueta_sumo.errors import UetaError


def add_backend(p: argparse.ArgumentParser) -> None:
    p.add_argument("--backend", choices=("local", "ray"), default="local",
                   help="local processes (default), or Ray: a cluster, or a local Ray (the 'ray' extra)")  # fmt: skip
    p.add_argument("--ray-address", help="with --backend ray: the cluster to join (default: start a local Ray)")


# what add_subparsers returns (argparse has no public name for it; subscripted for the type checker only)
Subcommands: TypeAlias = "argparse._SubParsersAction[argparse.ArgumentParser]"


def add_many_days(p: argparse.ArgumentParser) -> None:
    p.add_argument("--many-days", action="store_true", help="allow more than 10,000 days in --seeds")


def add_time_limit(p: argparse.ArgumentParser) -> None:
    p.add_argument("--solutions", type=int, default=100,
                   help="the hindsight reference's budget: OR-Tools solutions per solve, the same plan on any "
                   "machine (default 100)")  # fmt: skip
    p.add_argument("--time-limit", type=float, default=600.0,
                   help="a guard on the hindsight reference's wall time per day, seconds (default 600); a solve "
                   "it ends is counted in hindsight_cut")  # fmt: skip


def _add_network(sub: Subcommands, scale_help: str) -> None:
    """`ueta network`."""
    p = sub.add_parser("network", help="generate a grid network with netgenerate")
    p.add_argument("--scale", required=True, help=scale_help)
    p.add_argument("--out", type=Path, help="output .net.xml (default networks/<scale>.net.xml)")
    p.set_defaults(func=cmd_network)


def _add_scenario(sub: Subcommands, scale_help: str) -> None:
    """`ueta scenario`."""
    p = sub.add_parser("scenario", help="write a scenario folder (background demand, orders, riders)")
    p.add_argument("--scale", required=True, help=scale_help)
    p.add_argument("--seed", type=int, required=True, help="the day's seed; same seed, same scenario")
    p.add_argument("--out", type=Path, required=True, help="scenario folder to write")
    p.add_argument("--network", type=Path, help="network to use (default networks/<scale>.net.xml)")
    p.add_argument("--force", action="store_true", help="replace an existing scenario")
    p.set_defaults(func=cmd_scenario)


def _add_simulate(sub: Subcommands, scale_help: str) -> None:
    """`ueta simulate`."""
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


def _add_evaluate(sub: Subcommands) -> None:
    """`ueta evaluate`."""
    p = sub.add_parser("evaluate", help="run experiment groups A-E and write tables, tests and plots")
    p.add_argument(
        "--experiment", default="all", help="all, or some of final,runtime,noise,ablation,random,routing,admission"
    )
    p.add_argument(
        "--settings",
        help="only these settings of the groups (e.g. final: the final group's normal fleet, not its tight one); "
        "the rest can follow into the same --out later (default: all)",
    )
    p.add_argument("--methods", help="only these methods of the groups (e.g. pareto,sumo-greedyShared), with the "
                   "comparisons among them; the rest can follow into the same --out later (default: all)")  # fmt: skip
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
    p.add_argument("--leg-overhead", type=float, default=0.0,
                   help="with --world sumo: seconds added to every planned leg, what riders lose at a stop "
                   "that traffic does not (learn it on planning days: scripts/studies/leg_overhead.py)")  # fmt: skip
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


def _add_bound(sub: Subcommands) -> None:
    """`ueta bound`."""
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


def _add_train_eta(sub: Subcommands, scale_help: str) -> None:
    """`ueta train-eta`."""
    p = sub.add_parser("train-eta", help="train the GNN ETA ensemble and score it against the baselines")
    p.add_argument("--scale", required=True, help=scale_help)
    p.add_argument("--out", type=Path, required=True, help="model folder (checkpoint, metrics, report)")
    p.add_argument("--days", type=Path, default=Path("runs/days"), help="where days are made (default runs/days)")
    p.add_argument("--quick", action="store_true", help="a small, fast configuration (3 days, 2 members)")
    p.add_argument("--train-seeds", help="training days instead of 1000-1009 (e.g. 1000-1009,1012-1031)")
    p.add_argument("--jobs", type=int, default=2, help="processes and threads (default 2)")
    p.set_defaults(func=cmd_train_eta)


def _add_eval_eta(sub: Subcommands) -> None:
    """`ueta eval-eta`."""
    p = sub.add_parser("eval-eta", help="score a trained ETA ensemble on its test days or any folder of days")
    p.add_argument("--model", type=Path, required=True, help="a folder written by train-eta")
    p.add_argument("--days", type=Path, help="a folder of simulated days (day_<seed>/) to score; default: the "
                   "model's own test days")  # fmt: skip
    p.add_argument("--scale", help="the model's scale (default: the one it was trained for)")
    p.add_argument("--out", type=Path, help="report folder (default: the model folder, or <model>/eval_<days>)")
    p.add_argument("--calibration-seeds", help="more days (1000…, neither trained nor tested on) to calibrate "
                   "the intervals by regime on, with the validation days (e.g. 1012-1019)")  # fmt: skip
    p.add_argument("--jobs", type=int, default=2, help="processes and threads (default 2)")
    p.set_defaults(func=cmd_eval_eta)


def _add_train_rl(sub: Subcommands, scale_help: str) -> None:
    """`ueta train-rl`."""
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


def _add_calibrate(sub: Subcommands, scale_help: str) -> None:
    """`ueta calibrate`."""
    p = sub.add_parser("calibrate", help="measure a scale's world against real operations (Pareto only)")
    p.add_argument("--scale", required=True, help=scale_help)
    p.add_argument("--seeds", default="4000-4019", help="calibration days (default 4000-4019; never 0-999)")
    add_many_days(p)
    p.add_argument("--days", type=Path, default=Path("runs/days"), help="where days are made (default runs/days)")
    p.add_argument("--out", type=Path, required=True, help="folder for calibration.csv and calibration.md")
    p.add_argument("--jobs", type=int, default=2, help="SUMO runs in parallel (default 2)")
    p.set_defaults(func=cmd_calibrate)


def _add_mdrp(sub: Subcommands) -> None:
    """`ueta mdrp`."""
    p = sub.add_parser("mdrp", help="Grubhub's MDRP instances: solve, check, score (the field's shared yardstick)")
    p.add_argument("instances", nargs="+", type=Path,
                   help="instance folders, or folders of them (a clone's public_instances)")  # fmt: skip
    p.add_argument(
        "--methods",
        default="greedy,pareto,reopt",
        help="comma-separated, of greedy, pareto, reopt, ortools (default greedy,pareto,reopt)",
    )
    p.add_argument("--out", type=Path, required=True, help="folder for the solutions and results.csv")
    p.add_argument("--evaluator", type=Path,
                   help="the official evaluator, MDRP_code/compute_performance_summary.py of a clone of "
                   "grubhub/mdrplib: every solution is checked with it too, and its figures must agree")  # fmt: skip
    p.set_defaults(func=cmd_mdrp)


def _add_run(sub: Subcommands, scale_help: str) -> None:
    """`ueta run`."""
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


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="ueta", description="ETA-aware dispatch on SUMO-simulated traffic.")
    sub = parser.add_subparsers(dest="command", required=True)
    scale_help = f"one of {', '.join(SCALES)}, or a path to a scale .toml"

    _add_network(sub, scale_help)
    _add_scenario(sub, scale_help)
    _add_simulate(sub, scale_help)
    _add_evaluate(sub)
    _add_bound(sub)
    _add_train_eta(sub, scale_help)
    _add_eval_eta(sub)
    _add_train_rl(sub, scale_help)
    _add_calibrate(sub, scale_help)
    _add_mdrp(sub)
    _add_run(sub, scale_help)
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
        if exc.errno in (errno.ENOSPC, errno.EDQUOT):  # a full disk (writes through file objects name no file)
            where = exc.filename or output_folder(args) or "the output folder"
            print(f"ueta: error: {where}: no space left on device; free some or use another --out, then rerun "
                  "(finished files are complete and are kept)", file=sys.stderr)  # fmt: skip
            return 2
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
