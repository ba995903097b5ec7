"""Worker processes for the long runs (SUMO days, episodes), and how they stop.

Every pool is started with ``spawn`` (libsumo and torch do not survive ``fork``).
Workers ignore SIGINT: on Ctrl-C (which the terminal sends to the whole process
group) only the parent reacts. It terminates the workers at once, without a
traceback from any of them, and re-raises ``KeyboardInterrupt`` so the CLI
prints its one line. Results are written atomically, so what an interrupted
worker leaves is a temporary, never a file that looks finished, and a rerun
resumes.
"""

from __future__ import annotations

import multiprocessing
import signal
from collections.abc import Callable, Iterator, Sequence
from concurrent.futures import ProcessPoolExecutor, as_completed
from typing import Any, TypeVar

R = TypeVar("R")


def _worker_signals() -> None:
    signal.signal(signal.SIGINT, signal.SIG_IGN)


def run_parallel(
    fn: Callable[..., R], tasks: Sequence[tuple[Any, ...]], jobs: int, max_tasks_per_child: int | None = None
) -> Iterator[R]:
    """``fn(*args)`` for every ``args`` in ``tasks`` on ``jobs`` processes, yielded as they finish.

    A task's exception is raised here, as in a plain loop, and the other tasks are
    stopped as on Ctrl-C. A worker that dies (killed, out of memory) is an error,
    never a hang (``BrokenProcessPool``).
    """
    others = set(multiprocessing.active_children())
    pool = ProcessPoolExecutor(
        max_workers=max(1, jobs),
        mp_context=multiprocessing.get_context("spawn"),
        initializer=_worker_signals,
        max_tasks_per_child=max_tasks_per_child,
    )
    try:
        futures = [pool.submit(fn, *args) for args in tasks]
        for future in as_completed(futures):
            yield future.result()
    except BaseException:
        # the pool has no public "terminate" before Python 3.14: stop its workers as children of ours
        for worker in set(multiprocessing.active_children()) - others:
            worker.terminate()
        pool.shutdown(wait=True, cancel_futures=True)
        raise
    pool.shutdown(wait=True)
