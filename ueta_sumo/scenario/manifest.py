"""The scenario manifest ``scenario.toml``: what a scenario folder is and how it was made."""

from __future__ import annotations

import functools
import hashlib
import os
import tomllib
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

import tomli_w

from ueta_sumo.config import NETWORK_DIR, ScaleConfig, config_from_dict, config_to_dict
from ueta_sumo.errors import ConfigError, ScenarioError
from ueta_sumo.fileio import write_text_atomic

MANIFEST = "scenario.toml"
ORDERS = "orders.csv"
RIDERS = "riders.csv"
BACKGROUND = "background.rou.xml"
TRACES = "traces"


@dataclass(frozen=True)
class Manifest:
    """Identity of a scenario: scale, seeds, network and the counts it was made with."""

    scale: str
    seed: int
    horizon_s: float
    network: str  # path of the .net.xml, relative to the scenario folder
    network_sha256: str
    sumo_seed: int
    trips_seed: int
    background_vehicles: int
    orders: int
    riders: int


@functools.lru_cache(maxsize=64)
def _cached_sha256(path: Path, size: int, mtime_ns: int, ctime_ns: int, inode: int) -> str:
    digest = hashlib.sha256()
    with path.open("rb") as fh:
        for block in iter(lambda: fh.read(1 << 20), b""):
            digest.update(block)
    return digest.hexdigest()


def file_sha256(path: Path) -> str:
    """The file's sha256, hashed once per process while the file (inode, size, times) stays the same."""
    stat = path.stat()
    return _cached_sha256(path.resolve(), stat.st_size, stat.st_mtime_ns, stat.st_ctime_ns, stat.st_ino)


def relative_network(network: Path, folder: Path) -> str:
    return os.path.relpath(network.resolve(), folder.resolve())


def write_manifest(
    folder: Path,
    manifest: Manifest,
    config: ScaleConfig,
    conditions: dict[str, Any] | None = None,
    fleet: dict[str, Any] | None = None,
) -> None:
    """``scenario.toml``: the manifest, the scale config, what the day's conditions were drawn to be and
    how its fleet was scheduled (``[fleet]``: the demand forecast the riders were scheduled to)."""
    doc: dict[str, Any] = {"scenario": asdict(manifest), "config": config_to_dict(config)}
    if conditions is not None:
        doc["conditions"] = conditions
    if fleet is not None:
        doc["fleet"] = fleet
    write_text_atomic(folder / MANIFEST, tomli_w.dumps(doc))


@dataclass(frozen=True)
class Scenario:
    """A scenario folder on disk, validated: its manifest, config and resolved network path, and the demand
    forecast its riders were scheduled to (``[fleet]``; 1 for a day made before schedules existed)."""

    folder: Path
    manifest: Manifest
    config: ScaleConfig
    network_path: Path
    fleet_forecast: float = 1.0

    @property
    def traces_dir(self) -> Path:
        return self.folder / TRACES


def check_counts(scenario: Scenario, orders: int, riders: int) -> None:
    """The manifest's counts are those of the tables (reports take them from the manifest)."""
    for name, recorded, rows, table in (("orders", scenario.manifest.orders, orders, ORDERS),
                                         ("riders", scenario.manifest.riders, riders, RIDERS)):  # fmt: skip
        if recorded != rows:
            raise ScenarioError(
                f"{scenario.folder / MANIFEST}: field 'scenario.{name}': expected the {rows} rows of {table}, "
                f"got {recorded}"
            )


def _network_by_sha256(sha256: str) -> Path | None:
    """The repository's network (``networks/*.net.xml``) with this content, if one has it."""
    return next((p.resolve() for p in sorted(NETWORK_DIR.glob("*.net.xml")) if file_sha256(p) == sha256), None)


def load_scenario(folder: Path) -> Scenario:
    """Open a scenario folder; a missing or inconsistent manifest raises ScenarioError."""
    path = folder / MANIFEST
    if not path.is_file():
        raise ScenarioError(f"{path}: not found; expected a scenario folder made by `ueta scenario`")
    try:
        doc = tomllib.loads(path.read_text(encoding="utf-8"))
    except tomllib.TOMLDecodeError as exc:
        raise ScenarioError(f"{path}: not valid TOML: {exc}") from None
    fields = Manifest.__dataclass_fields__
    raw = doc.get("scenario")
    if not isinstance(raw, dict) or set(fields) - set(raw):
        missing = sorted(set(fields) - set(raw or {}))
        raise ScenarioError(f"{path}: field 'scenario': expected a [scenario] table with {missing}")
    kinds: dict[str, tuple[type, ...]] = {"scale": (str,), "network": (str,), "network_sha256": (str,),
                                          "horizon_s": (int, float)}  # fmt: skip
    for name in fields:
        kind = kinds.get(name, (int,))
        value = raw[name]
        if not isinstance(value, kind) or isinstance(value, bool):
            expected = "a number" if float in kind else f"a {kind[0].__name__}"
            raise ScenarioError(f"{path}: field 'scenario.{name}': expected {expected}, got {value!r}")
    try:
        manifest = Manifest(**{k: raw[k] for k in fields})
        config = config_from_dict(doc.get("config", {}), source=f"{path} [config]")
    except (TypeError, ConfigError) as exc:
        raise ScenarioError(str(exc)) from None
    for name, recorded, configured in (("horizon_s", manifest.horizon_s, config.horizon_s),
                                       ("scale", manifest.scale, config.name)):  # fmt: skip
        if recorded != configured:
            raise ScenarioError(
                f"{path}: field 'scenario.{name}': expected the [config] value {configured!r}, got {recorded!r}"
            )
    network_path = (folder / manifest.network).resolve()
    if not network_path.is_file():
        # a folder copied out of the repository: its relative path leads nowhere, but the network it was
        # made on may still be one of the repository's, known by its content
        network_path = _network_by_sha256(manifest.network_sha256) or network_path
    if not network_path.is_file():
        raise ScenarioError(
            f"{path}: field 'network': expected an existing .net.xml, got {manifest.network!r} "
            f"(looked for by its sha256 {manifest.network_sha256[:12]}… in {NETWORK_DIR} too)"
        )
    actual = file_sha256(network_path)
    if actual != manifest.network_sha256:
        raise ScenarioError(
            f"{path}: field 'network_sha256': expected the sha256 of {network_path} ({actual[:12]}…), "
            f"got {str(manifest.network_sha256)[:12]}…; the network changed after this day was made — "
            "restore it, or remake the day (`ueta scenario --force`)"
        )
    fleet = doc.get("fleet", {})
    forecast = fleet.get("forecast", 1.0) if isinstance(fleet, dict) else None
    if not isinstance(forecast, int | float) or isinstance(forecast, bool) or not forecast > 0:
        raise ScenarioError(f"{path}: field 'fleet.forecast': expected a number > 0, got {forecast!r}")
    return Scenario(folder=folder, manifest=manifest, config=config, network_path=network_path,
                    fleet_forecast=float(forecast))  # fmt: skip
