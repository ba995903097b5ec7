"""Headless SUMO runs through libsumo, turned into Parquet traces.

libsumo runs one simulation per process (it is SUMO linked into Python); a run
that finds one already loaded raises SimulationError instead of corrupting it.
Many days run in worker processes, one fresh process per day.
"""

from __future__ import annotations

import json
import tempfile
import time
import xml.etree.ElementTree as ET
from collections.abc import Callable
from dataclasses import asdict, dataclass, field, replace
from pathlib import Path

from ueta_sumo.errors import ScenarioError, SimulationError
from ueta_sumo.fileio import atomic_dir, remove_stale_temporaries, write_parquet_atomic, write_text_atomic
from ueta_sumo.roadnet import RoadNetwork, load_network
from ueta_sumo.scenario.conditions import INCIDENTS, read_conditions
from ueta_sumo.scenario.manifest import (
    BACKGROUND,
    MANIFEST,
    ORDERS,
    RIDERS,
    Scenario,
    check_counts,
    file_sha256,
    load_scenario,
)
from ueta_sumo.scenario.tables import read_day_tables
from ueta_sumo.sumo.conditions import CONDITIONS_ADDITIONAL, conditions_additional
from ueta_sumo.sumo.sumocfg import as_arguments, day_options
from ueta_sumo.sumo.tools import binary
from ueta_sumo.sumo.traces import edge_data_additional, edge_intervals, read_edge_data, read_traversals

EDGES_FILE = "edges.parquet"
TRAVERSALS_FILE = "traversals.parquet"
SUMMARY_FILE = "summary.json"

Progress = Callable[[float], None]  # called with simulated seconds advanced


@dataclass(frozen=True)
class DaySummary:
    """What one simulated day cost and produced."""

    scale: str
    seed: int
    horizon_s: float
    wall_s: float
    vehicles_loaded: int
    vehicles_inserted: int
    teleports: int
    traversals: int
    files_sha256: dict[str, str] = field(default_factory=dict)  # the trace files as written (empty: an older day)
    inputs_sha256: dict[str, str] = field(default_factory=dict)  # what SUMO ran on (sim_inputs; empty: an older day)


def sim_inputs(folder: Path) -> dict[str, str]:
    """The sha256 of every file of the day that SUMO's run depends on: its manifest (seeds, the network's
    sha256, the scale config), the background routes and the conditions it loads."""
    names = [MANIFEST, BACKGROUND] + ([CONDITIONS_ADDITIONAL] if (folder / CONDITIONS_ADDITIONAL).exists() else [])
    return {name: file_sha256(folder / name) for name in names}


def check_background_edges(routes: Path, network: RoadNetwork) -> None:
    """Every edge of the background routes must exist in the network."""
    known = set(network.edge_ids)
    try:
        for _, el in ET.iterparse(routes):
            if el.tag == "route":
                unknown = [e for e in el.get("edges", "").split() if e not in known]
                if unknown:
                    raise ScenarioError(
                        f"{routes}: field 'route.edges': expected edge ids of {network.path.name}, "
                        f"got unknown {unknown[0]!r}"
                    )
            el.clear()
    except (ET.ParseError, FileNotFoundError) as exc:
        raise ScenarioError(f"{routes}: not a readable SUMO route file: {exc}") from None


def _statistics(path: Path) -> tuple[int, int, int]:
    """(loaded, inserted, teleports) from SUMO's ``--statistic-output``."""
    root = ET.parse(path).getroot()
    vehicles = root.find("vehicles")
    teleports = root.find("teleports")
    if vehicles is None or teleports is None:
        raise SimulationError(f"{path}: SUMO's statistics lack vehicles/teleports")
    return int(vehicles.get("loaded", 0)), int(vehicles.get("inserted", 0)), int(teleports.get("total", 0))


def _run_libsumo(args: list[str], horizon_s: float, progress: Progress | None, chunk_s: float = 300.0) -> None:
    import libsumo  # imported here: the only module that links SUMO into the process

    if libsumo.simulation.isLoaded():
        raise SimulationError("libsumo allows one simulation per process and one is already running")
    try:
        libsumo.start(args)
    except Exception as exc:  # libsumo raises its own exception types for bad input
        raise SimulationError(f"SUMO did not start: {exc}") from None
    try:
        t = 0.0
        while t < horizon_s:
            step_to = min(horizon_s, t + chunk_s)
            libsumo.simulationStep(step_to)
            if progress is not None:
                progress(step_to - t)
            t = step_to
    except Exception as exc:
        raise SimulationError(f"SUMO failed at t={t:g} s: {exc}") from None
    finally:
        libsumo.close()


def conditions_file(folder: Path, network: RoadNetwork, horizon_s: float) -> Path | None:
    """The day's ``conditions.add.xml``, checked against what ``scenario.toml`` and ``incidents.csv`` record
    (the file ``day.sumocfg`` loads must be the conditions the reports show); None on a day without one."""
    expected = conditions_additional(read_conditions(folder, network, horizon_s), network)
    path = folder / CONDITIONS_ADDITIONAL
    found = path.read_text(encoding="utf-8") if path.is_file() else None
    if found != expected:
        state = "is missing" if found is None else ("is there but the day has no conditions" if expected is None
                                                    else "differs from them")  # fmt: skip
        raise ScenarioError(
            f"{path}: expected the SUMO file of the conditions recorded in {folder / INCIDENTS} and the [conditions] "
            f"of scenario.toml, but it {state}; remake the day (`ueta scenario --force`)"
        )
    return None if expected is None else path.resolve()


