"""Sweeps on Ray: the same results as local processes; a dying worker is named and the run resumes."""

from __future__ import annotations

import importlib
import importlib.util
import json
import socket
import threading
import time
from collections.abc import Iterator
from pathlib import Path

import pytest

from ueta_sumo.cluster import Backend, pack_days, require_ray, run_on_ray, unpacked
from ueta_sumo.config import ScaleConfig
from ueta_sumo.env.dispatch_env import EnvConfig
from ueta_sumo.errors import ConfigError, SimulationError, UetaError
from ueta_sumo.experiments.evaluate import episode_keys
from ueta_sumo.experiments.runner import run_episodes
from ueta_sumo.experiments.spec import select
from ueta_sumo.scenario.manifest import load_scenario

from . import ray_tasks
from .conftest import GRID3

RAY = Backend("ray")
TIMING = ("wall_s", "decision_ms_p50", "decision_ms_p99", "env_step_ms_p50", "env_step_ms_p99")


@pytest.fixture(scope="module")
def local_ray() -> Iterator[None]:
    """One local Ray with 2 CPUs for the module, shut down after it."""
    ray = pytest.importorskip("ray")
    import cloudpickle

    cloudpickle.register_pickle_by_value(ray_tasks)  # the workers need not import the tests
    ray.init(num_cpus=2, include_dashboard=False, log_to_driver=False, configure_logging=False)
    yield
    ray.shutdown()


def _rows(folder: Path) -> dict[str, dict[str, object]]:
    out = {}
    for path in sorted(folder.glob("*__*.json")):
        row = json.loads(path.read_text())
        out[path.name] = {k: v for k, v in row.items() if k not in TIMING}
    return out


@pytest.mark.sumo
def test_episodes_on_ray_match_the_local_run(
    local_ray: None, tmp_path: Path, simulated_day: Path, training_day: Path
) -> None:
    keys = [k for k in episode_keys(select("final"), ["tiny"], [0, 1]) if k.method in ("greedy", "pareto", "random")]
    days = {("tiny", 0): simulated_day, ("tiny", 1): simulated_day}
    training = {"tiny": [training_day]}
    run_episodes(keys, days, training, EnvConfig(), tmp_path / "local", jobs=2, show_progress=False)
    run_episodes(keys, days, training, EnvConfig(), tmp_path / "ray", jobs=2, show_progress=False, backend=RAY)
    local, on_ray = _rows(tmp_path / "local"), _rows(tmp_path / "ray")
    assert len(local) == len(keys) and set(on_ray) == set(local)
    assert on_ray == local  # every column but the timings, episode by episode

    stamps = {p.name: p.stat().st_mtime_ns for p in (tmp_path / "ray").glob("*.json")}
    (tmp_path / "ray" / keys[0].file_name).unlink()
    run_episodes(keys, days, training, EnvConfig(), tmp_path / "ray", jobs=2, show_progress=False, backend=RAY)
    again = {p.name: p.stat().st_mtime_ns for p in (tmp_path / "ray").glob("*.json")}
    assert [n for n in again if again[n] != stamps.get(n)] == [keys[0].file_name]  # only the missing one redone


@pytest.mark.sumo
def test_a_day_made_on_ray_is_the_day_made_here(local_ray: None, tmp_path: Path, tiny_config: ScaleConfig) -> None:
    from ueta_sumo.pipeline import day_folder, make_days

    here = make_days(tiny_config, GRID3, [5], tmp_path / "local", jobs=1, show_progress=False)
    there = make_days(tiny_config, GRID3, [5], tmp_path / "ray", jobs=1, show_progress=False, backend=RAY)
    assert there[0].files_sha256 == here[0].files_sha256 and there[0].traversals == here[0].traversals > 0
    folder = day_folder(tmp_path / "ray", 5)
    assert load_scenario(folder).network_path == GRID3.resolve()  # the manifest's relative network holds here
    names = sorted(p.relative_to(folder).as_posix() for p in folder.rglob("*") if p.is_file())
    assert names == sorted(p.relative_to(day_folder(tmp_path / "local", 5)).as_posix()
                           for p in day_folder(tmp_path / "local", 5).rglob("*") if p.is_file())  # fmt: skip


def test_a_bundle_carries_the_day_and_its_network(simulated_day: Path) -> None:
    bundle = pack_days([simulated_day])
    root = unpacked(bundle.data)
    copy = load_scenario(root / bundle.days[0])  # finds its network at the same relative path, sha256 checked
    assert copy.manifest == load_scenario(simulated_day).manifest
    assert copy.network_path == (root / bundle.network).resolve()
    assert Path(bundle.days[0]).name == simulated_day.name
    assert unpacked(bundle.data) == root  # unpacked once per worker


def test_a_worker_that_dies_is_named_and_the_others_finish(local_ray: None) -> None:
    got: dict[int, int] = {}
    with pytest.raises(SimulationError, match=r"1 of 4 Ray tasks failed.*task k=2: its worker died 2 times"):
        tasks, labels = [(k,) for k in range(4)], [f"task k={k}" for k in range(4)]
        for index, value in run_on_ray(ray_tasks.dies_on_two, tasks, labels, RAY, jobs=2, retries=1):
            got[index] = value
    assert got == {0: 0, 1: 1, 3: 9}


def test_a_tasks_error_is_its_one_line(local_ray: None) -> None:
    with pytest.raises(SimulationError, match=r"task 7: bad input 7$"):
        list(run_on_ray(ray_tasks.user_error, [(7,)], ["task 7"], RAY, jobs=1))


