"""Worker processes for the long runs (SUMO days, episodes), and how they stop.

Every worker is started with ``spawn`` (libsumo and torch do not survive ``fork``).
Two shapes, one function (:func:`run_parallel`):

* ``fresh_process=True`` (SUMO days): one new process per task, in a process group
  of its own, so that SUMO's tools it starts (randomTrips, duarouter) go with it. The
  terminal's Ctrl-C does not reach the group; the parent ends it (``killpg``) on
  Ctrl-C or on another task's error. Results come back through a pipe per task, so
  a killed worker cannot leave a shared queue locked.
* a pool (episodes): workers that keep what they loaded between tasks. They ignore
  SIGINT; on Ctrl-C or on a task's error the parent terminates them and cancels the rest;
  killed outright, the parent takes them with it (Linux: ``PR_SET_PDEATHSIG``).

Either way the parent raises the task's error (a :class:`UetaError` as the same
one-line message, an ``OSError`` as the same error) or ``KeyboardInterrupt``, and a worker
never prints a traceback.
Results are written atomically, so what an interrupted worker leaves is a temporary,
never a file that looks finished; a rerun resumes.
"""

from __future__ import annotations

import contextlib
import ctypes
import multiprocessing
import os
import signal
import sys
import threading
import traceback
from collections.abc import Callable, Iterator, Sequence
from concurrent.futures import ProcessPoolExecutor, as_completed
from concurrent.futures.process import BrokenProcessPool
from multiprocessing.connection import Connection, wait
from typing import Any, TypeVar

from ueta_sumo.errors import SimulationError, UetaError

R = TypeVar("R")
PR_SET_PDEATHSIG = 1  # <linux/prctl.h>


def _worker_signals() -> None:
    """A pool worker: Ctrl-C is the parent's to handle, and the worker dies with its parent (a SIGKILL to
    the run must not leave idle workers holding their worlds in memory)."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    _die_with_parent()


def _die_with_parent() -> None:
    """Linux: a fresh worker is killed when its parent dies (a SIGKILL to the run ends it too)."""
    if sys.platform.startswith("linux"):
        with contextlib.suppress(OSError, AttributeError):
            ctypes.CDLL("libc.so.6", use_errno=True).prctl(PR_SET_PDEATHSIG, signal.SIGKILL)


def _run_one(fn: Callable[..., Any], args: tuple[Any, ...], conn: Connection) -> None:
    """A fresh worker: its own process group, then one task; the outcome goes back through ``conn``."""
    os.setpgrp()
    _die_with_parent()
    try:
        conn.send(("ok", fn(*args)))
    except UetaError as exc:
        conn.send(("user", str(exc)))
    except BaseException as exc:
        if isinstance(exc, OSError) and exc.errno is not None:
            # raised again in the parent as itself: there a folder it cannot write becomes one line
            conn.send(("os", (exc.errno, exc.strerror, exc.filename, exc.filename2, traceback.format_exc())))
        else:
            conn.send(("bug", traceback.format_exc()))
    finally:
        conn.close()


def _kill_group(process: multiprocessing.process.BaseProcess) -> None:
    """End a fresh worker and whatever it started (its group; itself too, if it had not made it yet)."""
    if process.pid is not None:
        with contextlib.suppress(ProcessLookupError, PermissionError):
            os.killpg(process.pid, signal.SIGKILL)
    process.kill()
    process.join()


def _fresh_processes(fn: Callable[..., R], tasks: Sequence[tuple[Any, ...]], jobs: int) -> Iterator[R]:
    context = multiprocessing.get_context("spawn")
    queue = list(enumerate(tasks))
    running: dict[Connection, tuple[multiprocessing.process.BaseProcess, int]] = {}
    process: multiprocessing.process.BaseProcess
    try:
        while queue or running:
            while queue and len(running) < max(1, jobs):
                index, args = queue.pop(0)
                receive, send = context.Pipe(duplex=False)
                process = context.Process(target=_run_one, args=(fn, args, send), daemon=True)
                process.start()
                send.close()
                running[receive] = (process, index)
            for conn in wait(list(running)):
                assert isinstance(conn, Connection)
                process, index = running.pop(conn)
                try:
                    kind, value = conn.recv()
                except EOFError:
                    process.join()
                    raise SimulationError(
                        f"the worker of task {index + 1} of {len(tasks)} died (exit code {process.exitcode}); "
                        "rerun to resume"
                    ) from None
                finally:
                    conn.close()
                process.join()
                if kind == "user":
                    raise UetaError(value)
                if kind == "os":
                    number, strerror, filename, filename2, where = value
                    error = OSError(number, strerror, filename, None, filename2)  # its subclass: PermissionError…
                    error.add_note(f"in the worker:\n{where}")
                    raise error
                if kind == "bug":
                    raise RuntimeError(f"a worker failed:\n{value}")
                yield value
    finally:  # an error, Ctrl-C or a caller that stopped early: nothing may outlive the run
        for conn, (process, _) in running.items():
            _kill_group(process)
            conn.close()


def _pool(fn: Callable[..., R], tasks: Sequence[tuple[Any, ...]], jobs: int) -> Iterator[R]:
    others = set(multiprocessing.active_children())
    pool = ProcessPoolExecutor(
        max_workers=max(1, jobs), mp_context=multiprocessing.get_context("spawn"), initializer=_worker_signals
    )
    try:
        futures = [pool.submit(fn, *args) for args in tasks]
        for future in as_completed(futures):
            yield future.result()
    except BaseException as exc:
        # a task's error or Ctrl-C: stop now, not after the running episodes. There is no public
        # "terminate" before Python 3.14: the workers are stopped as children of ours. The pool is
        # then given a little time to wind down (it frees its queues), never long: a worker stopped
        # while sending a result can leave the pool's queue locked
        for worker in set(multiprocessing.active_children()) - others:
            worker.terminate()
        closer = threading.Thread(target=pool.shutdown, kwargs={"wait": True, "cancel_futures": True}, daemon=True)
        closer.start()
        closer.join(timeout=5.0)
        if isinstance(exc, BrokenProcessPool):
            raise SimulationError("a worker process died (killed, or out of memory?); rerun to resume") from None
        raise
    pool.shutdown(wait=True)


def run_parallel(
    fn: Callable[..., R], tasks: Sequence[tuple[Any, ...]], jobs: int, fresh_process: bool = False
) -> Iterator[R]:
    """``fn(*args)`` for every ``args`` in ``tasks`` on ``jobs`` processes, yielded as they finish.

    ``fresh_process`` gives each task a new process (libsumo holds one simulation per
    process). A task's error is raised here, as in a plain loop.
    """
    if fresh_process:
        return _fresh_processes(fn, tasks, jobs)
    return _pool(fn, tasks, jobs)
