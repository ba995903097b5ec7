"""Small instances in the MDRP format, drawn here (the real ones may not be copied into the repository).

Shaped like the public instances in the large: a city a few kilometres across, restaurants in it,
customers within a few kilometres of theirs, about 17 minutes of preparation, couriers on shifts of
two to four hours, 320 m a minute, 4 + 4 minutes of service, a 40-minute target.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ueta_sumo.fileio import write_text_atomic
from ueta_sumo.mdrp.instance import COURIERS, ORDERS, PARAMETERS, RESTAURANTS


def write_instance(folder: Path, seed: int, orders: int = 60, restaurants: int = 12, couriers: int = 12,
                   hours: float = 3.0, side_m: float = 6000.0) -> Path:  # fmt: skip
    """Draw an instance from ``seed`` into ``folder`` (four tab-separated files) and return the folder."""
    rng = np.random.default_rng(seed)
    period = int(hours * 60)
    r_xy = rng.uniform(0, side_m, size=(restaurants, 2)).round()
    o_rest = rng.integers(0, restaurants, size=orders)
    o_xy = np.clip(r_xy[o_rest] + rng.normal(0, side_m / 6, size=(orders, 2)), 0, side_m).round()
    placed = np.sort(rng.integers(0, period - 30, size=orders))
    ready = placed + np.clip(rng.gamma(4.0, 17.0 / 4.0, size=orders), 1, 55).round().astype(int)
    c_xy = rng.uniform(0, side_m, size=(couriers, 2)).round()
    on = rng.integers(0, max(1, period - 120), size=couriers) // 15 * 15
    off = np.minimum(on + rng.choice([120, 180, 240], size=couriers), period + 60)
    folder.mkdir(parents=True, exist_ok=True)

    def table(header: str, rows: list[str]) -> str:
        return "\n".join([header, *rows]) + "\n"

    write_text_atomic(folder / RESTAURANTS, table("restaurant\tx\ty", [
        f"r{i + 1}\t{x:.0f}\t{y:.0f}" for i, (x, y) in enumerate(r_xy)]))  # fmt: skip
    write_text_atomic(folder / ORDERS, table("order\tx\ty\tplacement_time\trestaurant\tready_time", [
        f"o{i + 1}\t{x:.0f}\t{y:.0f}\t{placed[i]}\tr{o_rest[i] + 1}\t{ready[i]}"
        for i, (x, y) in enumerate(o_xy)]))  # fmt: skip
    write_text_atomic(folder / COURIERS, table("courier\tx\ty\ton_time\toff_time", [
        f"c{i + 1}\t{x:.0f}\t{y:.0f}\t{on[i]}\t{off[i]}" for i, (x, y) in enumerate(c_xy)]))  # fmt: skip
    write_text_atomic(folder / PARAMETERS, table(
        "meters_per_minute\tpickup service minutes\tdropoff service minutes\ttarget click-to-door\t"
        "maximum click-to-door\tpay per order\tguaranteed pay per hour", ["320\t4\t4\t40\t90\t10\t15"]))  # fmt: skip
    return folder
