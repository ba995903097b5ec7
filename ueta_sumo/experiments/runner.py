"""Running episodes: one world per (scale, seed), every episode on it, results written as they finish.

Each finished episode is one JSON file ``episodes/<setting>__<scale>__<method>__<seed>.json``
written atomically; a rerun skips the episodes that have one, so an interrupted
evaluation resumes without recomputing anything. Each file records the sha256 of every
input its result depends on (:func:`episode_inputs`: the day's tables, manifest and
traces, the planning days' traces, the models): one whose inputs have changed since
(an edited ``orders.csv``, another ``policy.json``) is made again, and the run says so.
"""

from __future__ import annotations

import functools
import json
import math
import time
from collections.abc import Iterator, Sequence
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

from ueta_sumo.cluster import LOCAL, Backend
from ueta_sumo.env.dispatch_env import DispatchEnv, EnvConfig
from ueta_sumo.errors import ConfigError, ScenarioError, SimulationError
from ueta_sumo.experiments.spec import Setting
from ueta_sumo.fileio import write_text_atomic
from ueta_sumo.methods import make_method
from ueta_sumo.policies.base import env_config_for
from ueta_sumo.scenario.manifest import file_sha256
from ueta_sumo.sim.hindsight import play_hindsight
from ueta_sumo.sim.kpis import episode_kpis
from ueta_sumo.sim.live import LiveSimulator
from ueta_sumo.sim.realised import RealisedTimes, noise_delta
from ueta_sumo.sim.world import World, load_world, with_fleet
from ueta_sumo.workers import run_parallel

# SUMO's own dispatchers (live world only), by method name
SUMO_METHODS = {f"sumo-{name}": name for name in ("greedy", "greedyClosest", "greedyShared", "routeExtension")}
HINDSIGHT = "hindsight"  # the reference with perfect information (``ueta bound``; replay world only)
READY_SUFFIX = "@ready"  # e.g. "pareto@ready": the policy told of each order at its ready time, as SUMO's are


@dataclass(frozen=True)
class EpisodeKey:
    """One episode; ``variant`` tells apart results of different trained models of one method."""

    setting: Setting
    scale: str
    method: str
    seed: int
    variant: str = ""

    @property
    def file_name(self) -> str:
        method = f"{self.method}-{self.variant}" if self.variant else self.method
        return f"{self.setting.name}__{self.scale}__{method}__{self.seed}.json"


# the files of a day an episode reads (the scenario's, then its traces), and of the models
DAY_FILES = ("scenario.toml", "orders.csv", "riders.csv", "incidents.csv", "background.rou.xml",
             "conditions.add.xml", "traces/edges.parquet", "traces/traversals.parquet")  # fmt: skip
RL_FILES, ETA_FILES = ("policy.pt", "policy.json"), ("ensemble.pt", "ensemble.json")
INPUTS = "inputs"  # the episode file's field: {what: sha256}


@dataclass(frozen=True)
class LearnedModels:
    """Trained parts an evaluation may use: the ETA model the dispatcher plans on, UETA's policy."""

    eta_model: Path | None = None
    rl_model: Path | None = None
    rl_fallback: str = "greedy"  # UETA's fall-back when its model cannot act (Algorithm 2, line 19)


def run_episode(
    world: World, config: EnvConfig, method: str, seed: int, rl_model: Path | None = None,
    rl_fallback: str = "greedy",
) -> dict[str, float]:  # fmt: skip
    """One episode of ``method`` on ``world``, scored with both yardsticks (the same for every method)."""
    return play_episode(world, config, method, seed, rl_model, rl_fallback)[1]


def play_episode(
    world: World, config: EnvConfig, method: str, seed: int, rl_model: Path | None = None,
    rl_fallback: str = "greedy",
) -> tuple[DispatchEnv | None, dict[str, float]]:  # fmt: skip
    """:func:`run_episode`, also returning the finished environment (its simulator's records and traversals;
    None for SUMO's own dispatchers and the hindsight reference, which run without one).

    ``seed`` keys the day's common random numbers, so every method evaluated with it
    shares its draws. A policy with its own candidate generation (the Ablation's kernel
    β, UETA's candidate rule) gets an environment that uses it; the yardsticks do not change.
    """
    if method in SUMO_METHODS:
        return None, play_sumo_dispatcher(world, config, SUMO_METHODS[method], seed)
    if method == HINDSIGHT:
        if config.world != "replay":
            raise ConfigError("--methods", "method", "the hindsight reference in the replay world only", method)
        return None, play_hindsight(world, config.sim, seed, noise_delta(config.noise), config.hindsight,
                                    config.outcome, config.horizon_s, config.dispatch_period_s)  # fmt: skip
    if method.endswith(READY_SUFFIX):  # the policy in the live world, told of each order at its ready time
        if config.world != "sumo":
            raise ConfigError("--methods", "method", f"{method!r} only in the live world (--world sumo)", method)
        method, config = method.removesuffix(READY_SUFFIX), replace(config, reveal="ready")
    policy = make_method(method, seed, rl_model, rl_fallback)
    # policies read what they need from the Decision; no observation is encoded they would not use
    config = replace(env_config_for(policy, config), observe=False)
    env = DispatchEnv(world, config)
    try:
        return env, _play(env, policy, config, seed)
    finally:
        env.close()  # a live episode ends its SUMO run (libsumo allows one per process)


