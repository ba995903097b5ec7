"""Training a deep ensemble of EdgeGNNs (Lakshminarayanan et al., 2017) and using it.

Members differ only by seed. The ensemble's predictive distribution is the
Gaussian with ``μ = mean μ_m`` and ``σ² = mean σ_m² (aleatoric) + var μ_m (epistemic)``
(thesis §3.3). A single scale ``c`` on σ is then fitted on the validation days
(the NLL-optimal one, closed form) — post-hoc recalibration.
"""

from __future__ import annotations

import copy
import json
import math
import pickle
from collections.abc import Callable
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import torch

from ueta_sumo.errors import ConfigError, ScenarioError
from ueta_sumo.eta.dataset import Snapshots
from ueta_sumo.eta.model import EdgeGNN, batched_edge_index, cell_beta_nll
from ueta_sumo.fileio import atomic_path, write_text_atomic
from ueta_sumo.scenario.manifest import file_sha256

CHECKPOINT = "ensemble.pt"


@dataclass(frozen=True)
class EnsembleConfig:
    members: int = 5
    hidden: int = 64
    layers: int = 2
    epochs: int = 15
    batch: int = 16
    lr: float = 1e-3  # the peak of a one-cycle schedule
    # β = 1: μ's gradient is the squared error's, so a heavy-tailed cell inflating its own σ cannot pull
    # the shared μ up (with β = 0.5 the committed model ran 7-13% above the truth on its own training days)
    beta_nll: float = 1.0
    patience: int = 15  # = epochs: the one-cycle schedule runs to its end; the best epoch is kept
    clip_norm: float = 1.0  # on the gradient: an incident cell's squared error is 100 × a calm one's
    seed: int = 0
    horizons: tuple[int, ...] = (0, 1, 2, 3, 4, 6)  # slots ahead

    @classmethod
    def quick(cls) -> EnsembleConfig:
        """A small ensemble for a first look (``train-eta --quick``, ``ueta run --demo``)."""
        return cls(members=2, epochs=8, patience=8)

    def __post_init__(self) -> None:
        for name in ("members", "hidden", "layers", "epochs", "batch", "patience"):
            if getattr(self, name) < 1:
                raise ConfigError("<eta>", name, "an integer >= 1", getattr(self, name))
        if not self.clip_norm > 0:
            raise ConfigError("<eta>", "clip_norm", "a number > 0", self.clip_norm)
        if not 0.0 <= self.beta_nll <= 1.0:
            raise ConfigError("<eta>", "beta_nll", "a number in [0, 1]", self.beta_nll)