def traces_complete(traces_dir: Path) -> bool:
    """Every trace file is there and is the file that was written (its sha256 is the one in
    ``summary.json``; a day made before the hashes were recorded: its Parquet footers read), and the
    traces are of the day's own inputs as they are now (:func:`sim_inputs`; a day made before those were
    recorded: of its seed and scale). Anything else means "simulate it again"."""
    import pyarrow.parquet as pq

    try:
        summary = json.loads((traces_dir / SUMMARY_FILE).read_text())
        recorded = summary.get("files_sha256") or {}
        inputs = summary.get("inputs_sha256") or {}
        folder = traces_dir.parent
        if inputs:
            if inputs != sim_inputs(folder):
                return False
        else:
            manifest = load_scenario(folder).manifest
            if (summary.get("seed"), summary.get("scale")) != (manifest.seed, manifest.scale):
                return False
    except (OSError, json.JSONDecodeError, AttributeError, ScenarioError):
        return False
    for name in (EDGES_FILE, TRAVERSALS_FILE):
        path = traces_dir / name
        try:
            if recorded:
                if file_sha256(path) != recorded.get(name):
                    return False
            else:
                pq.read_metadata(path)
        except Exception:  # missing, truncated, not Parquet: all mean "make it again"
            return False
    return True


def simulate_scenario(folder: Path, progress: Progress | None = None, force: bool = False) -> DaySummary:
    """Run one scenario headless and write ``<folder>/traces/`` atomically.

    An existing complete ``traces/`` is kept (the run resumes) unless ``force``; an
    incomplete one (a file missing or truncated), or one of other inputs (an edited
    ``background.rou.xml`` or ``scenario.toml``, another day's traces), is made again.
    """
    scenario = load_scenario(folder)
    network = load_network(scenario.network_path)
    # validated before the early return: a day with traces but broken tables is not "done"
    orders, riders = read_day_tables(folder / ORDERS, folder / RIDERS, network, scenario.config.horizon_s)
    check_counts(scenario, len(orders), len(riders))
    if not force and traces_complete(scenario.traces_dir):
        return read_summary(scenario)
    check_background_edges(folder / BACKGROUND, network)
    config = scenario.config
    # SUMO's files go to a hidden folder of the day, so that a killed run's are removed by the next
    work_area = folder / "sumo-work"
    remove_stale_temporaries(work_area)
    with tempfile.TemporaryDirectory(prefix=f".{work_area.name}.", dir=folder) as work_dir:
        work = Path(work_dir).resolve()  # SUMO resolves paths in an additional file against its folder
        (work / "edgedata.add.xml").write_text(edge_data_additional(config.traces.interval_s, work / "edgedata.xml"))
        extra = conditions_file(folder, network, config.horizon_s)
        options = day_options(scenario.network_path, folder / BACKGROUND, config, scenario.manifest.sumo_seed, extra)
        # the day's conditions load before the routes (rain redefines the default vehicle type)
        additional = [options.pop("additional-files")] if "additional-files" in options else []
        additional.append(str(work / "edgedata.add.xml"))
        args = [
            str(binary("sumo")),
            *as_arguments(options),
            "--additional-files", ",".join(additional),
            "--vehroute-output", str(work / "vehroutes.xml"),
            "--vehroute-output.exit-times", "true",
            "--vehroute-output.write-unfinished", "true",
            "--statistic-output", str(work / "statistics.xml"),
            "--no-step-log", "true",
            "--no-warnings", "true",
        ]  # fmt: skip
        started = time.perf_counter()
        _run_libsumo(args, config.horizon_s, progress)
        wall = time.perf_counter() - started
        traversals = read_traversals(work / "vehroutes.xml", set(network.edge_ids))
        edges = edge_intervals(
            traversals,
            read_edge_data(work / "edgedata.xml"),
            network.edge_ids,
            config.traces.interval_s,
            config.horizon_s,
        )
        loaded, inserted, teleports = _statistics(work / "statistics.xml")
    summary = DaySummary(
        scale=config.name,
        seed=scenario.manifest.seed,
        horizon_s=config.horizon_s,
        wall_s=round(wall, 3),
        vehicles_loaded=loaded,
        vehicles_inserted=inserted,
        teleports=teleports,
        traversals=len(traversals),
    )
    with atomic_dir(scenario.traces_dir) as tmp:
        write_parquet_atomic(tmp / EDGES_FILE, edges)
        write_parquet_atomic(tmp / TRAVERSALS_FILE, traversals)
        summary = replace(summary, files_sha256={n: file_sha256(tmp / n) for n in (EDGES_FILE, TRAVERSALS_FILE)},
                          inputs_sha256=sim_inputs(folder))  # fmt: skip
        write_text_atomic(tmp / SUMMARY_FILE, json.dumps(asdict(summary), indent=2) + "\n")
    return summary


def read_summary(scenario: Scenario) -> DaySummary:
    """The summary of a simulated scenario."""
    path = scenario.traces_dir / SUMMARY_FILE
    try:
        return DaySummary(**json.loads(path.read_text()))
    except (OSError, json.JSONDecodeError, TypeError) as exc:
        raise ScenarioError(f"{path}: not a readable trace summary: {exc}") from None
