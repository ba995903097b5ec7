"""The candidate-scoring policy: one shared network scores every candidate, ``wait`` has its own logit.

Built into sb3-contrib's :class:`MaskableActorCriticPolicy` through its two seams, not a fork:

* :class:`CandidateEncoder` (the features extractor) embeds every candidate row with one
  shared MLP and pools the valid rows (masked mean) with the global features into a
  context vector: permutation-equivariant in the candidates.
* :class:`CandidateHeads` (the ``mlp_extractor``) gives the actor K + 1 logits — each
  candidate scored from its embedding and the context, ``wait`` from the context — and
  the critic the context. The policy's ``action_net`` is the identity, so the logits
  reach the masked categorical unchanged (masked candidates get zero probability).
* The joint ETA head of Algorithm 2 (lines 10–15) reads the same embedding and context
  and predicts (Ê, log Σ̂) of a candidate's delivery time, in units of 10 minutes from now.
  Ê is a correction to the planner's own forecast (the row's ``eta_to_delivery``): an
  untrained head forecasts what the planner does, so what it injects is never noise.
"""

from __future__ import annotations

from typing import Any

import gymnasium as gym
import numpy as np
import torch
from sb3_contrib.common.maskable.policies import MaskableActorCriticPolicy
from stable_baselines3.common.torch_layers import BaseFeaturesExtractor
from torch import nn

from ueta_sumo.env.observation import CANDIDATE_FEATURES

PLANNER_ETA = CANDIDATE_FEATURES.index("eta_to_delivery")  # the planner's delivery forecast, 10-min units
LOG_SIGMA_RANGE = (-5.0, 3.0)  # the ETA head's log σ is clamped to this (σ from 4 s to 3.3 h)


def _mlp(n_in: int, hidden: int, n_out: int) -> nn.Sequential:
    return nn.Sequential(
        nn.Linear(n_in, hidden), nn.Tanh(), nn.Linear(hidden, hidden), nn.Tanh(), nn.Linear(hidden, n_out)
    )


class CandidateEncoder(BaseFeaturesExtractor):
    """(B, K, F) candidates and (B, G) globals → concatenated (B, K·H) embeddings and (B, H) context."""

    def __init__(self, observation_space: gym.spaces.Dict, hidden: int = 64) -> None:
        k, f = observation_space["candidates"].shape  # type: ignore[misc,index]
        g = observation_space["global"].shape[0]  # type: ignore[index]
        super().__init__(observation_space, features_dim=(k + 1) * hidden)
        self.k, self.hidden = int(k), hidden
        self.embed = _mlp(int(f), hidden, hidden)
        self.context = _mlp(hidden + int(g), hidden, hidden)

    def forward(self, obs: dict[str, torch.Tensor]) -> torch.Tensor:  # type: ignore[override]
        cands, glob = obs["candidates"], obs["global"]
        valid = cands[..., :1]  # the "valid" column (see ueta_sumo.env.observation)
        h = self.embed(cands) * valid
        pooled = h.sum(dim=1) / valid.sum(dim=1).clamp(min=1.0)
        c = self.context(torch.cat([pooled, glob], dim=1))
        return torch.cat([h.flatten(1), c], dim=1)


def split_features(features: torch.Tensor, k: int, hidden: int) -> tuple[torch.Tensor, torch.Tensor]:
    """The encoder's output back into (B, K, H) embeddings and (B, H) context."""
    return features[:, : k * hidden].reshape(-1, k, hidden), features[:, k * hidden :]


