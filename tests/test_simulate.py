from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from ueta_sumo.errors import ScenarioError, SimulationError
from ueta_sumo.roadnet import RoadNetwork
from ueta_sumo.sumo.run import _run_libsumo, simulate_scenario, traces_complete
from ueta_sumo.sumo.tools import binary
from ueta_sumo.sumo.traces import EDGE_COLUMNS, TRAVERSAL_COLUMNS, edge_intervals, read_traversals

pytestmark = pytest.mark.sumo


def test_traces_follow_the_contract(simulated_day: Path, grid3: RoadNetwork) -> None:
    edges = pd.read_parquet(simulated_day / "traces" / "edges.parquet")
    traversals = pd.read_parquet(simulated_day / "traces" / "traversals.parquet")
    assert list(edges.columns) == EDGE_COLUMNS
    assert list(traversals.columns) == TRAVERSAL_COLUMNS
    # every edge has a row in every 60 s interval of the 300 s day
    assert len(edges) == grid3.n_edges * 5
    assert set(edges.edge_id) == set(grid3.edge_ids)
    assert len(traversals) > 50
    assert (traversals.t_exit_s > traversals.t_enter_s).all()
    assert edges.n.sum() == len(traversals)
    sampled = edges[edges.n > 0]
    assert sampled.mean_tt_s.notna().all()
    assert edges[edges.n == 0].mean_tt_s.isna().all()
    # crossing a 200 m edge and its junction takes at least the free-flow time
    ff = pd.Series(grid3.free_flow_s, index=list(grid3.edge_ids))
    assert (traversals.t_exit_s - traversals.t_enter_s >= 0.9 * ff[traversals.edge_id].to_numpy()).all()


def test_summary_records_the_run(simulated_day: Path) -> None:
    summary = json.loads((simulated_day / "traces" / "summary.json").read_text())
    assert summary["vehicles_inserted"] > 0
    assert summary["teleports"] == 0
    assert summary["wall_s"] > 0


def test_same_seed_gives_identical_traces(simulated_day: Path, fresh_scenario: Path) -> None:
    simulate_scenario(fresh_scenario)
    for name in ("edges.parquet", "traversals.parquet"):
        a = pd.read_parquet(simulated_day / "traces" / name)
        b = pd.read_parquet(fresh_scenario / "traces" / name)
        pd.testing.assert_frame_equal(a, b)


def test_finished_day_is_not_simulated_again(fresh_scenario: Path) -> None:
    first = simulate_scenario(fresh_scenario)
    stamp = (fresh_scenario / "traces" / "edges.parquet").stat().st_mtime_ns
    again = simulate_scenario(fresh_scenario)
    assert again == first
    assert (fresh_scenario / "traces" / "edges.parquet").stat().st_mtime_ns == stamp


def test_background_edges_missing_from_the_network(fresh_scenario: Path) -> None:
    routes = fresh_scenario / "background.rou.xml"
    routes.write_text('<routes><vehicle id="v" depart="0"><route edges="A0A1 Q7Q8"/></vehicle></routes>')
    with pytest.raises(ScenarioError, match=r"background\.rou\.xml: field 'route.edges'.*'Q7Q8'"):
        simulate_scenario(fresh_scenario)
    assert not (fresh_scenario / "traces").exists()


def test_orders_naming_unknown_edges_stop_the_run(fresh_scenario: Path) -> None:
    path = fresh_scenario / "orders.csv"
    frame = pd.read_csv(path)
    frame.loc[0, "dropoff_edge"] = "X1X2"
    frame.to_csv(path, index=False)
    with pytest.raises(ScenarioError, match=r"orders\.csv: field 'dropoff_edge'"):
        simulate_scenario(fresh_scenario)


