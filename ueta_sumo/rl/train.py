"""Training UETA (``ueta train-rl``): clone a heuristic, then MaskablePPO on the outcome reward.

``ueta train-rl --scale S --out DIR [--quick]`` runs :func:`train_rl`, which composes the
steps that live in their own modules:

1. **Days** (:mod:`~ueta_sumo.rl.config`). Training days are seeds 2000… (never the planning
   days 1000–1009 behind the planner's tables, never the evaluated days 0–9), validation days
   2100…. Each episode draws a day and a fleet (``fleets``: the normal and the tight fleet).
2. **Warm start** (:mod:`~ueta_sumo.rl.demos`, :mod:`~ueta_sumo.rl.cloning`). The teacher, Pareto
   (thesis, Algorithm 2) or ``--teacher pareto-admit`` (Pareto that refuses what the yardstick
   prices below a rejection), plays every training day on the same *spread* candidates; the actor
   is cloned from its choices, the critic fitted to the discounted outcome returns and the joint
   ETA head to the deliveries. The agreement with the teacher on a held-out day is in ``bc.json``.
3. **PPO** (:mod:`~ueta_sumo.rl.ppo`, :mod:`~ueta_sumo.rl.eta_head`): MaskablePPO over ``n_envs``
   processes, the ETA head's predictions injected in the rollouts and the head fitted after each
   (``--eta-lambda 0``: neither), TensorBoard logs, a checkpoint at every evaluation, between two
   rollouts (:mod:`~ueta_sumo.rl.checkpoints`, :mod:`~ueta_sumo.rl.resume`): an interrupted run
   resumes from its last one, and a run asked for more steps trains on, both to the bit as the
   run never stopped.
4. **Learning curve** (:mod:`~ueta_sumo.rl.curve`). Every evaluation, the greedy policy plays the
   validation days in every fleet; its outcome return is plotted against Pareto's (and the
   teacher's) on the same days.
5. **The model kept** (:mod:`~ueta_sumo.rl.selection`) is the evaluation with the best validation
   return: the clone, a checkpoint, or the last policy (also kept in ``last/``).

Steps have different durations (assignments take no time, a ``wait`` 30 s); we do not
discount by elapsed time: the yardstick is the undiscounted episode return, and γ per
step close to 1 (0.999) keeps the credit of a delivery, a few hundred steps after its
assignment, nearly whole.
"""

from __future__ import annotations

import contextlib
import json
import time
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any, cast

import torch

from ueta_sumo.errors import UetaError
from ueta_sumo.policies.heuristics import Pareto
from ueta_sumo.rl.checkpoints import LAST, checkpoint_steps, resumable_checkpoint, saved_checkpoints
from ueta_sumo.rl.checkpoints import write_checkpoint_model as write_checkpoint_model  # (the scripts' import)
from ueta_sumo.rl.config import TEACHERS, RLConfig, day_seeds, made_as, rl_config, run_settings
from ueta_sumo.sim.world import World

RL_CONFIG, SUMMARY, CLONED = "rl_config.json", "training.json", "bc.json"  # a run folder's records


@dataclass(frozen=True)
class RunDays:
    """The days of a run, as folders (what the training processes load) and as worlds (played here)."""

    planning: list[Path]
    train: list[Path]
    train_worlds: list[World]  # every training day in every fleet, fleet by fleet (a world's day: index mod days)
    val_worlds: list[World]  # the same for the validation days
    coverage: dict[str, Any]  # how the training days' loads cover the validation days' (validation.load_coverage)