def check_outcome(step_credits: float, from_records: float, day: str) -> None:
    """The step credits and the return computed from the records are the same number, two ways; a
    difference is a bug in the environment's credit (a real check: ``python -O`` keeps it)."""
    if not abs(step_credits - from_records) <= 1e-6 * max(1.0, abs(step_credits)):
        raise SimulationError(f"{day}: the outcome return paid as step rewards ({step_credits:.6f}) differs from "
                              f"the one computed from the order records ({from_records:.6f})")  # fmt: skip


def _play(env: DispatchEnv, policy: Any, config: EnvConfig, seed: int) -> dict[str, float]:
    env.reset(seed=seed)
    algorithm1, outcome, steps = 0.0, 0.0, 0
    decision_ms: list[float] = []
    env_step_ms: list[float] = []
    done = False
    while not done:
        started = time.perf_counter()
        action = policy.act(env.decision())
        decision_ms.append(env.candidates_ms + 1e3 * (time.perf_counter() - started))
        started = time.perf_counter()
        _, _, done, _, info = env.step(action)
        env_step_ms.append(1e3 * (time.perf_counter() - started) - env.step_candidates_ms - env.step_plan_ms)
        algorithm1 += info["reward_algorithm1"]
        outcome += info["reward_outcome"]
        steps += 1
    assert env.sim is not None
    # an epoch planner's work (reopt, ortools) is a decision of its own (taken out of the step times)
    kpis = episode_kpis(env.sim, decision_ms + env.epoch_plan_ms, env_step_ms, config.outcome)
    check_outcome(outcome, kpis["outcome_return"], env.sim.world.name)
    fallbacks = float(getattr(policy, "fallbacks", 0))
    cut = [e.cut_short for e in env.reopt_stats]
    extra = {"reopt_cut_share": float(sum(cut)) / len(cut)} if cut else {}  # epochs the budget cut short
    if config.ortools is not None and env.epoch_plan_ms:  # epochs whose search the time guard, not its limit, ended
        guard = 0.95 * config.ortools.time_cap_ms
        extra["ortools_cut_share"] = float(sum(ms >= guard for ms in env.epoch_plan_ms)) / len(env.epoch_plan_ms)
    if isinstance(env.sim, LiveSimulator):
        env.sim.close()  # SUMO writes the background's traversals when it ends
        extra["riders_left_sumo"] = float(len(env.sim.run.left))
        extra["orders_dropped_by_sumo"] = float(len(env.sim.run.dropped))
        extra["traffic_tt_change"] = env.sim.traffic_change()
    return {"reward": algorithm1, "steps": float(steps), "fallbacks": fallbacks, **kpis, **extra}


def play_sumo_dispatcher(world: World, config: EnvConfig, algorithm: str, seed: int) -> dict[str, float]:
    """One live episode dispatched by SUMO's own ``algorithm``, scored by the same KPI code.

    Nobody plans here: SUMO assigns and routes, and every order is known to it from its
    ready time (see :mod:`ueta_sumo.sumo.live`). There is no Algorithm 1 reward (it is a
    function of planned insertions) and no quote or leg forecast.
    """
    if config.world != "sumo":
        raise ConfigError("--methods", "method", f"SUMO's {algorithm!r} only in the live world (--world sumo)",
                          algorithm)  # fmt: skip
    realised = RealisedTimes(world.truth, 0.0)  # unused: SUMO makes every travel time
    sim = LiveSimulator(world, realised, config.sim, seed, dispatcher=algorithm,
                        dispatch_period_s=config.dispatch_period_s, gui=config.gui)  # fmt: skip
    try:
        period = config.dispatch_period_s
        while not sim.done():
            sim.advance(min(sim.now + period, sim.end_s))
    finally:
        sim.close()
    kpis = episode_kpis(sim, (), (), config.outcome)
    return {"reward": math.nan, "steps": 0.0, "fallbacks": 0.0, **kpis, "riders_left_sumo": float(len(sim.run.left)),
            "traffic_tt_change": sim.traffic_change()}  # fmt: skip


