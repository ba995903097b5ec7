"""Comparing the recorded inputs of a run with this run's: resume only what was made the same way."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from ueta_sumo.errors import UetaError

_ABSENT = object()


def first_difference(old: object, new: object, path: str = "") -> tuple[str, object, object] | None:
    """The first (dotted) field where two fingerprints differ, with both values; None if they agree.

    A field the old fingerprint lacks counts as equal when the new value is None: a setting
    added to the code later and left off cannot have changed the old results.
    """
    if isinstance(old, dict) and isinstance(new, dict):
        for key in [*old, *(k for k in new if k not in old)]:
            found = first_difference(old.get(key, _ABSENT), new.get(key, _ABSENT), f"{path}.{key}" if path else key)
            if found is not None:
                return found
        return None
    if old is _ABSENT and new is None:
        return None
    if old != new:
        return path, "nothing" if old is _ABSENT else old, "nothing" if new is _ABSENT else new
    return None


def refuse_if_made_otherwise(
    recorded: Path, current: dict[str, object], what: str, folder: Path, may_differ: tuple[str, ...] = (),
    defaults: dict[str, object] | None = None,
) -> Any:  # fmt: skip
    """Raise a one-line UetaError when the inputs ``recorded`` (a JSON file) differ from ``current``;
    return what ``recorded`` holds.

    ``what`` names the results at stake ("the episodes", "the checkpoints") in the message. Top-level
    fields in ``may_differ`` are not compared (a training budget that a resumed run may extend). A
    top-level field the recorded file lacks counts as equal when its current value is its value in
    ``defaults``: a setting added to the code later, left at the default, cannot have changed the results.
    """
    try:
        old = json.loads(recorded.read_text())
    except (OSError, json.JSONDecodeError) as exc:
        raise UetaError(f"{recorded}: unreadable ({exc}); delete {folder} to start over") from None
    compared = {k: v for k, v in old.items() if k not in may_differ} if isinstance(old, dict) else old
    added_later = {
        k for k, v in (defaults or {}).items() if isinstance(old, dict) and k not in old and current.get(k) == v
    }
    found = first_difference(compared, {k: v for k, v in current.items() if k not in (*may_differ, *added_later)})
    if found is not None:
        field, was, now = found
        raise UetaError(
            f"{recorded}: field '{field}': {what} there were made with {was!r}, this run has {now!r}; "
            f"use another --out or delete {folder} to start over"
        )
    return old
