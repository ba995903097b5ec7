"""A trained UETA model on disk: the network's weights, its observation normalisation, and acting with it.

``policy.pt`` holds only tensors (loaded with ``weights_only=True``); ``policy.json``
holds the shapes, the environment settings the model was trained with and the
running mean and variance of the global features.
"""

from __future__ import annotations

import json
import math
from dataclasses import asdict, dataclass, replace
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np
import numpy.typing as npt
import torch

from ueta_sumo.env.observation import CANDIDATE_FEATURES, FEATURE_BOUND, GLOBAL_FEATURES, TIME_SCALE_S
from ueta_sumo.errors import UetaError
from ueta_sumo.rl.network import CandidatePolicy, FrozenPolicy
from ueta_sumo.scenario.manifest import file_sha256

WEIGHTS, META = "policy.pt", "policy.json"
CLIP_OBS = 10.0


@dataclass(frozen=True)
class ModelMeta:
    top_k: int
    candidate_rule: str
    riders_per_order: int
    hidden: int
    global_mean: tuple[float, ...]
    global_var: tuple[float, ...]
    extra: dict[str, Any]
    epsilon: float = 1e-8  # added to the variance before dividing (VecNormalize's epsilon at training)
    inject: bool = False  # the ETA head's predictions feed the next observations (trained with λ_η > 0)
    # it decides where Pareto and pareto-admit differ and follows them elsewhere (a recipe commit 12c0d19 still has)
    contested_only: bool = False
    weights_sha256: str = ""  # policy.pt's sha256 when it was written, checked when it is read ("": an older model)


def spaces(top_k: int) -> tuple[gym.spaces.Dict, gym.spaces.Discrete]:
    obs = gym.spaces.Dict(
        {
            "candidates": gym.spaces.Box(-FEATURE_BOUND, FEATURE_BOUND, (top_k, len(CANDIDATE_FEATURES)), np.float32),
            "global": gym.spaces.Box(-FEATURE_BOUND, FEATURE_BOUND, (len(GLOBAL_FEATURES),), np.float32),
        }
    )
    return obs, gym.spaces.Discrete(top_k + 1)


def make_policy_net(top_k: int, hidden: int, lr: float = 3e-4) -> CandidatePolicy:
    obs, act = spaces(top_k)
    return CandidatePolicy(obs, act, lambda _: lr, hidden=hidden)


def normalise_global(glob: npt.NDArray[np.float32], meta: ModelMeta) -> npt.NDArray[np.float32]:
    mean, var = np.asarray(meta.global_mean), np.asarray(meta.global_var)
    scaled = (glob - mean) / np.sqrt(var + meta.epsilon)
    out: npt.NDArray[np.float32] = np.clip(scaled, -CLIP_OBS, CLIP_OBS).astype(np.float32)
    return out


def save_model(folder: Path, policy: CandidatePolicy, meta: ModelMeta) -> None:
    from ueta_sumo.fileio import atomic_path, write_text_atomic

    folder.mkdir(parents=True, exist_ok=True)
    # through a file object: torch names the archive's records after a path it is given (here a temporary
    # one), so the same weights would differ byte for byte, and an evaluation tells a model by its bytes
    with atomic_path(folder / WEIGHTS) as tmp, tmp.open("wb") as fh:
        torch.save({k: v.detach().cpu() for k, v in policy.state_dict().items()}, fh)
    meta = replace(meta, weights_sha256=file_sha256(folder / WEIGHTS))
    write_text_atomic(folder / META, json.dumps(asdict(meta), indent=2, default=str) + "\n")


