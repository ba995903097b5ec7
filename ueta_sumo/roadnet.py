"""The road network as plain arrays: what the scenario, traffic and dispatch layers need.

Read once from a SUMO ``.net.xml`` with ``sumolib``; internal (junction) edges are
left out, so every edge is a road between two junctions on which a stop can lie.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import numpy.typing as npt

from ueta_sumo.errors import ScenarioError


@dataclass(frozen=True)
class RoadNetwork:
    """Directed road graph of a SUMO network.

    Attributes:
        path: the ``.net.xml`` it was read from.
        edge_ids: SUMO edge ids, index ``e`` of every array below.
        from_node / to_node: junction index of each edge's tail and head.
        length_m, speed_mps, lanes: per edge.
        tls: whether the edge ends at a traffic light.
        node_ids: SUMO junction ids; node_xy: their coordinates in metres, shape (N, 2).
    """

    path: Path
    edge_ids: tuple[str, ...]
    from_node: npt.NDArray[np.int64]
    to_node: npt.NDArray[np.int64]
    length_m: npt.NDArray[np.float64]
    speed_mps: npt.NDArray[np.float64]
    lanes: npt.NDArray[np.int64]
    tls: npt.NDArray[np.bool_]
    node_ids: tuple[str, ...]
    node_xy: npt.NDArray[np.float64]

    @property
    def n_edges(self) -> int:
        return len(self.edge_ids)

    @property
    def free_flow_s(self) -> npt.NDArray[np.float64]:
        """Free-flow traversal time ``length / speed limit`` per edge, in seconds."""
        return self.length_m / self.speed_mps

    def edge_index(self) -> dict[str, int]:
        """Map from SUMO edge id to array index."""
        return {e: i for i, e in enumerate(self.edge_ids)}

    def check_edges(self, edges: list[str] | tuple[str, ...], source: str, field: str) -> None:
        """Raise ScenarioError naming ``source`` and ``field`` if an edge is not in the network."""
        known = set(self.edge_ids)
        missing = sorted({e for e in edges if e not in known})
        if missing:
            shown = ", ".join(repr(m) for m in missing[:3]) + (" ..." if len(missing) > 3 else "")
            raise ScenarioError(
                f"{source}: field '{field}': expected edge ids of {self.path.name}, got {len(missing)} unknown: {shown}"
            )


def load_network(path: Path) -> RoadNetwork:
    """Read a SUMO network; a missing or malformed file raises ScenarioError naming it."""
    import sumolib  # SUMO's own reader; imported here to keep `import ueta_sumo` light

    if not path.is_file():
        raise ScenarioError(f"{path}: network file not found (make it with `ueta network --scale S`)")
    try:
        ET.parse(path)  # sumolib reports XML errors to stderr and carries on; check first
        net = sumolib.net.readNet(str(path))
    except (ET.ParseError, ValueError, AttributeError, KeyError) as exc:
        raise ScenarioError(f"{path}: not a valid SUMO network (.net.xml): {exc}") from None
    edges = [e for e in net.getEdges() if e.getFunction() != "internal"]
    if not edges:
        raise ScenarioError(f"{path}: network has no edges; expected a SUMO .net.xml with roads")
    nodes = net.getNodes()
    node_index = {n.getID(): i for i, n in enumerate(nodes)}
    return RoadNetwork(
        path=path,
        edge_ids=tuple(e.getID() for e in edges),
        from_node=np.array([node_index[e.getFromNode().getID()] for e in edges], dtype=np.int64),
        to_node=np.array([node_index[e.getToNode().getID()] for e in edges], dtype=np.int64),
        length_m=np.array([e.getLength() for e in edges], dtype=np.float64),
        speed_mps=np.array([e.getSpeed() for e in edges], dtype=np.float64),
        lanes=np.array([e.getLaneNumber() for e in edges], dtype=np.int64),
        tls=np.array([e.getTLS() is not None for e in edges], dtype=np.bool_),
        node_ids=tuple(n.getID() for n in nodes),
        node_xy=np.array([n.getCoord()[:2] for n in nodes], dtype=np.float64),
    )
