"""Several training seeds of UETA (``ueta train-rl --seeds``): one after the other here, or side by side on Ray.

Seed ``k`` is a whole :func:`~ueta_sumo.rl.train.train_rl` run with ``RLConfig.seed = k``,
written to ``<out>/seed_<k>/``. A seed whose folder holds a finished run
(``training.json``) of the same settings is kept, not trained again; asked for more steps, it
trains on from its checkpoints (here; on Ray it trains again from the start, see below).

On Ray (no shared file system), the driver makes the days first (on Ray too), puts them
into the object store as one bundle, and each seed trains on a worker from its unpacked
copy; the finished model folder comes back as a bundle and is written here atomically.
A seed interrupted on Ray starts again from its beginning (its checkpoints stay on the
worker); one trained here resumes from its checkpoints.

**Which seed is UETA.** PPO's outcome varies from seed to seed (at main one seed in three
learned to refuse orders), so the method evaluated is a protocol, not a lucky seed: train
several, and keep the one whose kept model did best on the validation days (seeds 2100…,
both fleets, the same episodes for every seed). The choice never sees an evaluated day. It
is written to ``<out>/selected.json``, and ``ueta evaluate --rl-model <out>`` evaluates the
selected seed (:func:`resolve_model`); every seed can still be evaluated by its own folder.
"""

from __future__ import annotations

import json
import tempfile
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from ueta_sumo.cluster import LOCAL, Backend

DONE = "training.json"
SELECTED = "selected.json"


def seed_folder(out: Path, seed: int) -> Path:
    return out / f"seed_{seed}"


def train_on_ray(scale: str, days: bytes, days_root: str, network: str, quick: bool,
                 overrides: dict[str, Any]) -> tuple[dict[str, Any], bytes]:  # fmt: skip
    """One seed on a Ray worker, from the unpacked days: its summary and its model folder as a bundle."""
    import shutil

    from ueta_sumo.cluster import pack_folder, unpacked
    from ueta_sumo.rl.train import train_rl

    root = unpacked(days)
    out = Path(tempfile.mkdtemp(prefix="ueta_rl_"))
    try:
        summary = train_rl(scale, out, root / days_root, quick=quick, jobs=1, overrides=overrides,
                           network=root / network)  # fmt: skip
        return summary, pack_folder(out, ".")
    finally:
        shutil.rmtree(out, ignore_errors=True)


def train_seeds(
    scale: str,
    out: Path,
    days_root: Path,
    seeds: Sequence[int],
    quick: bool = False,
    jobs: int = 2,
    overrides: dict[str, Any] | None = None,
    backend: Backend = LOCAL,
) -> dict[int, dict[str, Any]]:
    """Train one model per seed into ``out/seed_<k>``; their summaries by seed (finished ones read back)."""
    from ueta_sumo.rl.config import made_as, rl_config, run_settings
    from ueta_sumo.rl.train import train_rl

    summaries: dict[int, dict[str, Any]] = {}
    todo = []
    for seed in seeds:
        folder = seed_folder(out, seed)
        if (folder / DONE).is_file():
            # a finished seed is kept only if it was trained with these settings; asked for more steps
            # than it had, it trains on from its last checkpoint (train_rl refuses fewer)
            cfg = rl_config(quick, {**(overrides or {}), "seed": seed})
            made = made_as(folder / "rl_config.json", run_settings(scale, cfg), "the model", folder)
            if int(made["timesteps"]) == cfg.timesteps:
                summaries[seed] = json.loads((folder / DONE).read_text(encoding="utf-8"))
                continue
        todo.append(seed)
    if not backend.is_ray:
        for seed in todo:
            summaries[seed] = train_rl(scale, seed_folder(out, seed), days_root, quick=quick, jobs=jobs,
                                       overrides={**(overrides or {}), "seed": seed})  # fmt: skip
    else:
        summaries.update(_train_on_ray(scale, out, days_root, todo, quick, jobs, overrides or {}, backend))
    summaries = dict(sorted(summaries.items()))
    select_seed(out, summaries)
    return summaries


def select_seed(out: Path, summaries: dict[int, dict[str, Any]]) -> dict[str, Any]:
    """Write ``<out>/selected.json``: the seed whose kept model has the best validation outcome."""
    from ueta_sumo.fileio import write_text_atomic

    values = {seed: float(summary["kept"]["validation_outcome_return"]) for seed, summary in summaries.items()}
    best = max(values, key=lambda seed: (values[seed], -seed))  # the lowest of equal seeds
    record = {
        "rule": "the best validation outcome of each seed's kept model (validation days, both fleets)",
        "validation_outcome_return": {str(seed): value for seed, value in values.items()},
        "selected": best,
        "model": seed_folder(out, best).name,
    }
    write_text_atomic(out / SELECTED, json.dumps(record, indent=2) + "\n")
    return record


def resolve_model(folder: Path) -> Path:
    """The model folder ``--rl-model`` names: itself, or for ``train-rl --seeds`` output its selected seed."""
    from ueta_sumo.errors import UetaError
    from ueta_sumo.rl.model import WEIGHTS

    selected = folder / SELECTED
    if (folder / WEIGHTS).is_file() or not selected.is_file():
        return folder  # a model folder (or not one: UetaModel.load names what is missing)
    try:
        name = json.loads(selected.read_text(encoding="utf-8"))["model"]
    except (json.JSONDecodeError, KeyError, TypeError) as exc:
        raise UetaError(f"{selected}: field 'model': expected the selected seed's folder name ({exc!r})") from None
    if not isinstance(name, str) or not name.startswith("seed_") or not (folder / name).is_dir():
        raise UetaError(f"{selected}: field 'model': expected a seed_<k> folder next to it, got {name!r}")
    return folder / name


def _train_on_ray(scale: str, out: Path, days_root: Path, seeds: Sequence[int], quick: bool, jobs: int,
                  overrides: dict[str, Any], backend: Backend) -> dict[int, dict[str, Any]]:  # fmt: skip
    from ueta_sumo.cluster import connect, pack_days, run_on_ray, unpack
    from ueta_sumo.config import load_config
    from ueta_sumo.fileio import atomic_dir
    from ueta_sumo.pipeline import day_folder, make_days
    from ueta_sumo.rl.config import day_seeds, rl_config
    from ueta_sumo.sumo.network import scale_network

    config = load_config(scale)
    network = scale_network(config)
    needed = day_seeds(rl_config(quick, overrides))
    make_days(config, network, needed, days_root / config.name, jobs=jobs, backend=backend)
    bundle = pack_days([day_folder(days_root / config.name, s) for s in needed])
    inside_root = str(Path(bundle.days[0]).parent.parent)  # <days root>/<scale>/day_<seed>
    ray = connect(backend, jobs)
    days = ray.put(bundle.data)
    tasks = [(scale, days, inside_root, bundle.network, quick, {**overrides, "seed": s}) for s in seeds]
    summaries: dict[int, dict[str, Any]] = {}
    for index, (summary, model) in run_on_ray(train_on_ray, tasks, [f"training seed {s}" for s in seeds], backend,
                                              jobs):  # fmt: skip
        seed = seeds[index]
        with atomic_dir(seed_folder(out, seed)) as tmp:
            unpack(model, tmp)
        summaries[seed] = summary
    return summaries
