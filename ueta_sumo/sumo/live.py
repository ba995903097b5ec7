"""A live day in SUMO: the day's traffic, riders as taxis, orders as persons who ride with them.

The replay world (:mod:`ueta_sumo.sim.realised`) draws a rider's travel times from the
day's traces; here the riders drive in the same SUMO run as the background traffic —
they queue at lights, add to jams and take the routes SUMO's router gives them.

* **Riders** are vehicles with SUMO's taxi device (``line="taxi"``), inserted at their
  start edge at the start of their shift, gone after its end plus the overtime.
* **Orders** are persons with one taxi ``ride`` from the pickup edge to the drop-off
  edge. A person appears (and SUMO books its reservation) when the order becomes known:
  at placement, or at the ready time (``reveal="ready"``).
* **Dispatch** is either the project's (``dispatcher="traci"``: every plan is sent with
  ``vehicle.dispatchTaxi``; a pickup stop holds the rider until the order is ready
  plus the service time; a plan for a rider in the middle of a stop goes out when the
  stop's service is over) or one of SUMO's own algorithms (``greedy``,
  ``greedyClosest``, ``greedyShared``, ``routeExtension``), called every
  ``dispatch_period_s``.

**Prebooking.** SUMO 1.28's built-in algorithms see a request only once its reservation
exists. Its source has a prebooking path (a ride parameter ``earliestPickupTime``),
but with it the built-ins still picked an order up before its ready time (tried on
the small grid), so an order the built-ins see is revealed at its ready time:
they can neither know it earlier nor collect it too early. The project's policies
can be run the same way (``reveal="ready"``) for a like-for-like comparison.

libsumo runs one simulation per process; a second start raises SimulationError.
With ``gui=True`` the same run goes through TraCI and ``sumo-gui`` instead.
"""

from __future__ import annotations

import math
import os
import re
import sys
import tempfile
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any, Literal
from xml.sax.saxutils import quoteattr

from ueta_sumo.errors import ConfigError, SimulationError
from ueta_sumo.scenario.manifest import BACKGROUND, load_scenario
from ueta_sumo.sumo.sumocfg import as_arguments, day_options
from ueta_sumo.sumo.tools import binary

if TYPE_CHECKING:
    import pandas as pd

BUILTIN_DISPATCHERS = ("greedy", "greedyClosest", "greedyShared", "routeExtension")
DISPATCHERS = ("traci", *BUILTIN_DISPATCHERS)
REVEALS = ("placed", "ready")
PICKED_UP = 8  # SUMO's reservation state: the person is on board
PERSON_LEAD_S = 2.0
_PICKUP = re.compile(r"pickup ([^()]+?) \(")
_DROPOFF = re.compile(r"dropOff ([^()]+?) \(")
_SERVING = re.compile(r"(pickup|dropOff) ")  # a stop of the taxi device that serves a person (not idling)


@dataclass(frozen=True)
class LiveRider:
    rider_id: str
    start_edge: str
    capacity: int
    shift_start_s: float
    end_s: float  # when the taxi leaves the simulation (shift end plus overtime)


@dataclass(frozen=True)
class LiveOrder:
    order_id: str
    pickup_edge: str
    dropoff_edge: str
    t_reveal_s: float  # when the person appears and its reservation is booked
    t_ready_s: float
    pickup_pos_m: float  # where on the pickup edge the person waits (its end: where the planner puts a stop)


@dataclass(frozen=True)
class LiveEvent:
    """A person boarded (``pickup``) or left (``delivery``) a rider's vehicle at ``t_s``."""

    t_s: float
    kind: Literal["pickup", "delivery"]
    order_id: str
    rider_id: str


@dataclass
class RiderView:
    """Where a rider is now, as the planner needs it."""

    edge: str  # the (normal) edge it is on or will start from
    in_network: bool
    busy: bool  # SUMO's taxi state is not "empty"


