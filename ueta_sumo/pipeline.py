"""Composition root for making worlds: scenarios and their SUMO days, many at once, and their report.

A folder of days holds one scenario per seed, ``day_<seed>/``, each with its
``traces/``. Finished days are skipped, so an interrupted run resumes where it
stopped; ``days.csv`` and ``congestion.md`` are rewritten atomically at the end.
"""

from __future__ import annotations

from collections.abc import Iterator, Sequence
from dataclasses import asdict
from pathlib import Path

import pandas as pd

from ueta_sumo.cluster import LOCAL, Backend
from ueta_sumo.config import ScaleConfig, config_to_dict
from ueta_sumo.days import make_scenario
from ueta_sumo.errors import ConfigError, ScenarioError
from ueta_sumo.fileio import folder_lock, write_csv_atomic, write_text_atomic
from ueta_sumo.fingerprints import first_difference
from ueta_sumo.report.congestion import (
    CongestionFigures,
    congestion_figures,
    plot_congestion_map,
    plot_ratio_over_day,
)
from ueta_sumo.roadnet import RoadNetwork
from ueta_sumo.scenario.conditions import DayConditions, read_conditions
from ueta_sumo.scenario.manifest import MANIFEST, TRACES, file_sha256, load_scenario
from ueta_sumo.sumo.run import EDGES_FILE, DaySummary, read_summary, simulate_scenario, traces_complete
from ueta_sumo.workers import run_parallel

MAX_SEEDS = 10_000  # more days than any study here needs; a typo like 0-999999999 must not start them
CEILING_SEEDS = 1_000_000  # even with --many-days: a million days is beyond any machine's disk


def parse_seeds(text: str, limit: int | None = MAX_SEEDS) -> list[int]:
    """``"0-11"``, ``"3"`` or ``"0,2,5-7"`` → sorted unique seeds (at most ``limit``; None: no cap)."""
    seeds: set[int] = set()
    expected = "a list like '0-11' or '0,2,5-7' of integers >= 0"
    try:
        for part in text.split(","):
            lo, dash, hi = part.strip().partition("-")
            if dash and not hi:
                raise ValueError  # "0-" is not "0"
            first, last = int(lo), int(hi) if dash else int(lo)
            if first < 0 or last < first:
                raise ValueError
            if limit is not None and last - first + 1 + len(seeds) > limit:
                raise ConfigError("--seeds", "seeds", f"at most {limit} days (--many-days lifts the cap)", text)
            if last - first + 1 + len(seeds) > CEILING_SEEDS:
                raise ConfigError("--seeds", "seeds", f"at most {CEILING_SEEDS} days, even with --many-days", text)
            seeds.update(range(first, last + 1))
    except ValueError:
        raise ConfigError("--seeds", "seeds", expected, text) from None
    return sorted(seeds)


def day_folder(out: Path, seed: int) -> Path:
    return out / f"day_{seed:03d}"


def check_day_matches(folder: Path, config: ScaleConfig, network_path: Path, seed: int) -> None:
    """Refuse an existing day made with another seed, scale config or network (its results would be mislabelled)."""
    if not (folder / MANIFEST).exists():
        return
    scenario = load_scenario(folder)
    if scenario.manifest.seed != seed:
        raise ScenarioError(f"{folder / MANIFEST}: field 'scenario.seed': expected {seed} (the folder's), "
                            f"got {scenario.manifest.seed}")  # fmt: skip
    found = first_difference(config_to_dict(scenario.config), config_to_dict(config))
    if found is not None:
        field, was, now = found
        raise ScenarioError(
            f"{folder / MANIFEST}: field 'config.{field}': the day was made with {was!r}, this run's scale config "
            f"has {now!r}; use another folder of days or delete {folder}"
        )
    # the network is compared by content, not by path: days made in one checkout serve another's
    # identical network (a copy of the repository, a Ray worker's unpacked file)
    ours = file_sha256(network_path)
    if scenario.manifest.network_sha256 != ours:
        raise ScenarioError(
            f"{folder / MANIFEST}: field 'network': the day was made on another network than this run's "
            f"{network_path.resolve()} (sha256 {scenario.manifest.network_sha256[:12]}… against "
            f"{ours[:12]}…); use another folder of days or delete {folder}"
        )


def make_day(config: ScaleConfig, network_path: Path, seed: int, folder: Path) -> DaySummary:
    """Make (if needed) and simulate one day. Runs in a worker process of its own.

    The day is locked while it is made: two runs that need the same day (an
    evaluation and a training sharing ``runs/days``) make it once.
    """
    with folder_lock(folder, wait=True):
        check_day_matches(folder, config, network_path, seed)  # again: another run may have made it meanwhile
        if not (folder / MANIFEST).exists():
            make_scenario(config, network_path, seed, folder)
        return simulate_scenario(folder)


