"""Which days an ETA model trains, stops, calibrates and is tested on.

Days are split by whole day. Training days are seeds 1000–1009 (the family the dispatcher
plans on); test days 0–9 (the days dispatch is evaluated on). The validation days — early
stopping, the pooled σ scale and the trip correlation ρ — are chosen by their conditions, drawn
from the seed without simulating: from 1010 on, a day is taken while the set still lacks two
rainy days or two with a surge (where the scale's conditions have rain or surges at all), so
that a regime is not calibrated on days that never show it. The intervals by regime are
calibrated on the validation days and the first calibration days (4000…), which hold more of
every regime.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from ueta_sumo.config import ScaleConfig
from ueta_sumo.days import derive_seeds
from ueta_sumo.errors import ConfigError
from ueta_sumo.roadnet import RoadNetwork
from ueta_sumo.scenario.conditions import DayConditions, draw_conditions
from ueta_sumo.seeds import TRAINING_SEED_BASE

VALIDATION_FROM = TRAINING_SEED_BASE + 10
WANTED = 2  # rainy days, and days with a surge, among the validation days
SEARCH = 60  # seeds looked at before settling for what was found
CALIBRATION_SEEDS = tuple(range(4000, 4010))  # more days for the intervals by regime (the calibration family)


def drawn_conditions(config: ScaleConfig, network: RoadNetwork, seed: int) -> DayConditions:
    """The conditions day ``seed`` of ``config`` is drawn to have (as ``ueta scenario`` draws them)."""
    return draw_conditions(config, network, derive_seeds(seed).conditions)


def choose_validation(config: ScaleConfig, network: RoadNetwork, exclude: Sequence[int]) -> tuple[int, ...]:
    """At least two days from 1010 on, not in ``exclude``, taken in order while rain or surge days are missing."""
    c = config.conditions
    want_rain = WANTED if c.rain_probability > 0 else 0
    want_surge = WANTED if c.surges_per_day > 0 else 0
    chosen: list[int] = []
    rain = surge = 0
    for seed in range(VALIDATION_FROM, VALIDATION_FROM + SEARCH):
        if seed in exclude:
            continue
        day = drawn_conditions(config, network, seed)
        useful = (day.rain and rain < want_rain) or (bool(day.surges) and surge < want_surge)
        if useful or len(chosen) < WANTED:
            chosen.append(seed)
            rain += day.rain
            surge += bool(day.surges)
        if len(chosen) >= WANTED and rain >= want_rain and surge >= want_surge:
            break
    if len(chosen) < WANTED:
        free = f"{VALIDATION_FROM}-{VALIDATION_FROM + SEARCH - 1}"
        raise ConfigError("--train-seeds", "train_seeds", f"days that leave at least {WANTED} of {free} for "
                          "validation", sorted(exclude))  # fmt: skip
    return tuple(chosen)


@dataclass(frozen=True)
class Split:
    train: tuple[int, ...]
    val: tuple[int, ...]
    test: tuple[int, ...]

    @classmethod
    def default(cls, quick: bool) -> Split:
        """The fixed split of ``--quick`` (one validation day: the demo's), or the defaults before
        :meth:`with_validation` chooses the validation days."""
        if quick:
            return cls((1000, 1001, 1002), (1003,), (0,))
        return cls(tuple(range(1000, 1010)), (), tuple(range(10)))

    def with_train(self, seeds: Sequence[int]) -> Split:
        """The split with other training days; they may be neither a validation nor a test day."""
        clash = sorted(set(seeds) & {*self.val, *self.test})
        if clash:
            raise ConfigError("--train-seeds", "train_seeds", f"days other than the validation days {list(self.val)} "
                              f"and the test days {list(self.test)}", clash)  # fmt: skip
        return Split(tuple(sorted(set(seeds))), self.val, self.test)

    def with_validation(self, config: ScaleConfig, network: RoadNetwork) -> Split:
        """The split with its validation days chosen by their conditions (kept where already set)."""
        if self.val:
            return self
        return Split(self.train, choose_validation(config, network, (*self.train, *self.test)), self.test)