def episode_inputs(day: Path, training: Sequence[Path], method: str, models: LearnedModels) -> dict[str, str]:
    """The sha256 of every file an episode of ``method`` on ``day`` depends on, by a name that says which:
    the day's files, each planning day's traces, and the models the method reads."""
    files = {f"day/{name}": day / name for name in DAY_FILES if (day / name).exists()}
    files |= {f"planning day {t.name}/traces/edges.parquet": t / "traces" / "edges.parquet" for t in training}
    if models.rl_model is not None and method == "ueta":
        files |= {f"--rl-model/{name}": models.rl_model / name for name in RL_FILES}
    if models.eta_model is not None:
        files |= {f"--eta-model/{name}": models.eta_model / name for name in ETA_FILES}
    return {name: file_sha256(path) for name, path in files.items()}


def changed_input(recorded: object, now: dict[str, str]) -> str | None:
    """The first input whose sha256 differs from the one recorded (None: the same inputs)."""
    if not isinstance(recorded, dict):
        return "every input (the episode was made before inputs were recorded)"
    return next((name for name in sorted({*recorded, *now}) if recorded.get(name) != now.get(name)), None)


def setting_config(base: EnvConfig, setting: Setting, world: World) -> EnvConfig:
    return replace(base, noise=setting.noise, horizon_s=world.horizon_s * setting.horizon_fraction)


def setting_world(world: World, setting: Setting) -> World:
    """The world of a setting: with a tight fleet, only the first riders of the day work."""
    return with_fleet(world, setting.fleet_fraction)


def build_world(day: Path, training: Sequence[Path], eta_model: Path | None = None) -> World:
    """The world of ``day``; with ``eta_model`` the dispatcher plans on that learned ETA model."""
    world = load_world(day, training)
    if eta_model is None:
        return world
    from ueta_sumo.eta import require_learn

    require_learn()
    from ueta_sumo.eta.provider import GnnPlanner  # torch only when a model is asked for

    return replace(world, planner=GnnPlanner.from_folder(eta_model, day, world.network))


@functools.lru_cache(maxsize=2)
def _cached_world(day: Path, training: tuple[Path, ...], eta_model: Path | None) -> World:
    """A worker keeps the last worlds it built: consecutive episodes of one world share it."""
    return build_world(day, training, eta_model)


def episode_row(
    day: Path, training: tuple[Path, ...], key: EpisodeKey, base: EnvConfig, models: LearnedModels
) -> dict[str, Any]:
    """One episode's result row (in a worker process)."""
    world = _cached_world(day, training, models.eta_model)
    world = setting_world(world, key.setting)
    started = time.perf_counter()
    result = run_episode(world, setting_config(base, key.setting, world), key.method, key.seed, models.rl_model,
                         models.rl_fallback)  # fmt: skip
    wall = time.perf_counter() - started  # a timing column: machine-dependent, like decision_ms
    return {"setting": key.setting.name, "scale": key.scale, "method": key.method, "seed": key.seed, **result,
            "wall_s": wall}  # fmt: skip


def store_row(out: Path, key: EpisodeKey, row: dict[str, Any]) -> None:
    write_text_atomic(out / key.file_name, json.dumps(row, sort_keys=True) + "\n")


def run_and_store(
    day: Path, training: tuple[Path, ...], key: EpisodeKey, base: EnvConfig, out: Path, models: LearnedModels,
    inputs: dict[str, str] | None = None,
) -> EpisodeKey:  # fmt: skip
    """One episode (in a local worker process); its result file, with the ``inputs`` it was made from, is
    written atomically when it finishes."""
    store_row(out, key, {**episode_row(day, training, key, base, models), INPUTS: inputs or {}})
    return key


def episode_on_ray(
    day: bytes, day_inside: str, training: bytes, training_inside: tuple[str, ...], key: EpisodeKey,
    base: EnvConfig, policy: bytes | None, rl_fallback: str = "greedy",
) -> dict[str, Any]:  # fmt: skip
    """One episode on a Ray worker, from bundles (no shared file system): its row goes back to the driver."""
    from ueta_sumo.cluster import unpacked

    days, trained = unpacked(day), unpacked(training)
    models = LearnedModels(rl_model=None if policy is None else unpacked(policy) / "rl", rl_fallback=rl_fallback)
    return episode_row(days / day_inside, tuple(trained / t for t in training_inside), key, base, models)


