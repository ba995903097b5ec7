"""UETA: the MaskablePPO dispatcher (thesis Algorithm 2), its network and its training.

Needs the ``rl`` extra (torch, sb3-contrib, tensorboard); :func:`require_rl` says so in one line.
"""

from __future__ import annotations

import importlib

from ueta_sumo.errors import UetaError


def require_rl() -> None:
    """Raise a one-line UetaError naming the extra when the RL stack is not installed."""
    missing = []
    for name in ("torch", "sb3_contrib", "tensorboard"):
        try:
            importlib.import_module(name)
        except ImportError:
            missing.append(name)
    if missing:
        raise UetaError(f"UETA needs the 'rl' extra ({', '.join(missing)} missing): pip install -e '.[rl]'")
