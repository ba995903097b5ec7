"""The live world: riders drive in SUMO (taxi device), on the 3x3 grid for five simulated minutes plus the drain."""

from __future__ import annotations

import itertools
import math
import os
from dataclasses import replace
from pathlib import Path

import pandas as pd
import pytest

from ueta_sumo.cli import main
from ueta_sumo.env.dispatch_env import EnvConfig
from ueta_sumo.errors import ConfigError, SimulationError
from ueta_sumo.experiments.runner import EpisodeKey, LearnedModels, play_episode, run_and_store
from ueta_sumo.experiments.spec import FINAL, for_live_world, select
from ueta_sumo.sim.kpis import episode_kpis
from ueta_sumo.sim.simulator import OrderStatus, SimParams

pytestmark = pytest.mark.sumo

LIVE = EnvConfig(world="sumo", debug=True)  # debug: the order-state invariant is checked after every step
TERMINAL = (OrderStatus.DELIVERED, OrderStatus.REJECTED)


def test_riders_collect_after_the_ready_time_and_deliver_in_sumo(tiny_world) -> None:  # type: ignore[no-untyped-def]
    env, kpis = play_episode(tiny_world, LIVE, "greedy", 0)
    assert env is not None and env.sim is not None
    service = tiny_world.service_s
    delivered = [(o, r) for o, r in zip(tiny_world.orders, env.sim.records, strict=True)
                 if r.status == OrderStatus.DELIVERED]  # fmt: skip
    assert delivered and kpis["delivered"] == len(delivered)
    for order, record in delivered:
        # SUMO held the pickup stop until the order was ready plus the service time, then drove to the door
        assert record.t_delivered_s > order.t_ready_s + service, (order, record)
        assert record.t_assigned_s <= record.t_picked_up_s < record.t_delivered_s
    env.sim.check_invariants()
    # each order ends in exactly one state, and the KPIs count every placed order once
    placed = [r for r in env.sim.records if r.status != OrderStatus.FUTURE]
    assert len(placed) == len(tiny_world.orders) == kpis["orders"]
    assert kpis["delivered"] + kpis["rejected"] + kpis["undelivered"] == kpis["orders"]
    # the riders' effect on traffic: the background's traversals, without the riders' own
    background = env.sim.run.background
    assert background is not None and len(background) > 0
    assert not set(background.vehicle_id) & {r.rider_id for r in tiny_world.riders}
    assert math.isfinite(kpis["traffic_tt_change"]) and abs(kpis["traffic_tt_change"]) < 1.0


def test_the_live_world_differs_from_the_replay_but_is_scored_the_same_way(tiny_world) -> None:  # type: ignore[no-untyped-def]
    live_env, live = play_episode(tiny_world, LIVE, "pareto", 0)
    replay_env, replay = play_episode(tiny_world, EnvConfig(debug=True), "pareto", 0)
    assert live_env is not None and replay_env is not None and live_env.sim and replay_env.sim
    assert set(live) - {"riders_left_sumo", "traffic_tt_change", "orders_dropped_by_sumo"} == set(replay)  # live extras
    # scored the same way: each world's row is the one KPI code applied to that world's records
    for env, row in ((live_env, live), (replay_env, replay)):
        again = episode_kpis(env.sim)
        for key, value in again.items():
            if "_ms_" not in key and key != "decisions":  # the policy's timings are the runner's to pass
                assert row[key] == pytest.approx(value, nan_ok=True), key
    # but not the same world: live riders draw no replay travel time, their legs take what SUMO made of them
    assert replay_env.sim.traversals and not live_env.sim.traversals
    live_legs = {round(leg.realised_s, 3) for leg in live_env.sim.legs}
    replay_legs = {round(leg.realised_s, 3) for leg in replay_env.sim.legs}
    assert live_legs and replay_legs and live_legs != replay_legs


def test_no_live_rider_acts_after_its_shift_and_overtime(tiny_world) -> None:  # type: ignore[no-untyped-def]
    """As in the replay (tests/test_sim_env.py): SUMO removes the taxi at shift end + overtime."""
    end_s = 260.0  # a plan or two fits in the shift as planned; driven in SUMO, some run past it
    world = replace(tiny_world, riders=tuple(replace(r, shift_end_s=end_s) for r in tiny_world.riders))
    env, _ = play_episode(world, replace(LIVE, sim=SimParams(overtime_s=0.0)), "greedy", 0)
    assert env is not None and env.sim is not None
    assert any(r.rider >= 0 for r in env.sim.records), "nothing was assigned: the test checks nothing"
    for record in env.sim.records:
        for t in (record.t_picked_up_s, record.t_delivered_s):
            assert math.isnan(t) or t <= end_s + 1.0, f"rider {record.rider} acted at {t:.0f} s"  # a step of SUMO


