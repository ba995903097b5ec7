"""Travel-time traces from SUMO's own outputs, in the Parquet layout of DESIGN.md.

* Traversals come from ``vehroute-output`` with ``exit-times``: a vehicle enters
  edge ``k`` when it leaves edge ``k-1``. A vehicle that rerouted (the rerouting device
  of varied days) is written as a ``routeDistribution``; its last route, the one it
  drove, from its first edge, carries the exit times. Only *interior* edges of a route are kept
  (entered from the upstream junction and left through the downstream one); the
  first edge starts mid-edge from standstill and the last ends before the
  junction, so neither is a traversal of the whole edge. A traversal's time
  therefore includes crossing the downstream junction, as routing costs do.
* Edge intervals aggregate traversals by the interval in which the vehicle
  *entered* the edge: ``mean_tt_s``, ``std_tt_s`` (sample std, ddof=1; NaN when
  ``n < 2``) and ``n``; ``mean_tt_s`` is NaN when ``n == 0``. ``speed_mps`` and
  ``density`` (vehicles/km) come from SUMO's ``edgeData`` over the same interval.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pandas as pd

from ueta_sumo.errors import SimulationError

EDGE_COLUMNS = ["edge_id", "t_begin_s", "t_end_s", "mean_tt_s", "std_tt_s", "n", "speed_mps", "density"]
TRAVERSAL_COLUMNS = ["vehicle_id", "edge_id", "t_enter_s", "t_exit_s"]


def edge_data_additional(interval_s: float, out_file: Path) -> str:
    """The additional-file text that makes SUMO write ``edgeData`` every ``interval_s``."""
    return (
        "<additional>\n"
        f'    <edgeData id="ueta" period="{interval_s:g}" file="{out_file}" excludeEmpty="false"/>\n'
        "</additional>\n"
    )


def read_traversals(vehroute_xml: Path, known_edges: set[str]) -> pd.DataFrame:
    """Per-vehicle interior-edge traversals from a vehroute output with exit times."""
    vehicles: list[str] = []
    edges: list[str] = []
    enter: list[float] = []
    exit_: list[float] = []
    try:
        for _, el in ET.iterparse(vehroute_xml):
            if el.tag != "vehicle":
                continue
            route = el.find("route")
            if route is None:  # rerouted: a routeDistribution of the routes it had; the one driven has exit times
                driven = [r for r in el.findall("routeDistribution/route") if r.get("exitTimes")]
                route = driven[-1] if driven else None
            times = route.get("exitTimes") if route is not None else None
            if route is not None and times:
                ids = route.get("edges", "").split()
                ex = [float(x) for x in times.split()]
                # an unfinished vehicle lists its whole route, with exit time -1 for edges not yet left
                left = next((k for k, x in enumerate(ex) if x < 0), len(ex))
                vid = el.get("id", "")
                for k in range(1, min(left, len(ids) - 1)):
                    if ids[k] in known_edges:
                        vehicles.append(vid)
                        edges.append(ids[k])
                        enter.append(ex[k - 1])
                        exit_.append(ex[k])
            el.clear()
    except (ET.ParseError, FileNotFoundError) as exc:
        raise SimulationError(f"{vehroute_xml}: SUMO's vehroute output is unreadable: {exc}") from None
    return pd.DataFrame(
        {
            "vehicle_id": pd.Series(vehicles, dtype=str),
            "edge_id": pd.Series(edges, dtype=str),
            "t_enter_s": np.asarray(enter, dtype=np.float64),
            "t_exit_s": np.asarray(exit_, dtype=np.float64),
        }
    )


def read_edge_data(edgedata_xml: Path) -> pd.DataFrame:
    """SUMO's ``edgeData``: one row per (edge, interval) with speed and density."""
    rows: list[tuple[str, float, float, float, float]] = []
    try:
        for _, el in ET.iterparse(edgedata_xml):
            if el.tag == "interval":
                begin, end = float(el.get("begin", "nan")), float(el.get("end", "nan"))
                for edge in el.iter("edge"):
                    speed = float(edge.get("speed", "nan"))
                    density = float(edge.get("density", "0"))
                    rows.append((edge.get("id", ""), begin, end, speed, density))
                el.clear()
    except (ET.ParseError, FileNotFoundError) as exc:
        raise SimulationError(f"{edgedata_xml}: SUMO's edgeData output is unreadable: {exc}") from None
    return pd.DataFrame(rows, columns=["edge_id", "t_begin_s", "t_end_s", "speed_mps", "density"])


def edge_intervals(
    traversals: pd.DataFrame, edge_data: pd.DataFrame, edge_ids: tuple[str, ...], interval_s: float, horizon_s: float
) -> pd.DataFrame:
    """Per (edge, interval) travel-time statistics; every edge and interval gets a row."""
    n_slots = math.ceil(horizon_s / interval_s)
    grid = pd.MultiIndex.from_product([list(edge_ids), range(n_slots)], names=["edge_id", "slot"])
    tt = traversals.t_exit_s - traversals.t_enter_s
    slot = np.minimum((traversals.t_enter_s // interval_s).astype(np.int64), n_slots - 1)
    stats = (
        pd.DataFrame({"edge_id": traversals.edge_id, "slot": slot, "tt": tt})
        .groupby(["edge_id", "slot"])["tt"]
        .agg(mean_tt_s="mean", std_tt_s="std", n="count")
        .reindex(grid)
    )
    stats["n"] = stats["n"].fillna(0).astype(np.int64)
    frame = stats.reset_index()
    frame["t_begin_s"] = frame.slot * interval_s
    frame["t_end_s"] = np.minimum((frame.slot + 1) * interval_s, horizon_s)
    meandata = edge_data.assign(slot=(edge_data.t_begin_s // interval_s).astype(np.int64))
    frame = frame.merge(meandata[["edge_id", "slot", "speed_mps", "density"]], on=["edge_id", "slot"], how="left")
    frame["density"] = frame["density"].fillna(0.0)
    return frame[EDGE_COLUMNS]
