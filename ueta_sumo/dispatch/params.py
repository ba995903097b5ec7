"""Parameters of route costing and the insertion kernel, one frozen dataclass."""

from __future__ import annotations

from dataclasses import dataclass

from ueta_sumo.errors import ConfigError


@dataclass(frozen=True)
class KernelParams:
    """How routes are costed and candidates chosen.

    Attributes:
        beta: risk weight β in the segment cost ``c = μ + β σ`` (thesis §3.2), >= 0.
        service_s: time spent at each stop, seconds.
        late_weight: Ψ, cost per second of planned lateness at drop-offs (soft deadlines).
        hard_deadlines: if true, an insertion is infeasible when the new order would be
            late, or when it makes any drop-off later than its deadline by more than
            before (a stop already late stays allowed, but may not get later).
        top_k: candidates returned, best ΔC first (``0``: all feasible ones).
        nearest_riders: pruning — consider only the riders whose free-flow-ish η to the
            pickup is among the ``nearest_riders`` smallest (``0``: all riders).
    """

    beta: float = 0.5
    service_s: float = 60.0
    late_weight: float = 2.0
    hard_deadlines: bool = False
    top_k: int = 16
    nearest_riders: int = 0

    def __post_init__(self) -> None:
        checks = (
            ("beta", 0 <= self.beta <= 100, "a number in [0, 100]"),  # σ priced 100 × over μ is past any use
            ("service_s", self.service_s >= 0, "a time >= 0 s"),
            ("late_weight", self.late_weight >= 0, "a number >= 0"),
            ("top_k", self.top_k >= 0, "an integer >= 0"),
            ("nearest_riders", self.nearest_riders >= 0, "an integer >= 0"),
        )
        for name, ok, expected in checks:
            if not ok:
                raise ConfigError("<kernel>", name, expected, getattr(self, name))
