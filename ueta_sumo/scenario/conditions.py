"""A day's conditions: incidents, rain, a demand level and surges, drawn per seed and recorded.

The scale's ``[conditions]`` (:class:`~ueta_sumo.config.ConditionsConfig`) says how
likely each is; :func:`draw_conditions` draws one day's from its own random stream,
so a calm scale draws nothing that touches the orders, riders or traffic — its days
are, bit for bit, those made before conditions existed. What was drawn is written to
the day folder: the incidents to ``incidents.csv`` (``edge_id, t_start_s, t_end_s,
kind, severity``) and the rest to the ``[conditions]`` table of ``scenario.toml``.
SUMO applies them in the run itself (``ueta_sumo.sumo.conditions``).

* **Incidents**: a Poisson number (``incidents_per_hour`` × horizon) on distinct edges;
  each lowers the edge's speed limit to ``severity`` (a share, 0.1–0.3) of its own for
  15–60 min (kind ``slowdown``). With one lane per direction a closed lane is a closed
  road, so no other kind is drawn.
* **Rain**: with ``rain_probability``; drivers want a lower speed and keep a longer
  headway, and more orders come in.
* **Demand**: a lognormal day factor with mean 1 on background traffic and orders.
* **Surges**: a Poisson number of extra flows between one origin and one distant
  destination edge for 30–60 min.
"""

from __future__ import annotations

import math
import tomllib
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from ueta_sumo.config import ScaleConfig
from ueta_sumo.errors import ScenarioError
from ueta_sumo.roadnet import RoadNetwork
from ueta_sumo.scenario.tables import Column, check_rows, read_table

INCIDENTS = "incidents.csv"
INCIDENT_TABLE = (Column("edge_id", "str"), Column("t_start_s", "float"), Column("t_end_s", "float"),
                  Column("kind", "str"), Column("severity", "float"))  # fmt: skip
INCIDENT_COLUMNS = [c.name for c in INCIDENT_TABLE]
INCIDENT_KINDS = ("slowdown",)


@dataclass(frozen=True)
class Incident:
    """An edge whose speed limit is ``severity`` × its own in ``[t_start_s, t_end_s)``."""

    edge_id: str
    t_start_s: float
    t_end_s: float
    kind: str = "slowdown"
    severity: float = 0.2


@dataclass(frozen=True)
class Surge:
    """Extra vehicles from one edge to another, ``vehicles_per_hour`` in ``[t_start_s, t_end_s)``."""

    origin_edge: str
    destination_edge: str
    t_start_s: float
    t_end_s: float
    vehicles_per_hour: float


@dataclass(frozen=True)
class DayConditions:
    """What one day was drawn to be like. The defaults are a calm day."""

    demand_factor: float = 1.0  # on background traffic and orders
    rain: bool = False
    speed_factor: float = 1.0  # drivers' desired speed (1 when dry)
    headway_s: float = 1.0  # drivers' time headway (SUMO's default when dry)
    order_factor: float = 1.0  # on orders, from rain
    incidents: tuple[Incident, ...] = ()
    surges: tuple[Surge, ...] = field(default_factory=tuple)

    @property
    def calm(self) -> bool:
        return self == DayConditions()

    @property
    def orders_factor(self) -> float:
        """The day's factor on the order rate: demand level times rain."""
        return self.demand_factor * self.order_factor

    @property
    def label(self) -> str:
        """A short name for reports: ``calm``, or what the day had (``rain+incidents``)."""
        parts = [name for name, on in (("rain", self.rain), ("incidents", bool(self.incidents)),
                                       ("surge", bool(self.surges))) if on]  # fmt: skip
        return "+".join(parts) or ("calm" if self.calm else "dry")


def _uniform(rng: np.random.Generator, bounds: tuple[float, float]) -> float:
    return float(rng.uniform(bounds[0], bounds[1]))


