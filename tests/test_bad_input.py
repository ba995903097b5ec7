"""Bad scenario data, changed networks, damaged results and clashing runs: each a clear error or a repair."""

from __future__ import annotations

import json
import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pandas as pd
import pytest

from ueta_sumo.cli import main
from ueta_sumo.config import ScaleConfig
from ueta_sumo.days import make_scenario
from ueta_sumo.errors import ScenarioError, UetaError
from ueta_sumo.fileio import atomic_dir, folder_lock
from ueta_sumo.pipeline import parse_seeds
from ueta_sumo.scenario.manifest import load_scenario
from ueta_sumo.scenario.tables import read_day_tables

from .conftest import GRID3, TINY_TOML


def _edit(path: Path, column: str, value: object, row: int = 0) -> None:
    frame = pd.read_csv(path, dtype=str, keep_default_na=False)
    frame.loc[row, column] = str(value)
    frame.to_csv(path, index=False)


def _tables(folder: Path, tiny_config: ScaleConfig) -> tuple[pd.DataFrame, pd.DataFrame]:
    from ueta_sumo.roadnet import load_network

    network = load_network(load_scenario(folder).network_path)
    return read_day_tables(folder / "orders.csv", folder / "riders.csv", network, tiny_config.horizon_s)


@pytest.mark.parametrize(
    ("table", "column", "value", "message"),
    [
        ("orders.csv", "t_placed_s", "1e6", r"orders\.csv: field 't_placed_s': expected a time before the horizon"),
        ("orders.csv", "load", "99", r"orders\.csv: field 'load': expected a load no rider exceeds"),
        ("riders.csv", "shift_start_s", "1e6", r"riders\.csv: field 'shift_start_s': expected a time before"),
    ],
)
def test_out_of_range_day_data_is_refused(
    fresh_scenario: Path, tiny_config: ScaleConfig, table: str, column: str, value: str, message: str
) -> None:
    _edit(fresh_scenario / table, column, value)
    if column == "shift_start_s":
        _edit(fresh_scenario / table, "shift_end_s", "2e6")  # keep end after start: only the horizon is wrong
    if column == "t_placed_s":
        orders = pd.read_csv(fresh_scenario / table)
        orders.loc[0, ["t_ready_s", "deadline_s"]] = [1.1e6, 1.2e6]
        orders.to_csv(fresh_scenario / table, index=False)
    with pytest.raises(ScenarioError, match=message):
        _tables(fresh_scenario, tiny_config)


@pytest.mark.parametrize("table", ["orders.csv", "riders.csv"])
def test_a_day_without_orders_or_riders_is_refused(fresh_scenario: Path, tiny_config: ScaleConfig, table: str) -> None:
    path = fresh_scenario / table
    path.write_text(path.read_text().splitlines()[0] + "\n")  # the header only
    with pytest.raises(ScenarioError, match=rf"{table}: expected at least one"):
        _tables(fresh_scenario, tiny_config)


def test_legal_but_odd_data_is_kept(fresh_scenario: Path, tiny_config: ScaleConfig) -> None:
    """A shift that ends after the horizon is legal: the day ends, the rider finishes in overtime."""
    _edit(fresh_scenario / "riders.csv", "shift_end_s", tiny_config.horizon_s * 10)
    _, riders = _tables(fresh_scenario, tiny_config)
    assert riders.shift_end_s.iloc[0] == tiny_config.horizon_s * 10


