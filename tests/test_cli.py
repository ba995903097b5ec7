"""The ``ueta`` command line, end to end on the 3x3 grid, and its one-line errors."""

from __future__ import annotations

from pathlib import Path

import pandas as pd
import pytest

from ueta_sumo.cli import main

DATA = Path(__file__).parent / "data"
TINY = str(DATA / "tiny.toml")
GRID3 = str(DATA / "grid3.net.xml")


def one_line_error(capsys: pytest.CaptureFixture[str]) -> str:
    err = capsys.readouterr().err.strip().splitlines()
    assert err, "an error message on stderr"
    last = err[-1]
    assert last.startswith("ueta: error: ")
    assert "Traceback" not in "\n".join(err)
    return last


@pytest.mark.sumo
def test_network_scenario_simulate_chain(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    net = tmp_path / "tiny.net.xml"
    assert main(["network", "--scale", TINY, "--out", str(net)]) == 0
    assert "24 edges" in capsys.readouterr().out
    day = tmp_path / "day"
    assert main(["scenario", "--scale", TINY, "--seed", "3", "--out", str(day), "--network", str(net)]) == 0
    assert main(["simulate", str(day)]) == 0
    assert "teleports" in capsys.readouterr().out
    assert (day / "traces" / "edges.parquet").exists()


@pytest.mark.sumo
def test_simulate_many_days_resumes_and_reports(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "days"
    args = ["simulate", "--scale", TINY, "--seeds", "0-1", "--out", str(out), "--network", GRID3, "--jobs", "2"]
    assert main(args) == 0
    days = pd.read_csv(out / "days.csv")
    assert list(days.seed) == [0, 1]
    assert {"wall_s", "vehicles_inserted", "teleports", "peak_median", "peak_p90", "orders", "riders"} <= set(days)
    assert (out / "plots" / "ratio_over_day.png").stat().st_size > 1000
    assert (out / "plots" / "peak_map.png").stat().st_size > 1000
    assert "peak p90 ratio to free flow" in (out / "congestion.md").read_text()
    stamp = (out / "day_000" / "traces" / "summary.json").stat().st_mtime_ns
    assert main([*args[:4], "0-2", *args[5:]]) == 0  # one more day: the first two are kept
    assert (out / "day_000" / "traces" / "summary.json").stat().st_mtime_ns == stamp
    assert list(pd.read_csv(out / "days.csv").seed) == [0, 1, 2]


@pytest.mark.parametrize(
    ("argv", "expected"),
    [
        (["network", "--scale", "huge"], "field 'scale': expected one of small, main, large"),
        (["scenario", "--scale", "nowhere.toml", "--seed", "0", "--out", "x"], "expected an existing TOML file"),
        (["simulate", "--scale", "small", "--seeds", "3-1", "--out", "x"], "field 'seeds'"),
        (["simulate", "/definitely/not/here"], "expected a scenario folder"),
        (["simulate"], "expected a scenario FOLDER"),
        (["scenario", "--scale", TINY, "--seed", "-1", "--out", "x", "--network", GRID3], "--seed: expected"),
    ],
)
def test_bad_input_is_one_line_and_exit_two(
    argv: list[str], expected: str, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch, tmp_path: Path
) -> None:
    monkeypatch.chdir(tmp_path)
    assert main(argv) == 2
    assert expected in one_line_error(capsys)


def test_out_of_range_config_from_the_cli(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    bad = tmp_path / "bad.toml"
    bad.write_text(Path(TINY).read_text().replace("capacity = 2", "capacity = -2"))
    assert main(["scenario", "--scale", str(bad), "--seed", "0", "--out", str(tmp_path / "d"), "--network", GRID3]) == 2
    line = one_line_error(capsys)
    assert str(bad) in line and "riders.capacity" in line and "-2" in line


def test_malformed_network_from_the_cli(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    net = tmp_path / "bad.net.xml"
    net.write_text("<net")
    argv = ["scenario", "--scale", TINY, "--seed", "0", "--out", str(tmp_path / "d"), "--network", str(net)]
    assert main(argv) == 2
    assert "bad.net.xml: not a valid SUMO network" in one_line_error(capsys)
    assert not (tmp_path / "d").exists()


def test_missing_learning_stack_is_one_line(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    import sys

    monkeypatch.setitem(sys.modules, "torch_geometric", None)  # as if the learn extra were not installed
    assert main(["train-eta", "--scale", "small", "--out", str(tmp_path / "m"), "--days", str(tmp_path)]) == 2
    assert "needs the 'learn' extra" in one_line_error(capsys)


def test_eta_model_folder_is_checked_first(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    argv = ["evaluate", "--scales", "small", "--out", str(tmp_path / "e"), "--days", str(tmp_path / "d"),
            "--eta-model", str(tmp_path / "no-model")]  # fmt: skip
    assert main(argv) == 2
    assert "expected a folder written by `ueta train-eta`" in one_line_error(capsys)
    assert not (tmp_path / "d").exists()  # nothing was simulated before the check


def test_rl_model_folder_is_checked_first(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    pytest.importorskip("sb3_contrib", reason="the rl extra is not installed")
    argv = ["evaluate", "--scales", "small", "--out", str(tmp_path / "e"), "--days", str(tmp_path / "d"),
            "--rl-model", str(tmp_path / "no-model")]  # fmt: skip
    assert main(argv) == 2
    assert "expected a folder written by `ueta train-rl`" in one_line_error(capsys)
    assert not (tmp_path / "d").exists()


def test_missing_rl_stack_is_one_line(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    import sys

    monkeypatch.setitem(sys.modules, "sb3_contrib", None)  # as if the rl extra were not installed
    assert main(["train-rl", "--scale", "small", "--out", str(tmp_path / "m"), "--days", str(tmp_path)]) == 2
    assert "needs the 'rl' extra" in one_line_error(capsys)


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        (["simulate", "--scale", "small", "--seeds", "0-", "--out", "x"], "field 'seeds'"),
        (["simulate", "--scale", "small", "--seeds", "0-999999999", "--out", "x"], "at most 10000 days"),
        (["evaluate", "--out", "x", "--jobs", "0"], "field 'jobs'"),
        (["evaluate", "--out", "x", "--train-days", "0"], "field 'train_days'"),
        (["train-rl", "--scale", "small", "--out", "x", "--train-days", "0"], "field 'train_days'"),
        (["train-rl", "--scale", "small", "--out", "x", "--val-days", "0"], "field 'val_days'"),
        (["train-rl", "--scale", "small", "--out", "x", "--eta-lambda", "-1"], "field 'eta_lambda'"),
        (["evaluate", "--out", "x", "--train-days", "200000"], "at most 10000 days"),
        (["evaluate", "--out", "x", "--beta", "1e308"], "--beta: field 'beta': expected a finite number in [0, 100]"),
        (["train-rl", "--scale", "small", "--out", "x", "--eta-lambda", "1e300"], "field 'eta_lambda'"),
        (["bound", "--scale", "small", "--seeds", "0", "--out", "x", "--time-limit", "inf"], "field 'time_limit_s'"),
        (["train-rl", "--scale", "small", "--out", "x", "--train-days", "200000"], "at most 10000 days"),
    ],
)
def test_bad_ranges_are_one_line_errors(
    argv: list[str], message: str, tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.chdir(tmp_path)
    assert main(argv) == 2
    assert message in one_line_error(capsys)
    assert not (tmp_path / "x").exists()


def test_more_jobs_than_cores_run_on_the_cores(
    monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    import argparse
    import os

    from ueta_sumo.cli import check_common

    monkeypatch.setattr(os, "cpu_count", lambda: 2)
    args = argparse.Namespace(command="evaluate", jobs=1000, backend="local")
    check_common(args)
    assert args.jobs == 2 and "this machine has 2 cores; running 2 processes" in capsys.readouterr().err
    args = argparse.Namespace(command="evaluate", jobs=1000, backend="ray")  # a cluster's cores are its own
    check_common(args)
    assert args.jobs == 1000


def test_train_rl_hands_its_options_to_the_training(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    """--train-days, --val-days, --teacher and --timesteps reach the training's configuration; left out, they
    are not set. The options of the recipes that left the code are unknown."""
    import ueta_sumo.rl.train as training

    asked: list[dict[str, object]] = []
    monkeypatch.setattr(training, "train_rl", lambda *args, overrides, **kwargs: asked.append(overrides) or {})
    common = ["train-rl", "--scale", "small", "--out", str(tmp_path / "m")]
    options = ["--train-days", "6", "--val-days", "6", "--teacher", "pareto-admit", "--timesteps", "40000"]
    assert main([*common, *options]) == 0
    assert main(common) == 0
    assert asked == [{"train_days": 6, "val_days": 6, "teacher": "pareto-admit", "timesteps": 40000}, {}]
    for removed in (["--anchor", "0.5"], ["--contested-only"], ["--selection", "paired"], ["--teacher-model", "m"]):
        with pytest.raises(SystemExit):
            main([*common, *removed])
        assert f"unrecognized arguments: {' '.join(removed)}" in capsys.readouterr().err


def test_out_naming_a_file_is_a_one_line_error(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    (tmp_path / "file").write_text("")
    assert main(["evaluate", "--out", str(tmp_path / "file")]) == 2
    assert "expected a folder, found a file" in one_line_error(capsys)


@pytest.mark.sumo
def test_evaluate_given_scenario_folders(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """`--scenario` evaluates the folders themselves (simulated in place); planning days are made beside."""
    for seed in (3, 4):
        assert main(["scenario", "--scale", TINY, "--seed", str(seed), "--out", str(tmp_path / f"ref{seed}"),
                     "--network", GRID3]) == 0  # fmt: skip
    folders = [str(tmp_path / "ref3"), str(tmp_path / "ref4")]
    argv = ["evaluate", "--experiment", "random", "--train-days", "1", "--jobs", "1",
            "--days", str(tmp_path / "days"), "--out", str(tmp_path / "eval")]  # fmt: skip
    assert main([*argv, "--scenario", *folders]) == 0
    episodes = pd.read_csv(tmp_path / "eval" / "episodes.csv")
    assert set(episodes.scale) == {"tiny"} and set(episodes.seed) == {3, 4}
    assert (tmp_path / "ref3" / "traces" / "edges.parquet").is_file()
    assert (tmp_path / "days" / "tiny" / "day_1000" / "traces" / "edges.parquet").is_file()
    capsys.readouterr()
    assert main([*argv[:-1], str(tmp_path / "eval2"), "--scenario", folders[0], folders[0]]) == 2
    assert "expected one folder per scale and seed" in one_line_error(capsys)


def test_evaluate_hands_the_live_groups_their_settings_and_sumo_gui_one_job(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """What `ueta evaluate` asks of the evaluation: the live final group with SUMO's dispatchers, only the
    settings named, and with --gui one job (one sumo-gui window at a time)."""
    import ueta_sumo.experiments.evaluate as evaluation

    asked: dict[str, object] = {}

    def record(experiments, scales, seeds, out, days, train_days, jobs, **kwargs):  # type: ignore[no-untyped-def]
        asked.update(experiments=experiments, jobs=jobs, base=kwargs["base"])
        (out / "tables.md").parent.mkdir(parents=True, exist_ok=True)
        (out / "tables.md").write_text("")

    monkeypatch.setattr(evaluation, "evaluate", record)
    common = ["evaluate", "--world", "sumo", "--experiment", "final,admission", "--out", str(tmp_path / "x")]
    assert main([*common, "--settings", "final", "--jobs", "2"]) == 0
    groups = asked["experiments"]
    assert [(e.name, [s.name for s in e.settings]) for e in groups] == [("final", ["final"]), ("admission", ["final"])]  # type: ignore[attr-defined]
    assert "sumo-greedyShared" in groups[0].methods and asked["jobs"] == 2  # type: ignore[index]
    monkeypatch.setenv("DISPLAY", ":99")  # as if a display were there (evaluate checks for one before anything)
    assert main([*common, "--gui", "--jobs", "2"]) == 0
    assert asked["jobs"] == 1 and asked["base"].gui  # type: ignore[attr-defined]
    assert [[s.name for s in e.settings] for e in asked["experiments"]] == [["final", "tight"]] * 2  # type: ignore[attr-defined]