def fleet_routes(riders: Sequence[LiveRider], service_s: float) -> str:
    """The riders as a SUMO route file: one vehicle type per capacity, the taxi device, stop durations."""
    lines = ["<routes>"]
    for cap in sorted({r.capacity for r in riders}):
        lines += [
            f'    <vType id="rider_c{cap}" vClass="taxi" personCapacity="{cap}" color="1,0,1">',
            '        <param key="has.taxi.device" value="true"/>',
            f'        <param key="device.taxi.pickUpDuration" value="{service_s:g}"/>',
            f'        <param key="device.taxi.dropOffDuration" value="{service_s:g}"/>',
            "    </vType>",
        ]
    for r in sorted(riders, key=lambda r: r.shift_start_s):
        lines += [
            f'    <vehicle id={quoteattr(r.rider_id)} type="rider_c{r.capacity}" depart="{r.shift_start_s:.2f}" '
            f'line="taxi" departPos="free">',
            f"        <route edges={quoteattr(r.start_edge)}/>",
            f'        <param key="device.taxi.end" value="{r.end_s:.2f}"/>',
            "    </vehicle>",
        ]
    lines.append("</routes>")
    return "\n".join(lines) + "\n"


def order_persons(orders: Sequence[LiveOrder]) -> str:
    """The orders as persons, sorted by when they appear (SUMO reads route files in time order).

    A person appears ``PERSON_LEAD_S`` before its order is revealed: SUMO books a reservation
    a step after the person departs, and the project's dispatcher may send it the moment
    it is told. SUMO's own dispatchers are thus told 2 s earlier than the project's.
    """
    lines = ["<routes>"]
    for o in sorted(orders, key=lambda o: o.t_reveal_s):
        depart = max(0.0, o.t_reveal_s - PERSON_LEAD_S)
        lines += [
            f'    <person id={quoteattr(o.order_id)} depart="{depart:.2f}" departPos="{o.pickup_pos_m:.2f}" '
            'color="0,1,1">',
            f'        <ride from={quoteattr(o.pickup_edge)} to={quoteattr(o.dropoff_edge)} lines="taxi"/>',
            "    </person>",
        ]
    lines.append("</routes>")
    return "\n".join(lines) + "\n"


