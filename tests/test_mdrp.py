"""The MDRP world: instances read with clear errors, every method feasible, the checker awake, the runner resuming.

The official evaluator (grubhub/mdrplib) has no licence and is not in the repository: set ``MDRPLIB`` to a
clone's path to check solutions with it too (skipped otherwise).
"""

from __future__ import annotations

import os
import shutil
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from ueta_sumo.errors import ConfigError, ScenarioError, UetaError
from ueta_sumo.mdrp.dispatch import METHODS, make_methods
from ueta_sumo.mdrp.instance import load_instance
from ueta_sumo.mdrp.plan import halves, time_assignment
from ueta_sumo.mdrp.run import RESULTS, run_mdrp
from ueta_sumo.mdrp.simulate import play
from ueta_sumo.mdrp.solution import ASSIGNMENTS, COURIERS, ORDERS, check_solution, write_solution
from ueta_sumo.mdrp.synthetic import write_instance

EXAMPLE = Path(__file__).resolve().parents[1] / "examples" / "mdrp" / "example0"
MDRPLIB = os.environ.get("MDRPLIB")


@pytest.fixture
def instance_dir(tmp_path: Path) -> Path:
    return write_instance(tmp_path / "inst", seed=3)


def _solve(folder: Path, method: str, out: Path) -> Path:
    inst = load_instance(folder)
    write_solution(play(inst, make_methods([method])[0]), out)
    return out


# --- the instance ---------------------------------------------------------------------------------


def test_travel_minutes_are_the_instances_definition(instance_dir: Path) -> None:
    inst = load_instance(instance_dir)
    a, b = 0, inst.n_orders  # a restaurant and an order's drop-off
    dist = np.hypot(*(inst.xy[b] - inst.xy[a]))
    assert inst.minutes(a, b) == int(np.ceil(dist / inst.params.meters_per_minute))
    assert inst.minutes(a, a) == 0
    assert inst.point_id(int(inst.order_point(0))) == inst.order_ids[0]
    assert inst.point_id(int(inst.courier_point(0))) == inst.courier_ids[0]


def _set_field(text: str, line: int, field: int, value: str) -> str:
    rows = [r.split("\t") for r in text.splitlines()]
    rows[line][field] = value
    return "\n".join("\t".join(r) for r in rows) + "\n"


@pytest.mark.parametrize(
    ("file", "edit", "message"),
    [
        ("orders.txt", lambda t: _set_field(t, 1, 4, "zz"), "field 'restaurant': 'zz"),
        ("orders.txt", lambda t: t.replace("ready_time", "ready"), "field 'ready_time'"),
        ("couriers.txt", lambda t: t.replace("\t0\t", "\t0.5\t", 1), "expected an integer"),
        ("instance_parameters.txt", lambda t: t.replace("\n320", "\n-1"), "field 'meters_per_minute'"),
    ],
)
def test_bad_instance_names_file_and_field(instance_dir: Path, file: str, edit, message: str) -> None:  # type: ignore[no-untyped-def]
    path = instance_dir / file
    path.write_text(edit(path.read_text()))
    with pytest.raises(ScenarioError, match=message) as err:
        load_instance(instance_dir)
    assert file in str(err.value)


def test_ready_before_placement_is_refused(instance_dir: Path) -> None:
    path = instance_dir / "orders.txt"
    placed = int(path.read_text().splitlines()[1].split("\t")[3])
    path.write_text(_set_field(path.read_text(), 1, 5, str(placed - 1)))
    with pytest.raises(ScenarioError, match="field 'ready_time' of order 'o1': expected >= placement_time"):
        load_instance(instance_dir)


def test_missing_file_and_unknown_method(tmp_path: Path, instance_dir: Path) -> None:
    (instance_dir / "couriers.txt").unlink()
    with pytest.raises(ScenarioError, match=r"couriers\.txt: missing"):
        load_instance(instance_dir)
    with pytest.raises(ConfigError, match="--methods"):
        make_methods(["greedy", "clairvoyant"])


# --- the timing -----------------------------------------------------------------------------------


def test_assignment_timing_follows_the_problem(instance_dir: Path) -> None:
    inst = load_instance(instance_dir)
    o = 0
    r = int(inst.order_restaurant[o])
    start = int(inst.courier_point(0))
    t = int(inst.placed[o])
    tm = time_assignment(inst, start, t, r, (o,))
    before, after = halves(inst.params.pickup_service_min)
    assert tm.arrive_restaurant == t + inst.minutes(start, r)
    assert tm.pickup == max(tm.arrive_restaurant + before, int(inst.ready[o]))
    assert tm.leave_restaurant == tm.pickup + after
    assert tm.dropoff[0] == tm.leave_restaurant + inst.minutes(r, inst.order_point(o)) + halves(4)[0]
    assert halves(5) == (3, 2)


