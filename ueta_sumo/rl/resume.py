"""What a run resumes from besides SB3's zip, in a file that cannot run code (``.npz`` read without pickle).

A checkpoint falls between two rollouts (:mod:`~ueta_sumo.rl.ppo`), and the run after it
depends on more than the weights and the optimiser SB3 saves: the random generators
(numpy's, torch's and Python's, which sample the actions and shuffle the minibatches),
VecNormalize's running returns, the observation each env was left at, the joint ETA head's
labels and its generator, and each env's episode so far (played again on resume:
:meth:`~ueta_sumo.rl.training_env.DayPoolEnv.replay`). With all of them a resumed run is
the run that was not stopped, to the bit. The normalisation statistics, which every
checkpoint needs (the model kept may be any of them), are a file of their own.
"""

from __future__ import annotations

import json
import random
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import torch

from ueta_sumo.errors import UetaError

OBS_KEYS = ("candidates", "global")


def write_npz(path: Path, arrays: dict[str, np.ndarray]) -> None:
    """``arrays`` as ``path`` (whole or not at all)."""
    from ueta_sumo.fileio import atomic_path

    with atomic_path(path) as tmp, tmp.open("wb") as fh:
        np.savez_compressed(fh, allow_pickle=False, **arrays)  # (the labels' candidate rows are mostly padding)


def read_npz(path: Path, names: tuple[str, ...]) -> dict[str, np.ndarray]:
    """The arrays ``names`` of ``path``, read without pickle; a missing or damaged file is one line."""
    try:
        with np.load(path, allow_pickle=False) as data:
            return {name: data[name] for name in names}
    except (OSError, ValueError, KeyError) as exc:
        raise UetaError(f"{path}: unreadable ({exc}); delete {path.parent} to start over") from None


STATS = ("obs_mean", "obs_var", "obs_count", "ret_mean", "ret_var", "ret_count", "returns")


def write_stats(path: Path, norm: Any) -> None:
    """VecNormalize's statistics: the global features' and the returns' (and each env's running return)."""
    obs, ret = norm.obs_rms["global"], norm.ret_rms
    write_npz(path, {"obs_mean": obs.mean, "obs_var": obs.var, "obs_count": np.array(obs.count, np.float64),
                     "ret_mean": ret.mean, "ret_var": ret.var, "ret_count": np.array(ret.count, np.float64),
                     "returns": norm.returns})  # fmt: skip


def read_stats(path: Path) -> dict[str, np.ndarray]:
    return read_npz(path, STATS)


def load_stats(path: Path, norm: Any) -> None:
    """Put :func:`write_stats`'s statistics back into ``norm``."""
    stats = read_stats(path)
    obs, ret = norm.obs_rms["global"], norm.ret_rms
    obs.mean, obs.var, obs.count = stats["obs_mean"], stats["obs_var"], float(stats["obs_count"])
    ret.mean, ret.var, ret.count = stats["ret_mean"], stats["ret_var"], float(stats["ret_count"])
    norm.returns = stats["returns"]


@dataclass(frozen=True)
class RunState:
    """The state of a run between two rollouts that SB3's zip and the statistics do not hold."""

    last_obs: dict[str, np.ndarray]  # the (normalised) observation each env was left at
    episode_starts: np.ndarray  # whether that observation began an episode
    labels: tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]  # the ETA head's: candidates, global, action, target
    torch_rng: np.ndarray
    numpy_rng: np.ndarray  # MT19937's key; the rest of numpy's state is in ``info``
    info: dict[str, Any]  # JSON: numpy's and Python's generators, the head's, the envs' episodes, injections
    source: Path | None = None  # the file it was read from


def capture(model: Any, norm: Any, eta_head: Any) -> RunState:
    """The run's state now (between two rollouts)."""
    labels = eta_head.labels
    k, f = model.observation_space["candidates"].shape
    g = model.observation_space["global"].shape[0]
    _, key, pos, has_gauss, cached = np.random.get_state()
    version, python_state, gauss_next = random.getstate()
    info = {"numpy_rng": [int(pos), int(has_gauss), float(cached)], "python_rng": [version, list(python_state),
            gauss_next], "head_rng": eta_head.rng.bit_generator.state, "episodes": norm.env_method("episode"),
            "injected": int(model.get_env().injected)}  # fmt: skip
    return RunState(
        last_obs={name: np.asarray(model._last_obs[name]) for name in OBS_KEYS},
        episode_starts=np.asarray(model._last_episode_starts, dtype=bool),
        labels=(np.asarray([b[0]["candidates"] for b in labels], np.float32).reshape(-1, k, f),
                np.asarray([b[0]["global"] for b in labels], np.float32).reshape(-1, g),
                np.asarray([b[1] for b in labels], np.int64), np.asarray([b[2] for b in labels], np.float64)),
        torch_rng=torch.get_rng_state().numpy().copy(), numpy_rng=np.asarray(key), info=info,
    )  # fmt: skip


NAMES = ("obs_candidates", "obs_global", "episode_starts", "label_candidates", "label_global", "label_action",
         "label_target", "torch_rng", "numpy_rng", "info")  # fmt: skip


def write_state(path: Path, state: RunState) -> None:
    arrays = [state.last_obs["candidates"], state.last_obs["global"], state.episode_starts, *state.labels,
              state.torch_rng, state.numpy_rng, np.array(json.dumps(state.info))]  # fmt: skip
    write_npz(path, dict(zip(NAMES, arrays, strict=True)))


def read_state(path: Path) -> RunState:
    data = read_npz(path, NAMES)
    labels = (data["label_candidates"], data["label_global"], data["label_action"], data["label_target"])
    return RunState({"candidates": data["obs_candidates"], "global": data["obs_global"]}, data["episode_starts"],
                    labels, data["torch_rng"], data["numpy_rng"], json.loads(str(data["info"])), path)  # fmt: skip


def restore(state: RunState, model: Any, norm: Any, eta_head: Any) -> None:
    """Put ``state`` back (but the global generators, :func:`restore_rngs`): the envs play their episodes
    again, which must end at the observations saved (a one-line error names the file if they do not)."""
    for i, episode in enumerate(state.info["episodes"]):
        raw = norm.env_method("replay", episode, indices=[i])[0]
        seen = norm.normalize_obs({name: raw[name][None] for name in OBS_KEYS})
        if not all(np.array_equal(seen[name][0], state.last_obs[name][i]) for name in OBS_KEYS):
            raise UetaError(f"{state.source}: env {i}'s episode, played again, does not end where it was saved "
                            "(the days or the code changed since); delete its folder to start over")  # fmt: skip
    model._last_obs = {name: state.last_obs[name].copy() for name in OBS_KEYS}
    model._last_episode_starts = state.episode_starts.copy()
    inject = model.get_env()
    inject._obs, inject.injected = model._last_obs, int(state.info["injected"])
    candidates, glob, action, target = state.labels
    eta_head.labels = [({"candidates": c, "global": g}, int(a), float(t))
                       for c, g, a, t in zip(candidates, glob, action, target, strict=True)]  # fmt: skip
    eta_head.rng.bit_generator.state = state.info["head_rng"]


def restore_rngs(state: RunState) -> None:
    """The global generators as they were (after SB3's load, which seeds them again)."""
    pos, has_gauss, cached = state.info["numpy_rng"]
    np.random.set_state(("MT19937", state.numpy_rng, pos, has_gauss, cached))
    version, python_state, gauss_next = state.info["python_rng"]
    random.setstate((version, tuple(python_state), gauss_next))
    torch.set_rng_state(torch.from_numpy(state.torch_rng.copy()))