class UetaModel:
    """A loaded model: ``act(observation, mask)`` is the masked argmax of its logits.

    It acts with a numpy snapshot of the policy's weights taken here (:class:`FrozenPolicy`);
    ``policy`` stays the torch network, for training and for its distribution.
    """

    def __init__(self, policy: CandidatePolicy, meta: ModelMeta) -> None:
        self.policy = policy.eval()
        self.meta = meta
        self._frozen = FrozenPolicy(self.policy)

    @classmethod
    def load(cls, folder: Path, flag: str = "--rl-model") -> UetaModel:
        """Raises UetaError (one line, naming the file and ``flag``, the option that named the folder) for a
        missing, corrupt or mismatched model."""
        meta_path, weights_path = folder / META, folder / WEIGHTS
        for path in (meta_path, weights_path):
            if not path.is_file():
                raise UetaError(f"{path}: {flag}: expected a folder written by `ueta train-rl`")
        try:
            meta = ModelMeta(**json.loads(meta_path.read_text()))
        except (json.JSONDecodeError, TypeError) as exc:
            raise UetaError(f"{meta_path}: not a UETA model description ({exc})") from None
        n = len(GLOBAL_FEATURES)
        for name in ("global_mean", "global_var"):  # the normalisation of the global features it was trained with
            values = getattr(meta, name)
            numbers = isinstance(values, list | tuple) and len(values) == n
            fine = numbers and all(
                isinstance(v, int | float) and math.isfinite(v) and (name == "global_mean" or v >= 0) for v in values
            )
            if not fine:
                what = "finite numbers" if name == "global_mean" else "finite variances >= 0"
                raise UetaError(f"{meta_path}: field '{name}': expected {n} {what} (one per global feature), "
                                f"got {values!r}")  # fmt: skip
        if meta.weights_sha256 and file_sha256(weights_path) != meta.weights_sha256:
            raise UetaError(f"{weights_path}: {flag}: not the file that was written (its sha256 differs from "
                            f"field 'weights_sha256' of {META}): damaged or replaced; restore it or "
                            "train again")  # fmt: skip
        torch.set_num_threads(1)  # it acts in numpy (FrozenPolicy); torch threads would only crowd the workers
        try:
            state = torch.load(weights_path, map_location="cpu", weights_only=True)
            policy = make_policy_net(meta.top_k, meta.hidden)
            policy.load_state_dict(state)
        except Exception as exc:  # torch raises many kinds for a damaged or foreign file
            raise UetaError(f"{weights_path}: corrupt or not this model's weights ({type(exc).__name__})") from None
        return cls(policy, meta)

    def logits(self, obs: dict[str, npt.NDArray[np.float32]]) -> npt.NDArray[np.float64]:
        return self.evaluate(obs, with_eta=False)[0]

    def evaluate(self, obs: dict[str, npt.NDArray[np.float32]], with_eta: bool = True) -> tuple[
            npt.NDArray[np.float64], npt.NDArray[np.float64] | None, npt.NDArray[np.float64] | None]:  # fmt: skip
        """One forward pass: the K + 1 logits and (with ``with_eta``) the ETA head's μ and σ of every
        candidate's delivery, in seconds from now."""
        if obs["candidates"].shape != (self.meta.top_k, len(CANDIDATE_FEATURES)):
            raise UetaError(
                f"UETA model: field 'observation': expected {self.meta.top_k} candidates of "
                f"{len(CANDIDATE_FEATURES)} features, got {obs['candidates'].shape}"
            )
        logits, eta = self._frozen(obs["candidates"], normalise_global(obs["global"], self.meta), with_eta)
        out: npt.NDArray[np.float64] = logits.astype(np.float64)
        if eta is None:
            return out, None, None
        mu, log_sigma = (x.astype(np.float64) for x in eta)
        return out, mu * TIME_SCALE_S, np.exp(log_sigma) * TIME_SCALE_S

    def act(self, obs: dict[str, npt.NDArray[np.float32]], mask: npt.NDArray[np.bool_]) -> int | None:
        """The best valid action, or None when the model cannot act (non-finite scores)."""
        return best_valid(self.logits(obs), mask)


def best_valid(scores: npt.NDArray[np.float64], mask: npt.NDArray[np.bool_]) -> int | None:
    """The masked argmax of ``scores``; None when a valid action's score is not finite."""
    if not np.all(np.isfinite(scores[mask])):
        return None
    return int(np.argmax(np.where(mask, scores, -math.inf)))