def test_a_policy_told_at_the_ready_time_assigns_nothing_before_it(tiny_world) -> None:  # type: ignore[no-untyped-def]
    env, _ = play_episode(tiny_world, LIVE, "pareto@ready", 0)
    assert env is not None and env.sim is not None
    assigned = [(o, r) for o, r in zip(tiny_world.orders, env.sim.records, strict=True)
                if not math.isnan(r.t_assigned_s)]  # fmt: skip
    assert assigned
    assert all(r.t_assigned_s >= o.t_ready_s for o, r in assigned)


def test_a_leg_overhead_is_not_read_as_traffic_by_the_observation(tiny_world) -> None:  # type: ignore[no-untyped-def]
    """The overhead sits on every edge's τ of the planning tables; the observation's congestion (mean τ over
    free flow) must not double with it, or a policy trained without it refuses everything live."""
    from ueta_sumo.env.dispatch_env import DispatchEnv

    congestion = {}
    for overhead in (0.0, 30.0):
        env = DispatchEnv(tiny_world, replace(LIVE, leg_overhead_s=overhead))
        try:
            obs, _ = env.reset(seed=0)
            congestion[overhead] = float(obs["global"][-1])
        finally:
            env.close()
    assert congestion[0.0] > 0
    assert congestion[30.0] == pytest.approx(congestion[0.0], rel=1e-4)


def test_a_leg_overhead_lengthens_every_planned_leg_once_and_changes_no_route(tiny_world) -> None:  # type: ignore[no-untyped-def]
    import numpy as np

    from ueta_sumo.sim.world import planning_with_leg_overhead

    slow = planning_with_leg_overhead(tiny_world, 30.0)
    n = tiny_world.network.n_edges
    u, v = np.meshgrid(np.arange(n), np.arange(n))
    t = np.full(u.shape, 120.0)
    before, _ = tiny_world.planning.eta(u, v, t)
    after, _ = slow.planning.eta(u, v, t)
    np.testing.assert_allclose(after - before, np.where(u == v, 0.0, 30.0))
    assert slow.planning.path(0, n - 1, 120.0) == tiny_world.planning.path(0, n - 1, 120.0)
    assert slow.truth is tiny_world.truth  # what riders really take is SUMO's, untouched
    from ueta_sumo.sim.world import OverheadPlanner

    learned = OverheadPlanner(tiny_world, 30.0)  # (a world is a planner too: its paths_at)
    first = learned.paths_at(120.0)
    assert learned.paths_at(300.0) is first  # the same inner tables are shifted once
    np.testing.assert_allclose(first.eta(u, v, t)[0], after)
    env, kpis = play_episode(tiny_world, replace(LIVE, leg_overhead_s=30.0), "pareto", 0)
    assert env is not None and kpis["delivered"] > 0
    with pytest.raises(ConfigError, match="leg_overhead_s"):
        EnvConfig(leg_overhead_s=30.0)  # the replay's riders drive the tables' own times


def test_a_new_plan_never_restarts_the_stop_in_progress_and_a_delivery_is_dated_at_the_door(  # type: ignore[no-untyped-def]
    tiny_world, monkeypatch: pytest.MonkeyPatch
) -> None:
    """SUMO's own record of each rider's stops, read before the day closes. A plan sent while a rider
    served a stop used to end that stop and make it again (another 60 s, and a pickup's wait for the
    ready time lost), and a delivery was dated when SUMO let the person go: at the end of the service."""
    from ueta_sumo.sumo.live import LiveRun

    past: dict[str, list] = {}  # type: ignore[type-arg]
    close = LiveRun.close

    def close_after_reading_the_stops(run: LiveRun) -> None:
        api = run._api
        if api is not None:
            for rider in set(api.vehicle.getIDList()) & {r.rider_id for r in tiny_world.riders}:
                past[rider] = list(api.vehicle.getStops(rider, -1000))
        close(run)

    monkeypatch.setattr(LiveRun, "close", close_after_reading_the_stops)
    env, _ = play_episode(tiny_world, replace(LIVE, dispatch_period_s=10.0), "pareto", 0)  # many plans, many stops
    assert env is not None and env.sim is not None and past
    served = [s for stops in past.values() for s in stops if s.actType.startswith(("pickup", "dropOff"))]
    assert len(served) >= 4
    for stops in past.values():
        acts = [s.actType for s in stops if s.actType.startswith(("pickup", "dropOff"))]
        assert all(a != b for a, b in itertools.pairwise(acts)), acts  # no stop made twice
    ready = {o.order_id: o.t_ready_s for o in tiny_world.orders}
    service = tiny_world.service_s
    for s in served:
        if s.actType.startswith("pickup"):  # held until ready plus the service, as the planner assumes
            wanted = max(s.arrival, *(ready[p] for p in s.actType.split() if p in ready)) + service
            assert s.depart >= wanted - 1.0, (s.actType, s.arrival, s.depart, wanted)
    door = {p: s.arrival for s in served if s.actType.startswith("dropOff") for p in s.actType.split() if p in ready}
    delivered = [(o.order_id, r.t_delivered_s) for o, r in zip(tiny_world.orders, env.sim.records, strict=True)
                 if r.status == OrderStatus.DELIVERED and o.order_id in door]  # fmt: skip
    assert delivered
    assert all(t == pytest.approx(door[o]) for o, t in delivered), (delivered, door)


