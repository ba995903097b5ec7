"""Digests of a day's files that ignore what legitimately differs between runs (tools' timestamps)."""

from __future__ import annotations

import hashlib
import xml.etree.ElementTree as ET
from pathlib import Path

import pandas as pd


def routes_digest(path: Path) -> str:
    """sha256 over every vehicle's id, departure and route: the comments (with dates) left out."""
    digest = hashlib.sha256()
    for _, el in ET.iterparse(path):
        if el.tag == "vehicle":
            route = el.find("route")
            edges = route.get("edges", "") if route is not None else ""
            digest.update(f"{el.get('id')}|{el.get('depart')}|{edges}\n".encode())
            el.clear()
    return digest.hexdigest()


def day_digest(folder: Path) -> dict[str, str]:
    """The tables, the background routes and (when simulated) the traces of a day folder, as digests."""
    out = {name: hashlib.sha256((folder / name).read_bytes()).hexdigest() for name in ("orders.csv", "riders.csv")}
    out["background.rou.xml"] = routes_digest(folder / "background.rou.xml")
    for name in ("edges", "traversals"):
        path = folder / "traces" / f"{name}.parquet"
        if path.exists():
            out[name] = hashlib.sha256(pd.read_parquet(path).to_csv(index=False).encode()).hexdigest()
    return out
