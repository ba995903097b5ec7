"""Playing a method through an instance's day, one decision epoch a minute.

The world is deterministic (travel times are the instance's own), so what a method plans is what
happens: the simulator times each assignment sent (:func:`~ueta_sumo.mdrp.plan.time_assignment`),
moves the courier to its last customer and keeps the record the evaluator's files are written from.
It refuses what the problem forbids (a courier told while busy or off duty, an order sent twice, a
pickup after the courier's off-time), so a method's bug cannot become a result.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ueta_sumo.errors import UetaError
from ueta_sumo.mdrp.dispatch import Fleet, Method
from ueta_sumo.mdrp.instance import Instance
from ueta_sumo.mdrp.plan import Timing, time_assignment


@dataclass(frozen=True)
class Executed:
    """One assignment as it happened."""

    courier: int
    restaurant: int
    sequence: tuple[int, ...]
    origin: int  # the point it left from
    from_start: bool  # it left from the courier's start (written as origin 0)
    timing: Timing


@dataclass
class DayRecord:
    inst: Instance
    method: str
    executed: list[Executed] = field(default_factory=list)


def play(inst: Instance, method: Method) -> DayRecord:
    """Every minute from the first placement to the last off-time: the waiting orders and the fleet to
    ``method``, and what it sends executed."""
    fleet = Fleet.at_start(inst)
    moved = np.zeros(inst.n_couriers, dtype=bool)
    assigned = np.zeros(inst.n_orders, dtype=bool)
    by_placement = np.argsort(inst.placed, kind="stable")
    record = DayRecord(inst, method.name)
    t_end = int(inst.off_time.max())
    n_placed = 0
    for t in range(int(inst.placed.min()), t_end + 1):
        while n_placed < inst.n_orders and inst.placed[by_placement[n_placed]] <= t:
            n_placed += 1
        placed = by_placement[:n_placed]
        waiting = placed[~assigned[placed]]
        if waiting.size == 0:
            if n_placed == inst.n_orders:
                break
            continue
        for courier, restaurant, sequence in method.decide(inst, t, waiting, fleet):
            _check(inst, t, courier, restaurant, sequence, fleet, assigned, method.name)
            origin = int(fleet.point[courier])
            timing = time_assignment(inst, origin, t, restaurant, sequence)
            if timing.pickup > inst.off_time[courier]:
                raise UetaError(f"method {method.name!r} at minute {t}: courier {inst.courier_ids[courier]} would pick "
                                f"up at {timing.pickup}, after its off-time {inst.off_time[courier]}")  # fmt: skip
            record.executed.append(Executed(courier, restaurant, sequence, origin, not moved[courier], timing))
            assigned[list(sequence)] = True
            moved[courier] = True
            fleet.point[courier] = inst.order_point(sequence[-1])
            fleet.free_at[courier] = timing.free_at
    return record


def _check(inst: Instance, t: int, courier: int, restaurant: int, sequence: tuple[int, ...], fleet: Fleet,
           assigned: np.ndarray, name: str) -> None:  # fmt: skip
    where = f"method {name!r} at minute {t}"
    if not (inst.on_time[courier] <= t <= inst.off_time[courier]) or fleet.free_at[courier] > t:
        raise UetaError(f"{where}: courier {inst.courier_ids[courier]} is not idle and on duty")
    if not sequence or len(set(sequence)) != len(sequence):
        raise UetaError(f"{where}: an empty bundle, or an order twice in it: {sequence}")
    for o in sequence:
        if assigned[o] or inst.placed[o] > t or inst.order_restaurant[o] != restaurant:
            raise UetaError(f"{where}: order {inst.order_ids[o]} is taken, not placed yet, or of another restaurant")
