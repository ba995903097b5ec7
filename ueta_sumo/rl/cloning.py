"""Behaviour cloning: the warm start of PPO from the teacher's demonstrations (:mod:`ueta_sumo.rl.demos`).

The actor is cloned from the teacher's choices (cross-entropy, smoothed so that the clone
keeps some entropy to explore with), the critic fitted to the discounted outcome returns
in the units of the reward normalisation that PPO then uses, and the joint ETA head to the
chosen orders' deliveries (so that what it injects from the first rollout on is a forecast,
not an untrained head's noise). :func:`agreement` measures the clone on held-out rows.
"""

from __future__ import annotations

import math
from typing import cast

import numpy as np
import torch

from ueta_sumo.rl.demos import Demos
from ueta_sumo.rl.eta_head import chosen_eta, gaussian_nll
from ueta_sumo.rl.model import ModelMeta, UetaModel, normalise_global
from ueta_sumo.rl.network import CandidatePolicy

BATCH = 256  # demonstrations per gradient step


def teacher_cross_entropy(policy: CandidatePolicy, features: torch.Tensor, mask: torch.Tensor, action: torch.Tensor,
                          smoothing: float) -> torch.Tensor:  # fmt: skip
    """The actor's mean cross-entropy to the teacher's action, smoothed: the target is 1 − ε on it and ε
    spread over the valid actions (masked actions get none)."""
    logits = policy.mlp_extractor.forward_actor(features)  # type: ignore[operator]
    log_p = torch.log_softmax(logits.masked_fill(~mask, -1e8), dim=1).masked_fill(~mask, 0.0)
    target = smoothing * mask / mask.sum(dim=1, keepdim=True)
    target = target + (1.0 - smoothing) * torch.nn.functional.one_hot(action, mask.shape[1])
    return -(target * log_p).sum(dim=1).mean()


def clone(policy: CandidatePolicy, demos: Demos, train: np.ndarray, meta: ModelMeta, return_scale: float,
          epochs: int, lr: float, seed: int, smoothing: float = 0.0, eta_weight: float = 0.0) -> None:  # fmt: skip
    """Behaviour cloning on the rows ``train`` of ``demos``: the actor (:func:`teacher_cross_entropy`), the
    critic (MSE to the discounted returns over ``return_scale``) and, with ``eta_weight`` > 0, the joint ETA
    head (``eta_weight`` × NLL of the chosen orders' deliveries); ``meta`` normalises the global features."""
    gen = torch.Generator().manual_seed(seed)
    opt = torch.optim.Adam(policy.parameters(), lr=lr)
    idx = np.flatnonzero(train)
    cands = torch.as_tensor(demos.candidates[idx])
    globs = torch.as_tensor(normalise_global(demos.globals_[idx], meta))
    masks = torch.as_tensor(demos.masks[idx])
    actions = torch.as_tensor(demos.actions[idx])
    targets = torch.as_tensor(demos.returns[idx] / return_scale, dtype=torch.float32)
    eta_targets = torch.as_tensor(demos.eta_targets[idx], dtype=torch.float32)
    for _ in range(epochs):
        for batch in torch.randperm(len(idx), generator=gen).split(BATCH):  # type: ignore[no-untyped-call]
            obs = {"candidates": cands[batch], "global": globs[batch]}
            features = cast(torch.Tensor, policy.extract_features(obs, policy.features_extractor))
            imitation = teacher_cross_entropy(policy, features, masks[batch], actions[batch], smoothing)
            values = policy.value_net(policy.mlp_extractor.forward_critic(features)).squeeze(-1)  # type: ignore[arg-type]
            loss = imitation + torch.nn.functional.mse_loss(values, targets[batch])
            labelled = batch[torch.isfinite(eta_targets[batch])]
            if eta_weight > 0 and labelled.numel():
                mu, log_sigma = chosen_eta(policy, {"candidates": cands[labelled], "global": globs[labelled]},
                                           actions[labelled])  # fmt: skip
                loss = loss + eta_weight * gaussian_nll(mu, log_sigma, eta_targets[labelled])
            opt.zero_grad()
            loss.backward()  # type: ignore[no-untyped-call]
            opt.step()


def agreement(model: UetaModel, demos: Demos, rows: np.ndarray) -> float:
    """Share of the recorded decisions in ``rows`` on which the model picks the teacher's action."""
    idx = np.flatnonzero(rows)
    same = [
        model.act({"candidates": demos.candidates[i], "global": demos.globals_[i]}, demos.masks[i]) == demos.actions[i]
        for i in idx
    ]
    return float(np.mean(same)) if same else math.nan