def test_traces_of_other_inputs_are_made_again(fresh_scenario: Path, training_day: Path) -> None:
    import re
    import shutil

    first = simulate_scenario(fresh_scenario)
    routes = fresh_scenario / "background.rou.xml"
    text = routes.read_text()
    vehicles = re.findall(r"<vehicle .*?</vehicle>", text, flags=re.S)
    assert len(vehicles) > 10
    for vehicle in vehicles[len(vehicles) // 2 :]:  # the routes edited: half the cars gone
        text = text.replace(vehicle, "")
    routes.write_text(text)
    assert not traces_complete(fresh_scenario / "traces")
    edited = simulate_scenario(fresh_scenario)
    assert edited.vehicles_loaded < first.vehicles_loaded  # simulated again, on the edited routes
    # another day's traces copied in (seed 1000's, of its own inputs): not this day's
    shutil.rmtree(fresh_scenario / "traces")
    shutil.copytree(training_day / "traces", fresh_scenario / "traces")
    assert not traces_complete(fresh_scenario / "traces")
    assert simulate_scenario(fresh_scenario).seed == 0


def test_failing_sumo_run_is_one_error_and_leaves_no_traces(fresh_scenario: Path) -> None:
    routes = fresh_scenario / "background.rou.xml"
    # known edges, but not connected: SUMO itself refuses the route
    routes.write_text('<routes><vehicle id="v" depart="0"><route edges="A0A1 C2C1"/></vehicle></routes>')
    with pytest.raises(SimulationError, match="No connection between edge 'A0A1' and edge 'C2C1'"):
        simulate_scenario(fresh_scenario)
    assert not (fresh_scenario / "traces").exists()
    assert not list(fresh_scenario.glob(".traces*"))


def test_second_simulation_in_one_process_is_refused(grid3_path: Path) -> None:
    import libsumo

    libsumo.start([str(binary("sumo")), "--net-file", str(grid3_path), "--no-step-log", "true"])
    try:
        with pytest.raises(SimulationError, match="one simulation per process"):
            _run_libsumo([str(binary("sumo")), "--net-file", str(grid3_path)], 10.0, None)
    finally:
        libsumo.close()


def test_edge_intervals_aggregate_by_entry_interval() -> None:
    """Hand-made traversals: two on edge a in the first minute, one in the second."""
    traversals = pd.DataFrame(
        {
            "vehicle_id": ["v1", "v2", "v3"],
            "edge_id": ["a", "a", "a"],
            "t_enter_s": [10.0, 50.0, 70.0],
            "t_exit_s": [30.0, 90.0, 85.0],  # v2 enters in the first minute and leaves in the second
        }
    )
    meandata = pd.DataFrame(
        {"edge_id": ["a", "b"], "t_begin_s": [0.0, 0.0], "t_end_s": [60.0, 60.0], "speed_mps": [9.0, np.nan],
         "density": [3.0, 0.0]}
    )  # fmt: skip
    frame = edge_intervals(traversals, meandata, ("a", "b"), 60.0, 120.0).set_index(["edge_id", "t_begin_s"])
    assert frame.loc[("a", 0.0), "n"] == 2
    assert frame.loc[("a", 0.0), "mean_tt_s"] == pytest.approx(30.0)
    assert frame.loc[("a", 0.0), "std_tt_s"] == pytest.approx(np.std([20.0, 40.0], ddof=1))
    assert frame.loc[("a", 60.0), "n"] == 1
    assert np.isnan(frame.loc[("a", 60.0), "std_tt_s"])
    assert frame.loc[("b", 0.0), "n"] == 0 and np.isnan(frame.loc[("b", 0.0), "mean_tt_s"])
    assert frame.loc[("a", 0.0), "speed_mps"] == 9.0


def test_damaged_traces_are_a_clear_error_and_a_rerun_repairs_them(fresh_scenario: Path, training_day: Path) -> None:
    from ueta_sumo.sim.world import load_world

    simulate_scenario(fresh_scenario)
    edges = fresh_scenario / "traces" / "edges.parquet"
    good = pd.read_parquet(edges)
    edges.write_bytes(edges.read_bytes()[:200])  # truncated, as by a full disk
    with pytest.raises(ScenarioError, match=r"edges\.parquet: unreadable traces"):
        load_world(fresh_scenario, [training_day])
    simulate_scenario(fresh_scenario)  # summary.json is there, but the traces are not whole: made again
    pd.testing.assert_frame_equal(pd.read_parquet(edges), good)
    (fresh_scenario / "traces" / "traversals.parquet").unlink()
    simulate_scenario(fresh_scenario)
    assert (fresh_scenario / "traces" / "traversals.parquet").is_file()


@pytest.mark.sumo
def test_a_folder_given_by_a_relative_path_simulates(fresh_scenario: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(fresh_scenario.parent)
    summary = simulate_scenario(Path(fresh_scenario.name))
    assert summary.traversals > 0
    assert not [p for p in fresh_scenario.iterdir() if p.name.startswith(".")]  # SUMO's work folder is gone


def test_a_rerouted_vehicle_keeps_its_traversals(tmp_path: Path) -> None:
    """SUMO writes a vehicle that rerouted as a routeDistribution: its last route, the one driven, has the times."""
    xml = tmp_path / "vehroutes.xml"
    xml.write_text("""<routes>
    <vehicle id="plain" depart="0.00" arrival="40.00">
        <route edges="a b c d" exitTimes="10.00 20.00 30.00 40.00"/>
    </vehicle>
    <vehicle id="rerouted" depart="7.00" arrival="141.00">
        <routeDistribution>
            <route replacedOnEdge="" reason="device.rerouting" replacedAtTime="7.00" probability="0" edges="a x y d"/>
            <route edges="a b c d" exitTimes="32.00 60.00 88.00 141.00"/>
        </routeDistribution>
    </vehicle>
</routes>
""")
    t = read_traversals(xml, {"a", "b", "c", "d", "x", "y"})
    rerouted = t[t.vehicle_id == "rerouted"]
    assert list(rerouted.edge_id) == ["b", "c"]  # interior edges of the route it drove, not the one it dropped
    assert list(rerouted.t_enter_s) == [32.0, 60.0] and list(rerouted.t_exit_s) == [60.0, 88.0]
    assert len(t[t.vehicle_id == "plain"]) == 2