def _run_episodes_on_ray(
    todo: Sequence[EpisodeKey],
    days: dict[tuple[str, int], Path],
    training: dict[str, list[Path]],
    base: EnvConfig,
    out: Path,
    models: LearnedModels,
    jobs: int,
    backend: Backend,
    inputs: dict[EpisodeKey, dict[str, str]],
) -> Iterator[EpisodeKey]:
    """The episodes on Ray: each world's files put once into the object store, rows written here."""
    from ueta_sumo.cluster import connect, pack_days, pack_folder, run_on_ray

    if models.eta_model is not None:
        raise ConfigError("--backend", "backend", "local with --eta-model (its planner reads the days' folders)",
                          backend.name)  # fmt: skip
    ray = connect(backend, jobs)
    day_refs: dict[tuple[str, int], tuple[Any, str]] = {}
    train_refs: dict[str, tuple[Any, tuple[str, ...]]] = {}
    for k in todo:
        if (k.scale, k.seed) not in day_refs:
            bundle = pack_days([days[(k.scale, k.seed)]])
            day_refs[(k.scale, k.seed)] = (ray.put(bundle.data), bundle.days[0])
        if k.scale not in train_refs:
            bundle = pack_days(training[k.scale])
            train_refs[k.scale] = (ray.put(bundle.data), bundle.days)
    policy = None if models.rl_model is None else ray.put(pack_folder(models.rl_model, "rl"))
    tasks = [(*day_refs[(k.scale, k.seed)], *train_refs[k.scale], k, base, policy, models.rl_fallback) for k in todo]
    labels = [f"episode {k.setting.name}/{k.scale}/{k.method}/{k.seed}" for k in todo]
    written: set[str] = set()
    for index, row in run_on_ray(episode_on_ray, tasks, labels, backend, jobs):
        key = todo[index]
        if key.file_name in written:  # a result that arrives twice is written once
            continue
        store_row(out, key, {**row, INPUTS: inputs[key]})
        written.add(key.file_name)
        yield key


def run_episodes(
    keys: Sequence[EpisodeKey],
    days: dict[tuple[str, int], Path],
    training: dict[str, list[Path]],
    base: EnvConfig,
    out: Path,
    jobs: int = 2,
    show_progress: bool = True,
    models: LearnedModels | None = None,
    backend: Backend = LOCAL,
) -> None:
    """Run the episodes that have no result file in ``out`` yet, ``jobs`` at a time, world by world
    (on Ray with ``backend``: the driver writes each result as it comes back)."""
    from tqdm import tqdm

    models = models or LearnedModels()
    out.mkdir(parents=True, exist_ok=True)
    inputs = {k: episode_inputs(days[(k.scale, k.seed)], training[k.scale], k.method, models) for k in keys}
    todo, remade = [], []
    for k in keys:
        row = _read_episode(out / k.file_name)
        changed = None if row is None else changed_input(row.get(INPUTS), inputs[k])
        if row is None or changed is not None:
            todo.append(k)
        if changed is not None:
            remade.append(f"{out / k.file_name} ({changed})")
    if remade:
        print(f"{len(remade)} episode(s) made on other inputs than now are made again, e.g. {remade[0]}")
    todo.sort(key=lambda k: (k.scale, k.seed))
    if backend.is_ray:
        finished = _run_episodes_on_ray(todo, days, training, base, out, models, jobs, backend, inputs)
    else:
        tasks = [(days[(k.scale, k.seed)], tuple(training[k.scale]), k, base, out, models, inputs[k]) for k in todo]
        finished = run_parallel(run_and_store, tasks, jobs)
    with tqdm(total=len(keys), initial=len(keys) - len(todo), desc="episodes", unit="ep",
              disable=not show_progress) as bar:  # fmt: skip
        for done in finished:
            bar.set_postfix(last=f"{done.setting.name}/{done.scale}/{done.method}/{done.seed}")
            bar.update()


def _read_episode(path: Path) -> dict[str, float | str] | None:
    """An episode's result, or None when it is missing or damaged (then it is run again)."""
    try:
        row = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, json.JSONDecodeError):
        return None
    if not isinstance(row, dict) or not isinstance(row.get("outcome_return"), int | float):
        return None  # a result without a number for the yardstick is no result: run again, not dropped later
    return row


def read_episodes(out: Path, keys: Sequence[EpisodeKey]) -> list[dict[str, float | str]]:
    rows = []
    for k in keys:
        row = _read_episode(out / k.file_name)
        if row is None:
            raise ScenarioError(f"{out / k.file_name}: missing or not a readable episode result; rerun to remake it")
        row.pop(INPUTS, None)  # what it was made from, not a result
        rows.append(row)
    return rows