def make_day_on_ray(config: ScaleConfig, network: bytes, relative: str, seed: int) -> tuple[DaySummary, bytes]:
    """:func:`make_day` on a Ray worker, with no shared file system: the network comes as bytes, the
    simulated day goes back as a bundle. The day is made at the same path relative to its network
    (``relative``, the manifest's) as the driver's, so its manifest holds there unchanged."""
    import shutil
    import tempfile

    from ueta_sumo.cluster import climbs, pack_folder

    ups = climbs(relative)
    root = Path(tempfile.mkdtemp(prefix="ueta_day_"))
    try:
        folder = root.joinpath(*(["up"] * max(0, ups - 1)), day_folder(Path(), seed).name)
        network_path = (folder / relative).resolve()
        network_path.parent.mkdir(parents=True, exist_ok=True)
        network_path.write_bytes(network)
        summary = make_day(config, network_path, seed, folder)
        return summary, pack_folder(folder, ".")
    finally:
        shutil.rmtree(root, ignore_errors=True)


def install_day(bundle: bytes, folder: Path) -> None:
    """A day made elsewhere, written into ``folder`` atomically (under its lock)."""
    from ueta_sumo.cluster import unpack
    from ueta_sumo.fileio import atomic_dir

    with folder_lock(folder, wait=True), atomic_dir(folder) as tmp:
        unpack(bundle, tmp)


def simulate_locked(folder: Path) -> DaySummary:
    """Simulate one scenario folder (if it has no traces yet) under its lock. Runs in a worker."""
    with folder_lock(folder, wait=True):
        return simulate_scenario(folder)


def simulate_folders(folders: Sequence[Path], jobs: int = 2) -> list[DaySummary]:
    """Simulate the given scenario folders that lack traces, one process per day."""
    todo = [f for f in folders if not traces_complete(f / TRACES)]
    for _ in run_parallel(simulate_locked, [(f,) for f in todo], jobs, fresh_process=True):
        pass
    return [read_summary(load_scenario(f)) for f in folders]


def make_days(
    config: ScaleConfig,
    network_path: Path,
    seeds: Sequence[int],
    out: Path,
    jobs: int = 2,
    show_progress: bool = True,
    backend: Backend = LOCAL,
) -> list[DaySummary]:
    """Make and simulate one day per seed under ``out``; returns the summaries in seed order.

    With a Ray ``backend`` each day is made on a worker and comes back as a bundle (no shared
    file system), written here as it arrives."""
    from tqdm import tqdm

    results: dict[int, DaySummary] = {}
    for s in seeds:  # a day made otherwise is never taken for one of these
        check_day_matches(day_folder(out, s), config, network_path, s)
    for s in seeds:  # finished days are read, not handed to a worker; a damaged one is made again
        if traces_complete(day_folder(out, s) / TRACES):
            results[s] = read_summary(load_scenario(day_folder(out, s)))
    todo = [s for s in seeds if s not in results]
    if not todo:
        return [results[s] for s in sorted(results)]
    # one fresh process per day: libsumo holds one simulation per process
    tasks = [(config, network_path, s, day_folder(out, s)) for s in todo]
    finished = _days_on_ray(config, network_path, todo, out, jobs, backend) if backend.is_ray else (
        run_parallel(make_day, tasks, jobs, fresh_process=True))  # fmt: skip
    with tqdm(total=len(seeds), initial=len(results), desc=f"{config.name} days", unit="day",
              disable=not show_progress) as bar:  # fmt: skip
        for summary in finished:
            results[summary.seed] = summary
            bar.set_postfix(seed=summary.seed, wall_s=summary.wall_s)
            bar.update()
    return [results[s] for s in sorted(results)]


def _days_on_ray(
    config: ScaleConfig, network_path: Path, seeds: Sequence[int], out: Path, jobs: int, backend: Backend
) -> Iterator[DaySummary]:
    from ueta_sumo.cluster import connect, run_on_ray
    from ueta_sumo.scenario.manifest import relative_network

    ray = connect(backend, jobs)
    network = ray.put(network_path.read_bytes())
    out.mkdir(parents=True, exist_ok=True)
    tasks = [(config, network, relative_network(network_path, day_folder(out, s)), s) for s in seeds]
    labels = [f"{config.name} day {s}" for s in seeds]
    for index, (summary, bundle) in run_on_ray(make_day_on_ray, tasks, labels, backend, jobs, fresh_process=True):
        install_day(bundle, day_folder(out, seeds[index]))
        yield summary


