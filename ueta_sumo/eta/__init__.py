"""ETA models: free flow, historical average and a GNN ensemble with calibrated (μ, σ).

Torch and torch-geometric are imported only inside this package (the ``learn`` extra).
"""
