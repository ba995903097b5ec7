"""Where the dispatcher's travel-time beliefs come from, as a small protocol.

A :class:`Planner` answers "which tables (μ, σ per edge and slot, with their
shortest paths) does the dispatcher use at time t?". The static planner is the
historical average of other days; a learned planner (``ueta_sumo.eta.provider``)
re-predicts the coming slots from what has been observed so far.
"""

from __future__ import annotations

from typing import Protocol

from ueta_sumo.traffic.paths import SlotPaths


class Planner(Protocol):
    def paths_at(self, t_s: float) -> SlotPaths: ...