def train_rl(scale: str, out: Path, days_root: Path, quick: bool = False, jobs: int = 2,
             overrides: dict[str, Any] | None = None, network: Path | None = None) -> dict[str, Any]:  # fmt: skip
    """The whole training run (see the module docstring); returns the summary written to ``training.json``.

    ``network``: the scale's network if not the repository's ``networks/<scale>.net.xml`` (a Ray
    worker's unpacked copy)."""
    from ueta_sumo.rl import require_rl

    require_rl()
    from ueta_sumo.config import load_config
    from ueta_sumo.fileio import write_text_atomic
    from ueta_sumo.rl.ppo import run_ppo, training_env
    from ueta_sumo.rl.validation import heuristic_level

    torch.set_num_threads(1)
    cfg = rl_config(quick, overrides)
    settings = run_settings(scale, cfg)
    finished = finished_run(out, cfg, settings)
    if finished is not None:
        return finished
    scale_config = load_config(scale)
    days = run_days(scale_config, network, cfg, days_root, jobs)
    out.mkdir(parents=True, exist_ok=True)
    started = time.perf_counter()
    norm = training_env(cfg, days.train, days.planning)
    try:
        model, resumed, bc_agreement, wall_s = start_model(cfg, norm, out, days, scale_config, settings, jobs)
        # (written once the checkpoint resumed is checked: a refused resume leaves the folder as it was)
        write_text_atomic(out / RL_CONFIG, json.dumps(settings, indent=2) + "\n")
        started -= wall_s  # the curve's clock goes on from its checkpoint
        # the evaluation's Pareto (its own candidates), and the teacher where it is not Pareto (a line on the
        # curve: has PPO added to the clone?)
        pareto_level = heuristic_level(Pareto(), days.val_worlds)
        teacher = TEACHERS[cfg.teacher]()
        teacher_level = None if cfg.teacher == "pareto" else heuristic_level(teacher, days.val_worlds)
        run_ppo(cfg, model, norm, out, days.val_worlds, started, pareto_level, resumed)
    except BaseException:  # an interrupted or refused run leaves no training processes behind
        with contextlib.suppress(Exception):  # (after Ctrl-C they may be gone already)
            norm.close()
        raise
    summary: dict[str, Any] = {
        "scale": scale, "wall_s": round(time.perf_counter() - started, 1), "timesteps": int(model.num_timesteps),
        "fleets": list(cfg.fleets), "injected_in_rollouts": injected(model), "bc_agreement": bc_agreement,
        "pareto_validation": pareto_level, "teacher": cfg.teacher, "teacher_validation": teacher_level,
        "teacher_level_of": teacher.name, "load_coverage": days.coverage,
    }  # fmt: skip
    return finish(cfg, model, norm, out, days, summary)


def start_model(cfg: RLConfig, norm: Any, out: Path, days: RunDays, scale_config: Any, settings: dict[str, Any],
                jobs: int) -> tuple[Any, Any, float, float]:  # fmt: skip
    """The model PPO starts from: the newest checkpoint's, or a new one cloned from the teacher. Returns it, the
    run's state saved with the checkpoint (None for a new one), the clone's agreement with the teacher, and
    the wall time of the curve's last point kept (0 for a new one)."""
    from ueta_sumo.rl.curve import CURVE, cut_curve_at
    from ueta_sumo.rl.ppo import resumed_model

    checkpoint = resumable_checkpoint(out)
    if checkpoint is None:
        (out / CURVE).unlink(missing_ok=True)  # a point whose checkpoint's writing was cut
        model, bc_agreement = warm_start(cfg, norm, out, days, scale_config, settings, jobs)
        return model, None, bc_agreement, 0.0
    print(f"resuming from {checkpoint}")  # the clone is in the checkpoint: no demonstrations to collect again
    model, resumed = resumed_model(cfg, checkpoint, norm, out)  # (its files checked before the curve is cut)
    wall_s = cut_curve_at(out / CURVE, checkpoint_steps(checkpoint))
    return model, resumed, json.loads((out / CLONED).read_text())["agreement"], wall_s


def injected(model: Any) -> int:
    """The ETA head's predictions injected in the rollouts (0 with ``eta_lambda = 0``)."""
    from ueta_sumo.rl.inject import InjectVecEnv

    return cast(InjectVecEnv, model.get_env()).injected


def finished_run(out: Path, cfg: RLConfig, settings: dict[str, Any]) -> dict[str, Any] | None:
    """The summary of this run if ``out`` holds it finished; None where there is training to do. Checkpoints
    resume only their own run, which may be given more steps (its curve goes on), never fewer."""
    previous = out / RL_CONFIG
    if not previous.is_file() or not saved_checkpoints(out):
        return None
    made_for = int(made_as(previous, settings, "the checkpoints", out)["timesteps"])
    if made_for > cfg.timesteps:
        raise UetaError(f"{previous}: field 'timesteps': the checkpoints there are of a run of {made_for} steps, "
                        f"this run asks {cfg.timesteps}; ask at least {made_for} or use another --out")  # fmt: skip
    if made_for < cfg.timesteps or not (out / SUMMARY).is_file():
        return None
    print(f"{out} holds this run, finished: kept as it is")
    return cast(dict[str, Any], json.loads((out / SUMMARY).read_text()))