class CandidateHeads(nn.Module):
    """The actor's K + 1 logits, the critic's latent, and the ETA head, from the encoder's output."""

    def __init__(self, k: int, hidden: int) -> None:
        super().__init__()
        self.k, self.hidden = k, hidden
        self.latent_dim_pi = k + 1
        self.latent_dim_vf = hidden
        self.score = _mlp(2 * hidden, hidden, 1)
        self.wait = _mlp(hidden, hidden, 1)
        self.critic = nn.Sequential(nn.Linear(hidden, hidden), nn.Tanh())
        self.eta = _mlp(2 * hidden, hidden, 2)

    def _pairs(self, features: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        h, c = split_features(features, self.k, self.hidden)
        return torch.cat([h, c[:, None, :].expand(-1, self.k, -1)], dim=2), c

    def forward_actor(self, features: torch.Tensor) -> torch.Tensor:
        pairs, c = self._pairs(features)
        logits: torch.Tensor = torch.cat([self.score(pairs).squeeze(-1), self.wait(c)], dim=1)
        return logits

    def forward_critic(self, features: torch.Tensor) -> torch.Tensor:
        latent: torch.Tensor = self.critic(split_features(features, self.k, self.hidden)[1])
        return latent

    def forward(self, features: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        return self.forward_actor(features), self.forward_critic(features)

    def forward_eta(self, features: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """(B, K) correction to the planner's mean, and log-std, of each candidate's delivery time (10-min units)."""
        out = self.eta(self._pairs(features)[0])
        return out[..., 0], out[..., 1].clamp(*LOG_SIGMA_RANGE)


class CandidatePolicy(MaskableActorCriticPolicy):
    """MaskablePPO's actor-critic with the candidate-scoring encoder and heads."""

    def __init__(self, *args: Any, hidden: int = 64, **kwargs: Any) -> None:
        self._hidden = hidden
        kwargs.setdefault("features_extractor_class", CandidateEncoder)
        kwargs.setdefault("features_extractor_kwargs", {"hidden": hidden})
        kwargs.setdefault("ortho_init", False)  # the heads' own init; sb3's gains assume flat MLPs
        super().__init__(*args, **kwargs)

    def _build_mlp_extractor(self) -> None:
        k = int(self.observation_space["candidates"].shape[0])  # type: ignore[index]
        self.mlp_extractor = CandidateHeads(k, self._hidden)  # type: ignore[assignment]

    def _build(self, lr_schedule: Any) -> None:
        super()._build(lr_schedule)
        self.action_net = nn.Identity()  # the heads already produce one logit per action
        self.optimizer = self.optimizer_class(self.parameters(), lr=lr_schedule(1), **self.optimizer_kwargs)  # type: ignore[call-arg]

    def _get_constructor_parameters(self) -> dict[str, Any]:
        data = super()._get_constructor_parameters()
        data["hidden"] = self._hidden
        return data

    def eta(self, obs: dict[str, torch.Tensor]) -> tuple[torch.Tensor, torch.Tensor]:
        """The joint ETA head on an observation batch: (B, K) μ and log σ (10-minute units from now)."""
        return self.eta_from(obs, self.features_extractor(obs))

    def eta_from(self, obs: dict[str, torch.Tensor], features: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """:meth:`eta` from the encoder's output already computed (one forward pass for acting and forecasting)."""
        correction, log_sigma = self.mlp_extractor.forward_eta(features)  # type: ignore[operator]
        return obs["candidates"][..., PLANNER_ETA] + correction, log_sigma


class FrozenPolicy:
    """The trained network's inference in numpy, for acting one decision at a time.

    A forward pass of :class:`CandidatePolicy` for one observation is ~15 small matrix
    products; torch spends most of its time there in per-call overhead, numpy a fraction of it
    (``scripts/benchmarks/env.py`` measures both). The weights are a snapshot taken at
    construction: build a new one after training further. ``tests/test_rl.py`` checks it
    against the torch forward pass, so a change to the network above must be made here too.
    """

    def __init__(self, policy: CandidatePolicy) -> None:
        encoder, heads = policy.features_extractor, policy.mlp_extractor
        self._embed, self._context = _frozen(encoder.embed), _frozen(encoder.context)  # type: ignore[arg-type]
        self._score, self._wait, self._eta = (_frozen(m) for m in (heads.score, heads.wait, heads.eta))  # type: ignore[union-attr,arg-type]

    def __call__(self, cands: np.ndarray, glob: np.ndarray, with_eta: bool) -> tuple[
            np.ndarray, tuple[np.ndarray, np.ndarray] | None]:  # fmt: skip
        """(K, F) candidates and (G,) normalised globals → K + 1 logits, and the ETA head's (μ, log σ)."""
        valid = cands[:, :1]
        h = _run(self._embed, cands) * valid
        pooled = h.sum(axis=0) / max(float(valid.sum()), 1.0)
        c = _run(self._context, np.concatenate([pooled, glob]))
        pairs = np.concatenate([h, np.broadcast_to(c, h.shape)], axis=1)
        logits = np.concatenate([_run(self._score, pairs)[:, 0], _run(self._wait, c)])
        if not with_eta:
            return logits, None
        eta = _run(self._eta, pairs)
        return logits, (cands[:, PLANNER_ETA] + eta[:, 0], np.clip(eta[:, 1], *LOG_SIGMA_RANGE))


Layers = list[tuple[np.ndarray, np.ndarray] | None]  # (Wᵀ, b) of a Linear, None for a Tanh


def _frozen(mlp: nn.Sequential) -> Layers:
    layers: Layers = []
    for module in mlp:
        if isinstance(module, nn.Linear):
            layers.append((module.weight.detach().numpy().T.copy(), module.bias.detach().numpy().copy()))
        elif isinstance(module, nn.Tanh):
            layers.append(None)
        else:
            raise TypeError(f"FrozenPolicy: no numpy version of {type(module).__name__}")
    return layers


def _run(layers: Layers, x: np.ndarray) -> np.ndarray:
    for layer in layers:
        x = np.tanh(x) if layer is None else x @ layer[0] + layer[1]
    return x
