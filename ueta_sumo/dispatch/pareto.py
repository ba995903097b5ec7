"""The Pareto filter over candidates' objective vectors, shared by the Pareto policy and the observation."""

from __future__ import annotations

import numpy as np
import numpy.typing as npt


def non_dominated(objectives: npt.NDArray[np.float64]) -> npt.NDArray[np.bool_]:
    """Pareto filter (all objectives minimised): true where no other row is <= everywhere and < somewhere."""
    a = objectives[:, None, :]
    b = objectives[None, :, :]
    dominates = np.all(b <= a, axis=2) & np.any(b < a, axis=2)  # [i, j]: j dominates i
    return np.asarray(~dominates.any(axis=1))


def best_on_front(front: npt.NDArray[np.bool_], score: npt.NDArray[np.float64]) -> int:
    """The highest-scoring row among the non-dominated ones (the first on ties)."""
    return int(np.argmax(np.where(front, score, -np.inf)))
