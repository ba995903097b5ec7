"""Everything that runs SUMO: netgenerate, randomTrips, headless libsumo runs, traces.

This is the only package that imports ``libsumo``; the rest of ``ueta_sumo`` reads
the files it writes (networks, routes, Parquet traces).
"""
