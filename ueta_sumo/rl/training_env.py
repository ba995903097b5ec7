"""The training environment: a new day per episode, drawn from the training days.

Each reset draws one of the training days (seeds 2000…, never the planning days
1000–1009 behind the planner's tables, never the evaluated days 0–9) and a fleet
(a fraction of the day's riders: the normal and the tight fleet of the evaluation, so
that a short-handed day is not out of distribution for the policy), and runs a
:class:`~ueta_sumo.env.dispatch_env.DispatchEnv` on it with the evaluation's planner,
noise and common random numbers. Worlds are loaded once per process and kept.

It also collects the labels of the joint ETA head: when a candidate is chosen, the
observation and action are kept until the order is delivered; then ``info["eta_labels"]``
carries ``(observation, action, delivery time after the decision in 10-minute units)``.
Labels of orders never delivered are dropped with the episode.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np

from ueta_sumo.env.dispatch_env import DispatchEnv, EnvConfig, Obs
from ueta_sumo.env.observation import TIME_SCALE_S
from ueta_sumo.sim.simulator import OrderStatus
from ueta_sumo.sim.world import World, load_world, with_fleet

EtaLabel = tuple[Obs, int, float]


class DayPoolEnv(gym.Env[Obs, int]):
    metadata = {"render_modes": []}  # noqa: RUF012 — gymnasium's convention

    def __init__(self, days: Sequence[Path], planning_days: Sequence[Path], config: EnvConfig,
                 fleets: Sequence[float] = (1.0,)) -> None:  # fmt: skip
        if not days:
            raise ValueError("DayPoolEnv needs at least one training day")
        if not fleets or not all(0.0 < f <= 1.0 for f in fleets):
            raise ValueError(f"DayPoolEnv: fleets are fractions of the riders in (0, 1], got {list(fleets)}")
        self.fleets = tuple(float(f) for f in fleets)
        self.days = [Path(d) for d in days]
        self.planning_days = [Path(d) for d in planning_days]
        self.config = config
        self._worlds: dict[Path, World] = {}
        self.env = DispatchEnv(self._world(self.days[0]), config)
        self.observation_space = self.env.observation_space
        self.action_space = self.env.action_space
        self._waiting: dict[int, tuple[Obs, int, float]] = {}  # order -> (obs, action, decision time)
        self._obs: Obs | None = None

    def _world(self, day: Path) -> World:
        if day not in self._worlds:
            self._worlds[day] = load_world(day, self.planning_days)
        return self._worlds[day]

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None) -> tuple[Obs, dict[str, Any]]:
        super().reset(seed=seed)
        day = self.days[int(self.np_random.integers(len(self.days)))]
        fleet = self.fleets[int(self.np_random.integers(len(self.fleets)))]
        self.env = DispatchEnv(with_fleet(self._world(day), fleet), self.config)
        obs, info = self.env.reset(seed=int(self.np_random.integers(0, 2**31 - 1)))
        self._waiting = {}
        self._obs = obs
        return obs, {**info, "day": day.name, "fleet": fleet}

    def step(self, action: int) -> tuple[Obs, float, bool, bool, dict[str, Any]]:
        sim = self.env.sim
        assert sim is not None and self._obs is not None
        action = int(action)
        decision = self.env.decision()
        if 0 <= action < decision.n_choices:
            self._waiting[int(decision.candidates.order[action])] = (self._obs, action, sim.now)
        obs, reward, done, truncated, info = self.env.step(action)
        labels: list[EtaLabel] = []
        for order in [o for o in self._waiting if sim.records[o].status == OrderStatus.DELIVERED]:
            seen, chosen, t_decided = self._waiting.pop(order)
            labels.append((seen, chosen, (sim.records[order].t_delivered_s - t_decided) / TIME_SCALE_S))
        self._obs = obs
        return obs, reward, done, truncated, {**info, "eta_labels": labels}

    def inject(self, action: int, delivery_in_s: float, sigma_s: float) -> None:
        self.env.inject(action, delivery_in_s, sigma_s)

    def action_masks(self) -> np.ndarray:
        return self.env.action_masks()

    def decision(self) -> Any:
        return self.env.decision()
