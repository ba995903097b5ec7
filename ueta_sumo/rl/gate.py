"""Contested decisions: the ones where Pareto and ``pareto-admit`` choose differently.

``pareto-admit`` is Pareto that refuses what the yardstick prices below a rejection, so
the two differ where Pareto's pick is such an insertion (and, rarely, where the front
among the insertions left picks another). That is the question the heuristics leave
open: take the late insertion, take another, or hold the order back. Everywhere else
(70–80% of a day's decisions at main) they agree.

A model trained with ``contested_only`` (``ueta train-rl --contested-only``) decides
only the contested decisions; at the others it takes the heuristics' shared choice, in
training (:func:`skip_agreed`, in the training environment and in the teacher's play)
and in evaluation (:class:`~ueta_sumo.rl.policy.UetaPolicy`). An episode is then
about a quarter as many steps, each of which matters: PPO's credit of a delivery
reaches back over fewer steps, and the clone is fitted to the decisions that differ.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from ueta_sumo.env.dispatch_env import Decision, DispatchEnv, Obs
from ueta_sumo.policies.heuristics import Admission, Pareto


@dataclass
class Gate:
    pareto: Pareto = field(default_factory=Pareto)
    admission: Admission = field(default_factory=Admission)

    def choices(self, decision: Decision) -> tuple[int, int]:
        """Pareto's action and pareto-admit's."""
        return self.pareto.act(decision), self.admission.act(decision)

    def agreed(self, decision: Decision) -> int | None:
        """The action Pareto and pareto-admit both take, or None where they differ (contested)."""
        pick, admit = self.choices(decision)
        return pick if pick == admit else None


def skip_agreed(env: DispatchEnv, gate: Gate, obs: Obs, done: bool = False,
                info: dict[str, Any] | None = None) -> tuple[Obs, float, bool, dict[str, Any]]:  # fmt: skip
    """From observation ``obs`` (and its ``info``), take the agreed action while there is one and the day goes
    on. Returns the observation and info then (a contested decision's, or the day's last), the summed reward
    of the steps taken (undiscounted: a handful of steps at γ = 0.999) and whether the day ended."""
    reward = 0.0
    while not done:
        action = gate.agreed(env.decision())
        if action is None:
            break
        obs, r, done, _, info = env.step(action)
        reward += r
    return obs, reward, done, info or {}
