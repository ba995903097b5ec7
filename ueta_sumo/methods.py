"""Methods by name, at the boundary of files and the command line: a heuristic, or UETA.

It stands above ``policies/`` (the heuristics) and ``rl/`` (UETA, a trained model, which
builds on the heuristics), so that neither of them needs the other's names.
"""

from __future__ import annotations

from pathlib import Path

from ueta_sumo.errors import ConfigError
from ueta_sumo.policies.base import Policy
from ueta_sumo.policies.heuristics import HEURISTICS, make_policy

METHODS = (*HEURISTICS, "ueta")


def make_method(name: str, seed: int, rl_model: Path | None = None, rl_fallback: str = "greedy") -> Policy:
    """The policy of method ``name``; ``ueta`` needs a trained model (``rl_model``) and falls back on
    ``rl_fallback`` when it cannot act (Algorithm 2, line 19)."""
    if name != "ueta":
        return make_policy(name, seed)
    if rl_model is None:
        raise ConfigError("--rl-model", "rl_model", "a folder written by `ueta train-rl` for method 'ueta'")
    from ueta_sumo.rl import require_rl

    require_rl()
    from ueta_sumo.rl.policy import UetaPolicy  # torch only when UETA is asked for

    return UetaPolicy.from_folder(rl_model, rl_fallback)
