"""ETA models: free flow, historical average and a GNN ensemble with calibrated (μ, σ).

Torch and torch-geometric are imported only inside this package (the ``learn`` extra),
and only by ``model``, ``ensemble`` and ``provider``; :func:`require_learn` turns their
absence into a one-line error naming the extra.
"""

from ueta_sumo.errors import UetaError


def require_learn() -> None:
    """Raise UetaError unless torch and torch-geometric can be imported."""
    try:
        import torch  # noqa: F401
        import torch_geometric  # noqa: F401
    except ImportError as exc:
        raise UetaError(
            f"the ETA model needs the 'learn' extra ({exc.name} is missing): pip install -e '.[learn]'"
        ) from None