def _recorded_sha256(folder: Path) -> str:
    """``weights_sha256`` of the folder's ensemble.json ("" when there is none: an older model, or no file)."""
    try:
        meta = json.loads((folder / "ensemble.json").read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return ""
    value = meta.get("weights_sha256", "") if isinstance(meta, dict) else ""
    return value if isinstance(value, str) else ""


def _tensors(s: Snapshots, idx: np.ndarray) -> tuple[torch.Tensor, ...]:
    def t(a: np.ndarray) -> torch.Tensor:
        return torch.as_tensor(a[idx].reshape(-1), dtype=torch.float32)

    x = torch.as_tensor(s.x[idx].reshape(-1, s.x.shape[2]), dtype=torch.float32)
    return x, t(s.ha_mean), t(s.count), t(s.mean), t(s.var)


def _loss(model: EdgeGNN, s: Snapshots, idx: np.ndarray, edge_index: torch.Tensor, beta: float) -> torch.Tensor:
    x, ha, count, mean, var = _tensors(s, idx)
    ei = batched_edge_index(edge_index, len(idx), s.x.shape[1])
    mu, sigma = model(x, ei, ha)
    return cell_beta_nll(mu, sigma, count, mean, var, beta)


@dataclass
class TrainHistory:
    train_loss: list[float] = field(default_factory=list)
    val_nll: list[float] = field(default_factory=list)


def train_member(
    train: Snapshots, val: Snapshots, edge_index: torch.Tensor, config: EnsembleConfig, seed: int,
    progress: Callable[[int, float, float], None] | None = None,
) -> tuple[EdgeGNN, TrainHistory]:  # fmt: skip
    """One member, trained with Adam on β-NLL under a one-cycle learning rate, the gradient's norm clipped;
    the epoch with the best validation NLL is kept."""
    torch.manual_seed(seed)
    rng = np.random.default_rng(seed)
    model = EdgeGNN(train.x.shape[2], config.hidden, config.layers)
    opt = torch.optim.Adam(model.parameters(), lr=config.lr)
    steps = config.epochs * math.ceil(len(train.keys) / config.batch)
    schedule = torch.optim.lr_scheduler.OneCycleLR(opt, max_lr=config.lr, total_steps=steps)
    history = TrainHistory()
    best, best_state, stale = math.inf, copy.deepcopy(model.state_dict()), 0
    val_idx = np.arange(len(val.keys))
    for epoch in range(config.epochs):
        model.train()
        order = rng.permutation(len(train.keys))
        losses = []
        for start in range(0, len(order), config.batch):
            opt.zero_grad()
            loss = _loss(model, train, order[start : start + config.batch], edge_index, config.beta_nll)
            loss.backward()  # type: ignore[no-untyped-call]
            torch.nn.utils.clip_grad_norm_(model.parameters(), config.clip_norm)
            opt.step()
            schedule.step()
            losses.append(float(loss.detach()))
        model.eval()
        with torch.no_grad():
            val_nll = float(_loss(model, val, val_idx, edge_index, 0.0))
        history.train_loss.append(float(np.mean(losses)))
        history.val_nll.append(val_nll)
        if progress is not None:
            progress(epoch, history.train_loss[-1], val_nll)
        if val_nll < best - 1e-4:
            best, best_state, stale = val_nll, copy.deepcopy(model.state_dict()), 0
        else:
            stale += 1
            if stale >= config.patience:
                break
    model.load_state_dict(best_state)
    model.eval()
    return model, history


class Ensemble:
    """A trained ensemble with its σ calibration; predicts (μ, σ) for stacked snapshots."""

    def __init__(self, members: list[EdgeGNN], edge_index: torch.Tensor, config: EnsembleConfig, scale: float = 1.0):
        self.members = members
        self.edge_index = edge_index
        self.config = config
        self.scale = scale

    def predict_raw(self, s: Snapshots) -> tuple[np.ndarray, np.ndarray]:
        """(B, E) μ and σ before calibration."""
        b, e = s.count.shape
        mus, vars_ = [], []
        with torch.no_grad():
            for start in range(0, b, 64):
                idx = np.arange(start, min(b, start + 64))
                x, ha, *_ = _tensors(s, idx)
                ei = batched_edge_index(self.edge_index, len(idx), e)
                outs = [m(x, ei, ha) for m in self.members]
                mu_m = torch.stack([o[0] for o in outs])
                sig_m = torch.stack([o[1] for o in outs])
                mus.append(mu_m.mean(0).reshape(len(idx), e).numpy())
                vars_.append(((sig_m**2).mean(0) + mu_m.var(0, unbiased=False)).reshape(len(idx), e).numpy())
        return np.concatenate(mus).astype(np.float64), np.sqrt(np.concatenate(vars_)).astype(np.float64)

    def predict(self, s: Snapshots) -> tuple[np.ndarray, np.ndarray]:
        mu, sigma = self.predict_raw(s)
        return mu, sigma * self.scale

    def calibrate(self, val: Snapshots) -> float:
        """Fit the σ scale c minimising the validation NLL: c² = mean over traversals of (y−μ)²/σ²."""
        mu, sigma = self.predict_raw(val)
        sq = val.count * (val.mean - mu) ** 2 + np.maximum(val.count - 1, 0) * val.var
        self.scale = float(math.sqrt((sq / sigma**2).sum() / max(val.count.sum(), 1.0)))
        return self.scale

    def save(self, folder: Path, extra: dict[str, Any]) -> Path:
        """``ensemble.pt`` (weights, loadable with ``weights_only=True``) and ``ensemble.json`` (config, metrics)."""
        folder.mkdir(parents=True, exist_ok=True)
        payload = {
            "members": [m.state_dict() for m in self.members],
            "in_dim": self.members[0].inp.in_features,
            "n_edges_edge_index": int(self.edge_index.shape[1]),
            "scale": self.scale,
        }
        with atomic_path(folder / CHECKPOINT) as tmp:
            torch.save(payload, tmp)
        # checked when it is read: a damaged or replaced checkpoint must not load without a word
        meta = {"config": asdict(self.config), "scale": self.scale, **extra,
                "weights_sha256": file_sha256(folder / CHECKPOINT)}  # fmt: skip
        write_text_atomic(folder / "ensemble.json", json.dumps(meta, indent=2, default=str) + "\n")
        return folder / CHECKPOINT

    @classmethod
    def load(cls, folder: Path, edge_index: torch.Tensor, in_dim: int) -> Ensemble:
        """Load safely; a missing, corrupt or mismatched checkpoint raises ScenarioError naming it."""
        path = folder / CHECKPOINT
        recorded = _recorded_sha256(folder)
        if recorded and path.is_file() and file_sha256(path) != recorded:
            raise ScenarioError(f"{path}: not the file that was written (its sha256 differs from field "
                                "'weights_sha256' of ensemble.json): damaged or replaced; restore it or "
                                "train again")  # fmt: skip
        try:
            payload = torch.load(path, weights_only=True)
        except FileNotFoundError as exc:
            raise ScenarioError(f"{exc.filename}: checkpoint not found (train one with `ueta train-eta`)") from None
        except Exception as exc:  # torch raises many types for a corrupt file
            # torch's own message is pages long and advises weights_only=False: never, for a file not known
            # to be ours (unpickling runs code)
            why = ("torch's weights-only loader refused it: damaged, or holding objects other than weights"
                   if isinstance(exc, pickle.UnpicklingError) else f"unreadable: {type(exc).__name__}")  # fmt: skip
            raise ScenarioError(f"{path}: not a weights file written by `ueta train-eta` ({why}); "
                                "train again or restore it") from None  # fmt: skip
        if not isinstance(payload, dict):
            raise ScenarioError(f"{path}: not a weights file written by `ueta train-eta` (expected a dict of "
                                f"weights, got a {type(payload).__name__}); train again or restore it")  # fmt: skip
        meta = read_ensemble_meta(folder, with_split=False)
        meta_path = folder / "ensemble.json"
        try:
            config = EnsembleConfig(**{**meta["config"], "horizons": tuple(meta["config"]["horizons"])})
        except (KeyError, TypeError, ConfigError) as exc:
            raise ScenarioError(f"{meta_path}: field 'config': expected the ensemble's settings ({exc})") from None
        if len(payload.get("members", [])) != config.members:
            raise ScenarioError(
                f"{meta_path}: field 'config.members': expected {len(payload.get('members', []))} "
                f"(the members in {path.name}), got {config.members}"
            )
        if payload.get("in_dim") != in_dim or payload.get("n_edges_edge_index") != int(edge_index.shape[1]):
            got = f"{payload.get('in_dim')} features, {payload.get('n_edges_edge_index')} links"
            raise ScenarioError(
                f"{path}: field 'in_dim'/'network': expected a model for this network ({in_dim} features, "
                f"{int(edge_index.shape[1])} line-graph links), got {got}"
            )
        members = []
        for state in payload["members"]:
            model = EdgeGNN(in_dim, config.hidden, config.layers)
            try:
                model.load_state_dict(state)
            except RuntimeError:
                raise ScenarioError(
                    f"{meta_path}: field 'config.hidden'/'config.layers': expected the shape of the weights "
                    f"in {path.name}, got hidden {config.hidden}, layers {config.layers}"
                ) from None
            model.eval()
            members.append(model)
        return cls(members, edge_index, config, float(payload["scale"]))


def read_ensemble_meta(folder: Path, with_split: bool = True) -> dict[str, Any]:
    """``ensemble.json`` of a model folder, checked: a config table, the features this code computes and
    (``with_split``) the days' seeds."""
    path = folder / "ensemble.json"
    expected = "a JSON object written by `ueta train-eta`"
    try:
        meta = json.loads(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise ScenarioError(f"{path}: not found; expected a model folder written by `ueta train-eta`") from None
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise ScenarioError(f"{path}: expected {expected}, got unreadable JSON ({exc})") from None
    if not isinstance(meta, dict) or not isinstance(meta.get("config"), dict):
        raise ScenarioError(f"{path}: field 'config': expected {expected}")
    from ueta_sumo.eta.dataset import DYNAMIC_FEATURES

    if meta.get("features", list(DYNAMIC_FEATURES)) != list(DYNAMIC_FEATURES):
        raise ScenarioError(f"{path}: field 'features': the model was trained on {meta['features']}, this code "
                            f"computes {list(DYNAMIC_FEATURES)}; train it again")  # fmt: skip
    if not with_split:
        return meta
    split = meta.get("split")
    parts = ("train", "val", "test")
    if not isinstance(split, dict) or not all(
        isinstance(split.get(k), list) and split[k] and all(isinstance(s, int) and s >= 0 for s in split[k])
        for k in parts
    ):
        raise ScenarioError(f"{path}: field 'split': expected non-empty lists of day seeds under {list(parts)}")
    return meta
