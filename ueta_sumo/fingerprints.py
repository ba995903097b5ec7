"""Comparing the recorded inputs of a run with this run's: resume only what was made the same way."""

from __future__ import annotations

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
