"""An MDRP instance folder: four tab-separated files, times in integer minutes, positions in metres.

Every location (restaurant, drop-off, courier start) is a row of one point table, so that travel
between any two is one vectorised formula: ceil(Euclidean distance / metres per minute), the
instance's own definition (the triangle inequality need not hold).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import numpy.typing as npt
import pandas as pd

from ueta_sumo.errors import ScenarioError

IntArray = npt.NDArray[np.int64]

ORDERS = "orders.txt"
RESTAURANTS = "restaurants.txt"
COURIERS = "couriers.txt"
PARAMETERS = "instance_parameters.txt"
FILES = (ORDERS, RESTAURANTS, COURIERS, PARAMETERS)

_COLUMNS = {
    ORDERS: ("order", "x", "y", "placement_time", "restaurant", "ready_time"),
    RESTAURANTS: ("restaurant", "x", "y"),
    COURIERS: ("courier", "x", "y", "on_time", "off_time"),
    PARAMETERS: (
        "meters_per_minute",
        "pickup service minutes",
        "dropoff service minutes",
        "target click-to-door",
        "maximum click-to-door",
        "pay per order",
        "guaranteed pay per hour",
    ),
}


@dataclass(frozen=True)
class Parameters:
    meters_per_minute: float
    pickup_service_min: int
    dropoff_service_min: int
    target_click_to_door_min: int
    max_click_to_door_min: int
    pay_per_order: float
    pay_per_hour: float


@dataclass(frozen=True)
class Instance:
    """One instance. Point indices: restaurants first, then orders' drop-offs, then couriers' starts."""

    name: str
    folder: Path
    params: Parameters
    order_ids: tuple[str, ...]
    restaurant_ids: tuple[str, ...]
    courier_ids: tuple[str, ...]
    order_restaurant: IntArray  # restaurant index of each order
    placed: IntArray  # minutes
    ready: IntArray
    on_time: IntArray
    off_time: IntArray
    xy: npt.NDArray[np.float64]  # (points, 2) metres

    @property
    def n_orders(self) -> int:
        return len(self.order_ids)

    @property
    def n_couriers(self) -> int:
        return len(self.courier_ids)

    def restaurant_point(self, r: int | IntArray) -> int | IntArray:
        return r

    def order_point(self, o: int | IntArray) -> int | IntArray:
        return len(self.restaurant_ids) + o

    def courier_point(self, c: int | IntArray) -> int | IntArray:
        return len(self.restaurant_ids) + len(self.order_ids) + c

    def point_id(self, p: int) -> str:
        """The id the evaluator uses for point ``p`` (a courier's start is the courier's own id)."""
        n_r, n_o = len(self.restaurant_ids), len(self.order_ids)
        if p < n_r:
            return self.restaurant_ids[p]
        if p < n_r + n_o:
            return self.order_ids[p - n_r]
        return self.courier_ids[p - n_r - n_o]

    def minutes(self, a: int | IntArray, b: int | IntArray) -> IntArray:
        """Travel minutes from point(s) ``a`` to ``b`` (broadcast): ceil(distance / metres per minute)."""
        pa, pb = self.xy[a], self.xy[b]
        dist = np.sqrt((pb[..., 0] - pa[..., 0]) ** 2 + (pb[..., 1] - pa[..., 1]) ** 2)
        return np.asarray(np.ceil(dist / self.params.meters_per_minute), dtype=np.int64)


def _read_table(folder: Path, name: str) -> pd.DataFrame:
    path = folder / name
    if not path.is_file():
        raise ScenarioError(f"{path}: missing (an MDRP instance folder holds {', '.join(FILES)})")
    try:
        frame = pd.read_csv(path, sep="\t", dtype=str, keep_default_na=False)
    except (pd.errors.ParserError, UnicodeDecodeError, pd.errors.EmptyDataError) as exc:
        raise ScenarioError(f"{path}: not a tab-separated table ({exc})") from exc
    frame.columns = [str(c).strip() for c in frame.columns]
    missing = [c for c in _COLUMNS[name] if c not in frame.columns]
    if missing:
        raise ScenarioError(f"{path}: field '{missing[0]}': expected a column {_COLUMNS[name]}")
    if frame.empty:
        raise ScenarioError(f"{path}: expected at least one row")
    return frame


def _numbers(path: Path, frame: pd.DataFrame, column: str, key: str, integer: bool) -> npt.NDArray[np.float64]:
    values = pd.to_numeric(frame[column].str.strip(), errors="coerce").to_numpy(dtype=np.float64)
    bad = ~np.isfinite(values) | ((values != np.round(values)) if integer else False)
    if bad.any():
        i = int(np.flatnonzero(bad)[0])
        kind = "an integer" if integer else "a number"
        raise ScenarioError(f"{path}: field '{column}' of {key} {frame.iloc[i, 0]!r}: expected {kind}, got "
                            f"{frame[column].iloc[i]!r}")  # fmt: skip
    return values


def _ids(path: Path, frame: pd.DataFrame, column: str) -> tuple[str, ...]:
    ids = tuple(s.strip() for s in frame[column])
    seen: set[str] = set()
    for i in ids:
        if not i or i == "0" or i in seen:
            what = "repeated" if i in seen else "empty or '0' (the evaluator's name for a courier's start)"
            raise ScenarioError(f"{path}: field '{column}': id {i!r} is {what}")
        seen.add(i)
    return ids


def load_instance(folder: Path) -> Instance:
    """Read an instance folder, checking what the problem needs; every error names the file and field.

    Raises:
        ScenarioError: a missing file or column, a non-integer time, an unknown restaurant, a ready
            time before the placement, a shift that ends before it starts, an id used twice.
    """
    folder = Path(folder)
    if not folder.is_dir():
        raise ScenarioError(f"{folder}: not a folder (expected an MDRP instance folder with {ORDERS})")
    params_path = folder / PARAMETERS
    p = _read_table(folder, PARAMETERS)
    values = {c: _numbers(params_path, p, c, "row", integer=False)[0] for c in _COLUMNS[PARAMETERS]}
    if values["meters_per_minute"] <= 0:
        raise ScenarioError(
            f"{params_path}: field 'meters_per_minute': expected > 0, got {values['meters_per_minute']}"
        )
    for c in ("pickup service minutes", "dropoff service minutes"):
        if values[c] < 0 or values[c] != round(values[c]):
            raise ScenarioError(f"{params_path}: field '{c}': expected an integer >= 0, got {values[c]}")
    params = Parameters(
        meters_per_minute=float(values["meters_per_minute"]),
        pickup_service_min=int(values["pickup service minutes"]),
        dropoff_service_min=int(values["dropoff service minutes"]),
        target_click_to_door_min=int(values["target click-to-door"]),
        max_click_to_door_min=int(values["maximum click-to-door"]),
        pay_per_order=float(values["pay per order"]),
        pay_per_hour=float(values["guaranteed pay per hour"]),
    )

    r_path, o_path, c_path = folder / RESTAURANTS, folder / ORDERS, folder / COURIERS
    rest, orders, couriers = (_read_table(folder, n) for n in (RESTAURANTS, ORDERS, COURIERS))
    restaurant_ids = _ids(r_path, rest, "restaurant")
    order_ids = _ids(o_path, orders, "order")
    courier_ids = _ids(c_path, couriers, "courier")
    clash = (set(restaurant_ids) & set(order_ids)) | (set(courier_ids) & (set(restaurant_ids) | set(order_ids)))
    if clash:
        raise ScenarioError(f"{folder}: id {sorted(clash)[0]!r} names two locations (the evaluator keys them by id)")

    index = {r: i for i, r in enumerate(restaurant_ids)}
    unknown = [r.strip() for r in orders["restaurant"] if r.strip() not in index]
    if unknown:
        raise ScenarioError(f"{o_path}: field 'restaurant': {unknown[0]!r} is not in {RESTAURANTS}")
    order_restaurant = np.array([index[r.strip()] for r in orders["restaurant"]], dtype=np.int64)
    placed = _numbers(o_path, orders, "placement_time", "order", integer=True).astype(np.int64)
    ready = _numbers(o_path, orders, "ready_time", "order", integer=True).astype(np.int64)
    early = np.flatnonzero(ready < placed)
    if early.size:
        i = int(early[0])
        raise ScenarioError(f"{o_path}: field 'ready_time' of order {order_ids[i]!r}: expected >= placement_time "
                            f"{placed[i]}, got {ready[i]}")  # fmt: skip
    on = _numbers(c_path, couriers, "on_time", "courier", integer=True).astype(np.int64)
    off = _numbers(c_path, couriers, "off_time", "courier", integer=True).astype(np.int64)
    short = np.flatnonzero(off <= on)
    if short.size:
        i = int(short[0])
        raise ScenarioError(f"{c_path}: field 'off_time' of courier {courier_ids[i]!r}: expected > on_time "
                            f"{on[i]}, got {off[i]}")  # fmt: skip
    xy = np.concatenate([
        np.stack([_numbers(path, f, "x", key, integer=False), _numbers(path, f, "y", key, integer=False)], axis=1)
        for path, f, key in ((r_path, rest, "restaurant"), (o_path, orders, "order"), (c_path, couriers, "courier"))
    ])  # fmt: skip
    return Instance(
        name=folder.name,
        folder=folder,
        params=params,
        order_ids=order_ids,
        restaurant_ids=restaurant_ids,
        courier_ids=courier_ids,
        order_restaurant=order_restaurant,
        placed=placed,
        ready=ready,
        on_time=on,
        off_time=off,
        xy=xy,
    )


def instance_folders(paths: list[Path]) -> list[Path]:
    """The instance folders named: a folder with ``orders.txt`` itself, or every such folder just below it
    (so a clone's ``public_instances`` can be given whole), sorted by name."""
    found: list[Path] = []
    for path in paths:
        if (path / ORDERS).is_file():
            found.append(path)
            continue
        below = sorted(d for d in path.iterdir() if (d / ORDERS).is_file()) if path.is_dir() else []
        if not below:
            raise ScenarioError(f"{path}: not an MDRP instance folder, nor a folder of them (expected {ORDERS})")
        found.extend(below)
    return found
