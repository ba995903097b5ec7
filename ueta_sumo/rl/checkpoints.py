"""PPO's checkpoints in a run folder: written between rollouts, checked before they are read, resumed.

A checkpoint at t steps is SB3's zip of the model (``checkpoints/ppo_<t>_steps.zip``: the
weights, Adam's state, the step count), VecNormalize's statistics
(``ppo_vecnormalize_<t>_steps.npz``), the rest of the run's state (``ppo_resume_<t>_steps.npz``,
:mod:`~ueta_sumo.rl.resume`; only the newest checkpoint's is kept) and a record of the files'
sha256 (``ppo_<t>_steps.sha256.json``), written last: a checkpoint without it was cut while
written and is not resumed. Nothing of a checkpoint is unpickled: the zip's entries SB3 would
unpickle are replaced by what this run makes itself (:func:`pickled_entries`), torch reads the
weights with ``weights_only``, and numpy the arrays without pickle; the record is checked first
all the same, so that a damaged or swapped file is named rather than half read. A checkpoint
is exactly the policy evaluated at that point of the learning curve: what an interrupted run
resumes from, and a candidate for the model kept.
"""

from __future__ import annotations

import json
import zipfile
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
    return zipped.with_name(zipped.stem.replace("ppo_", "ppo_vecnormalize_") + ".npz")


def checkpoint_state(zipped: Path) -> Path:
    """The run's state saved with the checkpoint ``zipped`` (what a resume needs beyond the model)."""
    return zipped.with_name(zipped.stem.replace("ppo_", "ppo_resume_") + ".npz")


def checkpoint_steps(path: Path) -> int:
    """The step count of a checkpoint ``ppo_<steps>_steps.zip``."""
    return int(path.stem.split("_")[1])


def saved_checkpoints(out: Path) -> list[Path]:
    """The checkpoints of the run in ``out``, oldest first."""
    return sorted((out / CHECKPOINTS).glob("ppo_*_steps.zip"), key=checkpoint_steps)


def resumable_checkpoint(out: Path) -> Path | None:
    """The checkpoint a run resumes from: the newest one recorded with its state. None where none was recorded
    (the first one's writing was cut: the run starts over); a one-line error where those recorded have no
    state (checkpoints of an older ueta, whose statistics are a pickle)."""
    recorded = [c for c in saved_checkpoints(out) if _checkpoint_record(c).is_file()]
    ready = [c for c in recorded if checkpoint_state(c).is_file()]
    if ready:
        return ready[-1]
    if recorded:
        raise UetaError(f"{out / CHECKPOINTS}: no checkpoint there has its resume state (ppo_resume_<t>_steps.npz; "
                        "written by an older ueta?): delete the folder to train again from the start")  # fmt: skip
    return None


def save_checkpoint(model: Any, norm: Any, eta_head: Any, out: Path, steps: int) -> Path:
    """Save the PPO ``model``, its VecNormalize ``norm`` and the run's state at ``steps`` (between two rollouts);
    returns the zip. Its record is :func:`record_checkpoint`, once the curve has the checkpoint's point."""
    from ueta_sumo.rl.resume import capture, write_state, write_stats

    zipped = checkpoint_zip(out, steps)
    zipped.parent.mkdir(exist_ok=True)
    write_stats(checkpoint_stats(zipped), norm)
    write_state(checkpoint_state(zipped), capture(model, norm, eta_head))
    model.save(zipped)
    return zipped


def _checkpoint_record(zipped: Path) -> Path:
    return zipped.with_name(zipped.stem + ".sha256.json")


def record_checkpoint(zipped: Path) -> None:
    """Write the sha256 of a checkpoint's files beside them (the checkpoint is then whole), and drop the resume
    state of the older ones (the newest recorded is what a run resumes from)."""
    from ueta_sumo.fileio import write_text_atomic

    files = (zipped, checkpoint_stats(zipped), checkpoint_state(zipped))
    digests = {p.name: file_sha256(p) for p in files if p.is_file()}
    write_text_atomic(_checkpoint_record(zipped), json.dumps(digests, indent=2) + "\n")
    for older in saved_checkpoints(zipped.parent.parent):
        if checkpoint_steps(older) < checkpoint_steps(zipped):
            checkpoint_state(older).unlink(missing_ok=True)


def check_checkpoint(zipped: Path, *files: Path) -> None:
    """Refuse a checkpoint whose files (``zipped`` and ``files``) are not those the run wrote
    (:func:`record_checkpoint`), in one line naming the file, before any is read. This catches a damaged,
    swapped or edited file; reading one could not run code anyway (see the module docstring)."""
    record = _checkpoint_record(zipped)
    try:
        digests = json.loads(record.read_text(encoding="utf-8"))
    except (OSError, ValueError):
        raise UetaError(
            f"{record}: missing or unreadable: the checkpoint {zipped.name} is not read (nothing "
            f"says it is the one this run wrote); delete {zipped.parent} to start over"
        ) from None
    for path in (zipped, *files):
        if not path.is_file() or digests.get(path.name) != file_sha256(path):
            what = "missing" if not path.is_file() else f"its sha256 differs from {record.name}"
            raise UetaError(f"{path}: not the file this run wrote ({what}); it is not read: delete "
                            f"{zipped.parent} to start over")  # fmt: skip


def pickled_entries(zipped: Path) -> set[str]:
    """The entries of SB3's zip that SB3 would unpickle when it loads it (cloudpickled into its ``data``): the
    caller replaces each (SB3's ``custom_objects``), so that none is."""
    try:
        with zipfile.ZipFile(zipped) as archive:
            data = json.loads(archive.read("data"))
    except (OSError, KeyError, ValueError, zipfile.BadZipFile) as exc:
        raise UetaError(f"{zipped}: not a checkpoint of SB3 ({exc})") from None
    return {name for name, value in data.items() if isinstance(value, dict) and ":serialized:" in value}


def write_checkpoint_model(out: Path, steps: int, dest: Path) -> None:
    """Write checkpoint ``ppo_<steps>_steps`` of the run in ``out`` (its policy, with the normalisation saved
    beside it) as a model folder ``dest``, which ``ueta evaluate --rl-model`` reads.
    ``scripts/studies/export_checkpoint.py`` does it for any curve point, the clone's (the first) for instance."""
    from stable_baselines3.common.save_util import load_from_zip_file

    from ueta_sumo.rl.resume import read_stats

    zipped = checkpoint_zip(out, steps)
    stats = checkpoint_stats(zipped)
    for path in (zipped, stats, out / LAST / META):
        if not path.is_file():
            raise UetaError(f"{path}: missing (a finished run's checkpoint and its normalisation are needed)")
    last_meta = json.loads((out / LAST / META).read_text())
    check_checkpoint(zipped, stats)
    # the weights only: SB3's other entries are not read, let alone unpickled
    _, params, _ = load_from_zip_file(zipped, device="cpu", custom_objects=dict.fromkeys(pickled_entries(zipped)))
    rms = read_stats(stats)
    meta = ModelMeta(**{**last_meta, "global_mean": tuple(map(float, rms["obs_mean"])),
                        "global_var": tuple(map(float, rms["obs_var"])),
                        "extra": {**last_meta["extra"], "timesteps": steps}})  # fmt: skip
    policy = make_policy_net(meta.top_k, meta.hidden)
    policy.load_state_dict(cast(dict[str, Any], params["policy"]))
    save_model(dest, policy, meta)
