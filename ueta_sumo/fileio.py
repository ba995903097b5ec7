"""Atomic writes: a file or folder appears complete or not at all.

Every writer goes through a temporary sibling and an ``os.replace``, so an
interrupted run never leaves a half-written file that looks finished.
"""

from __future__ import annotations

import contextlib
import fcntl
import os
import re
import shutil
import tempfile
from collections.abc import Iterator
from pathlib import Path

import pandas as pd

from ueta_sumo.errors import UetaError


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def remove_stale_temporaries(target: Path, suffix: str = "") -> None:
    """Remove temporaries of ``target`` that a killed run left (SIGKILL skips every ``finally``).

    Safe because each target has one writer at a time: an output folder is locked
    per run (:func:`folder_lock`) and within a run every file has its own writer.
    """
    pattern = re.compile(re.escape(f".{target.name}.") + r"[a-z0-9_]{8}" + re.escape(suffix) + "$")
    for stale in target.parent.glob(f".{target.name}.*"):
        if not pattern.match(stale.name):
            continue
        if stale.is_dir():
            shutil.rmtree(stale, ignore_errors=True)
        else:
            stale.unlink(missing_ok=True)


@contextlib.contextmanager
def atomic_path(target: Path) -> Iterator[Path]:
    """Yield a temporary path next to ``target``; move it onto ``target`` on success.

    The temporary keeps ``target``'s suffixes so that tools which infer the format
    from the name (SUMO, pandas) still do.
    """
    target.parent.mkdir(parents=True, exist_ok=True)
    remove_stale_temporaries(target, "".join(target.suffixes))
    fd, name = tempfile.mkstemp(prefix=f".{target.name}.", suffix="".join(target.suffixes), dir=target.parent)
    os.close(fd)
    tmp = Path(name)
    try:
        yield tmp
        if tmp.exists():
            os.chmod(tmp, 0o666 & ~_umask())  # mkstemp makes 0600; give the usual file mode
        os.replace(tmp, target)
    finally:
        tmp.unlink(missing_ok=True)


@contextlib.contextmanager
def atomic_dir(target: Path) -> Iterator[Path]:
    """Yield a temporary folder next to ``target``; it replaces ``target`` on success."""
    target.parent.mkdir(parents=True, exist_ok=True)
    remove_stale_temporaries(target, "")
    tmp = Path(tempfile.mkdtemp(prefix=f".{target.name}.", dir=target.parent))
    try:
        yield tmp
        os.chmod(tmp, 0o777 & ~_umask())
        if target.exists():
            # move the old folder aside under a temporary's name first: a kill at any point leaves
            # the old folder, or the new one, or none (remade), never a half-deleted one
            aside = Path(tempfile.mkdtemp(prefix=f".{target.name}.", dir=target.parent))
            aside.rmdir()
            os.replace(target, aside)
            os.replace(tmp, target)
            shutil.rmtree(aside, ignore_errors=True)
        else:
            os.replace(tmp, target)
    finally:
        if tmp.exists():
            shutil.rmtree(tmp)


def write_text_atomic(target: Path, text: str) -> None:
    """Write a text file atomically."""
    with atomic_path(target) as tmp:
        tmp.write_text(text, encoding="utf-8")


def write_csv_atomic(target: Path, frame: pd.DataFrame) -> None:
    """Write a DataFrame as CSV (no index) atomically."""
    with atomic_path(target) as tmp:
        frame.to_csv(tmp, index=False)


def write_parquet_atomic(target: Path, frame: pd.DataFrame) -> None:
    """Write a DataFrame as Parquet (no index) atomically."""
    with atomic_path(target) as tmp:
        frame.to_parquet(tmp, index=False)


def lock_path(folder: Path) -> Path:
    """The lock file of ``folder``: a sibling, because :func:`atomic_dir` replaces the folder itself."""
    return folder.parent / f".{folder.name}.lock"


@contextlib.contextmanager
def folder_lock(folder: Path, wait: bool = False) -> Iterator[None]:
    """Hold an exclusive lock on ``folder`` while writing into it.

    Without ``wait``, a second run into the same folder fails at once with a
    one-line error instead of racing the first one's files; with ``wait`` it
    queues (two runs that need the same day: the second finds it made). The lock
    is the kernel's (``flock``), so a killed run never leaves it held.
    """
    path = lock_path(folder)
    path.parent.mkdir(parents=True, exist_ok=True)
    with path.open("a+") as fh:
        try:
            fcntl.flock(fh, fcntl.LOCK_EX if wait else fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            fh.seek(0)
            holder = fh.read().strip() or "another process"
            raise UetaError(
                f"{folder}: another ueta run ({holder}) is writing this folder; wait for it or pick another --out"
            ) from None
        fh.seek(0)
        fh.truncate()
        fh.write(f"pid {os.getpid()}")
        fh.flush()
        try:
            yield
        finally:
            fcntl.flock(fh, fcntl.LOCK_UN)
