"""How congested a simulated day is: travel-time ratios to free flow, over the day and on a map.

The ratio of an (edge, interval) is ``mean_tt_s / free_flow_s`` with free flow the
edge length over its speed limit. Network figures take the median and 90th
percentile of that ratio over the edges with at least one traversal in the
interval. The *peak* is the interval that holds the profile's ``peak_center_s``;
the *off-peak* reference is the first interval of the day.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
import pandas as pd

from ueta_sumo.fileio import atomic_path
from ueta_sumo.roadnet import RoadNetwork
from ueta_sumo.scenario.conditions import Incident

if TYPE_CHECKING:  # matplotlib is imported where a figure is drawn
    from matplotlib.figure import Figure


def ratio_frame(edges: pd.DataFrame, network: RoadNetwork) -> pd.DataFrame:
    """Edge intervals with samples, with their ``ratio`` to free flow."""
    ff = pd.Series(network.free_flow_s, index=list(network.edge_ids))
    sampled = edges[edges.n > 0].copy()
    sampled["ratio"] = sampled.mean_tt_s.to_numpy() / ff.reindex(sampled.edge_id).to_numpy()
    return sampled


def ratio_by_interval(edges: pd.DataFrame, network: RoadNetwork) -> pd.DataFrame:
    """Per interval: ``t_begin_s``, ``median``, ``p90`` of the ratio, and edges sampled."""
    grouped = ratio_frame(edges, network).groupby("t_begin_s")["ratio"]
    return pd.DataFrame(
        {"median": grouped.median(), "p90": grouped.quantile(0.9), "edges": grouped.count()}
    ).reset_index()


@dataclass(frozen=True)
class CongestionFigures:
    """Network travel-time ratios to free flow at the peak and off-peak, one day."""

    peak_t_s: float
    peak_median: float
    peak_p90: float
    offpeak_median: float
    offpeak_p90: float


def congestion_figures(edges: pd.DataFrame, network: RoadNetwork, peak_center_s: float) -> CongestionFigures:
    by_t = ratio_by_interval(edges, network)
    starts = by_t.t_begin_s.to_numpy()
    peak = by_t.iloc[int(np.searchsorted(starts, peak_center_s, side="right")) - 1]
    first = by_t.iloc[0]
    return CongestionFigures(
        peak_t_s=float(peak.t_begin_s),
        peak_median=float(peak["median"]),
        peak_p90=float(peak.p90),
        offpeak_median=float(first["median"]),
        offpeak_p90=float(first.p90),
    )


def plot_ratio_over_day(
    days: list[pd.DataFrame], network: RoadNetwork, title: str, out: Path, labels: list[str] | None = None
) -> None:
    """Median and p90 ratio over the day. Without ``labels``: a line per statistic, the band spans the
    days. With a label per day (its conditions: ``calm``, ``rain+incidents`` …): a colour per label, the
    median solid and the p90 dashed, each the mean over that label's days."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    series = [ratio_by_interval(d, network).set_index("t_begin_s") for d in days]
    fig, ax = plt.subplots(figsize=(7.4, 3.8))
    if labels is None or len(set(labels)) == 1:
        for stat, colour in (("median", "tab:blue"), ("p90", "tab:red")):
            table = pd.concat([s[stat] for s in series], axis=1)
            minutes = table.index.to_numpy() / 60.0
            ax.plot(minutes, table.mean(axis=1), color=colour, label=f"{stat} over edges")
            if len(series) > 1:
                ax.fill_between(minutes, table.min(axis=1), table.max(axis=1), color=colour, alpha=0.2)
        suffix = f" ({len(days)} days, band = min–max)" if len(days) > 1 else ""
    else:
        colours = plt.get_cmap("tab10")
        for k, label in enumerate(sorted(set(labels))):
            group = [s for s, lab in zip(series, labels, strict=True) if lab == label]
            for stat, style in (("median", "-"), ("p90", "--")):
                table = pd.concat([s[stat] for s in group], axis=1)
                ax.plot(table.index.to_numpy() / 60.0, table.mean(axis=1), color=colours(k), ls=style,
                        label=f"{label} ({len(group)} d)" if stat == "median" else None)  # fmt: skip
        suffix = f" ({len(days)} days; solid median, dashed p90 over edges)"
    ax.axhline(1.0, color="grey", lw=0.8, ls=":", label="free flow")
    ax.set_xlabel("time of day [min] (interval start)")
    ax.set_ylabel("travel time / free flow")
    ax.set_title(title + suffix, fontsize=9)
    ax.legend(loc="upper left", fontsize=7)
    fig.tight_layout()
    with atomic_path(out) as tmp:
        fig.savefig(tmp, dpi=120)
    plt.close(fig)


