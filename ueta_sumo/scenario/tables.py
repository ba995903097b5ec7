"""Reading and validating the plain CSV tables of a scenario (``orders.csv``, ``riders.csv``).

The column contracts are those of DESIGN.md. A reader checks columns, types and
ranges and raises :class:`ScenarioError` naming the file, the column and the
first offending row, so that bad input never travels further than the reader.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from ueta_sumo.errors import ScenarioError
from ueta_sumo.roadnet import RoadNetwork


@dataclass(frozen=True)
class Column:
    """One column of a table contract: its name and kind (``str``, ``int`` or ``float``)."""

    name: str
    kind: str


ORDER_COLUMNS = (
    Column("order_id", "str"),
    Column("t_placed_s", "float"),
    Column("t_ready_s", "float"),
    Column("pickup_edge", "str"),
    Column("dropoff_edge", "str"),
    Column("load", "int"),
    Column("deadline_s", "float"),
)
RIDER_COLUMNS = (
    Column("rider_id", "str"),
    Column("start_edge", "str"),
    Column("capacity", "int"),
    Column("shift_start_s", "float"),
    Column("shift_end_s", "float"),
)


def _fail(path: Path, column: str, expected: str, frame: pd.DataFrame, bad: pd.Series) -> None:
    row = int(np.flatnonzero(bad.to_numpy())[0])
    value = frame[column].iloc[row]
    value = value.item() if isinstance(value, np.generic) else value  # 423.0, not np.float64(423.0)
    raise ScenarioError(
        f"{path}: field '{column}': expected {expected}, got {value!r} "
        f"in data row {row + 1} ({int(bad.sum())} bad rows)"
    )


def read_table(path: Path, columns: tuple[Column, ...]) -> pd.DataFrame:
    """Read a CSV with the given columns (extra columns are kept), typed and without gaps."""
    if not path.is_file():
        raise ScenarioError(f"{path}: file not found")
    try:
        frame = pd.read_csv(path, dtype=str, keep_default_na=False)
    except (pd.errors.ParserError, pd.errors.EmptyDataError, UnicodeDecodeError) as exc:
        raise ScenarioError(f"{path}: not a readable CSV table: {exc}") from None
    with path.open(encoding="utf-8") as fh:  # pandas renames a repeated column (load, load.1): read the header
        header = [name.strip() for name in fh.readline().rstrip("\r\n").split(",")]
    repeated = sorted({name for name in header if header.count(name) > 1})
    if repeated:
        raise ScenarioError(
            f"{path}: field '{repeated[0]}': expected one column of that name, got {header.count(repeated[0])}"
        )
    missing = [c.name for c in columns if c.name not in frame.columns]
    if missing:
        raise ScenarioError(
            f"{path}: field '{missing[0]}': expected a column of that name, got columns {list(frame.columns)}"
        )
    for col in columns:
        text = frame[col.name].str.strip()
        check_rows(text != "", path, col.name, "a value (no empty cells)", frame)
        if col.kind == "str":
            frame[col.name] = text
            continue
        numbers = pd.to_numeric(text, errors="coerce")
        check_rows(np.isfinite(numbers.to_numpy(dtype=float)), path, col.name, f"a finite {col.kind}", frame)
        if col.kind == "int":
            check_rows(numbers == np.round(numbers), path, col.name, "an integer", frame)
            frame[col.name] = numbers.astype(np.int64)
        else:
            frame[col.name] = numbers.astype(np.float64)
    return frame


def check_rows(ok: object, path: Path, column: str, expected: str, frame: pd.DataFrame) -> None:
    """Raise the one-line error naming the file, the column and the first row where ``ok`` is false."""
    good = pd.Series(np.asarray(ok, dtype=bool), index=frame.index)
    if not good.all():
        _fail(path, column, expected, frame, ~good)


def _unique(frame: pd.DataFrame, column: str, path: Path) -> None:
    check_rows(~frame[column].duplicated(), path, column, "unique ids", frame)


def read_orders(path: Path, network: RoadNetwork | None = None) -> pd.DataFrame:
    """Read and validate ``orders.csv``; with a network, edges must exist in it."""
    frame = read_table(path, ORDER_COLUMNS)
    _unique(frame, "order_id", path)
    check_rows(frame.t_placed_s >= 0, path, "t_placed_s", "a time >= 0 s", frame)
    check_rows(frame.t_ready_s >= frame.t_placed_s, path, "t_ready_s", "a time >= t_placed_s", frame)
    check_rows(frame.deadline_s > frame.t_ready_s, path, "deadline_s", "a time after t_ready_s", frame)
    check_rows(frame.load >= 1, path, "load", "an integer >= 1", frame)
    check_rows(frame.pickup_edge != frame.dropoff_edge, path, "dropoff_edge", "an edge other than pickup_edge", frame)
    if network is not None:
        network.check_edges(tuple(frame.pickup_edge), str(path), "pickup_edge")
        network.check_edges(tuple(frame.dropoff_edge), str(path), "dropoff_edge")
    return frame


def read_riders(path: Path, network: RoadNetwork | None = None) -> pd.DataFrame:
    """Read and validate ``riders.csv``; with a network, start edges must exist in it."""
    frame = read_table(path, RIDER_COLUMNS)
    _unique(frame, "rider_id", path)
    check_rows(frame.capacity >= 1, path, "capacity", "an integer >= 1", frame)
    check_rows(frame.shift_start_s >= 0, path, "shift_start_s", "a time >= 0 s", frame)
    check_rows(frame.shift_end_s > frame.shift_start_s, path, "shift_end_s", "a time after shift_start_s", frame)
    if network is not None:
        network.check_edges(tuple(frame.start_edge), str(path), "start_edge")
    return frame


def read_day_tables(
    orders_path: Path, riders_path: Path, network: RoadNetwork, horizon_s: float
) -> tuple[pd.DataFrame, pd.DataFrame]:
    """Read a day's orders and riders and check them against each other and the horizon.

    Errors (data a run cannot use): no orders or no riders, an order placed at or
    after the horizon (it would never be seen), a load above every rider's capacity
    (it could never be served), a shift that starts at or after the horizon.
    Legal although odd, and kept: ready times, deadlines and shift ends after the
    horizon (the day ends, riders finish in overtime; KPIs count shifts up to the
    episode's end).
    """
    orders = read_orders(orders_path, network)
    riders = read_riders(riders_path, network)
    if orders.empty:
        raise ScenarioError(f"{orders_path}: expected at least one order, got an empty table")
    if riders.empty:
        raise ScenarioError(f"{riders_path}: expected at least one rider, got an empty table")
    before_horizon = f"a time before the horizon ({horizon_s:g} s)"
    check_rows(orders.t_placed_s < horizon_s, orders_path, "t_placed_s", before_horizon, orders)
    check_rows(riders.shift_start_s < horizon_s, riders_path, "shift_start_s", before_horizon, riders)
    biggest = int(riders.capacity.max())
    check_rows(
        orders.load <= biggest,
        orders_path,
        "load",
        f"a load no rider exceeds in {riders_path.name} (largest capacity {biggest})",
        orders,
    )
    return orders, riders
