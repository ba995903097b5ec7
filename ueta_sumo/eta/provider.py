"""The learned ETA as the dispatcher's planner: tables re-predicted every slot.

At time ``t`` (slot ``k``) the ensemble predicts μ, σ of every edge for the slots
``k … k + H`` from what is known then (the day's traces of finished slots, see
:mod:`ueta_sumo.eta.dataset`); later slots keep the historical average. Each μ is
clipped to ``[0.5, 1.5] ×`` its reference — Algorithm 1, line 17, applied per edge
against the fall-back. The thesis's reference is the historical average; here the
upper bound is 1.5 × the larger of the historical average and what the edge took in
the last finished slot today, so that an incident seen in the traces is believed
(an edge at 10% of its speed limit runs 5–10 × its history) while a prediction
beyond anything observed is still cut. The tables and their shortest paths are built
once per slot and cached.

σ is the ensemble's own (``predict_raw``), without the validation-fitted scale: the
historical-average planner's σ is not recalibrated either, and dispatch-level ETA
metrics must treat every model alike. Its history is the model's training days, the
same days the historical-average planner uses by default (seeds 1000–1009).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ueta_sumo.eta.dataset import DYNAMIC_FEATURES, STATIC_FEATURES, Days, historical, load_days, snapshots
from ueta_sumo.eta.ensemble import Ensemble, read_ensemble_meta
from ueta_sumo.eta.model import line_graph
from ueta_sumo.roadnet import RoadNetwork
from ueta_sumo.traffic.paths import EdgeGraph, SlotPaths
from ueta_sumo.traffic.travel_times import TravelTimes, enforce_fifo

CLIP_LOW, CLIP_HIGH = 0.5, 1.5


class GnnPlanner:
    def __init__(self, ensemble: Ensemble, ha: TravelTimes, day: Days, network: RoadNetwork) -> None:
        self.ensemble = ensemble
        self.ha = ha
        self.day = day
        self.network = network
        self.graph = EdgeGraph.from_network(network)
        self.horizons = tuple(range(max(ensemble.config.horizons) + 1))
        self._cache: dict[int, SlotPaths] = {}

    @classmethod
    def from_folder(cls, model_dir: Path, day_folder: Path, network: RoadNetwork) -> GnnPlanner:
        """The planner of a model trained by ``ueta train-eta``, for the day in ``day_folder``.

        The model's historical average comes from its own training days, found next to the
        evaluated day (the same folder of days).
        """
        meta = read_ensemble_meta(model_dir)
        train = [day_folder.parent / f"day_{s:03d}" for s in meta["split"]["train"]]
        ensemble = Ensemble.load(model_dir, line_graph(network), len(STATIC_FEATURES) + len(DYNAMIC_FEATURES))
        return cls(ensemble, historical(load_days(train, network), network), load_days([day_folder], network), network)

    def paths_at(self, t_s: float) -> SlotPaths:
        k = int(min(max(t_s // self.ha.slot_s, 0), self.ha.n_slots - 1))
        if k not in self._cache:
            self._cache[k] = SlotPaths.build(self.graph, self.tables_at(k))
        return self._cache[k]

    def tables_at(self, k: int) -> TravelTimes:
        """τ tables believed at the start of slot ``k``."""
        ha = self.ha
        mean, std = ha.mean_s.copy(), ha.std_s.copy()
        snaps = snapshots(self.day, ha, self.network, self.horizons, slots=[k])
        mu, sigma = self.ensemble.predict_raw(snaps)
        seen = self.day.observed[0, :, k - 1] if k >= 1 else np.full(ha.free_flow_s.shape, np.nan)
        for row, (_, _, h) in enumerate(snaps.keys):
            target = k + h
            reference = np.fmax(ha.mean_s[:, target], seen)  # fmax: an unobserved edge keeps its history
            mean[:, target] = np.clip(mu[row], CLIP_LOW * ha.mean_s[:, target], CLIP_HIGH * reference)
            std[:, target] = sigma[row]
        return TravelTimes(enforce_fifo(mean, ha.slot_s), std, ha.count, ha.slot_s, ha.free_flow_s)
