"""The yardstick on days small enough to check by hand: KPIs, the outcome return, leg ETAs, common random numbers."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from tests.hand_graphs import random_table, square
from ueta_sumo.dispatch.domain import Order, Rider
from ueta_sumo.dispatch.outcome import OutcomeConfig
from ueta_sumo.experiments.report import holm
from ueta_sumo.sim.kpis import episode_kpis
from ueta_sumo.sim.realised import CommonDraws, RealisedTimes
from ueta_sumo.sim.simulator import DispatchSimulator, OrderStatus, SimParams
from ueta_sumo.sim.world import World
from ueta_sumo.traffic.paths import EdgeGraph, SlotPaths
from ueta_sumo.traffic.travel_times import TravelTimes

NET = square()
E = {name: k for k, name in enumerate(NET.edge_ids)}


def exact_world(orders: tuple[Order, ...], riders: tuple[Rider, ...]) -> World:
    """The square, every edge at its free-flow time (10 s a side) with no spread: realised = planned."""
    ff = NET.free_flow_s
    tt = TravelTimes(ff[:, None].copy(), np.zeros((NET.n_edges, 1)), np.ones((NET.n_edges, 1), np.int64), 3600.0, ff)
    paths = SlotPaths.build(EdgeGraph.from_network(NET), tt)
    return World("hand", NET, orders, riders, paths, tt, horizon_s=600.0)


THREE_ORDERS = (
    Order("A", E["s01"], E["s12"], t_placed_s=0.0, t_ready_s=0.0, deadline_s=200.0),
    Order("B", E["s23"], E["in0"], t_placed_s=0.0, t_ready_s=100.0, deadline_s=150.0),
    Order("C", E["d02"], E["d20"], t_placed_s=0.0, t_ready_s=0.0, deadline_s=900.0),  # nobody takes it
)
ONE_RIDER = (Rider("r0", E["in0"], capacity=2, shift_start_s=0.0, shift_end_s=3600.0),)


def run_to_end(sim: DispatchSimulator) -> None:
    while not sim.done():
        sim.advance(min(sim.now + 30.0, sim.end_s))


def test_kpis_and_outcome_by_hand_on_a_three_order_day() -> None:
    """A then B on one rider, C never assigned: every figure below is worked out on paper.

    Rider at node 0. A: 10 s to s01, 60 s service, 10 s to s12 → delivered at 80, done 140.
    B: 10 s to s23 (arrive 150, ready 100), served to 210, 10 s to in0 → delivered at 220, 70 s late.
    C waits 600 s unassigned and is rejected.
    """
    sim = DispatchSimulator(exact_world(THREE_ORDERS, ONE_RIDER), RealisedTimes(exact_world((), ONE_RIDER).truth),
                            SimParams(max_wait_s=600.0), episode_key=1)  # fmt: skip
    sim.assign(0, 0, 1, 2, eta_mu_s=80.0, eta_sigma_s=5.0)
    sim.assign(0, 1, 3, 4, eta_mu_s=200.0, eta_sigma_s=5.0)
    run_to_end(sim)
    assert [r.status for r in sim.records] == [OrderStatus.DELIVERED, OrderStatus.DELIVERED, OrderStatus.REJECTED]
    assert sim.records[0].t_delivered_s == pytest.approx(80.0)
    assert sim.records[1].t_delivered_s == pytest.approx(220.0)

    k = episode_kpis(sim, outcome=OutcomeConfig())
    assert k["orders"] == 3 and k["delivered"] == 2 and k["rejected"] == 1 and k["undelivered"] == 0
    assert k["on_time_rate"] == pytest.approx(1 / 3)  # the rejected order is in the denominator
    assert k["mean_click_to_door_s"] == pytest.approx(150.0)
    assert k["mean_lateness_s"] == pytest.approx(35.0)
    assert k["p95_lateness_s"] == pytest.approx(66.5)  # numpy's linear percentile of [0, 70]
    # +1 per delivery, B late: refunded (−1) and −0.1/min × 70 s, −0.02/min × (80 + 220) s, −2 for the rejection
    late = 1 + 0.1 * 70 / 60
    assert k["outcome_return"] == pytest.approx(2 - late - 0.02 * 300 / 60 - 2)
    assert k["outcome_lateness"] == pytest.approx(-late)
    assert k["outcome_share_rejection"] == pytest.approx(2 / (2 + late + 0.1 + 2))
    # quotes 80 and 200 against 80 and 220: both kept within 5 min
    assert k["quote_mae_s"] == pytest.approx(10.0)
    assert k["quote_bias_s"] == pytest.approx(10.0)
    assert k["promise_kept_rate"] == 1.0
    # legs: 2 planned at A's assignment, 4 at B's, all driven as planned, all exact (σ = 0)
    assert k["eta_legs"] == 6 and sim.legs_broken == 0
    assert k["eta_mae_s"] == pytest.approx(0.0, abs=1e-9)
    leads = sorted(round(leg.lead_s) for leg in sim.legs)
    assert leads == [0, 0, 70, 70, 140, 210]  # departures from the anchor, pickup A, drop-off A, pickup B


def test_a_leg_broken_by_a_later_insertion_is_not_scored() -> None:
    """B planned first (anchor → pickup B), then A inserted before it: the first leg is never driven."""
    sim = DispatchSimulator(exact_world(THREE_ORDERS[:2], ONE_RIDER), RealisedTimes(exact_world((), ONE_RIDER).truth),
                            SimParams(), episode_key=1)  # fmt: skip
    sim.assign(0, 1, 1, 2, eta_mu_s=0.0, eta_sigma_s=0.0)
    sim.assign(0, 0, 1, 2, eta_mu_s=0.0, eta_sigma_s=0.0)
    run_to_end(sim)
    assert sim.legs_broken == 1  # anchor → pickup B, planned at B's assignment
    assert len(sim.legs) == 1 + 4  # B's second leg and the four legs of the final plan
    assert max(abs(leg.realised_s - leg.mu_s) for leg in sim.legs) < 1e-9


def test_same_path_same_time_same_realised_times_whichever_rider() -> None:
    """Common random numbers: the draw belongs to (day, edge, bucket, n), not to the rider or the exact second."""
    rng = np.random.default_rng(0)
    truth = random_table(NET, rng, n_slots=4, slot_s=300.0)
    riders = tuple(Rider(f"r{k}", E["in0"], 2, 0.0, 3600.0) for k in range(2))
    world = replace(exact_world(THREE_ORDERS[:1], riders), truth=truth)
    delivered = []
    for rider in (0, 1):
        sim = DispatchSimulator(world, RealisedTimes(truth, noise_delta=0.25), SimParams(), episode_key=42)
        sim.assign(rider, 0, 1, 2, 0.0, 0.0)
        run_to_end(sim)
        delivered.append(sim.records[0].t_delivered_s)
        assert {t.rider for t in sim.traversals} == {rider}
    assert delivered[0] == delivered[1]
    other_day = DispatchSimulator(world, RealisedTimes(truth, noise_delta=0.25), SimParams(), episode_key=43)
    other_day.assign(0, 0, 1, 2, 0.0, 0.0)
    run_to_end(other_day)
    assert other_day.records[0].t_delivered_s != delivered[0]


def test_draws_pair_within_a_bucket_and_count_within_a_cell() -> None:
    a, b = CommonDraws(7, 300.0), CommonDraws(7, 300.0)
    assert a.next(3, 100.0) == b.next(3, 299.9)  # same cell, first traversal: same numbers
    assert a.next(3, 120.0) != a.next(4, 120.0)  # another edge: another stream
    second = b.next(3, 150.0)
    assert second[2] == 1 and second[:2] != CommonDraws(7, 300.0).next(3, 150.0)[:2]  # the 2nd draw of the cell
    assert CommonDraws(7, 300.0).next(3, 300.0) != CommonDraws(7, 300.0).next(3, 299.0)  # the next bucket


def test_holm_by_hand() -> None:
    adjusted = holm(np.array([0.01, 0.04, 0.03, np.nan]))
    # sorted: 0.01 × 3 = 0.03; 0.03 × 2 = 0.06; 0.04 × 1 = 0.04, raised to 0.06 (monotone)
    np.testing.assert_allclose(adjusted[:3], [0.03, 0.06, 0.06])
    assert np.isnan(adjusted[3])
