"""A day's solution in the evaluator's three files, checked and scored from those files alone.

The files (whitespace-separated, a header line first, integer minutes; Reyes et al., section 2.1):

* ``solution_info_assignments.txt``: assignment_time pickup_time courier order…
* ``solution_info_orders.txt``: order placement_time ready_time pickup_time dropoff_time courier
* ``solution_info_couriers.txt``: courier departure_time origin destination (origin 0: the start)

:func:`check_solution` reads them back and checks the problem's rules, the official evaluator's and
the two it leaves out (a courier told only when idle and on duty; the click-to-door maximum, counted),
so that what is scored is what was written, not what the simulator believed.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ueta_sumo.errors import ScenarioError
from ueta_sumo.fileio import write_text_atomic
from ueta_sumo.mdrp.instance import Instance
from ueta_sumo.mdrp.plan import halves
from ueta_sumo.mdrp.simulate import DayRecord

ASSIGNMENTS = "solution_info_assignments.txt"
ORDERS = "solution_info_orders.txt"
COURIERS = "solution_info_couriers.txt"


def write_solution(record: DayRecord, folder: Path) -> None:
    """The three files of ``record`` into ``folder`` (each written atomically)."""
    inst = record.inst
    d_after = halves(inst.params.dropoff_service_min)[1]
    assignments = ["assignment_time pickup_time courier orders"]
    orders = ["order placement_time ready_time pickup_time dropoff_time courier"]
    moves: dict[int, list[str]] = {}
    for ex in sorted(record.executed, key=lambda e: (e.timing.depart, e.courier)):
        tm, cid = ex.timing, inst.courier_ids[ex.courier]
        assignments.append(" ".join([str(tm.depart), str(tm.pickup), cid, *(inst.order_ids[o] for o in ex.sequence)]))
        for o, drop in zip(ex.sequence, tm.dropoff, strict=True):
            orders.append(f"{inst.order_ids[o]} {inst.placed[o]} {inst.ready[o]} {tm.pickup} {drop} {cid}")
        origin = "0" if ex.from_start else inst.point_id(ex.origin)
        rid = inst.restaurant_ids[ex.restaurant]
        lines = moves.setdefault(ex.courier, [])
        lines.append(f"{cid} {tm.depart} {origin} {rid}")
        here, leave = rid, tm.leave_restaurant
        for o, drop in zip(ex.sequence, tm.dropoff, strict=True):
            lines.append(f"{cid} {leave} {here} {inst.order_ids[o]}")
            here, leave = inst.order_ids[o], drop + d_after
    couriers = ["courier departure_time origin destination"]
    for c in sorted(moves):
        couriers.extend(moves[c])
    folder.mkdir(parents=True, exist_ok=True)
    for name, lines in ((ASSIGNMENTS, assignments), (ORDERS, orders), (COURIERS, couriers)):
        write_text_atomic(folder / name, "\n".join(lines) + "\n")


@dataclass(frozen=True)
class Checked:
    """What the files say: the rules broken (empty: feasible) and the figures of ``results.csv``."""

    violations: list[str]
    figures: dict[str, float]


def _rows(path: Path, width: int) -> list[list[str]]:
    if not path.is_file():
        raise ScenarioError(f"{path}: missing (a solution folder holds {ASSIGNMENTS}, {ORDERS}, {COURIERS})")
    rows = [line.split() for line in path.read_text().splitlines()[1:] if line.strip()]
    short = [i for i, r in enumerate(rows) if len(r) < width]
    if short:
        raise ScenarioError(f"{path}: line {short[0] + 2}: expected at least {width} fields")
    return rows


def check_solution(inst: Instance, folder: Path) -> Checked:
    """The problem's rules on the files in ``folder``, and their figures."""
    p = inst.params
    order_index = {o: i for i, o in enumerate(inst.order_ids)}
    courier_index = {c: i for i, c in enumerate(inst.courier_ids)}
    point_index = {inst.point_id(k): k for k in range(len(inst.xy))}
    bad: list[str] = []
    p_before, _ = halves(p.pickup_service_min)
    d_before, _ = halves(p.dropoff_service_min)

    # the courier's moves: when it is where (arrival, departure), and its continuity
    stays: dict[int, list[tuple[int, int, int]]] = {}  # courier: (point, arrival, leaves) in order
    for cid, dep, origin, dest in (r[:4] for r in _rows(folder / COURIERS, 4)):
        c = courier_index.get(cid)
        if c is None or dest not in point_index or (origin != "0" and origin not in point_index):
            bad.append(f"move of {cid}: an unknown courier or place ({origin} -> {dest})")
            continue
        seq = stays.setdefault(c, [(int(inst.courier_point(c)), int(inst.on_time[c]), -1)])
        here, arrived, _ = seq[-1]
        o = int(inst.courier_point(c)) if origin == "0" else point_index[origin]
        if o != here:
            bad.append(f"courier {cid} leaves {origin} at {dep} but is at {inst.point_id(here)}")
        if int(dep) < arrived:
            bad.append(f"courier {cid} leaves {origin} at {dep}, before it arrived there at {arrived}")
        seq[-1] = (here, arrived, int(dep))
        d = point_index[dest]
        seq.append((d, int(dep) + int(inst.minutes(o, d)), -1))

    def at(c: int, point: int, t: int, service_before: int) -> bool:
        """The evaluator's test (the courier's last event before ``t`` is its arrival at ``point``), and the
        problem's: ``t`` is at least half a service after that arrival."""
        return any(pt == point and arr < t and arr + service_before <= t and (leave < 0 or t <= leave)
                   for pt, arr, leave in stays.get(c, []))  # fmt: skip

    # the assignments: each order once, never before it is placed, picked up when ready and before the
    # off-time, with the courier at the restaurant; and the courier idle and on duty when told
    seen: dict[int, int] = {}
    bundles: list[tuple[int, int, int, list[int]]] = []
    for row in _rows(folder / ASSIGNMENTS, 4):
        told, pickup, cid, names = int(row[0]), int(row[1]), row[2], row[3:]
        c = courier_index.get(cid)
        if c is None or any(n not in order_index for n in names):
            bad.append(f"assignment {row}: an unknown courier or order")
            continue
        os_ = [order_index[n] for n in names]
        for o in os_:
            seen[o] = seen.get(o, 0) + 1
            if told < inst.placed[o]:
                bad.append(f"order {inst.order_ids[o]} assigned at {told}, before it was placed at {inst.placed[o]}")
            if pickup < inst.ready[o]:
                bad.append(f"order {inst.order_ids[o]} picked up at {pickup}, before it was ready at {inst.ready[o]}")
        restaurants = {int(inst.order_restaurant[o]) for o in os_}
        if len(restaurants) != 1:
            bad.append(f"assignment {row}: a bundle of several restaurants")
        if pickup > inst.off_time[c]:
            bad.append(f"courier {cid} picks up at {pickup}, after its off-time {inst.off_time[c]}")
        r = restaurants.pop()
        if not at(c, r, pickup, p_before):
            bad.append(f"courier {cid} is not at restaurant {inst.restaurant_ids[r]} at its pickup {pickup}")
        bundles.append((c, told, pickup, os_))
    bad += [f"order {inst.order_ids[o]} is in {n} assignments" for o, n in seen.items() if n > 1]

    # the drop-offs: in the bundle's sequence, a full service apart, the courier there
    drops: dict[int, tuple[int, int, int]] = {}  # order: (pickup, dropoff, courier)
    for cid, *rest in _rows(folder / ORDERS, 6):
        o_, c_ = order_index.get(cid), courier_index.get(rest[4])
        if o_ is None or c_ is None:
            bad.append(f"order row {cid}: an unknown order or courier")
            continue
        drops[o_] = (int(rest[2]), int(rest[3]), c_)
        if not at(c_, int(inst.order_point(o_)), int(rest[3]), d_before):
            bad.append(f"courier {rest[4]} is not at the customer of {cid} at its drop-off {rest[3]}")
    busy: dict[int, list[tuple[int, int]]] = {}
    for c, told, _, os_ in bundles:
        times = [drops[o][1] for o in os_ if o in drops]
        if len(times) != len(os_):
            bad.append(f"an order of courier {inst.courier_ids[c]}'s bundle at {told} has no drop-off row")
            continue
        if any(b < a + p.dropoff_service_min for a, b in itertools.pairwise(times)):
            bad.append(f"the drop-offs of courier {inst.courier_ids[c]}'s bundle at {told} are out of sequence")
        busy.setdefault(c, []).append((told, times[-1] + p.dropoff_service_min - d_before))
    for c, spans in busy.items():
        spans.sort()
        if spans[0][0] < inst.on_time[c]:
            bad.append(f"courier {inst.courier_ids[c]} told at {spans[0][0]}, before its on-time {inst.on_time[c]}")
        for (_, end), (told, _) in itertools.pairwise(spans):
            if told < end:
                bad.append(f"courier {inst.courier_ids[c]} told at {told} while busy until {end}")
    return Checked(bad, _figures(inst, drops, bundles))


