"""The ETA seam between dispatch and whatever predicts travel times."""

from __future__ import annotations

from typing import Protocol

import numpy as np
import numpy.typing as npt

FloatArray = npt.NDArray[np.float64]
IntArray = npt.NDArray[np.int64]


class LegEta(Protocol):
    """Mean and std (seconds) of the time from location ``u`` to ``v`` departing at ``t_s``.

    Arguments broadcast; ``eta(u, u, t) == (0, 0)``. Implemented by
    :class:`~ueta_sumo.traffic.paths.SlotPaths` (from traces, free flow or a model's
    predicted tables).
    """

    def eta(self, u: IntArray, v: IntArray, t_s: FloatArray) -> tuple[FloatArray, FloatArray]: ...

    def eta_one(self, u: int, v: int, t_s: float) -> tuple[float, float]:
        """The same for one query, as plain floats."""
        ...
