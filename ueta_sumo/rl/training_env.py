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

Each env keeps its episode as far as it went (:meth:`DayPoolEnv.episode`: the generator's
state at the reset and every injection and action since), so that a resumed run can play it
again (:meth:`DayPoolEnv.replay`) and go on from exactly where the checkpoint was: an
episode is a function of those, and the simulation's state is too large to save.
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
# an episode so far: the generator's state at its reset, then [action] for a step, [action, μ_s, σ_s] for an injection
Episode = dict[str, Any]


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
        self._episode: Episode = {"rng": None, "events": []}

    def _world(self, day: Path) -> World:
        if day not in self._worlds:
            self._worlds[day] = load_world(day, self.planning_days)
        return self._worlds[day]

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None) -> tuple[Obs, dict[str, Any]]:
        super().reset(seed=seed)
        return self._begin()

    def _begin(self) -> tuple[Obs, dict[str, Any]]:
        """A new episode from the generator as it stands (recorded first: the episode's one random input)."""
        self._episode = {"rng": dict(self.np_random.bit_generator.state), "events": []}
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
        self._episode["events"].append([action])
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
        self._episode["events"].append([int(action), float(delivery_in_s), float(sigma_s)])
        self.env.inject(action, delivery_in_s, sigma_s)

    def episode(self) -> Episode:
        """The episode so far, as JSON holds it: what :meth:`replay` needs to bring an env back to this state."""
        return {"rng": self._episode["rng"], "events": [list(e) for e in self._episode["events"]]}

    def replay(self, episode: Episode) -> Obs:
        """Play ``episode`` (:meth:`episode` of an env of the same days) again from its reset; returns the
        observation it ends at. Labels delivered on the way were already handed out when it was first played."""
        self.np_random.bit_generator.state = episode["rng"]
        obs, _ = self._begin()
        for event in episode["events"]:
            if len(event) == 3:
                self.inject(int(event[0]), float(event[1]), float(event[2]))
            else:
                obs = self.step(int(event[0]))[0]
        return obs

    def action_masks(self) -> np.ndarray:
        return self.env.action_masks()

    def decision(self) -> Any:
        return self.env.decision()
