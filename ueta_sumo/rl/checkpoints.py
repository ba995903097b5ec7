"""PPO's checkpoints in a run folder: written at every evaluation, checked before they are read, resumed.

A checkpoint at t steps is sb3's zip (``checkpoints/ppo_<t>_steps.zip``), VecNormalize's
statistics beside it (``ppo_vecnormalize_<t>_steps.pkl``) and a record of both files' sha256
(``ppo_<t>_steps.sha256.json``): both formats unpickle, and can run code from a crafted file,
so a run reads only the files it wrote. It is exactly the policy evaluated at that point of
the learning curve: what an interrupted run resumes from, and a candidate for the model kept.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any, cast

from ueta_sumo.errors import UetaError
from ueta_sumo.rl.model import META, ModelMeta, make_policy_net, save_model
from ueta_sumo.scenario.manifest import file_sha256

CHECKPOINTS = "checkpoints"
LAST = "last"  # the last policy of a run, beside the model kept


def checkpoint_zip(out: Path, steps: int) -> Path:
    return out / CHECKPOINTS / f"ppo_{steps}_steps.zip"


def checkpoint_stats(zipped: Path) -> Path:
    """VecNormalize's statistics saved with the checkpoint ``zipped``."""
    return zipped.with_name(zipped.stem.replace("ppo_", "ppo_vecnormalize_") + ".pkl")


def checkpoint_steps(path: Path) -> int:
    """The step count of a checkpoint ``ppo_<steps>_steps.zip``."""
    return int(path.stem.split("_")[1])


def saved_checkpoints(out: Path) -> list[Path]:
    """The checkpoints of the run in ``out``, oldest first."""
    return sorted((out / CHECKPOINTS).glob("ppo_*_steps.zip"), key=checkpoint_steps)


def resumable_checkpoint(out: Path) -> Path | None:
    """The checkpoint a run resumes from: the newest one recorded. A newest checkpoint without its record is
    one whose writing was cut; with none recorded, the newest is returned (and refused by
    :func:`check_checkpoint`)."""
    found = saved_checkpoints(out)
    recorded = [c for c in found if _checkpoint_record(c).is_file()] or found
    return recorded[-1] if recorded else None


def save_checkpoint(model: Any, norm: Any, out: Path, steps: int) -> None:
    """Save the PPO ``model`` and its VecNormalize ``norm`` at ``steps``, then their record. The statistics go
    first: a run resumes from the newest zip, which must have them."""
    zipped = checkpoint_zip(out, steps)
    zipped.parent.mkdir(exist_ok=True)
    norm.save(str(checkpoint_stats(zipped)))
    model.save(zipped)
    record_checkpoint(zipped, checkpoint_stats(zipped))


def _checkpoint_record(zipped: Path) -> Path:
    return zipped.with_name(zipped.stem + ".sha256.json")


def record_checkpoint(zipped: Path, stats: Path) -> None:
    """Write the sha256 of a checkpoint's files (SB3's zip and VecNormalize's pickle) beside them."""
    from ueta_sumo.fileio import write_text_atomic

    digests = {p.name: file_sha256(p) for p in (zipped, stats) if p.is_file()}
    write_text_atomic(_checkpoint_record(zipped), json.dumps(digests, indent=2) + "\n")


def check_checkpoint(zipped: Path, stats: Path) -> None:
    """Refuse a checkpoint whose files are not those the run wrote (:func:`record_checkpoint`), before SB3 and
    pickle read them: both can run code from a crafted file. This catches a damaged, swapped or edited
    checkpoint; it cannot stop someone who rewrites the record too (a training folder is trusted data)."""
    record = _checkpoint_record(zipped)
    try:
        digests = json.loads(record.read_text(encoding="utf-8"))
    except (OSError, ValueError):
        raise UetaError(
            f"{record}: missing or unreadable: the checkpoint {zipped.name} is not resumed (nothing "
            f"says it is the one this run wrote); delete {zipped.parent} to start over"
        ) from None
    for path in (zipped, stats):
        if path.is_file() and digests.get(path.name) != file_sha256(path):
            raise UetaError(f"{path}: not the file this run wrote (its sha256 differs from {record.name}); it is "
                            f"not unpickled: delete {zipped.parent} to start over")  # fmt: skip


def write_checkpoint_model(out: Path, steps: int, dest: Path) -> None:
    """Write checkpoint ``ppo_<steps>_steps`` of the run in ``out`` (its policy, with the normalisation saved
    beside it) as a model folder ``dest``, which ``ueta evaluate --rl-model`` reads.
    ``scripts/studies/export_checkpoint.py`` does it for any curve point, the clone's (the first) for instance."""
    import pickle

    from stable_baselines3.common.save_util import load_from_zip_file

    zipped = checkpoint_zip(out, steps)
    stats = checkpoint_stats(zipped)
    for path in (zipped, stats, out / LAST / META):
        if not path.is_file():
            raise UetaError(f"{path}: missing (a finished run's checkpoint and its normalisation are needed)")
    last_meta = json.loads((out / LAST / META).read_text())
    check_checkpoint(zipped, stats)
    _, params, _ = load_from_zip_file(zipped, device="cpu")
    with stats.open("rb") as fh:
        rms = pickle.load(fh).obs_rms["global"]
    meta = ModelMeta(**{**last_meta, "global_mean": tuple(map(float, rms.mean)),
                        "global_var": tuple(map(float, rms.var)),
                        "extra": {**last_meta["extra"], "timesteps": steps}})  # fmt: skip
    policy = make_policy_net(meta.top_k, meta.hidden)
    policy.load_state_dict(cast(dict[str, Any], params["policy"]))
    save_model(dest, policy, meta)
