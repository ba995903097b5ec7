"""A teacher better than its heuristic: pareto-admit improved by one step of rollout.

At a contested decision (:mod:`ueta_sumo.rl.gate`), both answers, Pareto's pick and
pareto-admit's, are played out to the end of the day on copies of the environment, with
pareto-admit deciding after; the one with the better outcome return is taken (ties:
pareto-admit's). Elsewhere it is pareto-admit. This is one step of policy iteration by
rollouts (Bertsekas' rollout algorithm): it is at least as good as pareto-admit on the
day it is played on.

The copies carry the day's random numbers, so the teacher knows the realised future of
the day it plays: it is a hindsight teacher, only for training days. What a clone can
learn from it is the part of its choices that the observation tells; whether that is
more than pareto-admit knows is what the validation days say. Its own level is not put
on the learning curve (a clairvoyant's), pareto-admit's is.

``ueta train-rl --teacher pareto-admit-rollout``. The demonstrations cost two played-out
rest-of-days per contested decision: about 2 min a day at main, so ``--jobs`` plays
the training days in parallel.
"""

from __future__ import annotations

import copy
from dataclasses import dataclass, field

from ueta_sumo.env.dispatch_env import DispatchEnv, Obs
from ueta_sumo.rl.gate import Gate
from ueta_sumo.sim.kpis import episode_kpis


@dataclass
class RolloutTeacher:
    gate: Gate = field(default_factory=Gate)
    rollouts: int = 0  # decisions played out (two rest-of-days each)

    def act(self, env: DispatchEnv, obs: Obs | None = None) -> int:
        pick, admit = self.gate.choices(env.decision())
        if admit == pick:
            return admit
        self.rollouts += 1
        return pick if self.played_out(env, pick) > self.played_out(env, admit) else admit

    def played_out(self, env: DispatchEnv, action: int) -> float:
        """The day's outcome return if ``action`` is taken now and pareto-admit decides after (on a copy)."""
        twin = copy.deepcopy(env, {id(part): part for part in read_only(env)})
        _, _, done, _, _ = twin.step(action)
        while not done:
            _, _, done, _, _ = twin.step(self.gate.admission.act(twin.decision()))
        assert twin.sim is not None
        return float(episode_kpis(twin.sim)["outcome_return"])


def read_only(env: DispatchEnv) -> list[object]:
    """What a copy of ``env`` may share with it: its worlds and their tables, never written in an episode.
    (Copied, the planning tables would also cost each copy's candidate cache its entries.)"""
    worlds = {id(w): w for w in (env.world, getattr(env, "_world", env.world), getattr(env.sim, "world", env.world))}
    return [part for w in worlds.values() for part in (w, w.planning, w.truth, w.network)]
