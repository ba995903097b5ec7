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

``--teacher pareto-admit-deviation`` (:class:`DeviationTeacher`) asks the same question
without acting on the answer: it plays pareto-admit, and labels each contested decision
with the better answer, weighted by how much better, for the clone to learn from.
``--teacher ueta-deviation --teacher-model DIR`` is the next step of the same policy
iteration: the base policy that plays the day, and decides after each deviation, is a
trained UETA model, and the answer played out is whichever of Pareto's pick and
pareto-admit's answer the model did not take.
"""

from __future__ import annotations

import copy
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np
import numpy.typing as npt

from ueta_sumo.env.dispatch_env import Decision, DispatchEnv, Obs
from ueta_sumo.policies.base import Policy
from ueta_sumo.policies.heuristics import Admission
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
        return played_out(env, action, self.gate.admission.act)


def played_out(env: DispatchEnv, action: int, after: Callable[[Decision], int]) -> float:
    """The day's outcome return if ``action`` is taken now and ``after`` decides the rest (on a copy of ``env``)."""
    twin = copy.deepcopy(env, {id(part): part for part in read_only(env)})
    _, _, done, _, _ = twin.step(action)
    while not done:
        _, _, done, _, _ = twin.step(after(twin.decision()))
    assert twin.sim is not None
    return float(episode_kpis(twin.sim)["outcome_return"])


def read_only(env: DispatchEnv) -> list[object]:
    """What a copy of ``env`` may share with it: its worlds and their tables, never written in an episode.
    (Copied, the planning tables would also cost each copy's candidate cache its entries.)"""
    worlds = {id(w): w for w in (env.world, getattr(env, "_world", env.world), getattr(env.sim, "world", env.world))}
    return [part for w in worlds.values() for part in (w, w.planning, w.truth, w.network)]


@dataclass
class DeviationTeacher:
    """A base policy whose demonstrations are labelled by one-step deviations (cost-sensitive cloning).

    The base policy (pareto-admit unless given, or a trained UETA model) plays the day. At each contested
    decision, whichever of Pareto's pick and pareto-admit's answer the base did not take (pareto-admit's
    if it took neither) is also played out to the end of the day on a copy, the base deciding after, as
    in :class:`RolloutTeacher`. Once the day is over, the outcome return of the base's own answer is
    the day's (a copy played out by the base gives the real day's). The *gain* of a decision is the
    deviation's played-out return minus the day's; its label is the better answer, and its weight in
    cloning is |gain|: a cross-entropy so weighted is least for the policy that deviates where the expected
    gain given the observation is positive (cost-sensitive classification, as in classification-based
    policy iteration, on the base policy's states). The hindsight of each played-out day is noise in the
    labels that averages out, not information in the observation.

    With pareto-admit as the base, the deviation is always Pareto's pick. Half the cost of
    :class:`RolloutTeacher`: one rest-of-day per contested decision, not two. The base must not write
    into the environment when it acts (a UETA model that injects its ETA head's predictions does).
    """

    base: Policy = field(default_factory=Admission)
    gate: Gate = field(default_factory=Gate)
    rollouts: int = 0  # decisions played out
    # by decision asked, in order: (the deviation, its played-out return), or None where not contested
    deviations: list[tuple[int, float] | None] = field(default_factory=list)

    def act(self, env: DispatchEnv, obs: Obs | None = None) -> int:
        decision = env.decision()
        pick, admit = self.gate.choices(decision)
        action = self.base.act(decision)
        if pick == admit:
            self.deviations.append(None)
            return action
        deviation = admit if action != admit else pick
        self.rollouts += 1
        self.deviations.append((deviation, played_out(env, deviation, self.base.act)))
        return action

    def labels(self, actions: npt.NDArray[np.int64], day_return: float) -> tuple[
            npt.NDArray[np.int64], npt.NDArray[np.float64]]:  # fmt: skip
        """The decisions' labels and gains (NaN where not contested), given the base's ``actions`` and the
        day's outcome return. Ties (the deviation changes nothing) keep the base's answer."""
        if len(actions) != len(self.deviations):
            raise ValueError(f"{len(actions)} actions for {len(self.deviations)} decisions asked")
        labels, gains = actions.copy(), np.full(len(actions), np.nan)
        for row, deviation in enumerate(self.deviations):
            if deviation is not None:
                alternative, played = deviation
                gains[row] = played - day_return
                if gains[row] > 0:
                    labels[row] = alternative
        return labels, gains