# --- methods: feasible on any instance, by our checker ---------------------------------------------


@settings(max_examples=12, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(seed=st.integers(0, 10_000), couriers=st.integers(1, 15), restaurants=st.integers(1, 8),
       method=st.sampled_from(sorted(METHODS)))  # fmt: skip
def test_every_method_is_feasible(tmp_path: Path, seed: int, couriers: int, restaurants: int, method: str) -> None:
    folder = write_instance(tmp_path / f"i{seed}_{couriers}_{restaurants}", seed, orders=40, restaurants=restaurants,
                            couriers=couriers)  # fmt: skip
    inst = load_instance(folder)
    record = play(inst, make_methods([method])[0])
    out = tmp_path / f"sol{seed}_{couriers}_{restaurants}_{method}"
    write_solution(record, out)
    checked = check_solution(inst, out)
    assert checked.violations == []
    assert checked.figures["delivered"] == sum(len(e.sequence) for e in record.executed) <= inst.n_orders
    assert all(len({int(inst.order_restaurant[o]) for o in e.sequence}) == 1 for e in record.executed)


def test_reopt_never_sends_a_courier_to_wait_for_the_food(tmp_path: Path) -> None:
    """It sends an assignment at the latest departure that does not delay the pickup; greedy sends at once."""
    inst = load_instance(write_instance(tmp_path / "i", seed=5, orders=80, couriers=20))
    before, _ = halves(inst.params.pickup_service_min)
    waits = {}
    for name in ("greedy", "reopt"):
        record = play(inst, make_methods([name])[0])
        waits[name] = [e.timing.pickup - e.timing.arrive_restaurant - before for e in record.executed]
    assert max(waits["reopt"]) == 0
    assert max(waits["greedy"]) > 0


def test_reopt_bundles_when_couriers_are_scarce(tmp_path: Path) -> None:
    inst = load_instance(write_instance(tmp_path / "i", seed=1, orders=120, restaurants=2, couriers=3))
    record = play(inst, make_methods(["reopt"])[0])
    sizes = [len(e.sequence) for e in record.executed]
    assert max(sizes) > 1


def test_ortools_serves_the_short_bundle_first_where_reopt_starves_the_old_order(tmp_path: Path) -> None:
    """One courier, on duty from minute 30; A (placed at 0) is one minute from its restaurant, B (placed at
    29) 29 minutes from its own. Their click-to-door through this courier: A 38, B 37, so reopt's matching
    takes B first and A waits for B's long trip; OR-Tools routes both and serves the short one first."""
    folder = write_instance(tmp_path / "two", seed=0, orders=2, restaurants=2, couriers=1)  # then overwritten
    x0 = 10_000  # metres; 320 a minute
    (folder / "restaurants.txt").write_text(f"restaurant\tx\ty\nrA\t{x0 + 320}\t0\nrB\t{x0 - 320}\t0\n")
    (folder / "orders.txt").write_text("order\tx\ty\tplacement_time\trestaurant\tready_time\n"
                                       f"oA\t{x0 + 640}\t0\t0\trA\t30\noB\t{x0 - 9600}\t0\t29\trB\t30\n")  # fmt: skip
    (folder / "couriers.txt").write_text(f"courier\tx\ty\ton_time\toff_time\nc1\t{x0}\t0\t30\t300\n")
    inst = load_instance(folder)
    ctd, first = {}, {}
    for name in ("reopt", "ortools"):
        executed = play(inst, make_methods([name])[0]).executed
        first[name] = executed[0].sequence
        ctd[name] = sum(d - inst.placed[o] for e in executed for o, d in zip(e.sequence, e.timing.dropoff, strict=True))
    assert first == {"reopt": (1,), "ortools": (0,)}
    assert ctd["ortools"] < ctd["reopt"]


# --- the checker: each rule can fail ------------------------------------------------------------------


def _edit(path: Path, line: int, field: int, delta: int) -> None:
    rows = [r.split() for r in path.read_text().splitlines()]
    rows[line][field] = str(int(rows[line][field]) + delta)
    path.write_text("\n".join(" ".join(r) for r in rows) + "\n")


@pytest.mark.parametrize(
    ("file", "line", "field", "delta", "message"),
    [
        (ORDERS, 1, 4, -1, "not at the customer"),  # a drop-off before the courier gets there
        (ASSIGNMENTS, 1, 1, -60, "before it was ready|not at restaurant"),  # a pickup an hour early
        (ASSIGNMENTS, 1, 0, -1000, "before it was placed"),
        (COURIERS, 1, 1, 7, "not at restaurant|before it arrived|not at the customer"),  # a late departure
    ],
)
def test_checker_catches_a_broken_file(instance_dir: Path, tmp_path: Path, file: str, line: int, field: int,
                                       delta: int, message: str) -> None:  # fmt: skip
    inst = load_instance(instance_dir)
    out = _solve(instance_dir, "greedy", tmp_path / "sol")
    assert check_solution(inst, out).violations == []
    _edit(out / file, line, field, delta)
    violations = check_solution(inst, out).violations
    assert violations and any(__import__("re").search(message, v) for v in violations), violations


def test_checker_catches_an_order_twice_and_a_busy_courier(instance_dir: Path, tmp_path: Path) -> None:
    inst = load_instance(instance_dir)
    out = _solve(instance_dir, "greedy", tmp_path / "sol")
    lines = (out / ASSIGNMENTS).read_text().splitlines()
    first = lines[1].split()
    later = next(r.split() for r in lines[2:] if r.split()[2] == first[2])  # the same courier's next assignment
    lines.append(" ".join([first[0], first[1], first[2], *first[3:]]))
    (out / ASSIGNMENTS).write_text("\n".join(lines) + "\n")
    violations = check_solution(inst, out).violations
    assert any("in 2 assignments" in v for v in violations)
    assert any("while busy" in v for v in violations), later


# --- the runner ---------------------------------------------------------------------------------------


def test_run_writes_results_and_resumes_only_on_unchanged_inputs(tmp_path: Path) -> None:
    inst_dir = shutil.copytree(EXAMPLE, tmp_path / "example0")
    out = tmp_path / "out"
    first = run_mdrp([inst_dir], ["greedy", "reopt"], out, show_progress=False)
    table = pd.read_csv(out / RESULTS)
    for column in ("instance", "method", "orders", "delivered", "click_to_door_mean_min", "click_to_door_p90_min",
                   "ready_to_pickup_mean_min", "overage_mean_min", "cost_per_order", "orders_per_bundle",
                   "within_40_share", "over_90_count", "wall_s"):  # fmt: skip
        assert column in table.columns
    assert len(table) == 2 and (out / "example0" / "reopt" / ASSIGNMENTS).is_file()
    again = run_mdrp([tmp_path], ["greedy", "reopt"], out, show_progress=False)  # a folder of instances
    assert list(again["wall_s"]) == list(first["wall_s"])  # reused
    orders = inst_dir / "orders.txt"
    orders.write_text(orders.read_text().rstrip("\n").rsplit("\n", 1)[0] + "\n")  # one order fewer
    changed = run_mdrp([inst_dir], ["greedy"], out, show_progress=False)
    assert int(changed["orders"].iloc[0]) == int(first["orders"].iloc[0]) - 1
    assert len(pd.read_csv(out / RESULTS)) == 2  # greedy's row replaced, reopt's kept


def test_an_evaluator_that_disagrees_is_an_error(tmp_path: Path) -> None:
    fake = tmp_path / "evaluator.py"  # stands in for the official one, which may not be copied here
    fake.write_text("import sys, pathlib\nout = pathlib.Path([a for a in sys.argv if a.startswith('output_dir=')]"
                    "[0].split('=', 1)[1])\n(out / 'feasibility_check.txt').write_text('INFEASIBLE\\n')\n")  # fmt: skip
    with pytest.raises(UetaError, match="the official evaluator finds it infeasible"):
        run_mdrp([EXAMPLE], ["greedy"], tmp_path / "out", evaluator=fake, show_progress=False)
    with pytest.raises(ScenarioError, match="the evaluator script is missing"):
        run_mdrp([EXAMPLE], ["greedy"], tmp_path / "out", evaluator=tmp_path / "nope.py", show_progress=False)


@pytest.mark.skipif(not MDRPLIB, reason="set MDRPLIB to a clone of grubhub/mdrplib to run its evaluator")
def test_the_official_evaluator_agrees(tmp_path: Path) -> None:
    lib = Path(str(MDRPLIB))
    evaluator = lib / "MDRP_code" / "compute_performance_summary.py"
    rows = run_mdrp([EXAMPLE, lib / "public_instances" / "0o50t75s1p100"], sorted(METHODS), tmp_path / "out",
                    evaluator=evaluator, show_progress=False)  # fmt: skip
    assert rows["feasible"].all()


def test_cli_runs_the_example(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    from ueta_sumo.cli import main

    assert main(["mdrp", str(EXAMPLE), "--methods", "greedy,pareto", "--out", str(tmp_path / "o")]) == 0
    assert (tmp_path / "o" / RESULTS).is_file()
    assert "greedy: click-to-door" in capsys.readouterr().out
    assert main(["mdrp", str(EXAMPLE), "--methods", "magic", "--out", str(tmp_path / "o")]) == 2
    assert "--methods" in capsys.readouterr().err
    assert main(["mdrp", str(tmp_path / "nowhere"), "--out", str(tmp_path / "o")]) == 2
