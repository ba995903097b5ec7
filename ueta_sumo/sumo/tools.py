"""Locating SUMO (the ``eclipse-sumo`` wheel) and running its programs and scripts."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

from ueta_sumo.errors import SimulationError


def sumo_home() -> Path:
    """SUMO's installation folder, from the ``eclipse-sumo`` package or ``$SUMO_HOME``."""
    try:
        import sumo  # the eclipse-sumo wheel

        return Path(sumo.SUMO_HOME)
    except ImportError:
        env = os.environ.get("SUMO_HOME")
        if env and Path(env).is_dir():
            return Path(env)
    raise SimulationError(
        "SUMO not found: install the 'eclipse-sumo' package (pip install eclipse-sumo) or set SUMO_HOME"
    )


def binary(name: str) -> Path:
    """Path of a SUMO program such as ``netgenerate`` or ``duarouter``."""
    path = sumo_home() / "bin" / name
    if not path.exists():
        raise SimulationError(f"SUMO program '{name}' not found at {path}")
    return path


def tool_script(relative: str) -> Path:
    """Path of a script under SUMO's ``tools/`` folder, e.g. ``randomTrips.py``."""
    path = sumo_home() / "tools" / relative
    if not path.exists():
        raise SimulationError(f"SUMO tool '{relative}' not found at {path}")
    return path


def sumo_env() -> dict[str, str]:
    """Environment for SUMO subprocesses: ``SUMO_HOME`` set so tools find their programs."""
    env = dict(os.environ)
    env["SUMO_HOME"] = str(sumo_home())
    return env


def run_checked(args: list[str], what: str, cwd: Path | None = None) -> str:
    """Run a SUMO program or tool; raise SimulationError with the tail of its output on failure."""
    proc = subprocess.run(args, cwd=cwd, env=sumo_env(), capture_output=True, text=True, check=False)
    if proc.returncode != 0:
        tail = (proc.stderr or proc.stdout).strip().splitlines()[-3:]
        raise SimulationError(f"{what} failed (exit {proc.returncode}): {' | '.join(tail) or 'no output'}")
    return proc.stdout


def python_tool(script: Path, args: list[str], what: str, cwd: Path | None = None) -> str:
    """Run one of SUMO's Python tools with this interpreter."""
    return run_checked([sys.executable, str(script), *args], what, cwd=cwd)