def test_a_rider_standing_at_its_last_stop_takes_a_new_plan_at_once(tiny_world) -> None:  # type: ignore[no-untyped-def]
    from ueta_sumo.sumo.live import LiveEvent, LiveOrder, LiveRider, LiveRun

    net, rider = tiny_world.network, tiny_world.riders[0]
    a, b = tiny_world.orders[0], tiny_world.orders[1]
    orders = [LiveOrder(o.order_id, net.edge_ids[o.pickup], net.edge_ids[o.dropoff], 1.0, 1.0,
                        max(0.0, float(net.length_m[o.pickup]) - 1.0)) for o in (a, b)]  # fmt: skip
    run = LiveRun(tiny_world.folder, [LiveRider(rider.rider_id, net.edge_ids[rider.start_edge], rider.capacity, 0.0,
                                                2000.0)], orders, end_s=2000.0)  # fmt: skip
    run.start()
    try:
        run.step_to(10.0)
        run.dispatch(rider.rider_id, [(a.order_id, True), (a.order_id, False)])
        delivered: list[LiveEvent] = []
        while not delivered and run.now < 1500.0:
            delivered = [e for e in run.step_to(run.now + 10.0) if e.kind == "delivery"]
        assert delivered, "order a was never delivered"
        run.step_to(run.now + tiny_world.service_s + 30.0)  # the service is over; the taxi stands on its stop
        run.dispatch(rider.rider_id, [(b.order_id, True), (b.order_id, False)])
        assert rider.rider_id not in run._held  # sent at once, not held "until the stop ends"
    finally:
        run.close()


@pytest.mark.parametrize("method", ["sumo-greedy", "sumo-greedyShared"])
def test_sumos_own_dispatcher_runs_end_to_end(tiny_world, method: str) -> None:  # type: ignore[no-untyped-def]
    env, kpis = play_episode(tiny_world, LIVE, method, 0)
    assert env is None
    assert kpis["delivered"] >= 1 and kpis["rejected"] == 0  # SUMO keeps every request
    assert kpis["delivered"] + kpis["undelivered"] == kpis["orders"] == len(tiny_world.orders)
    assert math.isnan(kpis["quote_mae_s"]) and kpis["eta_legs"] == 0  # nobody quotes: no ETA is made up
    assert 0.0 < kpis["utilisation"] <= 1.0


def test_the_same_live_day_twice_gives_the_same_result(tiny_world) -> None:  # type: ignore[no-untyped-def]
    first = play_episode(tiny_world, LIVE, "greedy", 0)[1]
    again = play_episode(tiny_world, LIVE, "greedy", 0)[1]
    timing = {k for k in first if k.endswith(("_ms_p50", "_ms_p99"))}
    assert {k: v for k, v in first.items() if k not in timing} == pytest.approx(
        {k: v for k, v in again.items() if k not in timing}, nan_ok=True
    )


@pytest.mark.skipif(not os.environ.get("DISPLAY"), reason="sumo-gui needs a display (e.g. xvfb-run pytest ...)")
@pytest.mark.parametrize("method", ["pareto", "sumo-greedyShared"])
def test_the_day_watched_in_sumo_gui_is_the_day_run_headless(tiny_world, method: str) -> None:  # type: ignore[no-untyped-def]
    """--gui drives sumo-gui through TraCI: the same SUMO, so the same day to the last KPI, and the window
    closes by itself at the end (a dialog there would hang the episode)."""
    timing = ("_ms_p50", "_ms_p99")
    headless = play_episode(tiny_world, LIVE, method, 0)[1]
    watched = play_episode(tiny_world, replace(LIVE, gui=True), method, 0)[1]
    assert {k: v for k, v in watched.items() if not k.endswith(timing)} == pytest.approx(
        {k: v for k, v in headless.items() if not k.endswith(timing)}, nan_ok=True
    )