def draw_conditions(config: ScaleConfig, network: RoadNetwork, rng: np.random.Generator) -> DayConditions:
    """One day's conditions. Demand, rain, incidents and surges each draw from a stream of their own
    (children of ``rng``), so that changing one setting, say the incident rate, does not reshuffle the
    others."""
    c, horizon = config.conditions, config.horizon_s
    demand_rng, rain_rng, incident_rng, surge_rng = rng.spawn(4)
    z = float(demand_rng.standard_normal())
    demand = math.exp(c.demand_sigma * z - 0.5 * c.demand_sigma**2) if c.demand_sigma > 0 else 1.0
    rain = bool(rain_rng.random() < c.rain_probability)
    speed, orders = _uniform(rain_rng, c.rain_speed_factor), _uniform(rain_rng, c.rain_order_factor)
    n_incidents = min(int(incident_rng.poisson(c.incidents_per_hour * horizon / 3600.0)), network.n_edges)
    edges = incident_rng.choice(network.n_edges, size=n_incidents, replace=False)
    incidents = []
    for e in edges:
        duration = _uniform(incident_rng, c.incident_duration_s)
        start = float(np.floor(incident_rng.uniform(0.0, max(1.0, horizon - 0.5 * duration))))
        end = float(min(horizon, np.ceil(start + duration)))
        severity = round(_uniform(incident_rng, c.incident_speed_fraction), 3)
        incidents.append(Incident(network.edge_ids[int(e)], start, end, "slowdown", severity))
    surges = [_draw_surge(config, network, surge_rng) for _ in range(int(surge_rng.poisson(c.surges_per_day)))]
    return DayConditions(
        demand_factor=round(demand, 4),
        rain=rain,
        speed_factor=round(speed, 3) if rain else 1.0,
        headway_s=c.rain_headway_s if rain else 1.0,
        order_factor=round(orders, 3) if rain else 1.0,
        incidents=tuple(sorted(incidents, key=lambda i: (i.t_start_s, i.edge_id))),
        surges=tuple(sorted(surges, key=lambda s: s.t_start_s)),
    )


def _draw_surge(config: ScaleConfig, network: RoadNetwork, rng: np.random.Generator) -> Surge:
    """A surge between two edges at least 40% of the network's diagonal apart."""
    c = config.conditions
    mid = 0.5 * (network.node_xy[network.from_node] + network.node_xy[network.to_node])
    diagonal = float(np.linalg.norm(network.node_xy.max(axis=0) - network.node_xy.min(axis=0)))
    origin = int(rng.integers(network.n_edges))
    far = np.flatnonzero(np.linalg.norm(mid - mid[origin], axis=1) >= 0.4 * diagonal)
    far = far if far.size else np.flatnonzero(np.arange(network.n_edges) != origin)
    destination = int(far[rng.integers(far.size)])
    duration = _uniform(rng, c.surge_duration_s)
    start = float(np.floor(rng.uniform(0.0, max(1.0, config.horizon_s - duration))))
    return Surge(network.edge_ids[origin], network.edge_ids[destination], start,
                 float(min(config.horizon_s, np.ceil(start + duration))), c.surge_vehicles_per_hour)  # fmt: skip


def conditions_table(conditions: DayConditions) -> dict[str, Any]:
    """The ``[conditions]`` table of ``scenario.toml`` (the incidents themselves are in ``incidents.csv``)."""
    doc = {k: v for k, v in asdict(conditions).items() if k not in ("incidents", "surges")}
    doc["label"] = conditions.label
    doc["incidents"] = len(conditions.incidents)
    doc["surges"] = [asdict(s) for s in conditions.surges]
    return doc


def incidents_frame(conditions: DayConditions) -> pd.DataFrame:
    rows = [asdict(i) for i in conditions.incidents]
    return pd.DataFrame(rows, columns=INCIDENT_COLUMNS).astype({"t_start_s": float, "t_end_s": float,
                                                                 "severity": float})  # fmt: skip


