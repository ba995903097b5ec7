"""Tasks for the Ray tests, in a module of their own: a Ray worker imports only this, not the test module."""

from __future__ import annotations

import os

from ueta_sumo.errors import UetaError


def dies_on_two(k: int) -> int:
    if k == 2:
        os._exit(3)  # the worker process dies, as if killed
    return k * k


def user_error(k: int) -> int:
    raise UetaError(f"bad input {k}")