def test_a_sumo_failure_mid_run_is_one_line_and_leaves_no_result(  # type: ignore[no-untyped-def]
    tiny_world, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    import libsumo

    calls = {"n": 0}
    real_step = libsumo.simulationStep

    def failing_step(*args):  # type: ignore[no-untyped-def]
        calls["n"] += 1
        if calls["n"] == 120:  # SUMO dies two simulated minutes in (a fake: SUMO cannot be made to fail small)
            raise libsumo.TraCIException("connection lost")
        return real_step(*args)

    monkeypatch.setattr(libsumo, "simulationStep", failing_step)
    key = EpisodeKey(FINAL, "tiny", "greedy", 0)
    assert tiny_world.folder is not None
    with pytest.raises(SimulationError) as error:
        run_and_store(tiny_world.folder, (), key, LIVE, tmp_path, LearnedModels())
    message = str(error.value)
    assert "\n" not in message and "t=119 s" in message and "connection lost" in message
    assert not list(tmp_path.iterdir())  # no episode file: the run is redone, not taken as finished
    monkeypatch.setattr(libsumo, "simulationStep", real_step)
    assert not libsumo.simulation.isLoaded()  # the failed run was closed; the next one can start
    assert play_episode(tiny_world, LIVE, "greedy", 0)[1]["delivered"] >= 1


def test_a_second_simulation_in_one_process_is_refused(tiny_world) -> None:  # type: ignore[no-untyped-def]
    from ueta_sumo.sim.live import LiveSimulator
    from ueta_sumo.sim.realised import RealisedTimes
    from ueta_sumo.sim.simulator import SimParams

    first = LiveSimulator(tiny_world, RealisedTimes(tiny_world.truth), SimParams(), 0)
    try:
        with pytest.raises(SimulationError, match="one simulation per process"):
            LiveSimulator(tiny_world, RealisedTimes(tiny_world.truth), SimParams(), 0)
    finally:
        first.close()


def test_methods_sumo_cannot_express_are_left_out_and_noise_is_refused(tiny_world) -> None:  # type: ignore[no-untyped-def]
    final = for_live_world(select("final"))[0]
    assert "reopt" not in final.methods and "ortools" not in final.methods
    assert {"sumo-greedy", "sumo-greedyClosest", "sumo-greedyShared", "sumo-routeExtension", "pareto@ready"} <= set(
        final.methods
    )
    assert all("reopt" not in pair for pair in final.comparisons)
    with pytest.raises(ConfigError, match="in the live world one of"):
        for_live_world(select("noise"))
    with pytest.raises(ConfigError, match="no noise in the live world"):
        replace(LIVE, noise="low")
    with pytest.raises(SimulationError, match="never takes an assigned reservation back"):
        play_episode(tiny_world, LIVE, "reopt", 0)


def test_evaluate_in_the_live_world_from_the_command_line(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    from tests.test_cli import GRID3, TINY

    assert main(["scenario", "--scale", TINY, "--seed", "3", "--out", str(tmp_path / "ref3"), "--network", GRID3]) == 0
    argv = ["evaluate", "--world", "sumo", "--experiment", "final", "--train-days", "1", "--jobs", "1",
            "--days", str(tmp_path / "days"), "--out", str(tmp_path / "eval"),
            "--scenario", str(tmp_path / "ref3")]  # fmt: skip
    assert main(argv) == 0
    episodes = pd.read_csv(tmp_path / "eval" / "episodes.csv")
    methods = set(episodes.method)
    assert {"greedy", "pareto", "random", "ablation", "pareto@ready", "sumo-greedyShared"} <= methods
    assert "reopt" not in methods
    stats = pd.read_csv(tmp_path / "eval" / "stats.csv")
    assert {("sumo-greedyShared", "pareto"), ("pareto@ready", "sumo-greedyShared")} <= set(
        zip(stats.method, stats.baseline, strict=True)
    )
    capsys.readouterr()
    assert main(["evaluate", "--gui", "--out", str(tmp_path / "x")]) == 2
    assert "add --world sumo" in capsys.readouterr().err
