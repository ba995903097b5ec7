from __future__ import annotations

import shlex
from pathlib import Path

import numpy as np
import pytest

from ueta_sumo.config import load_config
from ueta_sumo.errors import ScenarioError
from ueta_sumo.roadnet import RoadNetwork, load_network
from ueta_sumo.sumo.network import build_network, command_file

DATA = Path(__file__).parent / "data"
GRID3 = DATA / "grid3.net.xml"


@pytest.mark.sumo
def test_netgenerate_builds_the_configured_grid(tmp_path: Path) -> None:
    config = load_config(DATA / "tiny.toml").network
    out = build_network(config, tmp_path / "g.net.xml")
    net = load_network(out)
    # a 3x3 grid has 12 two-way roads
    assert net.n_edges == 24
    assert len(net.node_ids) == 9
    np.testing.assert_allclose(net.length_m, 200.0, rtol=0.1)
    np.testing.assert_allclose(net.speed_mps, config.speed_mps)
    assert net.tls.any()
    recorded = shlex.split(command_file(out).read_text())
    assert recorded[0] == "netgenerate"
    assert recorded[recorded.index("--grid.x-number") + 1] == "3"
    leftovers = [p for p in tmp_path.glob(".*") if not p.name.endswith(".lock")]  # the lock file stays, by design
    assert not leftovers, "no temporary file is left behind"


@pytest.mark.sumo
def test_committed_test_grid_is_what_its_recorded_command_makes(tmp_path: Path, grid3: RoadNetwork) -> None:
    rebuilt = load_network(build_network(load_config(DATA / "tiny.toml").network, tmp_path / "grid3.net.xml"))
    assert rebuilt.edge_ids == grid3.edge_ids
    np.testing.assert_allclose(rebuilt.length_m, grid3.length_m)


def test_free_flow_is_each_edges_lane_length_over_its_speed_limit_as_the_file_says(grid3: RoadNetwork) -> None:
    # read the committed file with a plain XML parser, not the project's reader (sumolib)
    import xml.etree.ElementTree as ET

    written = {
        edge.get("id"): (float(lane.get("length", "nan")), float(lane.get("speed", "nan")))
        for edge in ET.parse(GRID3).getroot().iter("edge")
        if edge.get("function") != "internal"
        for lane in edge.iter("lane")
    }
    assert len(written) == grid3.n_edges
    for k, edge_id in enumerate(grid3.edge_ids):
        length, speed = written[edge_id]
        assert grid3.free_flow_s[k] == pytest.approx(length / speed, rel=1e-9), edge_id
    # by hand: A0A1 is 189.60 m at 13.89 m/s (200 m blocks less the junctions)
    assert grid3.free_flow_s[grid3.edge_index()["A0A1"]] == pytest.approx(189.60 / 13.89)


def test_missing_network_names_the_file(tmp_path: Path) -> None:
    with pytest.raises(ScenarioError, match=r"absent\.net\.xml: network file not found"):
        load_network(tmp_path / "absent.net.xml")


@pytest.mark.parametrize("text", ["<net><edge id='a'", "<html><body>not a net</body></html>", ""])
def test_malformed_network_names_the_file(tmp_path: Path, text: str) -> None:
    path = tmp_path / "broken.net.xml"
    path.write_text(text)
    with pytest.raises(ScenarioError, match=r"broken\.net\.xml"):
        load_network(path)


def test_unknown_edges_are_reported(grid3: RoadNetwork) -> None:
    with pytest.raises(ScenarioError, match=r"orders\.csv: field 'pickup_edge'.*'Z9Z9'"):
        grid3.check_edges(["A0A1", "Z9Z9"], "orders.csv", "pickup_edge")
