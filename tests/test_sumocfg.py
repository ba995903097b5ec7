"""A day's ``day.sumocfg``: SUMO reads from it exactly the options the headless run uses."""

from __future__ import annotations

import subprocess
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

from ueta_sumo.scenario.manifest import BACKGROUND, load_scenario
from ueta_sumo.sumo.sumocfg import SUMOCFG, day_options
from ueta_sumo.sumo.tools import binary, sumo_env


def run_sumo(*args: str, cwd: str | None = None) -> subprocess.CompletedProcess[str]:
    return subprocess.run([str(binary("sumo")), *args], cwd=cwd, env=sumo_env(), capture_output=True, text=True,
                          check=False)  # fmt: skip


@pytest.mark.sumo
def test_sumo_reads_the_day_config_as_the_headless_run_does(fresh_scenario: Path, tmp_path: Path) -> None:
    scenario = load_scenario(fresh_scenario)
    saved = tmp_path / "resolved.sumocfg"
    # SUMO resolves the file (relative paths against its folder) and writes what it read
    proc = run_sumo("-c", str(fresh_scenario / SUMOCFG), "--save-configuration", str(saved))
    assert proc.returncode == 0, proc.stderr
    read = {el.tag: el.get("value", "") for el in ET.parse(saved).getroot().iter() if el.get("value") is not None}
    expected = day_options(
        scenario.network_path, fresh_scenario / BACKGROUND, scenario.config, scenario.manifest.sumo_seed
    )
    for key, value in expected.items():
        got = read[key]
        if key in ("net-file", "route-files"):
            assert Path(got).resolve() == Path(value).resolve(), key
        else:
            assert float(got) == float(value), key


@pytest.mark.sumo
def test_the_day_config_runs_headless(fresh_scenario: Path) -> None:
    # paths in the file are relative to the file, not to where sumo starts
    proc = run_sumo("-c", str(fresh_scenario / SUMOCFG), "--end", "60", "--duration-log.statistics", "true", cwd="/")
    assert proc.returncode == 0, proc.stderr
    inserted = int(proc.stdout.split("Inserted: ")[1].split()[0])
    assert inserted > 0  # the background traffic of the day drives


REFERENCE = Path(__file__).resolve().parents[1] / "scenarios"


@pytest.mark.sumo
@pytest.mark.parametrize("scale", ["small", "main", "large"])
def test_the_committed_reference_days_open_in_sumo(scale: str) -> None:
    """`sumo-gui -c scenarios/<scale>/day.sumocfg` opens the day: SUMO loads it headless, and it is still valid."""
    folder = REFERENCE / scale
    scenario = load_scenario(folder)  # the network's sha256 still matches networks/<scale>.net.xml
    assert scenario.manifest.scale == scale and scenario.manifest.seed == 0
    proc = run_sumo("-c", str(folder / SUMOCFG), "--end", "1", "--duration-log.statistics", "true")
    assert proc.returncode == 0, proc.stderr
    inserted = int(proc.stdout.split("Inserted: ")[1].split()[0])
    assert inserted > 0  # the day's first background vehicles drive