def plot_congestion_map(
    edges: pd.DataFrame,
    network: RoadNetwork,
    t_begin_s: float,
    title: str,
    out: Path,
    incidents: Sequence[Incident] = (),
) -> None:
    """The network drawn edge by edge, coloured by the ratio in the interval starting at ``t_begin_s``;
    the day's incident edges are outlined (black while active in that interval, grey otherwise)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig = congestion_map_figure(edges, network, t_begin_s, title, incidents)
    with atomic_path(out) as tmp:
        fig.savefig(tmp, dpi=120)
    plt.close(fig)


def congestion_map_figure(
    edges: pd.DataFrame, network: RoadNetwork, t_begin_s: float, title: str, incidents: Sequence[Incident] = ()
) -> Figure:
    """The figure of :func:`plot_congestion_map`, not yet saved: its first axes hold two line collections,
    the unsampled edges (grey) and the sampled ones (coloured by their ratio, in the network's edge order)."""
    import matplotlib.pyplot as plt
    from matplotlib.collections import LineCollection

    sampled = ratio_frame(edges, network)
    at = sampled[sampled.t_begin_s == t_begin_s].set_index("edge_id")["ratio"]
    ratio = at.reindex(list(network.edge_ids)).to_numpy()
    a, b = network.node_xy[network.from_node], network.node_xy[network.to_node]
    direction = (b - a) / np.maximum(np.linalg.norm(b - a, axis=1, keepdims=True), 1e-9)
    shift = np.stack([direction[:, 1], -direction[:, 0]], axis=1) * 8.0  # right-hand side, 8 m apart
    segments = np.stack([a + shift, b + shift], axis=1)
    fig, ax = plt.subplots(figsize=(7.2, 6.0))
    unsampled = np.isnan(ratio)
    # LineCollection takes a sequence of (2, 2) segments: a list of the rows, not the 3-d array itself
    ax.add_collection(LineCollection(list(segments[unsampled]), colors="lightgrey", linewidths=1.0))
    lines = LineCollection(list(segments[~unsampled]), cmap="RdYlGn_r", linewidths=2.2)
    lines.set_array(ratio[~unsampled])
    lines.set_clim(1.0, max(3.0, float(np.nanpercentile(ratio, 95)) if (~unsampled).any() else 3.0))
    ax.add_collection(lines)
    index = network.edge_index()
    interval = float((edges.t_end_s - edges.t_begin_s).max()) if len(edges) else 0.0
    for incident in incidents:
        e = index[incident.edge_id]
        active = incident.t_start_s < t_begin_s + interval and incident.t_end_s > t_begin_s
        ax.plot(*segments[e].T, color="black" if active else "grey", lw=5.0, alpha=0.45, zorder=1)
        ax.annotate(f"{incident.severity:.0%} {incident.t_start_s / 60:.0f}–{incident.t_end_s / 60:.0f} min",
                    segments[e].mean(axis=0), fontsize=6, color="black" if active else "grey")  # fmt: skip
    fig.colorbar(lines, ax=ax, label="travel time / free flow")
    ax.autoscale()
    ax.set_aspect("equal")
    ax.set_axis_off()
    note = "; outlined: incidents (speed share, window)" if incidents else ""
    ax.set_title(f"{title}\ninterval from {t_begin_s / 60:.0f} min (grey: no traversal{note})", fontsize=8)
    fig.tight_layout()
    return fig
