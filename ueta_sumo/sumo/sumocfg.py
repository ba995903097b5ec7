"""The SUMO configuration of a day: the options of its headless run, also as a ``.sumocfg`` file.

One function says which options a day runs with (:func:`day_options`); the
headless run passes them on the command line, and :func:`write_sumocfg` writes
the same options, with paths relative to the folder, as ``day.sumocfg`` — the
file a user opens with ``sumo-gui -c`` or ``netedit`` to look at the day.
"""

from __future__ import annotations

import os
from pathlib import Path
from xml.sax.saxutils import quoteattr

from ueta_sumo.config import ScaleConfig
from ueta_sumo.fileio import write_text_atomic
from ueta_sumo.scenario.manifest import BACKGROUND

SUMOCFG = "day.sumocfg"

# the section each option belongs to in a .sumocfg (SUMO's own grouping)
_SECTIONS = {
    "net-file": "input",
    "route-files": "input",
    "additional-files": "input",
    "begin": "time",
    "end": "time",
    "time-to-teleport": "processing",
    "device.rerouting.probability": "routing",
    "device.rerouting.period": "routing",
    "seed": "random_number",
}


def day_options(
    network: Path, routes: Path, config: ScaleConfig, sumo_seed: int, conditions: Path | None = None
) -> dict[str, str]:
    """The options that make a day's traffic: network, background routes, the day's conditions (an
    additional file, if the day has any), time window, rerouting and seed. A calm scale adds nothing."""
    options = {"net-file": str(network), "route-files": str(routes)}
    if conditions is not None:
        options["additional-files"] = str(conditions)
    options |= {
        "begin": "0",
        "end": f"{config.horizon_s:g}",
        "time-to-teleport": f"{config.traffic.time_to_teleport_s:g}",
    }
    if config.conditions.rerouting_period_s > 0:  # every background driver reroutes on what it sees
        options["device.rerouting.probability"] = "1"
        options["device.rerouting.period"] = f"{config.conditions.rerouting_period_s:g}"
    options["seed"] = str(sumo_seed)
    return options


def as_arguments(options: dict[str, str]) -> list[str]:
    return [arg for key, value in options.items() for arg in (f"--{key}", value)]


def write_sumocfg(
    folder: Path, network: Path, config: ScaleConfig, sumo_seed: int, conditions: Path | None = None
) -> Path:
    """Write ``folder/day.sumocfg``; its paths are relative to ``folder``, as SUMO reads them."""
    network_rel = os.path.relpath(network.resolve(), folder.resolve())
    extra = None if conditions is None else Path(conditions.name)
    options = day_options(Path(network_rel), Path(BACKGROUND), config, sumo_seed, extra)
    lines = ['<?xml version="1.0" encoding="UTF-8"?>', "<!-- written by `ueta scenario`: sumo-gui -c day.sumocfg -->"]
    lines.append("<configuration>")
    for section in dict.fromkeys(_SECTIONS.values()):
        lines.append(f"    <{section}>")
        lines += [f"        <{k} value={quoteattr(v)}/>" for k, v in options.items() if _SECTIONS[k] == section]
        lines.append(f"    </{section}>")
    lines.append("</configuration>")
    path = folder / SUMOCFG
    write_text_atomic(path, "\n".join(lines) + "\n")
    return path
