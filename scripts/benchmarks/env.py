"""Benchmark of the dispatch environment: steps per second under a random masked policy.

    python scripts/benchmarks/env.py --scale main --days runs/days [--rl-model runs/ueta_main]

Uses day 0 of ``--days/<scale>`` as the world and days 1000–1009 as its planning
tables (made with SUMO if missing). One step is one decision: a policy act plus the
environment's step (assignment, candidate refresh, and time advancing when due).
The last line is JSON with ``steps_per_s`` and, per policy, decision latency (its
candidates plus its choice, as ``decision_ms`` in episodes.csv), the choice alone (what
the policy adds to the candidate refresh that every method pays: for UETA, encoding the
observation and one forward pass) and step latency.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from common import emit, scale_network

from ueta_sumo.env.dispatch_env import DispatchEnv, EnvConfig
from ueta_sumo.methods import make_method
from ueta_sumo.pipeline import day_folder, make_days
from ueta_sumo.policies.base import Policy, env_config_for
from ueta_sumo.policies.heuristics import Greedy, Pareto, RandomPolicy
from ueta_sumo.seeds import PLANNING_DAYS, TRAINING_SEED_BASE
from ueta_sumo.sim.world import load_world
from ueta_sumo.sumo.network import default_network_path


def measure(env: DispatchEnv, policy: Policy, seed: int) -> tuple[int, float, list[float], list[float], list[float]]:
    """Steps, wall seconds, per-step latency (act + step), per-decision latency (candidates + act)
    and the choice alone (act)."""
    env.reset(seed=seed)
    latencies: list[float] = []
    decisions: list[float] = []
    choices: list[float] = []
    steps, done = 0, False
    started = time.perf_counter()
    while not done:
        t = time.perf_counter()
        action = policy.act(env.decision())
        choices.append(1e3 * (time.perf_counter() - t))
        decisions.append(env.candidates_ms + choices[-1])
        _, _, done, _, _ = env.step(action)
        latencies.append(1e3 * (time.perf_counter() - t))
        steps += 1
    return steps, time.perf_counter() - started, latencies, decisions, choices


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--scale", default="small")
    parser.add_argument("--days", type=Path, default=Path("runs/days"))
    parser.add_argument("--episodes", type=int, default=10)
    parser.add_argument("--rl-model", type=Path, help="also measure UETA with this model (its own candidates)")
    parser.add_argument("--out", type=Path)
    args = parser.parse_args()

    config, _ = scale_network(args.scale)
    folder = args.days / config.name
    training = [TRAINING_SEED_BASE + k for k in range(PLANNING_DAYS)]
    make_days(config, default_network_path(config.name), [0, *training], folder, show_progress=False)
    world = load_world(day_folder(folder, 0), [day_folder(folder, s) for s in training])
    result: dict[str, object] = {"scale": args.scale, "episodes": args.episodes}
    policies: list[tuple[str, Policy]] = [("random", RandomPolicy(seed=0)), ("greedy", Greedy()), ("pareto", Pareto())]
    if args.rl_model:
        policies.append(("ueta", make_method("ueta", 0, args.rl_model)))
    for name, policy in policies:
        env = DispatchEnv(world, env_config_for(policy, EnvConfig()))
        measure(env, policy, seed=99)  # warm-up: numba's cached kernel is loaded on first use
        runs = [measure(env, policy, seed=s) for s in range(args.episodes)]
        steps = sum(r[0] for r in runs)
        wall = sum(r[1] for r in runs)
        lat = np.concatenate([r[2] for r in runs])
        decision = np.concatenate([r[3] for r in runs])
        choice = np.concatenate([r[4] for r in runs])
        result[name] = {
            "steps": steps,
            "steps_per_s": steps / wall,
            "step_ms_p50": float(np.percentile(lat, 50)),
            "step_ms_p99": float(np.percentile(lat, 99)),
            "decision_ms_p50": float(np.percentile(decision, 50)),
            "decision_ms_p99": float(np.percentile(decision, 99)),
            "choice_ms_p50": float(np.percentile(choice, 50)),
            "choice_ms_p99": float(np.percentile(choice, 99)),
        }
        print(f"{args.scale} {name}: {steps / wall:.0f} steps/s, decision (candidates + choice) p50 "
              f"{np.percentile(decision, 50):.2f} ms, p99 {np.percentile(decision, 99):.2f} ms; the choice alone "
              f"p50 {np.percentile(choice, 50):.2f} ms, p99 {np.percentile(choice, 99):.2f} ms")  # fmt: skip
    if args.rl_model:
        result["ueta_forward"] = forward_ratio(DispatchEnv(world, env_config_for(policies[-1][1], EnvConfig())),
                                               policies[-1][1], args.scale)  # fmt: skip
    result["steps_per_s"] = result["random"]["steps_per_s"]  # type: ignore[index]
    emit(result, args.out)


def forward_ratio(env: DispatchEnv, policy: Policy, scale: str) -> dict[str, float]:
    """UETA's forward pass in numpy (what it acts with) against the torch network's (the reference), on the
    observations of one episode, timed alternately in this process."""
    import torch

    from ueta_sumo.rl.model import normalise_global

    model = policy.model  # type: ignore[attr-defined]
    env.reset(seed=0)
    observations, done = [], False
    while not done:
        decision = env.decision()
        if decision.observation is not None:
            observations.append(decision.observation)
        _, _, done, _, _ = env.step(policy.act(decision))
    times: dict[str, list[float]] = {"numpy": [], "torch": []}
    for obs in observations:
        t = time.perf_counter()
        model.evaluate(obs, with_eta=False)
        times["numpy"].append(1e3 * (time.perf_counter() - t))
        t = time.perf_counter()
        batch = {"candidates": torch.as_tensor(obs["candidates"][None]),
                 "global": torch.as_tensor(normalise_global(obs["global"], model.meta)[None])}  # fmt: skip
        with torch.inference_mode():
            model.policy.mlp_extractor.forward_actor(model.policy.features_extractor(batch))[0].double().numpy()
        times["torch"].append(1e3 * (time.perf_counter() - t))
    out = {f"{k}_ms_{q}": float(np.percentile(v, q)) for k, v in times.items() for q in (50, 99)}
    out["ratio_p50"] = out["torch_ms_50"] / out["numpy_ms_50"]
    print(f"{scale} ueta forward pass on {len(observations)} observations: numpy p50 {out['numpy_ms_50']:.3f} / "
          f"p99 {out['numpy_ms_99']:.3f} ms, torch p50 {out['torch_ms_50']:.3f} / p99 {out['torch_ms_99']:.3f} ms "
          f"({out['ratio_p50']:.1f}x at p50)")  # fmt: skip
    return out


if __name__ == "__main__":
    main()