def test_backend_errors_are_one_line(monkeypatch: pytest.MonkeyPatch) -> None:
    with pytest.raises(ConfigError, match="backend"):
        Backend("slurm")
    with pytest.raises(ConfigError, match="only with --backend ray"):
        Backend("local", "auto")
    real = importlib.import_module

    def without_ray(name: str, *args: object) -> object:
        if name == "ray":
            raise ImportError(name)
        return real(name, *args)  # type: ignore[arg-type]

    monkeypatch.setattr(importlib, "import_module", without_ray)
    with pytest.raises(UetaError, match=r"needs the 'ray' extra: pip install -e '\.\[ray\]'"):
        require_ray()


def test_an_address_where_no_ray_head_answers_is_one_line_within_seconds(
    local_ray: None, monkeypatch: pytest.MonkeyPatch
) -> None:
    """``--ray-address 127.0.0.1:1``, a free port, a port whose listener is silent or speaks another protocol:
    one line naming the option and what was expected, in seconds (Ray itself retries for minutes). A real
    head's address passes."""
    import ray

    from ueta_sumo.cluster import check_head, connect

    check_head(ray.get_runtime_context().gcs_address)  # the module's Ray: a head
    monkeypatch.setattr(ray, "is_initialized", lambda: False)
    monkeypatch.setattr(ray, "init", lambda **_: pytest.fail("ray.init was called where no head answers"))
    with socket.socket() as free:
        free.bind(("127.0.0.1", 0))
        port = free.getsockname()[1]  # (nothing listens there once it is closed)
    for address in ("127.0.0.1:1", f"127.0.0.1:{port}", f"ray://localhost:{port}"):
        started = time.perf_counter()
        with pytest.raises(UetaError, match=rf"^--ray-address {address}: nothing answers at .*expected the address "
                           "of a running Ray head") as refused:  # fmt: skip
            connect(Backend("ray", address), 1)
        assert time.perf_counter() - started < 5 and "\n" not in str(refused.value)
    with socket.create_server(("127.0.0.1", 0)) as silent:  # listens, never answers
        address = f"127.0.0.1:{silent.getsockname()[1]}"
        with pytest.raises(UetaError, match=rf"^--ray-address {address}: nothing answered .* within 0.5 s"):
            check_head(address, timeout_s=0.5)
    with socket.create_server(("127.0.0.1", 0)) as other:  # answers, but not as gRPC (an SSH server, say)
        address = f"127.0.0.1:{other.getsockname()[1]}"

        def greet() -> None:
            conn, _ = other.accept()
            with conn:
                conn.sendall(b"SSH-2.0-OpenSSH_9.6\r\n")

        greeter = threading.Thread(target=greet)
        greeter.start()
        with pytest.raises(UetaError, match=rf"^--ray-address {address}: what listens at .* is no Ray head"):
            check_head(address)
        greeter.join()


def test_the_command_line_names_what_ray_cannot_do(simulated_day: Path, capsys: pytest.CaptureFixture[str]) -> None:
    from ueta_sumo.cli import main

    from .test_cli import one_line_error

    assert main(["simulate", str(simulated_day), "--backend", "ray"]) == 2
    assert "--backend ray is for --scale/--seeds/--out" in one_line_error(capsys)
    assert main(["evaluate", "--out", "unused", "--ray-address", "auto"]) == 2
    assert "only with --backend ray" in one_line_error(capsys)
    if importlib.util.find_spec("ray") and importlib.util.find_spec("sb3_contrib"):
        assert main(["train-rl", "--scale", "small", "--out", "unused", "--backend", "ray"]) == 2
        assert "add --seeds" in one_line_error(capsys)


@pytest.mark.sumo
@pytest.mark.slow
def test_training_seeds_on_ray_come_back_as_model_folders(local_ray: None, tmp_path: Path) -> None:
    pytest.importorskip("sb3_contrib")
    from ueta_sumo.rl.model import UetaModel
    from ueta_sumo.rl.seeds import seed_folder, train_seeds

    from .conftest import TINY_TOML

    small = {"planning_days": 1, "train_days": 1, "val_days": 1, "timesteps": 256, "n_steps": 128,
             "batch_size": 64, "bc_epochs": 1, "eval_every": 256, "n_envs": 1}  # fmt: skip
    out, days = tmp_path / "ueta", tmp_path / "days"
    summaries = train_seeds(str(TINY_TOML), out, days, [0, 1], quick=True, jobs=2, overrides=small, backend=RAY)
    assert sorted(summaries) == [0, 1]
    for seed in (0, 1):
        folder = seed_folder(out, seed)
        assert json.loads((folder / "rl_config.json").read_text())["seed"] == seed
        UetaModel.load(folder)  # a whole model folder, written here from the worker's bundle
    stamp = (seed_folder(out, 0) / "training.json").stat().st_mtime_ns
    train_seeds(str(TINY_TOML), out, days, [0], quick=True, jobs=2, overrides=small, backend=RAY)
    assert (seed_folder(out, 0) / "training.json").stat().st_mtime_ns == stamp  # a finished seed is kept


def test_tasks_unpacking_one_bundle_at_once_share_it(tmp_path: Path) -> None:
    from concurrent.futures import ThreadPoolExecutor

    from ueta_sumo.cluster import pack

    (tmp_path / "a.txt").write_text(f"unique {tmp_path}")  # a bundle no earlier test unpacked
    bundle = pack({"d/a.txt": tmp_path / "a.txt"})
    with ThreadPoolExecutor(4) as pool:
        roots = list(pool.map(lambda _: unpacked(bundle), range(8)))
    assert len(set(roots)) == 1 and (roots[0] / "d" / "a.txt").read_text() == f"unique {tmp_path}"