def _figures(inst: Instance, drops: dict[int, tuple[int, int, int]],
             bundles: list[tuple[int, int, int, list[int]]]) -> dict[str, float]:  # fmt: skip
    p = inst.params
    o = np.array(sorted(drops), dtype=np.int64)
    pickup = np.array([drops[i][0] for i in o], dtype=np.float64)
    drop = np.array([drops[i][1] for i in o], dtype=np.float64)
    ctd = drop - inst.placed[o]
    n_per_courier = (
        np.bincount([drops[i][2] for i in o], minlength=inst.n_couriers) if o.size else np.zeros(inst.n_couriers)
    )
    pay = np.maximum(p.pay_per_order * n_per_courier, p.pay_per_hour * (inst.off_time - inst.on_time) / 60.0)
    delivered = int(o.size)

    def mean(x: np.ndarray) -> float:
        return float(x.mean()) if x.size else float("nan")

    return {
        "orders": inst.n_orders,
        "delivered": delivered,
        "undelivered_share": 1.0 - delivered / inst.n_orders,
        "click_to_door_mean_min": mean(ctd),
        "click_to_door_p90_min": float(np.percentile(ctd, 90)) if ctd.size else float("nan"),
        "ready_to_pickup_mean_min": mean(pickup - inst.ready[o]),
        "overage_mean_min": mean(np.maximum(ctd - p.target_click_to_door_min, 0.0)),
        "total_pay": float(pay.sum()),
        "cost_per_order": float(pay.sum()) / delivered if delivered else float("nan"),
        "orders_per_bundle": delivered / len(bundles) if bundles else float("nan"),
        "within_40_share": float((ctd <= p.target_click_to_door_min).sum()) / inst.n_orders,
        "over_90_count": int((ctd > p.max_click_to_door_min).sum()),
        "couriers_guaranteed_share": float((p.pay_per_order * n_per_courier < pay).mean()),
    }
