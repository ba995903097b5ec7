"""Which days are for what: the seed ranges every room agrees on.

A day is made from its seed alone, so a seed range is a set of days. Nothing trains or
tunes on the evaluated days: 0–9 are the development comparisons and 10–29 confirm a
headline claim once; the planners' history and the ETA model learn from 1000…, UETA
trains on 2000… and selects on 2100…, and the world is calibrated on 4000….
"""

from __future__ import annotations

TRAINING_SEED_BASE = 1000  # planning and ETA-training days are seeds 1000, 1001, … — never an evaluated seed
PLANNING_DAYS = 10  # the history behind the planning tables: days 1000–1009, the ETA model's training days
RL_TRAIN_SEED_BASE = 2000  # UETA's training days
RL_VAL_SEED_BASE = 2100  # UETA's validation days (the model kept is chosen on them)
CALIBRATION_SEED_BASE = 4000  # the days a world is calibrated on (``ueta calibrate``)
