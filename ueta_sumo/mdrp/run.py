"""``ueta mdrp``: methods over instances, each solution checked, scored, and (if given) officially evaluated.

Layout of ``--out``::

    DIR/results.csv                    one row per instance and method
    DIR/<instance>/<method>/           the evaluator's three input files
    DIR/<instance>/<method>/evaluator/ its feasibility_check.txt and solution_performance.txt

A row is reused only while its inputs are the same (the instance's four files, the method and its
settings, and, with ``--evaluator``, the evaluator's file), so an edited instance is solved again.
"""

from __future__ import annotations

import hashlib
import re
import subprocess
import sys
import time
from collections.abc import Sequence
from dataclasses import asdict
from pathlib import Path

import pandas as pd

from ueta_sumo.errors import ScenarioError, UetaError
from ueta_sumo.fileio import write_csv_atomic
from ueta_sumo.mdrp.dispatch import Method, make_methods
from ueta_sumo.mdrp.instance import FILES, Instance, instance_folders, load_instance
from ueta_sumo.mdrp.simulate import play
from ueta_sumo.mdrp.solution import check_solution, write_solution

RESULTS = "results.csv"
EVALUATOR_DIR = "evaluator"
# the evaluator prints two decimals; ours agree within that rounding
TOLERANCE = 0.006
COMPARED = {  # our figure: the evaluator's
    "click_to_door_mean_min": "eval_click_to_door_mean_min",
    "click_to_door_p90_min": "eval_click_to_door_p90_min",
    "ready_to_pickup_mean_min": "eval_ready_to_pickup_mean_min",
    "overage_mean_min": "eval_overage_mean_min",
    "total_pay": "eval_total_pay",
    "delivered": "eval_delivered",
}


def _inputs_sha(instance: hashlib._Hash, method: Method, evaluator: bytes | None) -> str:
    """What a row depends on: the instance's files (``instance``, their running hash), the method and its
    settings, and the evaluator's script."""
    h = instance.copy()
    h.update(repr((type(method).__name__, asdict(method))).encode())  # type: ignore[call-overload]
    if evaluator is not None:
        h.update(evaluator)
    return h.hexdigest()


def _files_hash(folder: Path) -> hashlib._Hash:
    h = hashlib.sha256()
    for name in FILES:
        h.update((folder / name).read_bytes())
    return h


def _evaluate(evaluator: Path, instance: Path, solution: Path) -> dict[str, object]:
    """The official evaluator on one solution (in this interpreter, which has its pandas), and its figures."""
    out = solution / EVALUATOR_DIR
    out.mkdir(exist_ok=True)
    done = subprocess.run(
        [sys.executable, "-W", "ignore", str(evaluator), f"instance_dir={instance}", f"input_dir={solution}",
         f"output_dir={out}"],
        capture_output=True, text=True, check=False,
    )  # fmt: skip
    verdict_file = out / "feasibility_check.txt"
    if done.returncode != 0 or not verdict_file.is_file():
        tail = (done.stderr or done.stdout).strip().splitlines()[-1:] or ["no output"]
        raise UetaError(f"{evaluator}: the evaluator failed on {solution} (exit {done.returncode}: {tail[0]})")
    feasible = verdict_file.read_text().split()[-1] == "FEASIBLE"
    figures: dict[str, object] = {"feasible": feasible}
    perf = out / "solution_performance.txt"
    if feasible and perf.is_file():
        text = perf.read_text()
        delivered = re.search(r"number of orders delivered:\s*(\d+)", text)
        pay = re.search(r"total payment:\s*([\d.]+)", text)
        # the first table: click-to-door, ready-to-door, ready-to-pickup, overage
        mean = re.search(r"^mean\s+([\d.]+)\s+[\d.]+\s+([\d.]+)\s+([\d.]+)", text, re.MULTILINE)
        p90 = re.search(r"^90%\s+([\d.]+)", text, re.MULTILINE)
        if not (delivered and pay and mean and p90):
            raise UetaError(f"{perf}: not the evaluator's summary as expected (delivered, payment, mean, 90%)")
        figures |= {
            "eval_delivered": int(delivered.group(1)),
            "eval_total_pay": float(pay.group(1)),
            "eval_click_to_door_mean_min": float(mean.group(1)),
            "eval_ready_to_pickup_mean_min": float(mean.group(2)),
            "eval_overage_mean_min": float(mean.group(3)),
            "eval_click_to_door_p90_min": float(p90.group(1)),
        }
    return figures


def _solve(inst: Instance, method: Method, solution: Path, evaluator: Path | None) -> dict[str, object]:
    t0 = time.perf_counter()
    record = play(inst, method)
    wall = time.perf_counter() - t0
    write_solution(record, solution)
    checked = check_solution(inst, solution)
    if checked.violations:
        raise UetaError(f"{solution}: method {method.name!r} broke the problem's rules ({len(checked.violations)}), "
                        f"first: {checked.violations[0]}")  # fmt: skip
    row: dict[str, object] = {"instance": inst.name, "method": method.name, **checked.figures, "wall_s": wall}
    if evaluator is not None:
        row |= _evaluate(evaluator, inst.folder, solution)
        if not row["feasible"]:
            raise UetaError(
                f"{solution / EVALUATOR_DIR}: the official evaluator finds it infeasible, our check does not"
            )
        for ours, theirs in COMPARED.items():
            if abs(float(row[ours]) - float(row[theirs])) > TOLERANCE:  # type: ignore[arg-type]
                raise UetaError(f"{solution}: field '{ours}': ours {row[ours]} but the evaluator's {row[theirs]}")
    return row


def run_mdrp(paths: Sequence[Path], method_names: Sequence[str], out: Path, evaluator: Path | None = None,
             show_progress: bool = True) -> pd.DataFrame:  # fmt: skip
    """Solve every instance with every method into ``out`` (resuming), and return ``results.csv``'s table."""
    folders = instance_folders(list(paths))
    methods = make_methods(method_names)
    if evaluator is not None and not Path(evaluator).is_file():
        raise ScenarioError(f"{evaluator}: the evaluator script is missing (compute_performance_summary.py of a "
                            f"clone of grubhub/mdrplib)")  # fmt: skip
    out.mkdir(parents=True, exist_ok=True)
    results = out / RESULTS
    kept = pd.read_csv(results) if results.is_file() else pd.DataFrame(columns=["instance", "method", "inputs_sha"])
    done: dict[tuple[object, ...], dict[str, object]] = {
        (r["instance"], r["method"], r["inputs_sha"]): {str(k): v for k, v in r.items()}
        for r in kept.to_dict("records")
    }
    rows: list[dict[str, object]] = []
    from tqdm import tqdm

    bar = tqdm(folders, desc="MDRP instances", unit="instance", disable=not show_progress)
    script = None if evaluator is None else Path(evaluator).read_bytes()
    for folder in bar:
        files, inst = _files_hash(folder), None
        for method in methods:
            bar.set_postfix_str(f"{folder.name} {method.name}")
            sha = _inputs_sha(files, method, script)
            row = done.get((folder.name, method.name, sha))
            if row is None:
                inst = inst or load_instance(folder)  # once per instance, and only if something is to be solved
                row = _solve(inst, method, out / folder.name / method.name, evaluator) | {"inputs_sha": sha}
            rows.append(row)
        # after each instance, so that a stopped run resumes where it was
        others = kept[~kept.set_index(["instance", "method"]).index.isin([(r["instance"], r["method"]) for r in rows])]
        write_csv_atomic(results, pd.concat([others, pd.DataFrame(rows)], ignore_index=True))
    return pd.DataFrame(rows)
