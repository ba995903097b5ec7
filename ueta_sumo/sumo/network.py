"""Grid networks made by ``netgenerate``, with the exact command recorded beside them."""

from __future__ import annotations

import itertools
import shlex
from pathlib import Path

from ueta_sumo.config import NETWORK_DIR, NetworkConfig, ScaleConfig
from ueta_sumo.errors import ScenarioError
from ueta_sumo.fileio import atomic_path, folder_lock, write_text_atomic
from ueta_sumo.sumo.tools import binary, run_checked


def netgenerate_args(config: NetworkConfig, out: Path) -> list[str]:
    """The ``netgenerate`` arguments for a grid; ``out`` is the ``.net.xml`` to write."""
    args = [
        "--grid",
        "--grid.x-number", str(config.grid_x),
        "--grid.y-number", str(config.grid_y),
        "--grid.length", f"{config.block_m:g}",
        "--default.lanenumber", str(config.lanes),
        "--default.speed", f"{config.speed_mps:g}",
        "--no-turnarounds", "true",
        "--seed", "0",
        "--output-file", str(out),
    ]  # fmt: skip
    if config.traffic_lights:
        args += ["--default-junction-type", "traffic_light", "--tls.default-type", config.tls_type]
    return args


def command_file(net_path: Path) -> Path:
    """Where the command that made ``net_path`` is recorded."""
    return net_path.with_name(net_path.name.removesuffix(".net.xml") + ".netgenerate.txt")


def build_network(config: NetworkConfig, out: Path, only_if_missing: bool = False) -> Path:
    """Run ``netgenerate`` and write ``out`` (atomically) and its command file.

    The network is locked while it is built, so two runs that need it build it one after
    the other (with ``only_if_missing``, the second finds it made).

    Returns:
        The path of the written network.
    """
    out.parent.mkdir(parents=True, exist_ok=True)
    with folder_lock(out, wait=True):
        if only_if_missing and out.exists():
            return out
        with atomic_path(out) as tmp:
            args = netgenerate_args(config, tmp)
            run_checked([str(binary("netgenerate")), *args], f"netgenerate for {out}")
        recorded = ["netgenerate", *netgenerate_args(config, Path(out.name))]
        write_text_atomic(command_file(out), shlex.join(recorded) + "\n")
    return out


def default_network_path(scale: str) -> Path:
    """``networks/<scale>.net.xml`` in the repository."""
    return NETWORK_DIR / f"{scale}.net.xml"


def recorded_command(net_path: Path) -> list[str] | None:
    """The netgenerate command recorded beside a network (None: none recorded)."""
    try:
        return shlex.split(command_file(net_path).read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return None


def check_network_matches(config: NetworkConfig, net_path: Path, scale: str) -> None:
    """Refuse a network made by another ``[network]`` than ``config`` (its recorded netgenerate command
    differs): a scale file named like a committed scale must not run on, or overwrite, that scale's grid."""
    recorded = recorded_command(net_path)
    wanted = ["netgenerate", *netgenerate_args(config, Path(net_path.name))]
    if recorded is None or recorded == wanted:
        return

    def options(command: list[str]) -> dict[str, str]:
        return {k: v for k, v in itertools.pairwise(command) if k.startswith("--") and k != "--output-file"}

    was, now = options(recorded), options(wanted)
    name = next((k for k in sorted({*was, *now}) if was.get(k) != now.get(k)), "--grid")
    raise ScenarioError(
        f"{net_path}: field 'network': made by netgenerate with {name} {was.get(name)}, scale {scale!r} asks "
        f"{now.get(name)}; give the scale another name, or another --network"
    )


def scale_network(config: ScaleConfig) -> Path:
    """``networks/<name>.net.xml`` of a scale, built if missing, refused if made by another ``[network]``."""
    path = default_network_path(config.name)
    if not path.exists():
        build_network(config.network, path, only_if_missing=True)
    check_network_matches(config.network, path, config.name)
    return path
