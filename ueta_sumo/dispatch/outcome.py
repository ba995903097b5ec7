"""The outcome return: the primary yardstick, computed from what actually happened.

Per delivered order ``+ delivery − click_to_door_per_min × realised click-to-door``, and
if it arrived after its deadline also ``− late_order − lateness_per_min × realised
lateness``; per rejected order ``− rejection``; per order still open when the episode
ends ``− undelivered``. Times enter in minutes. Nothing in it is a
prediction — no method's own beliefs can move it — and noise reaches it through the
realised times.

The weights are fixed once, from the product's point of view, not tuned to any
method's result: a delivery is worth 1; a late delivery is refunded (−1) and each
minute late costs a tenth more; a 25-minute click-to-door costs half a delivery; a
rejected or undelivered order costs two (the delivery lost, and as much again for the
customer turned away). How much each term weighs depends on the world, so the report
gives each term's share of the total mass (``outcome_share_*``): a reader sees whether
lateness, delay or refusals decide a ranking.

It lives in ``dispatch/`` because planners price candidates with it too (the hindsight
reference's objective, pareto-admit's planned outcome); the simulator scores with it.

The environment pays the same terms as step rewards (``reward_mode="outcome"``): a
delivered or rejected order's credit arrives at the step in which it happens, the
undelivered penalty at the last step, so an episode's summed step rewards equal its
outcome return (a test holds them equal).
"""

from __future__ import annotations

from dataclasses import dataclass

from ueta_sumo.errors import ConfigError

MINUTE_S = 60.0
OUTCOME_TERMS = ("delivery", "lateness", "delay", "rejection", "undelivered")


@dataclass(frozen=True)
class OutcomeConfig:
    delivery: float = 1.0
    late_order: float = 1.0  # a late delivery is refunded
    lateness_per_min: float = 0.1
    click_to_door_per_min: float = 0.02
    rejection: float = 2.0
    undelivered: float = 2.0

    def __post_init__(self) -> None:
        for name in ("delivery", "late_order", "lateness_per_min", "click_to_door_per_min", "rejection", "undelivered"):
            if getattr(self, name) < 0:
                raise ConfigError("<outcome>", name, "a weight >= 0", getattr(self, name))

    def delivered_terms(self, click_to_door_s: float, lateness_s: float) -> tuple[float, float, float]:
        """(delivery, lateness, delay) terms of one delivered order (the last two <= 0)."""
        late = -(self.late_order + self.lateness_per_min * lateness_s / MINUTE_S) if lateness_s > 0.0 else 0.0
        return self.delivery, late, -self.click_to_door_per_min * click_to_door_s / MINUTE_S

    def delivered(self, click_to_door_s: float, lateness_s: float) -> float:
        return sum(self.delivered_terms(click_to_door_s, lateness_s))