def day_row(
    summary: DaySummary, figures: CongestionFigures, orders: int, riders: int, conditions: DayConditions
) -> dict[str, float | int | str]:
    return {
        **{k: v for k, v in asdict(summary).items() if k != "files_sha256"},
        **asdict(figures),
        "teleport_pct": 100.0 * summary.teleports / max(1, summary.vehicles_inserted),
        "orders": orders,
        "riders": riders,
        "conditions": conditions.label,
        "demand_factor": conditions.demand_factor,
        "rain": conditions.rain,
        "incidents": len(conditions.incidents),
        "surges": len(conditions.surges),
    }


def world_report(out: Path, summaries: Sequence[DaySummary], network: RoadNetwork, config: ScaleConfig) -> pd.DataFrame:
    """Write ``days.csv``, ``congestion.md`` and the plots for a folder of days; return the table."""
    rows, edge_tables, day_conditions = [], [], []
    for summary in summaries:
        scenario = load_scenario(day_folder(out, summary.seed))
        edges = pd.read_parquet(scenario.traces_dir / EDGES_FILE)
        edge_tables.append(edges)
        conditions = read_conditions(scenario.folder, network, config.horizon_s)
        day_conditions.append(conditions)
        figures = congestion_figures(edges, network, config.profile.peak_center_s)
        rows.append(day_row(summary, figures, scenario.manifest.orders, scenario.manifest.riders, conditions))
    table = pd.DataFrame(rows)
    write_csv_atomic(out / "days.csv", table)
    plots = out / "plots"
    title = f"{config.name}: travel time over free flow"
    labels = [c.label for c in day_conditions]
    plot_ratio_over_day(edge_tables, network, title, plots / "ratio_over_day.png", labels=labels)
    # the map shows the first day with incidents (what a user wants to see), else the first day
    shown = next((k for k, c in enumerate(day_conditions) if c.incidents), 0)
    peak_t = float(table.peak_t_s.iloc[shown])
    plot_congestion_map(edge_tables[shown], network, peak_t,
                        f"{config.name} day {summaries[shown].seed} ({day_conditions[shown].label}) at the peak",
                        plots / "peak_map.png", incidents=day_conditions[shown].incidents)  # fmt: skip
    write_text_atomic(out / "congestion.md", congestion_markdown(table, config))
    return table


def congestion_markdown(table: pd.DataFrame, config: ScaleConfig) -> str:
    """The per-scale figures an issue's closing note asks for, as markdown."""
    mean = table.mean(numeric_only=True)
    lines = [
        f"# {config.name}: {len(table)} simulated days of {config.horizon_s / 3600:g} h",
        "",
        "| figure | mean over days | min | max |",
        "|---|---|---|---|",
    ]
    for column, label in (
        ("wall_s", "SUMO wall time per day [s]"),
        ("vehicles_inserted", "vehicles inserted"),
        ("teleports", "teleports"),
        ("teleport_pct", "teleports [% of vehicles]"),
        ("peak_median", "peak median ratio to free flow"),
        ("peak_p90", "peak p90 ratio to free flow"),
        ("offpeak_median", "off-peak (first interval) median ratio"),
        ("offpeak_p90", "off-peak (first interval) p90 ratio"),
        ("orders", "orders"),
        ("riders", "riders"),
        ("demand_factor", "demand factor (traffic and orders)"),
        ("incidents", "incidents"),
        ("surges", "surges"),
    ):
        lines.append(f"| {label} | {mean[column]:.2f} | {table[column].min():.2f} | {table[column].max():.2f} |")
    c = config.conditions
    lines += ["", f"Conditions (`[conditions]`, preset `{c.preset}`): {c.incidents_per_hour:g} incidents/h, "
              f"rain on {c.rain_probability:.0%} of days, demand σ {c.demand_sigma:g}, "
              f"{c.surges_per_day:g} surges/day, rerouting every {c.rerouting_period_s:g} s (0: none).", "",
              "| conditions | days | peak median ratio | peak p90 ratio | orders |",
              "|---|---|---|---|---|"]  # fmt: skip
    for label, group in table.groupby("conditions"):  # type: ignore[assignment]
        lines.append(f"| {label} | {len(group)} | {group.peak_median.mean():.2f} | {group.peak_p90.mean():.2f} | "
                     f"{group.orders.mean():.0f} |")  # fmt: skip
    lines += ["", "Plots: `plots/ratio_over_day.png` (a colour per conditions), `plots/peak_map.png` (incident "
              "edges outlined).", ""]  # fmt: skip
    return "\n".join(lines)
