"""Timing an assignment as the problem defines it (Reyes et al., "The Grubhub Instances", section 1).

A courier told at minute ``t`` leaves its position at ``t``. At the restaurant, the pickup is at the
later of the orders' ready time and the arrival plus half the pickup service; it leaves half a
service later. At each customer, the drop-off is the arrival plus half the drop-off service; it
leaves half a service later. (An odd service time is split with the larger half first, so that
times stay whole minutes and consecutive drop-offs stay a full service apart.) The courier waits at
the last customer for its next instruction.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from ueta_sumo.mdrp.instance import Instance

IntArray = npt.NDArray[np.int64]

MAX_BUNDLE = 4  # the largest bundle whose drop-off order is enumerated (4! = 24 orders)


def halves(service_min: int) -> tuple[int, int]:
    """A service split into its part before the event (pickup or drop-off) and after it."""
    before = (service_min + 1) // 2
    return before, service_min - before


@dataclass(frozen=True)
class Timing:
    """When everything of one assignment happens, in minutes."""

    depart: int  # leaving the origin (= the assignment time)
    arrive_restaurant: int
    pickup: int
    leave_restaurant: int
    arrive: tuple[int, ...]  # at each customer, in sequence
    dropoff: tuple[int, ...]
    free_at: int  # leaving the last customer: ready for the next instruction


def bundle_offsets(inst: Instance, restaurant: int, sequence: tuple[int, ...]) -> IntArray:
    """Minutes from the pickup to each drop-off of ``sequence`` (independent of the courier)."""
    _, p_after = halves(inst.params.pickup_service_min)
    d_before, d_after = halves(inst.params.dropoff_service_min)
    points = [inst.restaurant_point(restaurant), *(inst.order_point(o) for o in sequence)]
    legs = inst.minutes(np.array(points[:-1]), np.array(points[1:]))
    # half the pickup service, the legs so far, half a drop-off service before this drop, and a whole
    # service at each customer before
    k = np.arange(len(sequence))
    offsets = p_after + np.cumsum(legs) + d_before + k * (d_before + d_after)
    return np.asarray(offsets, dtype=np.int64)


def time_assignment(inst: Instance, origin: int, depart: int, restaurant: int, sequence: tuple[int, ...]) -> Timing:
    """The timing of taking ``sequence`` (orders of ``restaurant``) from point ``origin`` at ``depart``."""
    p_before, p_after = halves(inst.params.pickup_service_min)
    d_before, d_after = halves(inst.params.dropoff_service_min)
    arrive_r = depart + int(inst.minutes(origin, inst.restaurant_point(restaurant)))
    pickup = max(arrive_r + p_before, int(inst.ready[list(sequence)].max()))
    leave = pickup + p_after
    arrive, drop = [], []
    t, here = leave, inst.restaurant_point(restaurant)
    for o in sequence:
        there = inst.order_point(o)
        a = t + int(inst.minutes(here, there))
        arrive.append(a)
        drop.append(a + d_before)
        t, here = a + d_before + d_after, there
    return Timing(depart, arrive_r, pickup, leave, tuple(arrive), tuple(drop), t)


def best_sequence(inst: Instance, restaurant: int, orders: tuple[int, ...]) -> tuple[tuple[int, ...], IntArray]:
    """The drop-off order of a bundle with the least total click-to-door, and the minutes from the pickup to
    each of its drop-offs. By enumeration (the placements are the same in every order, so the least sum of
    offsets is the least click-to-door); bundles are small (at most MAX_BUNDLE orders)."""
    if len(orders) > MAX_BUNDLE:
        raise ValueError(f"a bundle of {len(orders)} orders: at most {MAX_BUNDLE} are enumerated")
    best: tuple[tuple[int, ...], IntArray] | None = None
    for seq in itertools.permutations(orders):
        offsets = bundle_offsets(inst, restaurant, seq)
        if best is None or offsets.sum() < best[1].sum():
            best = (seq, offsets)
    assert best is not None  # (orders is not empty)
    return best
