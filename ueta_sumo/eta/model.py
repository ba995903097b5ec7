"""The GNN: message passing on the road network's line graph, a heteroscedastic Gaussian head.

Nodes are road edges; two edges are neighbours when one feeds the other (messages
flow both ways: congestion spills back upstream). The head predicts a multiplicative
correction of the historical average and a spread:
``μ = HA · exp(clip(o₀, −1.5, 3))``, ``σ = HA · softplus(o₁) / 2 + σ_floor``: up to 20 × the
historical average, since an edge behind an incident runs 3–10 × slower than usual.
"""

from __future__ import annotations

import torch
from torch import nn
from torch_geometric.nn import SAGEConv

from ueta_sumo.eta.metrics import SIGMA_FLOOR_S
from ueta_sumo.roadnet import RoadNetwork


def line_graph(network: RoadNetwork) -> torch.Tensor:
    """Edge index (2, M) of the line graph, both directions: e → e' when to(e) == from(e')."""
    src, dst = [], []
    by_tail: dict[int, list[int]] = {}
    for e, tail in enumerate(network.from_node.tolist()):
        by_tail.setdefault(tail, []).append(e)
    for e, head in enumerate(network.to_node.tolist()):
        for nxt in by_tail.get(head, []):
            src += [e, nxt]
            dst += [nxt, e]
    return torch.tensor([src, dst], dtype=torch.long)


class EdgeGNN(nn.Module):
    """(μ, σ) of every road edge from its features.

    Shapes:
        x: (B·E, F) node features of B stacked snapshots; edge_index: (2, B·M) batched;
        ha_mean: (B·E,) historical mean in seconds → μ, σ: (B·E,) seconds.
    """

    def __init__(self, in_dim: int, hidden: int = 64, layers: int = 2) -> None:
        super().__init__()
        self.inp = nn.Linear(in_dim, hidden)
        self.convs = nn.ModuleList([SAGEConv(hidden, hidden) for _ in range(layers)])
        self.head = nn.Linear(2 * hidden, 2)
        self.reset_parameters()

    def reset_parameters(self) -> None:
        self.inp.reset_parameters()
        for conv in self.convs:
            conv.reset_parameters()  # type: ignore[operator]
        nn.init.zeros_(self.head.weight)  # start at the historical average
        nn.init.zeros_(self.head.bias)

    def forward(
        self, x: torch.Tensor, edge_index: torch.Tensor, ha_mean: torch.Tensor
    ) -> tuple[torch.Tensor, torch.Tensor]:
        h0 = torch.relu(self.inp(x))
        h = h0
        for conv in self.convs:
            h = h + torch.relu(conv(h, edge_index))
        out = self.head(torch.cat([h0, h], dim=-1))
        mu = ha_mean * torch.exp(out[:, 0].clamp(-1.5, 3.0))
        sigma = ha_mean * nn.functional.softplus(out[:, 1] - 1.0) + SIGMA_FLOOR_S
        return mu, sigma


def batched_edge_index(edge_index: torch.Tensor, batch: int, n_nodes: int) -> torch.Tensor:
    """``batch`` copies of a graph's edge index, offset so the copies are disjoint."""
    offsets = (torch.arange(batch) * n_nodes).repeat_interleave(edge_index.shape[1])
    return edge_index.repeat(1, batch) + offsets


def cell_beta_nll(
    mu: torch.Tensor, sigma: torch.Tensor, count: torch.Tensor, mean: torch.Tensor, var: torch.Tensor, beta: float
) -> torch.Tensor:
    """β-NLL (Seitzer et al., 2022) of every traversal, from per-cell moments (n, ȳ, s²).

    Σᵢ NLL(yᵢ) over a cell = n log σ + [n(ȳ−μ)² + (n−1)s²] / (2σ²) (+ const); each
    cell is weighted by stop-grad(σ^{2β}); the mean is over traversals.
    """
    sq = count * (mean - mu) ** 2 + (count - 1).clamp(min=0) * var
    nll = count * torch.log(sigma) + sq / (2 * sigma**2)
    weight = sigma.detach() ** (2 * beta) if beta > 0 else torch.ones_like(sigma)
    return (weight * nll).sum() / count.sum().clamp(min=1.0)