@pytest.mark.sumo
def test_simulate_validates_a_day_that_already_has_traces(
    fresh_scenario: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    assert main(["simulate", str(fresh_scenario)]) == 0
    _edit(fresh_scenario / "orders.csv", "load", "99")
    assert main(["simulate", str(fresh_scenario)]) == 2
    assert "field 'load'" in capsys.readouterr().err


def test_a_changed_network_is_refused_where_the_scenario_is_loaded(tmp_path: Path, tiny_config: ScaleConfig) -> None:
    network = tmp_path / "grid.net.xml"
    shutil.copy(GRID3, network)
    day = make_scenario(tiny_config, network, 0, tmp_path / "day")
    load_scenario(day)  # unchanged: fine
    text = network.read_text()
    network.write_text(text.replace('speed="13.89"', 'speed="3.00"', 1))
    assert network.read_text() != text, "the test must change the network"
    with pytest.raises(ScenarioError, match=r"scenario\.toml: field 'network_sha256': expected the sha256 of"):
        load_scenario(day)


@pytest.mark.sumo
def test_an_edited_sha_is_blamed_on_the_day_that_has_it(
    fresh_scenario: Path, simulated_day: Path, tmp_path: Path
) -> None:
    from ueta_sumo.sim.world import load_world

    manifest = fresh_scenario / "scenario.toml"
    text = manifest.read_text()
    sha = load_scenario(fresh_scenario).manifest.network_sha256
    manifest.write_text(text.replace(sha, "0" * 64))
    with pytest.raises(ScenarioError, match=rf"^{fresh_scenario}/scenario\.toml: field 'network_sha256'"):
        load_world(simulated_day, [fresh_scenario])


@pytest.mark.parametrize(
    ("text", "field"),
    [("{not json", "unreadable JSON"), ("[1, 2]", "field 'config'"), ('{"config": {}}', "field 'split'")],
)
def test_a_malformed_ensemble_json_is_one_line(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], text: str, field: str
) -> None:
    pytest.importorskip("torch")
    model = tmp_path / "model"
    model.mkdir()
    (model / "ensemble.pt").write_bytes(b"")
    (model / "ensemble.json").write_text(text)
    assert main(["eval-eta", "--model", str(model), "--scale", "small", "--days", str(tmp_path / "days")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "ensemble.json" in err[0] and field in err[0]


def test_a_damaged_episode_result_is_run_again_and_named_when_read(tmp_path: Path) -> None:
    from ueta_sumo.experiments.evaluate import episode_keys
    from ueta_sumo.experiments.runner import _read_episode, read_episodes
    from ueta_sumo.experiments.spec import select

    key = episode_keys(select("final"), ["tiny"], [0])[0]
    path = tmp_path / key.file_name
    path.write_text(json.dumps({"outcome_return": 1.0, "method": key.method}))
    assert _read_episode(path) == {"outcome_return": 1.0, "method": key.method}
    path.write_text('{"outcome_return": 1.0, "meth')  # truncated by hand or by a full disk
    assert _read_episode(path) is None  # so run_episodes runs it again
    for damaged in ("abc", None, [1.0]):  # a yardstick that is not a number: run again, never left out of a table
        path.write_text(json.dumps({"outcome_return": damaged, "method": key.method}))
        assert _read_episode(path) is None
    with pytest.raises(ScenarioError, match=rf"{key.file_name}: missing or not a readable episode result"):
        read_episodes(tmp_path, [key])


def test_a_second_run_into_a_locked_folder_fails_fast(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "eval"
    with folder_lock(out):
        assert main(["evaluate", "--out", str(out), "--scales", "small"]) == 2
        assert "another ueta run (pid" in capsys.readouterr().err
        with pytest.raises(UetaError, match="is writing this folder"), folder_lock(out):
            pass
    with folder_lock(out):  # released: the next run may go
        pass


def test_temporaries_left_by_a_killed_run_are_removed_by_the_next_write(tmp_path: Path) -> None:
    target = tmp_path / "traces"
    (tmp_path / ".traces.ab12cd34").mkdir()  # what a SIGKILL inside atomic_dir leaves
    (tmp_path / ".traces.keepme").mkdir()  # not a temporary of ours: kept
    with atomic_dir(target) as tmp:
        (tmp / "x").write_text("1")
    assert sorted(p.name for p in tmp_path.iterdir()) == [".traces.keepme", "traces"]


def test_a_seed_range_above_the_cap_needs_the_flag() -> None:
    with pytest.raises(UetaError, match="--many-days lifts the cap"):
        parse_seeds("0-20000")
    assert len(parse_seeds("0-20000", limit=None)) == 20001


INTERRUPTIBLE = """
import os, sys, time
from ueta_sumo.workers import run_parallel
try:
    for _ in run_parallel(time.sleep, [(60,)] * 4, jobs=2, fresh_process={fresh}):
        pass
except KeyboardInterrupt:
    print("interrupted", file=sys.stderr, flush=True)
    os._exit(130)  # as the CLI does
"""


@pytest.mark.parametrize("fresh", [False, True])
def test_ctrl_c_stops_the_workers_at_once_and_quietly(fresh: bool) -> None:
    """Ctrl-C reaches the whole process group: one line from the parent, nothing from the workers."""
    child = subprocess.Popen(
        [sys.executable, "-c", INTERRUPTIBLE.format(fresh=fresh)],
        start_new_session=True,
        stderr=subprocess.PIPE,
        text=True,
        preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL),  # a background shell ignores it
    )
    time.sleep(4)  # the two workers are asleep in their first task
    workers = [p for p in _children_of(child.pid) if _is_worker(p)]
    assert len(workers) >= 2, "the workers had started"
    os.killpg(child.pid, signal.SIGINT)
    _, err = child.communicate(timeout=30)  # the tasks sleep 60 s: returning proves the workers were stopped
    assert child.returncode == 130
    assert err.strip() == "interrupted"
    time.sleep(0.5)
    assert not [p for p in workers if _is_worker(p)], "no worker outlives the run"


@pytest.mark.parametrize("fresh", [False, True])
def test_a_killed_run_takes_its_workers_with_it(fresh: bool) -> None:
    """SIGKILL leaves the parent no time to stop anything: the workers must die with it by themselves."""
    child = subprocess.Popen([sys.executable, "-c", INTERRUPTIBLE.format(fresh=fresh)], start_new_session=True,
                             stderr=subprocess.DEVNULL)  # fmt: skip
    time.sleep(4)
    workers = [p for p in _children_of(child.pid) if _is_worker(p)]
    assert len(workers) >= 2, "the workers had started"
    child.kill()
    child.wait(timeout=10)
    deadline = time.monotonic() + 10
    while any(_is_worker(p) for p in workers) and time.monotonic() < deadline:
        time.sleep(0.2)
    left = [p for p in workers if _is_worker(p)]
    for p in left:  # do not leave them to the next test
        os.kill(p, signal.SIGKILL)
    assert not left, "a worker outlived a killed run"


def _children_of(pid: int) -> list[int]:
    out = subprocess.run(["pgrep", "-P", str(pid)], capture_output=True, text=True).stdout.split()
    return [int(p) for p in out]


def _is_worker(pid: int) -> bool:
    """A live (not zombie) multiprocessing worker with this pid."""
    try:
        stat = Path(f"/proc/{pid}/stat").read_text()
        cmdline = Path(f"/proc/{pid}/cmdline").read_bytes()
    except OSError:
        return False
    return stat.split(") ", 1)[1][0] != "Z" and b"multiprocessing" in cmdline


@pytest.mark.sumo
def test_a_bad_day_among_many_is_one_line_not_a_hang(tmp_path: Path, tiny_config: ScaleConfig) -> None:
    """One day of a folder cannot be simulated: the run ends with its error; the other days are kept."""
    from ueta_sumo.pipeline import day_folder, make_days

    out = tmp_path / "days"
    make_days(tiny_config, GRID3, [0, 1, 2], out, jobs=2, show_progress=False)
    shutil.rmtree(day_folder(out, 1) / "traces")
    _edit(day_folder(out, 1) / "orders.csv", "t_placed_s", "abc")
    argv = [sys.executable, "-m", "ueta_sumo.cli", "simulate", "--scale", str(TINY_TOML), "--seeds", "0-3",
            "--out", str(out), "--network", str(GRID3), "--jobs", "2"]  # fmt: skip
    proc = subprocess.run(argv, capture_output=True, text=True, timeout=120)
    assert proc.returncode == 2
    assert proc.stderr.strip().splitlines()[-1].startswith("ueta: error: ") and "t_placed_s" in proc.stderr
    assert "Traceback" not in proc.stderr


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        (["network", "--scale", "small", "--out", "{tmp}"], "expected a .net.xml file, found a folder"),
        (["scenario", "--scale", "small", "--seed", "0", "--out", "{file}/sub"], "is a file"),
        (["evaluate", "--out", "{tmp}/e", "--days", "{file}"], "--days: expected a folder, found a file"),
        (["train-rl", "--scale", "small", "--out", "{tmp}/r", "--eta-lambda", "-1"], "field 'eta_lambda'"),
        (["train-rl", "--scale", "small", "--out", "{tmp}/r", "--eta-lambda", "nan"], "field 'eta_lambda'"),
        (["simulate", "--scale", "small", "--seeds", "0-2000000", "--many-days", "--out", "{tmp}/x"], "even with"),
    ],
)
def test_bad_paths_and_values_are_refused_before_any_work(
    argv: list[str], message: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    (tmp_path / "f").write_text("")
    filled = [a.format(tmp=tmp_path, file=tmp_path / "f") for a in argv]
    assert main(filled) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and message in err[0], err


@pytest.mark.sumo
def test_traces_damaged_behind_an_intact_footer_are_made_again(fresh_scenario: Path) -> None:
    from ueta_sumo.sumo.run import simulate_scenario, traces_complete

    simulate_scenario(fresh_scenario)
    edges = fresh_scenario / "traces" / "edges.parquet"
    good = edges.read_bytes()
    damaged = bytearray(good)
    damaged[100:400] = bytes(300)  # inside the data pages; the footer still reads
    edges.write_bytes(bytes(damaged))
    assert not traces_complete(fresh_scenario / "traces")
    simulate_scenario(fresh_scenario)
    assert edges.read_bytes() == good


@pytest.mark.parametrize(
    ("edit", "message"),
    [
        ({"sumo_seed": "abc"}, "field 'scenario.sumo_seed': expected a int"),
        ({"horizon_s": 100.0}, "field 'scenario.horizon_s': expected the [config] value 300.0"),
    ],
)
def test_a_manifest_with_wrong_types_or_values_is_refused(
    fresh_scenario: Path, edit: dict[str, object], message: str
) -> None:
    import tomllib

    import tomli_w

    path = fresh_scenario / "scenario.toml"
    doc = tomllib.loads(path.read_text())
    doc["scenario"].update(edit)
    path.write_text(tomli_w.dumps(doc))
    with pytest.raises(ScenarioError, match=message.replace("[", r"\[").replace("]", r"\]")):
        load_scenario(fresh_scenario)


@pytest.mark.sumo
def test_manifest_counts_must_be_those_of_the_tables(fresh_scenario: Path) -> None:
    from ueta_sumo.sumo.run import simulate_scenario

    path = fresh_scenario / "scenario.toml"
    path.write_text(path.read_text().replace("riders = 3", "riders = 30"))
    with pytest.raises(ScenarioError, match=r"field 'scenario.riders': expected the 3 rows of riders.csv, got 30"):
        simulate_scenario(fresh_scenario)


@pytest.mark.sumo
def test_days_made_with_another_config_or_network_are_refused_and_a_copy_of_the_network_is_the_same(
    tmp_path: Path, tiny_config: ScaleConfig
) -> None:
    from dataclasses import replace

    from ueta_sumo.pipeline import make_days

    make_days(tiny_config, GRID3, [0], tmp_path / "days", jobs=1, show_progress=False)
    fewer = replace(tiny_config, riders=replace(tiny_config.riders, count=2))
    with pytest.raises(ScenarioError, match=r"field 'config.riders.count': the day was made with 3, .* has 2"):
        make_days(fewer, GRID3, [0], tmp_path / "days", jobs=1, show_progress=False)
    bigger = replace(tiny_config, network=replace(tiny_config.network, grid_x=4))
    with pytest.raises(ScenarioError, match=r"expected the 4x3 grid of the scale config"):
        make_scenario(bigger, GRID3, 0, tmp_path / "other")
    # the network is compared by content: an identical copy elsewhere (another checkout) is the same network
    manifest = tmp_path / "days" / "day_000" / "scenario.toml"
    made = manifest.stat().st_mtime_ns
    copy = tmp_path / "checkout" / "grid3.net.xml"
    copy.parent.mkdir()
    copy.write_bytes(GRID3.read_bytes())
    make_days(tiny_config, copy, [0], tmp_path / "days", jobs=1, show_progress=False)
    assert manifest.stat().st_mtime_ns == made  # kept, not made again
    copy.write_bytes(GRID3.read_bytes() + b"<!-- edited -->\n")
    with pytest.raises(ScenarioError, match=r"day_000/scenario.toml: field 'network': the day was made on another "):
        make_days(tiny_config, copy, [0], tmp_path / "days", jobs=1, show_progress=False)


def test_a_mismatched_ensemble_is_one_line(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """Hand-edited ensemble.json files that disagree with their checkpoint or the command."""
    pytest.importorskip("torch")
    import json as json_

    from ueta_sumo.eta.dataset import DYNAMIC_FEATURES, STATIC_FEATURES
    from ueta_sumo.eta.ensemble import Ensemble, EnsembleConfig
    from ueta_sumo.eta.model import EdgeGNN, line_graph
    from ueta_sumo.roadnet import load_network

    network = load_network(GRID3)
    edge_index, n_in = line_graph(network), len(STATIC_FEATURES) + len(DYNAMIC_FEATURES)
    config = EnsembleConfig(members=2, hidden=8, layers=1)
    members = [EdgeGNN(n_in, config.hidden, config.layers) for _ in range(2)]
    model = tmp_path / "model"
    Ensemble(members, edge_index, config).save(
        model, {"scale": "tiny", "split": {"train": [1], "val": [2], "test": [3]}}
    )
    Ensemble.load(model, edge_index, n_in)  # as written: fine
    meta = json_.loads((model / "ensemble.json").read_text())
    for change, message in (({"members": 5}, "field 'config.members': expected 2"),
                            ({"hidden": 16}, "field 'config.hidden'/'config.layers'")):  # fmt: skip
        edited = {**meta, "config": {**meta["config"], **change}}
        (model / "ensemble.json").write_text(json_.dumps(edited))
        with pytest.raises(ScenarioError, match=message):
            Ensemble.load(model, edge_index, n_in)
    (model / "ensemble.json").write_text(json_.dumps(meta))
    assert main(["eval-eta", "--model", str(model), "--scale", "small", "--days", str(tmp_path / "d")]) == 2
    assert "field 'scale': expected 'small' (--scale), got 'tiny'" in capsys.readouterr().err


def test_train_rl_resumes_only_the_run_its_checkpoints_came_from(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    pytest.importorskip("sb3_contrib")
    import json as json_

    from ueta_sumo.rl.train import RLConfig

    out = tmp_path / "rl"
    (out / "checkpoints").mkdir(parents=True)
    (out / "checkpoints" / "ppo_2048_steps.zip").write_bytes(b"")
    from dataclasses import asdict

    made = json_.loads(json_.dumps({"scale": "small", **asdict(RLConfig.quick())}))
    (out / "rl_config.json").write_text(json_.dumps(made))
    argv = ["train-rl", "--scale", "small", "--out", str(out), "--quick", "--days", str(tmp_path / "days")]
    assert main([*argv, "--eta-lambda", "0.5"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "field 'eta_lambda': the checkpoints there were made with" in err[0]
    assert not (tmp_path / "days").exists()  # refused before any day was made


def test_atomic_dir_replaces_a_folder_whole(tmp_path: Path) -> None:
    target = tmp_path / "traces"
    with atomic_dir(target) as tmp:
        (tmp / "old").write_text("1")
    with atomic_dir(target) as tmp:
        (tmp / "new").write_text("2")
    assert sorted(p.name for p in target.iterdir()) == ["new"]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["traces"]  # the old one moved aside, then deleted


def test_a_config_error_crosses_from_a_worker_unchanged() -> None:
    import pickle

    from ueta_sumo.errors import ConfigError

    error = ConfigError("<reopt>", "max_evaluations", "an integer >= 1", 0)
    again = pickle.loads(pickle.dumps(error))
    assert isinstance(again, ConfigError) and str(again) == str(error) and again.field == "max_evaluations"


@pytest.mark.sumo
def test_a_day_folder_holding_another_seed_is_refused(tmp_path: Path, tiny_config: ScaleConfig) -> None:
    from ueta_sumo.pipeline import day_folder, make_days

    make_scenario(tiny_config, GRID3, 7, day_folder(tmp_path, 5))  # day_005 holds seed 7
    with pytest.raises(ScenarioError, match=r"field 'scenario.seed': expected 5 \(the folder's\), got 7"):
        make_days(tiny_config, GRID3, [5], tmp_path, jobs=1, show_progress=False)


def test_a_repeated_column_of_a_day_table_is_one_line(fresh_scenario: Path) -> None:
    from ueta_sumo.scenario.tables import read_orders

    path = fresh_scenario / "orders.csv"
    lines = path.read_text().splitlines()
    path.write_text("\n".join([lines[0] + ",load"] + [line + ",9" for line in lines[1:]]) + "\n")
    with pytest.raises(ScenarioError, match=r"orders\.csv: field 'load': expected one column of that name, got 2"):
        read_orders(path)


@pytest.mark.parametrize(
    ("field", "value"),
    [("global_var", [-1.0] * 7), ("global_mean", [0.0] * 3), ("global_mean", [float("nan")] * 7)],
)
def test_a_model_with_a_broken_normalisation_is_refused(tmp_path: Path, field: str, value: list[float]) -> None:
    pytest.importorskip("torch")
    from ueta_sumo.rl.model import ModelMeta, UetaModel, make_policy_net, save_model

    meta = ModelMeta(16, "spread", 3, 32, (0.0,) * 7, (1.0,) * 7, {})
    save_model(tmp_path, make_policy_net(16, 32), meta)
    described = json.loads((tmp_path / "policy.json").read_text())
    described[field] = value
    (tmp_path / "policy.json").write_text(json.dumps(described))
    with pytest.raises(UetaError, match=rf"policy\.json: field '{field}': expected 7"):
        UetaModel.load(tmp_path)


def test_a_scale_named_like_a_committed_one_neither_runs_on_nor_replaces_its_grid(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    from ueta_sumo.cli import main
    from ueta_sumo.config import CONFIG_DIR
    from ueta_sumo.sumo.network import default_network_path

    custom = tmp_path / "custom.toml"
    text = (CONFIG_DIR / "small.toml").read_text()
    assert "block_m = 200" in text
    custom.write_text(text.replace("block_m = 200", "block_m = 300"))  # name = "small", another grid
    committed = default_network_path("small")
    before = committed.read_bytes()
    for argv in (["network", "--scale", str(custom)],
                 ["scenario", "--scale", str(custom), "--seed", "0", "--out", str(tmp_path / "day")]):  # fmt: skip
        assert main(argv) == 2
        err = capsys.readouterr().err
        assert (
            "small.net.xml: field 'network': made by netgenerate with --grid.length 200, scale 'small' asks 300" in err
        )
    assert committed.read_bytes() == before and not (tmp_path / "day").exists()


def _one_line(capsys: pytest.CaptureFixture[str]) -> str:
    err = [line for line in capsys.readouterr().err.strip().splitlines() if line.startswith("ueta: error: ")]
    assert len(err) == 1, err
    return err[0]


@pytest.mark.sumo
def test_run_takes_a_scale_file_by_its_name(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    """``ueta run --scale path/custom.toml``: the days under the config's name, evaluated as scenario folders
    (the learning stages are stood in for: only where each is pointed is looked at)."""
    pytest.importorskip("sb3_contrib", reason="ueta run needs the rl extra")
    import ueta_sumo.eta.pipeline
    import ueta_sumo.experiments.evaluate
    import ueta_sumo.rl.train

    scale_file = tmp_path / "scales" / "custom.toml"  # name = "tiny": networks/tiny.net.xml is committed
    scale_file.parent.mkdir()
    scale_file.write_text(TINY_TOML.read_text())
    out = tmp_path / "run"
    seen: list[tuple[str, list[str], list[str]]] = []

    def train_rl(scale: str, model: Path, days: Path, **_: object) -> dict[str, object]:
        return {}

    def evaluate(experiments: object, scales: list[str], seeds: list[int], results: Path, days: Path, *_: object,
                 scenarios: tuple[Path, ...] = (), **__: object) -> None:  # fmt: skip
        seen.append((results.name, list(scales), [str(load_scenario(f).folder.relative_to(days)) for f in scenarios]))
        results.mkdir(parents=True, exist_ok=True)
        (results / "tables.md").write_text("tables\n")

    def train_eta(scale: str, model: Path, days: Path, **_: object) -> pd.DataFrame:
        row = {"regime": "peak", "horizon_min": 10.0, "model": "gnn_ensemble", "level": "edge", "mae_s": 1.0,
               "rmse_s": 1.0, "nll": 0.0, "picp90": 0.9}  # fmt: skip
        return pd.DataFrame([row])

    monkeypatch.setattr(ueta_sumo.rl.train, "train_rl", train_rl)
    monkeypatch.setattr(ueta_sumo.experiments.evaluate, "evaluate", evaluate)
    monkeypatch.setattr(ueta_sumo.eta.pipeline, "train_eta", train_eta)
    assert main(["run", "--scale", str(scale_file), "--seeds", "0", "--out", str(out), "--jobs", "1"]) == 0
    assert (out / "days" / "tiny" / "day_000" / "traces").is_dir()
    assert seen == [("eval", [], ["tiny/day_000"]), ("eval_gnn", [], ["tiny/day_000"])]


@pytest.mark.parametrize("address", ["notahost:99999", "::::", "host", "host:0", "host:6379/x", "a b:1", ":6379"])
def test_a_malformed_ray_address_is_one_line_before_ray_is_started(
    address: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    from ueta_sumo.cluster import Backend
    from ueta_sumo.errors import ConfigError

    with pytest.raises(ConfigError, match="field 'ray_address': expected auto, local, HOST:PORT or ray://HOST:PORT"):
        Backend("ray", address)
    argv = ["simulate", "--scale", str(TINY_TOML), "--seeds", "0", "--out", str(tmp_path / "d"),
            "--network", str(GRID3), "--backend", "ray", "--ray-address", address]  # fmt: skip
    assert main(argv) == 2
    line = _one_line(capsys)
    assert line.startswith("ueta: error: --ray-address: field 'ray_address'") and "HOST:PORT" in line
    assert not (tmp_path / "d").exists()


@pytest.mark.parametrize("address", ["auto", "local", "head:6379", "10.0.0.7:6379", "[::1]:6379", "ray://head:10001"])
def test_well_formed_ray_addresses_are_taken(address: str) -> None:
    from ueta_sumo.cluster import Backend

    assert Backend("ray", address).address == address


def test_a_ray_head_that_is_not_there_is_one_line(monkeypatch: pytest.MonkeyPatch) -> None:
    """An unknown host is refused before Ray's minutes of retries; no cluster at ``auto`` is one line too."""
    ray = pytest.importorskip("ray", reason="the ray extra is not installed")
    from ueta_sumo.cluster import Backend, connect

    def no_cluster(**_: object) -> None:
        raise ConnectionError("Could not find any running Ray instance.")

    monkeypatch.setattr(ray, "is_initialized", lambda: False)
    monkeypatch.setattr(ray, "init", lambda **_: pytest.fail("ray.init was called for a host no one knows"))
    with pytest.raises(UetaError, match=r"--ray-address nowhere\.invalid:6379: host 'nowhere\.invalid' not found"):
        connect(Backend("ray", "nowhere.invalid:6379"), 1)
    monkeypatch.setattr(ray, "init", no_cluster)
    with pytest.raises(UetaError, match="--ray-address auto: no running Ray cluster found"):
        connect(Backend("ray", "auto"), 1)


def _sysfs_refuses_writes() -> bool:
    """/sys refuses a new folder even to root (a chmod-ed folder does not, and the tests may run as root)."""
    try:
        os.mkdir("/sys/ueta_write_probe")
    except PermissionError:
        return True
    except OSError:
        return False
    os.rmdir("/sys/ueta_write_probe")
    return False


@pytest.mark.parametrize(
    "argv",
    [
        ["evaluate", "--scales", "small", "--out", "{sys}"],
        ["simulate", "--scale", "small", "--seeds", "0", "--out", "{sys}/days"],
        ["train-eta", "--scale", "small", "--out", "{sys}", "--days", "{tmp}/d"],
        ["eval-eta", "--model", "{tmp}/m", "--out", "{sys}"],
    ],
)
def test_an_out_folder_that_cannot_be_written_is_one_line(
    argv: list[str], tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    if not _sysfs_refuses_writes():
        pytest.skip("needs a folder no user can write (/sys on Linux)")
    folder = "/sys/ueta_out"
    assert main([a.format(sys=folder, tmp=tmp_path) for a in argv]) == 2
    line = _one_line(capsys)
    named = argv[argv.index("--out") + 1].format(sys=folder)
    assert line.startswith(f"ueta: error: {named}: --out: not writable (") and "expected a folder this user can" in line


def test_a_days_folder_a_worker_cannot_write_is_one_line(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """The day is made (and its folder locked) in a worker: its OSError reaches the command line as itself."""
    if not _sysfs_refuses_writes():
        pytest.skip("needs a folder no user can write (/sys on Linux)")
    argv = ["evaluate", "--scales", "small", "--seeds", "0", "--train-days", "1", "--out", str(tmp_path / "e"),
            "--days", "/sys/ueta_days", "--jobs", "1"]  # fmt: skip
    assert main(argv) == 2
    assert _one_line(capsys).startswith("ueta: error: /sys/ueta_days: --days: not writable (Operation not permitted")


def test_an_os_error_on_a_named_folder_is_one_line_and_others_keep_their_traceback(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    import errno

    import ueta_sumo.eta.pipeline
    from ueta_sumo.workers import run_parallel

    # a worker's OSError comes back as itself (os.mkdir: a task spawn can import)
    (tmp_path / "afile").write_text("")
    with pytest.raises(NotADirectoryError) as raised:
        list(run_parallel(os.mkdir, [(str(tmp_path / "afile" / "sub"),)], 1, fresh_process=True))
    assert raised.value.filename == str(tmp_path / "afile" / "sub")
    out = tmp_path / "model"
    error: OSError = PermissionError(errno.EACCES, "Permission denied", str(out / "eta_report.md"))

    def train_eta(*_: object, **__: object) -> None:
        raise error

    monkeypatch.setattr(ueta_sumo.eta.pipeline, "train_eta", train_eta)
    argv = ["train-eta", "--scale", "small", "--out", str(out), "--days", str(tmp_path / "d")]
    assert main(argv) == 2
    assert _one_line(capsys) == (f"ueta: error: {out}: --out: not writable (Permission denied on "
                                 f"{out / 'eta_report.md'}); expected a folder this user can write")  # fmt: skip
    error = FileNotFoundError(errno.ENOENT, "No such file or directory", str(tmp_path / "gone"))  # a bug's
    with pytest.raises(FileNotFoundError):
        main(argv)


def test_sumo_gui_without_a_display_fails_at_once(
    fresh_scenario: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    if not sys.platform.startswith("linux"):
        pytest.skip("a display is an environment variable on Linux")
    import ueta_sumo.experiments.evaluate
    from ueta_sumo.errors import SimulationError
    from ueta_sumo.sumo.live import LiveRun

    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    started = time.perf_counter()
    with pytest.raises(SimulationError, match="sumo-gui needs a display"):
        LiveRun(fresh_scenario, riders=(), orders=(), end_s=10.0, gui=True).start()
    assert time.perf_counter() - started < 10  # not TraCI's minute of retries
    monkeypatch.setattr(ueta_sumo.experiments.evaluate, "evaluate", lambda *_, **__: pytest.fail("evaluated"))
    argv = ["evaluate", "--world", "sumo", "--gui", "--scales", "small", "--seeds", "0", "--out", str(tmp_path / "e"),
            "--days", str(tmp_path / "d")]  # fmt: skip
    assert main(argv) == 2
    line = _one_line(capsys)
    assert "--gui: sumo-gui needs a display" in line and "xvfb-run" in line


class _NotWeights:
    """Any object of a class of its own: what ``torch.load(weights_only=True)`` refuses to unpickle."""


@pytest.mark.parametrize("payload", [{"members": [_NotWeights()]}, [1, 2]])
def test_an_ensemble_pt_that_is_not_weights_is_one_line(tmp_path: Path, payload: object) -> None:
    torch = pytest.importorskip("torch")
    from ueta_sumo.eta.ensemble import Ensemble

    model = tmp_path / "model"
    model.mkdir()
    torch.save(payload, model / "ensemble.pt")
    (model / "ensemble.json").write_text(json.dumps({"config": {}}))
    with pytest.raises(ScenarioError) as raised:
        Ensemble.load(model, torch.zeros((2, 4), dtype=torch.long), 5)
    message = str(raised.value)
    assert message.startswith(f"{model / 'ensemble.pt'}: not a weights file written by `ueta train-eta` (")
    assert "\n" not in message and "weights_only" not in message


def test_a_scenario_copied_out_of_the_repository_finds_its_network_by_content(tmp_path: Path) -> None:
    from ueta_sumo.config import NETWORK_DIR, REPO_ROOT

    mine = tmp_path / "x" / "mine"
    shutil.copytree(REPO_ROOT / "scenarios" / "small", mine, ignore=shutil.ignore_patterns("traces"))
    assert not (mine / "../../networks/small.net.xml").exists()
    assert load_scenario(mine).network_path == (NETWORK_DIR / "small.net.xml").resolve()
    manifest = mine / "scenario.toml"
    manifest.write_text(manifest.read_text().replace('network_sha256 = "', 'network_sha256 = "0', 1))
    with pytest.raises(ScenarioError, match=r"field 'network': expected an existing \.net\.xml, got "
                       r"'\.\./\.\./networks/small\.net\.xml' \(looked for by its sha256 0a49062200c7"):  # fmt: skip
        load_scenario(mine)


def test_a_full_disk_is_one_line(tmp_path: Path, monkeypatch: pytest.MonkeyPatch,
                                 capsys: pytest.CaptureFixture[str]) -> None:  # fmt: skip
    """ENOSPC from any write (here the MDRP solution files: a real full disk is not cheap to make) is one line
    naming where, not a traceback."""
    import errno

    import ueta_sumo.mdrp.solution as solution
    from ueta_sumo.cli import main

    def full(path: Path, text: str) -> None:
        raise OSError(errno.ENOSPC, "No space left on device")

    monkeypatch.setattr(solution, "write_text_atomic", full)
    example = Path(__file__).resolve().parents[1] / "examples" / "mdrp" / "example0"
    assert main(["mdrp", str(example), "--methods", "greedy", "--out", str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err
    line = err.strip().splitlines()[-1]  # (above it, the progress bar)
    assert "Traceback" not in err and line.startswith("ueta: error: ") and "no space left on device" in line
    assert str(tmp_path / "o") in line