def require_display() -> None:
    """sumo-gui needs a display: without one, TraCI retries for a minute before it gives up (Linux)."""
    if sys.platform.startswith("linux") and not (os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")):
        raise SimulationError("--gui: sumo-gui needs a display, and neither DISPLAY nor WAYLAND_DISPLAY is set; "
                              "run under a virtual one (xvfb-run ueta evaluate ...) or leave out --gui")  # fmt: skip


def _api(gui: bool) -> Any:
    if gui:
        import traci  # type: ignore[import-untyped]  # the same API as libsumo, through a socket to sumo-gui

        return traci
    import libsumo

    return libsumo


@dataclass
class LiveRun:
    """One live day. ``start()``, then alternately ``step_to`` and ``dispatch``, then ``close()``."""

    folder: Path  # the scenario folder: network, background routes, conditions, SUMO seed
    riders: Sequence[LiveRider]
    orders: Sequence[LiveOrder]
    end_s: float
    service_s: float = 60.0
    dispatcher: str = "traci"
    dispatch_period_s: float = 30.0
    gui: bool = False
    _api: Any = None
    _tmp: tempfile.TemporaryDirectory[str] | None = None
    _now: float = 0.0
    _ready: dict[str, float] = field(default_factory=dict)
    _reservation: dict[str, str] = field(default_factory=dict)  # order id -> SUMO reservation id
    _on_board: dict[str, str] = field(default_factory=dict)  # order id -> rider id
    _gone: set[str] = field(default_factory=set)  # orders the dispatcher gave up: their persons removed
    _arrived: set[str] = field(default_factory=set)  # persons that reached their destination and left SUMO
    _rider_ids: set[str] = field(default_factory=set)
    # plans sent while the rider was serving a stop, held until that stop ends: dispatchTaxi would restart it
    _held: dict[str, list[tuple[str, bool]]] = field(default_factory=dict)
    dropped: set[str] = field(default_factory=set)  # orders whose reservation SUMO closed unserved (see _send)
    left: dict[str, float] = field(default_factory=dict)  # riders that left SUMO before the end, and when
    # the background vehicles' interior-edge traversals in this run (the riders' own left out), read when it
    # closes; None until then, or if SUMO's vehroute output could not be read
    background: pd.DataFrame | None = None
    _edge_ids: tuple[str, ...] = ()

    def __post_init__(self) -> None:
        if self.dispatcher not in DISPATCHERS:
            raise ConfigError("<live>", "dispatcher", f"one of {', '.join(DISPATCHERS)}", self.dispatcher)
        self._ready = {o.order_id: o.t_ready_s for o in self.orders}
        self._rider_ids = {r.rider_id for r in self.riders}

    @property
    def now(self) -> float:
        return self._now

    def start(self) -> None:
        from ueta_sumo.sumo.run import conditions_file  # run imports this module's neighbours, not this one

        if self.gui:
            require_display()
        api = _api(self.gui)
        if not self.gui and api.simulation.isLoaded():
            raise SimulationError("libsumo allows one simulation per process and one is already running")
        scenario = load_scenario(self.folder)
        from ueta_sumo.roadnet import load_network

        network = load_network(scenario.network_path)
        self._edge_ids = network.edge_ids
        conditions = conditions_file(self.folder, network, scenario.config.horizon_s)
        self._tmp = tempfile.TemporaryDirectory(prefix="ueta-live-")
        work = Path(self._tmp.name)
        (work / "fleet.rou.xml").write_text(fleet_routes(self.riders, self.service_s), encoding="utf-8")
        (work / "orders.rou.xml").write_text(order_persons(self.orders), encoding="utf-8")
        config = scenario.config
        options = day_options(scenario.network_path, self.folder / BACKGROUND, config, scenario.manifest.sumo_seed,
                              conditions)  # fmt: skip
        options["route-files"] = ",".join([options["route-files"], str(work / "fleet.rou.xml"),
                                           str(work / "orders.rou.xml")])  # fmt: skip
        options["end"] = f"{self.end_s:g}"
        args = [
            str(binary("sumo-gui" if self.gui else "sumo")),
            *as_arguments(options),
            "--device.taxi.dispatch-algorithm", self.dispatcher,
            "--device.taxi.dispatch-period", f"{self.dispatch_period_s:g}",
            "--device.taxi.idle-algorithm", "stop",
            # the traversals of the background, as the day's own run writes them: the riders' effect on traffic
            "--vehroute-output", str(work / "vehroutes.xml"),
            "--vehroute-output.exit-times", "true",
            "--vehroute-output.write-unfinished", "true",
            "--no-step-log", "true",
            "--no-warnings", "true",
        ]  # fmt: skip
        if self.gui:
            # --start: the day runs at once (the user can still pause, slow down or step it in the window);
            # --quit-on-end: at the end sumo-gui would otherwise ask in a dialog whether to close, and the
            # episode's close() would wait for that answer
            args += ["--start", "true", "--quit-on-end", "true"]
        try:
            api.start(args)
        except Exception as exc:  # libsumo raises its own exception types for bad input
            self._cleanup()
            raise SimulationError(f"SUMO did not start the live day {self.folder}: {exc}") from None
        self._api = api
        self._now = 0.0

    def step_to(self, t_s: float) -> list[LiveEvent]:
        """Run SUMO second by second up to ``t_s``; the boardings and alightings on the way, in time order."""
        api = self._require()
        events: list[LiveEvent] = []
        try:
            while self._now < t_s - 1e-9:
                api.simulationStep()
                self._now = float(api.simulation.getTime())
                for vid in api.simulation.getArrivedIDList():
                    if vid in self._rider_ids:  # a taxi that left SUMO (its route ended after a teleport)
                        self.left[vid] = self._now
                for pid in api.simulation.getArrivedPersonIDList():
                    rider = self._on_board.pop(pid, None)
                    self._arrived.add(pid)
                    if rider is not None:
                        events.append(LiveEvent(self._dropoff_arrival(rider, pid), "delivery", pid, rider))
                for res in api.person.getTaxiReservations(PICKED_UP):
                    # a reservation whose person was removed (an order given up) lists no usable id
                    for pid in res.persons:
                        known = isinstance(pid, str) and pid in self._ready
                        # a reservation may still list a person that arrived (and left SUMO) this step
                        fresh = pid not in self._on_board and pid not in self._gone and pid not in self._arrived
                        if known and fresh:
                            rider = api.person.getVehicle(pid)
                            self._on_board[pid] = rider
                            events.append(LiveEvent(self._now, "pickup", pid, rider))
                for rider in [r for r in self._held if not self._serving(r)]:
                    self._send(rider, self._held.pop(rider))
        except SimulationError:
            raise
        except Exception as exc:
            raise SimulationError(f"SUMO failed in the live day {self.folder} after t={self._now:g} s: {exc}") from None
        return sorted(events, key=lambda e: e.t_s)

    def _dropoff_arrival(self, rider_id: str, person_id: str) -> float:
        """When the rider reached the stop where ``person_id`` alighted.

        SUMO lets the person arrive at the end of the drop-off stop (its ``dropOffDuration``,
        the service time), but an order is delivered when the rider is at the door, as in
        the replay; the service follows. In the step the person arrives, that stop is still the
        taxi's current one (reached: its arrival is set); the past ones are looked at too.
        """
        api = self._require()
        try:
            for stop in [*api.vehicle.getStops(rider_id, 1), *reversed(api.vehicle.getStops(rider_id, -2))]:
                persons = [p for group in _DROPOFF.findall(stop.actType) for p in group.split()]
                if person_id in persons and stop.arrival >= 0:
                    return min(self._now, float(stop.arrival))
        except Exception:  # a taxi that left SUMO in this very step has no stops to read
            pass
        return self._now

    def riders_now(self) -> dict[str, RiderView]:
        """Each rider's current edge (its start edge before it is inserted) and whether it is busy."""
        api = self._require()
        present = set(api.vehicle.getIDList())
        out = {}
        for r in self.riders:
            if r.rider_id not in present:
                out[r.rider_id] = RiderView(r.start_edge, False, False)
                continue
            road = api.vehicle.getRoadID(r.rider_id)
            if road.startswith(":") or not road:  # on a junction: the edge of its route it is on
                route = api.vehicle.getRoute(r.rider_id)
                road = route[min(api.vehicle.getRouteIndex(r.rider_id), len(route) - 1)]
            state = api.vehicle.getParameter(r.rider_id, "device.taxi.state")
            out[r.rider_id] = RiderView(road, True, state not in ("", "0"))
        return out

    def dispatch(self, rider_id: str, sequence: Sequence[tuple[str, bool]]) -> None:
        """Send a rider its plan: ``(order id, is pickup)`` in order; an on-board order appears once.

        Each pickup stop then holds the rider until the order is ready plus the service
        time, as in the replay (``max(arrival, ready) + service``).
        """
        self._require()
        if rider_id in self.left:
            raise SimulationError(f"dispatch: rider {rider_id!r} left SUMO at t={self.left[rider_id]:g} s")
        if self.dispatcher != "traci":
            raise SimulationError(f"dispatch: the live day is run by SUMO's {self.dispatcher!r} dispatcher")
        if self._serving(rider_id):
            # dispatchTaxi would end the stop in progress and make it again (60 s of service anew, or a
            # pickup's wait for the ready time): the plan goes out when the stop is over
            self._held[rider_id] = list(sequence)
            return
        self._held.pop(rider_id, None)
        self._send(rider_id, sequence)

    def _serving(self, rider_id: str) -> bool:
        """Whether the rider is in the middle of a pickup or drop-off stop: stopped there, with service
        time left (a reached stop's ``duration`` is what remains of it) or held until a ready time.

        Not serving: idling, driving, or still standing at its last stop after the service is over
        (with no next stop the taxi device keeps the vehicle on it, and a plan must go out at once).
        """
        api = self._require()
        if rider_id not in self._rider_ids or rider_id in self.left:
            return False
        try:
            if not api.vehicle.isStopped(rider_id):
                return False
            current = api.vehicle.getStops(rider_id, 1)
        except Exception:  # not in the network (before its shift, or briefly after leaving a parking stop)
            return False
        if not current or _SERVING.match(current[0].actType) is None:
            return False
        return bool(current[0].duration > 0 or current[0].until > self._now)

    def _send(self, rider_id: str, sequence: Sequence[tuple[str, bool]]) -> None:
        api = self._require()
        # a held plan may name persons that have since boarded (their pickup is done) or arrived
        done = self._arrived | self._gone
        sequence = [(o, pickup) for o, pickup in sequence if o not in done and not (pickup and o in self._on_board)]
        # a reservation SUMO has closed cannot be sent again. A person on board has alighted (SUMO reports
        # the arrival a step later). Any other was dropped by SUMO's taxi device: it boarded nobody at
        # the stop (seen when a person boarded early at another stop there and the taxi was full), and
        # closed the reservation when the taxi ran out of stops. Such an order stays with the rider
        # and ends undelivered; the episode counts it (``dropped``).
        active = self._refresh_reservations()
        closed = {o for o, _ in sequence if o in self._reservation and self._reservation[o] not in active}
        self.dropped |= closed - set(self._on_board)
        sequence = [(o, pickup) for o, pickup in sequence if o not in closed]
        if not sequence:
            return
        ids = []
        for order_id, _ in sequence:
            if order_id not in self._reservation:
                raise SimulationError(
                    f"dispatch: order {order_id!r} has no SUMO reservation at t={self._now:g} s "
                    "(its person has not appeared)"
                )
            ids.append(self._reservation[order_id])
        try:
            # no check against vehicle.getIDList(): a taxi sent off from a parking stop is briefly off it
            api.vehicle.dispatchTaxi(rider_id, ids)
            for index, stop in enumerate(api.vehicle.getStops(rider_id)):
                # "pickup <person> ... (<reservation>)", several joined by "," when two share a stop
                persons = [p for group in _PICKUP.findall(stop.actType) for p in group.split()]
                if persons:
                    ready = max(self._ready.get(p, -math.inf) for p in persons)
                    if ready > self._now:
                        api.vehicle.setStopParameter(rider_id, index, "until", f"{ready + self.service_s:.2f}")
        except SimulationError:
            raise
        except Exception as exc:
            raise SimulationError(f"SUMO refused the plan of rider {rider_id!r} at t={self._now:g} s ({exc})") from None

    def give_up(self, order_id: str) -> None:
        """The dispatcher rejected an order: its person leaves SUMO."""
        api = self._require()
        if order_id in self._gone:
            return
        self._gone.add(order_id)
        if order_id in set(api.person.getIDList()):
            api.person.remove(order_id)

    def _refresh_reservations(self) -> set[str]:
        """Learn the reservation of every person SUMO has one for; the ids of those open now."""
        active = set()
        for res in self._require().person.getTaxiReservations(0):
            active.add(res.id)
            for pid in res.persons:
                self._reservation[pid] = res.id
        return active

    def _require(self) -> Any:
        if self._api is None:
            raise SimulationError("the live day has not been started (or is closed)")
        return self._api

    def close(self) -> None:
        if self._api is not None:
            try:
                self._api.close()
                self._read_background()
            finally:
                self._api = None
                self._cleanup()

    def _read_background(self) -> None:
        from ueta_sumo.sumo.traces import read_traversals

        assert self._tmp is not None
        try:
            found = read_traversals(Path(self._tmp.name) / "vehroutes.xml", set(self._edge_ids))
        except SimulationError:
            return  # a run that failed before writing it: no traffic figure, the run's own error is raised
        self.background = found[~found.vehicle_id.isin(self._rider_ids)].reset_index(drop=True)

    def _cleanup(self) -> None:
        if self._tmp is not None:
            self._tmp.cleanup()
            self._tmp = None
