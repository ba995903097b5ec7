"""Contested decisions: the ones where Pareto and ``pareto-admit`` choose differently.

``pareto-admit`` is Pareto that refuses what the yardstick prices below a rejection, so
the two differ where Pareto's pick is such an insertion (and, rarely, where the front
among the insertions left picks another). Everywhere else (70–80% of a day's decisions
at main) they agree.

A model trained on the contested decisions only (``ueta train-rl --contested-only``, level with
training on every decision in docs/studies/2026-12-18-ueta-teachers.md, has left the code;
commit ``12c0d19`` still has it) still evaluates as it was trained:
:class:`~ueta_sumo.rl.policy.UetaPolicy` takes the heuristics' shared choice at the
others.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from ueta_sumo.env.dispatch_env import Decision
from ueta_sumo.policies.heuristics import Admission, Pareto


@dataclass
class Gate:
    """Asks both heuristics about a decision."""

    pareto: Pareto = field(default_factory=Pareto)
    admission: Admission = field(default_factory=Admission)

    def choices(self, decision: Decision) -> tuple[int, int]:
        """Pareto's action and pareto-admit's."""
        return self.pareto.act(decision), self.admission.act(decision)

    def agreed(self, decision: Decision) -> int | None:
        """The action Pareto and pareto-admit both take, or None where they differ (contested)."""
        pick, admit = self.choices(decision)
        return pick if pick == admit else None
