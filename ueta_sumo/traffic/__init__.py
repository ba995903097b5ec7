"""Travel times τ_e(t) from traces and time-dependent shortest paths η(u, v, t).

Pure numpy/scipy: no torch, gymnasium or libsumo, so it imports fast and tests fast.
"""
