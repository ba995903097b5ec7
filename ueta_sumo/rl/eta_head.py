"""Training the joint ETA head (thesis Algorithm 2, lines 10–15): its NLL on the delivery of the order chosen.

The head is fitted in cloning (on the teacher's play) and then, during PPO, after each
rollout: ``eta_steps`` gradient steps of ``λ_η × NLL`` on the delivery times of the orders
the policy chose (labels arrive when the order is delivered), through the shared encoder.
The PPO and ETA losses are minimised in alternation, not summed in one step (that would
need a fork of sb3's training loop), with PPO's Adam: Adam's steps hardly depend on a
gradient's scale, so λ_η acts as on/off more than as a weight.
"""

from __future__ import annotations

import math
from typing import Any, cast

import numpy as np
import torch
from stable_baselines3.common.callbacks import BaseCallback

from ueta_sumo.env.observation import CANDIDATE_FEATURES, TIME_SCALE_S
from ueta_sumo.rl.demos import Demos
from ueta_sumo.rl.model import ModelMeta, normalise_global
from ueta_sumo.rl.network import CandidatePolicy
from ueta_sumo.rl.training_env import EtaLabel

KEPT_LABELS = 20_000  # the newest labels the head is fitted on during PPO


def gaussian_nll(mu: torch.Tensor, log_sigma: torch.Tensor, target: torch.Tensor) -> torch.Tensor:
    """Mean Gaussian negative log-likelihood (without the constant) of ``target`` under (μ, σ = e^log σ)."""
    return (log_sigma + 0.5 * ((target - mu) / log_sigma.exp()) ** 2).mean()


def chosen_eta(policy: CandidatePolicy, obs: dict[str, torch.Tensor], action: torch.Tensor) -> tuple[
        torch.Tensor, torch.Tensor]:  # fmt: skip
    """The joint ETA head's (μ, log σ) of the chosen candidate of each row."""
    mu, log_sigma = policy.eta(obs)
    return mu.gather(1, action[:, None]).squeeze(1), log_sigma.gather(1, action[:, None]).squeeze(1)


def eta_fit(policy: CandidatePolicy, demos: Demos, rows: np.ndarray, meta: ModelMeta) -> dict[str, float]:
    """The joint ETA head against the planner on the labelled decisions in ``rows``: MAE [min] of the
    chosen order's delivery after the decision, and the head's NLL (10-minute units)."""
    idx = np.flatnonzero(rows & np.isfinite(demos.eta_targets))
    if idx.size == 0:
        return {"head_mae_min": math.nan, "planner_mae_min": math.nan, "head_nll": math.nan, "labels": 0}
    obs = {"candidates": torch.as_tensor(demos.candidates[idx]),
           "global": torch.as_tensor(normalise_global(demos.globals_[idx], meta))}  # fmt: skip
    action = torch.as_tensor(demos.actions[idx])
    target = torch.as_tensor(demos.eta_targets[idx], dtype=torch.float32)
    with torch.no_grad():
        mu, log_sigma = chosen_eta(policy, obs, action)
    planner = demos.candidates[idx, demos.actions[idx], CANDIDATE_FEATURES.index("eta_to_delivery")]
    minutes = TIME_SCALE_S / 60.0
    return {"head_mae_min": float((mu - target).abs().mean()) * minutes,
            "planner_mae_min": float(np.abs(planner - demos.eta_targets[idx]).mean()) * minutes,
            "head_nll": float(gaussian_nll(mu, log_sigma, target)), "labels": int(idx.size)}  # fmt: skip


class EtaHeadSteps(BaseCallback):  # type: ignore[misc]
    """Collects delivery-time labels as they arrive (the training env's ``info["eta_labels"]``); after each
    rollout, ``steps`` steps of ``weight × NLL`` on batches of them, with the policy's optimiser.

    ``norm`` is the VecNormalize the policy sees through: a label's global features were recorded raw and
    are normalised as the policy sees them now."""

    def __init__(self, norm: Any, weight: float, steps: int, batch_size: int, seed: int) -> None:
        super().__init__()
        self.norm, self.weight, self.steps, self.batch_size = norm, weight, steps, batch_size
        self.labels: list[EtaLabel] = []
        self.rng = np.random.default_rng(seed)

    def _on_step(self) -> bool:
        for info in self.locals["infos"]:
            self.labels.extend(info.get("eta_labels", ()))
        self.labels = self.labels[-KEPT_LABELS:]
        return True

    def _on_rollout_end(self) -> None:
        if self.weight <= 0 or len(self.labels) < self.batch_size:
            return
        policy = cast(CandidatePolicy, self.model.policy)
        losses = []
        for _ in range(self.steps):
            pick = self.rng.choice(len(self.labels), self.batch_size, replace=False)
            batch = [self.labels[i] for i in pick]
            obs = {
                "candidates": torch.as_tensor(np.stack([b[0]["candidates"] for b in batch])),
                "global": torch.as_tensor(
                    np.stack([self.norm.normalize_obs({"global": b[0]["global"]})["global"] for b in batch]),
                    dtype=torch.float32,
                ),
            }
            action = torch.as_tensor([b[1] for b in batch])
            target = torch.as_tensor([b[2] for b in batch], dtype=torch.float32)
            nll = gaussian_nll(*chosen_eta(policy, obs, action), target)
            policy.optimizer.zero_grad()
            (self.weight * nll).backward()  # type: ignore[no-untyped-call]
            policy.optimizer.step()
            losses.append(float(nll.detach()))
        self.logger.record("eta/nll", float(np.mean(losses)))
