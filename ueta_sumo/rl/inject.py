"""Inject (Algorithm 2, line 12) during PPO's rollouts, as a VecEnv wrapper rather than a fork of sb3.

sb3 chooses the actions and steps the vectorised environment; between the two, this
wrapper runs the policy's joint ETA head on the observation the actions were chosen
from and hands each environment the prediction for its chosen candidate
(:meth:`~ueta_sumo.env.dispatch_env.DispatchEnv.inject`). Evaluation does the same
through :class:`~ueta_sumo.rl.policy.UetaPolicy`, from the same forward pass.
"""

from __future__ import annotations

from typing import Any, cast

import numpy as np
import torch
from stable_baselines3.common.vec_env import VecEnv, VecEnvWrapper

from ueta_sumo.env.observation import TIME_SCALE_S
from ueta_sumo.rl.network import CandidatePolicy


class InjectVecEnv(VecEnvWrapper):  # type: ignore[misc]
    """Wraps the (normalised) training VecEnv; ``policy`` is set once the model exists (None: no injection)."""

    def __init__(self, venv: VecEnv) -> None:
        super().__init__(venv)
        self.policy: CandidatePolicy | None = None
        self._obs: dict[str, np.ndarray] | None = None
        self.injected = 0

    def reset(self) -> Any:
        obs = self.venv.reset()
        self._obs = cast(dict[str, np.ndarray], obs)  # the dispatch observation is a dict
        return obs

    def step_async(self, actions: np.ndarray) -> None:
        if self.policy is not None and self._obs is not None:
            k = int(self._obs["candidates"].shape[1])
            obs = {name: torch.as_tensor(value, device=self.policy.device) for name, value in self._obs.items()}
            with torch.no_grad():
                mu, log_sigma = self.policy.eta(obs)
            for i, action in enumerate(np.asarray(actions).reshape(-1)):
                if int(action) < k:
                    delivery_s = float(mu[i, action]) * TIME_SCALE_S
                    sigma_s = float(log_sigma[i, action].exp()) * TIME_SCALE_S
                    self.venv.env_method("inject", int(action), delivery_s, sigma_s, indices=[i])
                    self.injected += 1
        self.venv.step_async(actions)

    def step_wait(self) -> Any:
        obs, rewards, dones, infos = self.venv.step_wait()
        # after an episode's end, the next one's first observation (sb3 resets by itself)
        self._obs = cast(dict[str, np.ndarray], obs)
        return obs, rewards, dones, infos
