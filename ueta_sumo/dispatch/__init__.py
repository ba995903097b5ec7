"""Orders, riders, routes and the route-insertion kernel (thesis §3.1–3.2, Algorithm 1 l.1–9).

Imports no torch, gymnasium or libsumo.
"""
