"""Shared fixtures: the 3x3 test grid and one simulated five-minute day on it."""

from __future__ import annotations

from pathlib import Path

import pytest

from ueta_sumo.config import ScaleConfig, load_config
from ueta_sumo.days import make_scenario
from ueta_sumo.roadnet import RoadNetwork, load_network
from ueta_sumo.sumo.run import simulate_scenario

DATA = Path(__file__).parent / "data"
TINY_TOML = DATA / "tiny.toml"
GRID3 = DATA / "grid3.net.xml"


@pytest.fixture(scope="session")
def tiny_config() -> ScaleConfig:
    """The test scale: 3x3 grid, 300 s horizon, 3 riders."""
    return load_config(TINY_TOML)


@pytest.fixture(scope="session")
def grid3_path() -> Path:
    """Path of the committed 3x3 grid."""
    return GRID3


@pytest.fixture(scope="session")
def grid3() -> RoadNetwork:
    """The committed 3x3 grid (24 edges, traffic lights at every junction)."""
    return load_network(GRID3)


@pytest.fixture(scope="session")
def simulated_day(tmp_path_factory: pytest.TempPathFactory, tiny_config: ScaleConfig) -> Path:
    """A tiny scenario (seed 0) simulated once for the session. Tests must not modify it."""
    folder = tmp_path_factory.mktemp("days") / "day_000"
    make_scenario(tiny_config, GRID3, 0, folder)
    simulate_scenario(folder)
    return folder


@pytest.fixture
def fresh_scenario(tmp_path: Path, tiny_config: ScaleConfig) -> Path:
    """A private, writable tiny scenario (seed 0), not yet simulated."""
    return make_scenario(tiny_config, GRID3, 0, tmp_path / "day")


@pytest.fixture(scope="session")
def training_day(tmp_path_factory: pytest.TempPathFactory, tiny_config: ScaleConfig) -> Path:
    """A second tiny day (seed 1000): the planning tables of the test world."""
    folder = tmp_path_factory.mktemp("train") / "day_1000"
    make_scenario(tiny_config, GRID3, 1000, folder)
    simulate_scenario(folder)
    return folder


@pytest.fixture(scope="session")
def tiny_world(simulated_day: Path, training_day: Path):  # type: ignore[no-untyped-def]
    """The world of the simulated tiny day, planning on the training day."""
    from ueta_sumo.sim.world import load_world

    return load_world(simulated_day, [training_day])
