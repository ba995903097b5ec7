from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from ueta_sumo.fileio import atomic_path, write_text_atomic
from ueta_sumo.report.congestion import (
    congestion_figures,
    congestion_map_figure,
    plot_congestion_map,
    ratio_by_interval,
)
from ueta_sumo.roadnet import RoadNetwork
from ueta_sumo.scenario.conditions import Incident


def synthetic_edges(network: RoadNetwork, factors: list[float]) -> pd.DataFrame:
    """Every edge at ``factor × free flow`` in interval k, with edge i slowed by 1 + i/100 on top."""
    rows = []
    for k, factor in enumerate(factors):
        for i, (edge, ff) in enumerate(zip(network.edge_ids, network.free_flow_s, strict=True)):
            rows.append((edge, 60.0 * k, 60.0 * (k + 1), ff * factor * (1 + i / 100), 1.0, 3, 5.0, 2.0))
    cols = ["edge_id", "t_begin_s", "t_end_s", "mean_tt_s", "std_tt_s", "n", "speed_mps", "density"]
    return pd.DataFrame(rows, columns=cols)


def test_ratios_and_peak_figures(grid3: RoadNetwork) -> None:
    edges = synthetic_edges(grid3, [1.0, 2.0, 1.5])
    by_t = ratio_by_interval(edges, grid3)
    spread = 1 + np.arange(grid3.n_edges) / 100
    assert by_t["median"].tolist() == pytest.approx([np.median(spread) * f for f in (1.0, 2.0, 1.5)])
    assert by_t["p90"].iloc[1] == pytest.approx(2.0 * np.quantile(spread, 0.9))
    figures = congestion_figures(edges, grid3, peak_center_s=90.0)
    assert figures.peak_t_s == 60.0
    assert figures.peak_median == pytest.approx(2.0 * np.median(spread))
    assert figures.offpeak_median == pytest.approx(np.median(spread))


def test_unsampled_intervals_do_not_count(grid3: RoadNetwork) -> None:
    edges = synthetic_edges(grid3, [3.0])
    edges.loc[edges.index[:20], ["n", "mean_tt_s"]] = [0, np.nan]
    assert ratio_by_interval(edges, grid3)["edges"].iloc[0] == grid3.n_edges - 20


def test_the_map_shows_each_edges_ratio_and_the_incidents(grid3: RoadNetwork, tmp_path: Path) -> None:
    from matplotlib.collections import LineCollection

    edges = synthetic_edges(grid3, [1.0, 2.0])
    unsampled = list(grid3.edge_ids[:3])
    edges.loc[(edges.t_begin_s == 60.0) & edges.edge_id.isin(unsampled), ["n", "mean_tt_s"]] = [0, np.nan]
    incident = Incident(grid3.edge_ids[5], 30.0, 90.0, "incident", 0.2)
    fig = congestion_map_figure(edges, grid3, 60.0, "a day", [incident])
    ax = fig.axes[0]
    grey, coloured = (c for c in ax.collections if isinstance(c, LineCollection))
    assert len(grey.get_segments()) == 3 and len(coloured.get_segments()) == grid3.n_edges - 3
    expected = 2.0 * (1 + np.arange(3, grid3.n_edges) / 100)  # interval 1: 2 × free flow, edge i slowed by i %
    np.testing.assert_allclose(coloured.get_array(), expected)
    assert fig.axes[1].get_ylabel() == "travel time / free flow"  # the colour bar
    assert "interval from 1 min" in ax.get_title() and "incidents" in ax.get_title()
    outline = [line for line in ax.lines if line.get_linewidth() == 5.0]
    assert len(outline) == 1 and outline[0].get_color() == "black"  # active in the interval drawn
    out = tmp_path / "plots" / "map.png"
    plot_congestion_map(edges, grid3, 60.0, "a day", out, [incident])
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_atomic_write_leaves_nothing_on_failure(tmp_path: Path) -> None:
    target = tmp_path / "result.csv"
    with pytest.raises(RuntimeError), atomic_path(target) as tmp:
        tmp.write_text("half")
        raise RuntimeError("interrupted")
    assert list(tmp_path.iterdir()) == []
    write_text_atomic(target, "whole")
    assert target.read_text() == "whole"
