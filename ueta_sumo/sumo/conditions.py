"""A day's conditions as SUMO sees them: one additional file, loaded before the routes.

* an incident is a ``variableSpeedSign`` on every lane of its edge: the speed limit
  falls to ``severity`` × its own at ``t_start_s`` and returns to the network's value
  (``speed="-1"``) at ``t_end_s``;
* rain redefines SUMO's default vehicle type (``DEFAULT_VEHTYPE``, the type of every
  background vehicle): a lower desired speed (``speedFactor``, with SUMO's usual 10%
  spread between drivers) and a longer headway (``tau``);
* a surge is a ``flow`` from one edge to another, routed by SUMO at departure.

Background drivers reroute on the travel times they see through SUMO's rerouting device
(``--device.rerouting.*``, in :func:`ueta_sumo.sumo.sumocfg.day_options`), so a jam
behind an incident spreads the way it would.
"""

from __future__ import annotations

from xml.sax.saxutils import quoteattr

from ueta_sumo.roadnet import RoadNetwork
from ueta_sumo.scenario.conditions import DayConditions

CONDITIONS_ADDITIONAL = "conditions.add.xml"


def conditions_additional(conditions: DayConditions, network: RoadNetwork) -> str | None:
    """The additional-file text for a day's conditions; None on a day that needs none."""
    lines: list[str] = []
    if conditions.rain:
        lines.append(f'    <vType id="DEFAULT_VEHTYPE" speedFactor="normc({conditions.speed_factor:g},0.1,0.2,2)" '
                     f'tau="{conditions.headway_s:g}"/>')  # fmt: skip
    index = network.edge_index()
    for k, incident in enumerate(conditions.incidents):
        e = index[incident.edge_id]
        lanes = " ".join(f"{incident.edge_id}_{lane}" for lane in range(int(network.lanes[e])))
        speed = incident.severity * float(network.speed_mps[e])
        lines += [
            f"    <variableSpeedSign id={quoteattr(f'incident{k}')} lanes={quoteattr(lanes)}>",
            f'        <step time="{incident.t_start_s:g}" speed="{speed:.3f}"/>',
            f'        <step time="{incident.t_end_s:g}" speed="-1"/>',
            "    </variableSpeedSign>",
        ]
    for k, surge in enumerate(conditions.surges):
        lines.append(
            f"    <flow id={quoteattr(f'surge{k}')} from={quoteattr(surge.origin_edge)} "
            f'to={quoteattr(surge.destination_edge)} begin="{surge.t_start_s:g}" end="{surge.t_end_s:g}" '
            f'vehsPerHour="{surge.vehicles_per_hour:g}" departLane="best" departSpeed="max"/>'
        )
    if not lines:
        return None
    return "<additional>\n" + "\n".join(lines) + "\n</additional>\n"