def run_days(scale_config: Any, network: Path | None, cfg: RLConfig, days_root: Path, jobs: int) -> RunDays:
    """Make (or reuse) the run's days under ``days_root`` and load them."""
    from ueta_sumo.pipeline import day_folder, make_days
    from ueta_sumo.rl.validation import load_coverage
    from ueta_sumo.sim.world import load_world, with_fleet
    from ueta_sumo.sumo.network import scale_network

    folder = days_root / scale_config.name
    make_days(scale_config, network or scale_network(scale_config), day_seeds(cfg), folder, jobs=jobs)
    planning_seeds, train_seeds, val_seeds = cfg.seed_groups()
    planning = [day_folder(folder, s) for s in planning_seeds]
    train = [day_folder(folder, s) for s in train_seeds]
    day_worlds = [load_world(d, planning) for d in train]
    val_day_worlds = [load_world(day_folder(folder, s), planning) for s in val_seeds]
    coverage = load_coverage(day_worlds, val_day_worlds)
    print(f"orders a day: training days {'–'.join(map(str, coverage['train_orders']))}, validation days "
          f"{'–'.join(map(str, coverage['val_orders']))} ({coverage['val_days_heavier_than_every_train_day']} "
          f"of {len(val_seeds)} heavier than every training day)")  # fmt: skip
    return RunDays(planning, train, [with_fleet(w, f) for f in cfg.fleets for w in day_worlds],
                   [with_fleet(w, f) for f in cfg.fleets for w in val_day_worlds], coverage)  # fmt: skip


def warm_start(cfg: RLConfig, norm: Any, out: Path, days: RunDays, scale_config: Any, settings: dict[str, Any],
               jobs: int) -> tuple[Any, float]:  # fmt: skip
    """The teacher's play (reused where it was made with these settings), a new PPO model whose policy is
    cloned from it, and the clone's agreement with the teacher on the held-out training day."""
    from ueta_sumo.fileio import write_text_atomic
    from ueta_sumo.rl.cloning import agreement, clone
    from ueta_sumo.rl.demos import demos_made, teacher_demos
    from ueta_sumo.rl.eta_head import eta_fit
    from ueta_sumo.rl.model import UetaModel
    from ueta_sumo.rl.network import CandidatePolicy
    from ueta_sumo.rl.ppo import new_model, start_normalisation

    print(f"behaviour cloning: {cfg.teacher} on {len(days.train)} training day(s) × {len(cfg.fleets)} fleet(s)")
    demos = teacher_demos(out, demos_made(scale_config, settings), days.train_worlds, cfg.env_config(), cfg.gamma,
                          cfg.teacher, jobs)  # fmt: skip
    held_out = demos.held_out(len(days.train))
    glob_mean, glob_var, return_scale = start_normalisation(norm, demos)
    cloned_meta = cfg.model_meta(glob_mean, glob_var)
    model = new_model(cfg, norm, out)
    policy = cast(CandidatePolicy, model.policy)
    clone(policy, demos, ~held_out, cloned_meta, return_scale, cfg.bc_epochs, cfg.bc_lr, cfg.seed, cfg.bc_smoothing,
          eta_weight=cfg.eta_lambda)  # fmt: skip
    bc_agreement = agreement(UetaModel(policy, cloned_meta), demos, held_out)
    head = eta_fit(policy, demos, held_out, cloned_meta)
    model.policy.train()
    write_text_atomic(out / CLONED, json.dumps({"agreement": bc_agreement, "decisions": int(held_out.sum()),
                                                **head}) + "\n")  # fmt: skip
    print(
        f"cloned: agrees with {cfg.teacher} on {bc_agreement:.1%} of {int(held_out.sum())} held-out decisions; "
        f"ETA head MAE {head['head_mae_min']:.2f} min against the planner's {head['planner_mae_min']:.2f} min"
    )
    return model, bc_agreement


def finish(cfg: RLConfig, model: Any, norm: Any, out: Path, days: RunDays, summary: dict[str, Any]) -> dict[str, Any]:
    """After PPO: the last policy saved (its level is the curve's last point, a checkpoint too), the model
    kept chosen, ``training.json`` and the curve's plot written. Returns the summary."""
    from ueta_sumo.fileio import write_text_atomic
    from ueta_sumo.rl.curve import CURVE, last_level, plot_curve
    from ueta_sumo.rl.model import save_model
    from ueta_sumo.rl.selection import keep_best

    meta = cfg.model_meta(norm.obs_rms["global"].mean, norm.obs_rms["global"].var)
    meta = replace(meta, extra={"scale": summary["scale"], "train_seeds": cfg.seed_groups()[1],
                                "eta_lambda": cfg.eta_lambda, "timesteps": int(model.num_timesteps),
                                "bc_agreement": summary["bc_agreement"]})  # fmt: skip
    save_model(out / LAST, model.policy, meta)
    model.get_env().close()
    summary["ueta_validation"] = last_level(out / CURVE)
    summary["kept"] = keep_best(out)
    write_text_atomic(out / SUMMARY, json.dumps(summary, indent=2) + "\n")
    teacher = summary["teacher_validation"]
    levels = {} if teacher is None else {summary["teacher_level_of"]: teacher["outcome_return"]}
    plot_curve(out / CURVE, out / "learning_curve.png", levels)
    return summary