def read_incidents(path: Path, network: RoadNetwork, horizon_s: float) -> tuple[Incident, ...]:
    """``incidents.csv``, validated: known edges, a window that starts inside the horizon, a known kind,
    a severity in (0, 1], and no two incidents on one edge at once (one speed sign would cut the other)."""
    if not path.is_file():
        return ()  # a day made before conditions existed: calm
    table = read_table(path, INCIDENT_TABLE)
    network.check_edges(tuple(table.edge_id), str(path), "edge_id")
    in_horizon = (table.t_start_s >= 0) & (table.t_start_s < horizon_s)
    check_rows(in_horizon, path, "t_start_s", f"a time in [0, {horizon_s:g}) s", table)
    check_rows(table.t_end_s > table.t_start_s, path, "t_end_s", "a time after t_start_s", table)
    check_rows(table.kind.isin(INCIDENT_KINDS), path, "kind", f"one of {', '.join(INCIDENT_KINDS)}", table)
    share = (table.severity > 0) & (table.severity <= 1)
    check_rows(share, path, "severity", "a share of the speed limit in (0, 1]", table)
    ordered = table.sort_values(["edge_id", "t_start_s"])
    overlap = (ordered.edge_id == ordered.edge_id.shift()) & (ordered.t_start_s < ordered.t_end_s.shift())
    if overlap.any():
        edge = ordered.edge_id[overlap].iloc[0]
        raise ScenarioError(f"{path}: field 'edge_id': expected one incident at a time per edge, {edge!r} has two "
                            "that overlap")  # fmt: skip
    rows = zip(table.edge_id, table.t_start_s, table.t_end_s, table.kind, table.severity, strict=True)
    return tuple(Incident(str(e), float(t0), float(t1), str(k), float(v)) for e, t0, t1, k, v in rows)


def _positive_number(value: object, path: Path, name: str, zero: bool = False) -> float:
    ok = isinstance(value, int | float) and not isinstance(value, bool) and math.isfinite(value)
    if not ok or value < 0 or (value == 0 and not zero):  # type: ignore[operator]
        expected = "a number >= 0" if zero else "a number > 0"
        raise ScenarioError(f"{path}: field {name!r}: expected {expected}, got {value!r}")
    return float(value)  # type: ignore[arg-type]


def read_conditions(folder: Path, network: RoadNetwork, horizon_s: float) -> DayConditions:
    """What a day folder was drawn to be like (a folder from before conditions existed: calm)."""
    path = folder / "scenario.toml"
    try:
        raw = tomllib.loads(path.read_text(encoding="utf-8")).get("conditions")
    except (OSError, tomllib.TOMLDecodeError) as exc:
        raise ScenarioError(f"{path}: not a readable scenario manifest: {exc}") from None
    incidents = read_incidents(folder / INCIDENTS, network, horizon_s)
    if raw is None:
        return DayConditions(incidents=incidents)
    if not isinstance(raw, dict):
        raise ScenarioError(f"{path}: field 'conditions': expected a [conditions] table")
    values: dict[str, Any] = {}
    for name in ("demand_factor", "speed_factor", "headway_s", "order_factor"):
        if name in raw:
            values[name] = _positive_number(raw[name], path, f"conditions.{name}")
    if "rain" in raw:
        if not isinstance(raw["rain"], bool):
            raise ScenarioError(f"{path}: field 'conditions.rain': expected true or false, got {raw['rain']!r}")
        values["rain"] = raw["rain"]
    surges = []
    listed = raw.get("surges", [])
    for k, s in enumerate(listed if isinstance(listed, list) else [listed]):
        where = f"conditions.surges[{k}]"
        if not isinstance(s, dict) or set(s) != set(Surge.__dataclass_fields__):
            raise ScenarioError(f"{path}: field {where!r}: expected a table with {sorted(Surge.__dataclass_fields__)}")
        if not all(isinstance(s[e], str) for e in ("origin_edge", "destination_edge")):
            raise ScenarioError(f"{path}: field '{where}.origin_edge'/'destination_edge': expected edge ids")
        times = {n: _positive_number(s[n], path, f"{where}.{n}", zero=True)
                 for n in ("t_start_s", "t_end_s", "vehicles_per_hour")}  # fmt: skip
        surges.append(Surge(s["origin_edge"], s["destination_edge"], **times))
    conditions = DayConditions(**values, incidents=incidents, surges=tuple(surges))
    if raw.get("incidents", len(incidents)) != len(incidents):
        raise ScenarioError(f"{path}: field 'conditions.incidents': expected the {len(incidents)} rows of "
                            f"{INCIDENTS}, got {raw['incidents']}")  # fmt: skip
    for s in surges:
        network.check_edges([s.origin_edge, s.destination_edge], f"{path} [conditions]", "surges")
    return conditions
