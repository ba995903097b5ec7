"""Sweeps on Ray (``--backend ray``): the local workers' tasks on a cluster without a shared file system.

What a task needs travels with it as bytes: a day folder with its network, the planning
days' traces, a trained policy. Each is packed once (:func:`pack_days`), put into Ray's
object store, and unpacked once per worker into its temporary directory. What a task
makes comes back to the driver — an episode's row, a simulated day's folder — and the
driver writes the output exactly as a local run does: atomically, one file per result,
so a rerun resumes without redoing finished work.

Failures: Ray retries a task whose worker died (``RETRIES`` times). A task that still
fails does not stop the others; when they are done, the run raises one error naming
every failed task (its day or episode), after every finished result has been written.
A result that arrives twice is written once. ``ray`` is an optional dependency (the
``ray`` extra); ``--backend local`` (the default) never imports it.
"""

from __future__ import annotations

import hashlib
import importlib
import io
import ipaddress
import os
import socket
import tarfile
import tempfile
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any, TypeVar
from urllib.parse import urlsplit

from ueta_sumo.errors import ConfigError, SimulationError, UetaError

BACKENDS = ("local", "ray")
RETRIES = 2  # a task whose worker died is run again this many times
T = TypeVar("T")


@dataclass(frozen=True)
class Backend:
    """Where tasks run: ``local`` processes, or Ray (at ``address``; None starts a Ray on this machine)."""

    name: str = "local"
    address: str | None = None

    def __post_init__(self) -> None:
        if self.name not in BACKENDS:
            raise ConfigError("--backend", "backend", f"one of {', '.join(BACKENDS)}", self.name)
        if self.address is not None and self.name != "ray":
            raise ConfigError("--ray-address", "ray_address", "only with --backend ray", self.address)
        if self.address is not None:
            ray_host_port(self.address)  # a malformed address is refused here, before Ray is imported

    @property
    def is_ray(self) -> bool:
        return self.name == "ray"


LOCAL = Backend()
RAY_ADDRESS_FORMS = "auto, local, HOST:PORT or ray://HOST:PORT (a port in 1-65535)"


def ray_host_port(address: str) -> tuple[str, int] | None:
    """The host and port of a ``--ray-address`` (None for ``auto`` and ``local``), checked: Ray's own
    errors for a malformed address are a traceback, or minutes of retries (a port out of range)."""
    if address in ("auto", "local"):
        return None
    parts = urlsplit("//" + address.removeprefix("ray://"))
    try:
        port = parts.port
    except ValueError:  # not a number, or out of range
        port = None
    host = parts.hostname or ""
    plain = all(c.isascii() and (c.isalnum() or c in "._-") for c in host)
    if ":" in host:  # only an IPv6 address has colons, in brackets: [::1]:6379
        try:
            plain = ipaddress.ip_address(host).version == 6
        except ValueError:
            plain = False
    extra = parts.path or parts.query or parts.fragment or parts.username is not None
    if not host or not plain or extra or port is None or not 1 <= port <= 65535:
        raise ConfigError("--ray-address", "ray_address", RAY_ADDRESS_FORMS, address)
    return host, port


HEAD_TIMEOUT_S = 3.0  # a head answers in milliseconds; Ray's own wait for one is minutes
# what a gRPC client sends first (HTTP/2's connection preface and an empty SETTINGS frame): a Ray head, its GCS
# or the Ray Client server behind ray://, answers with a SETTINGS frame (type 4 in the frame header's 4th byte)
_GRPC_HELLO = b"PRI * HTTP/2.0\r\n\r\nSM\r\n\r\n" + bytes([0, 0, 0, 4, 0, 0, 0, 0, 0])


def check_head(address: str, timeout_s: float = HEAD_TIMEOUT_S) -> None:
    """Refuse in seconds, in one line, a ``--ray-address`` HOST:PORT where no Ray head answers (nothing
    listens, or something that does not speak gRPC): Ray itself retries there for minutes."""
    where = ray_host_port(address)
    if where is None:
        return
    host, port = where
    expected = f"expected the address of a running Ray head (ray start --head prints it), {RAY_ADDRESS_FORMS}"
    try:
        socket.getaddrinfo(host, port)
    except OSError as exc:  # a host no one knows
        raise UetaError(f"--ray-address {address}: host {host!r} not found ({exc.strerror}); {expected}") from None
    reply = b""
    try:
        with socket.create_connection(where, timeout=timeout_s) as sock:
            if os.environ.get("RAY_USE_TLS", "0").lower() in ("1", "true"):
                return  # (a head behind TLS answers the handshake, not plain gRPC: listening is all we check)
            sock.sendall(_GRPC_HELLO)
            while len(reply) < 9 and (chunk := sock.recv(9 - len(reply))):
                reply += chunk
    except TimeoutError:
        if not reply:
            raise UetaError(f"--ray-address {address}: nothing answered at {host}:{port} within {timeout_s:g} s; "
                            f"{expected}") from None  # fmt: skip
    except OSError as exc:  # refused, unreachable
        raise UetaError(f"--ray-address {address}: nothing answers at {host}:{port} "
                        f"({exc.strerror or type(exc).__name__}); {expected}") from None  # fmt: skip
    if len(reply) < 9 or reply[3] != 4:
        raise UetaError(f"--ray-address {address}: what listens at {host}:{port} is no Ray head (it does not "
                        f"answer as a gRPC server); {expected}")  # fmt: skip


def require_ray() -> None:
    """Raise a one-line UetaError naming the extra when Ray is not installed."""
    try:
        importlib.import_module("ray")
    except ImportError:
        raise UetaError("--backend ray needs the 'ray' extra: pip install -e '.[ray]'") from None


def connect(backend: Backend, jobs: int) -> Any:
    """The ``ray`` module, connected: to ``backend.address``, or to a new local Ray with ``jobs`` CPUs."""
    require_ray()
    import ray

    if not ray.is_initialized():
        if backend.address is not None:
            check_head(backend.address)  # one line now, not Ray's minutes of retries
        try:
            ray.init(
                address=backend.address,
                num_cpus=None if backend.address else max(1, jobs),
                include_dashboard=False,
                log_to_driver=False,
                configure_logging=False,
            )
        except ConnectionError:  # no Ray head there (--ray-address auto with none running)
            if backend.address is None:
                raise
            raise UetaError(
                f"--ray-address {backend.address}: no running Ray cluster found; start one (ray start --head) "
                "or leave out --ray-address for a Ray on this machine"
            ) from None
    return ray


# --- bundles: folders as bytes --------------------------------------------------------------


def pack(files: dict[str, Path]) -> bytes:
    """A tar archive (in memory) of ``files``, by their name inside it."""
    buffer = io.BytesIO()
    with tarfile.open(fileobj=buffer, mode="w") as tar:
        for name in sorted(files):
            tar.add(files[name], arcname=name, recursive=False)
    return buffer.getvalue()


def unpack(bundle: bytes, into: Path) -> None:
    """Unpack :func:`pack`'s archive into ``into`` (names are checked: nothing lands outside it)."""
    with tarfile.open(fileobj=io.BytesIO(bundle), mode="r") as tar:
        tar.extractall(into, filter="data")


def climbs(relative: str) -> int:
    """How many folders a relative path climbs (its leading ``..``) before it descends."""
    parts = Path(relative).parts
    return next((k for k, p in enumerate(parts) if p != ".."), len(parts))


def _day_layout(folder: Path) -> tuple[str, str, dict[str, Path]]:
    """Where a day folder and its network go inside a bundle, so that the manifest's relative path holds:
    both under the folder they share on disk, by their own names (``runs/days/main/day_000`` and
    ``networks/main.net.xml``)."""
    from ueta_sumo.scenario.manifest import load_scenario

    scenario = load_scenario(folder)
    parts = Path(scenario.manifest.network).parts
    ups = climbs(scenario.manifest.network)
    inside = "/".join(folder.resolve().parts[-max(1, ups) :])  # the day, as deep as its path to the network climbs
    files = {f"{inside}/{p.relative_to(folder)}": p for p in sorted(folder.rglob("*")) if p.is_file()}
    network = "/".join(parts[ups:]) if ups else f"{inside}/{scenario.manifest.network}"
    files[network] = scenario.network_path
    return inside, network, files


@dataclass(frozen=True)
class DaysBundle:
    """Day folders and their network as bytes, with where each lies once unpacked."""

    data: bytes
    days: tuple[str, ...]
    network: str


def pack_days(folders: Sequence[Path]) -> DaysBundle:
    """The day folders and their network as one bundle."""
    files: dict[str, Path] = {}
    inside: list[str] = []
    network = ""
    for folder in folders:
        where, network, more = _day_layout(folder)
        if where in inside:
            raise UetaError(f"{folder}: two days of one bundle share the path {where!r}")
        inside.append(where)
        files.update(more)
    return DaysBundle(pack(files), tuple(inside), network)


def pack_folder(folder: Path, name: str) -> bytes:
    """Every file of ``folder`` under ``name/`` (a trained model)."""
    return pack({f"{name}/{p.relative_to(folder)}": p for p in sorted(folder.rglob("*")) if p.is_file()})


def unpacked(bundle: bytes) -> Path:
    """Where ``bundle`` lies unpacked in this worker's temporary directory (unpacked on first use)."""
    digest = hashlib.sha256(bundle).hexdigest()[:20]
    root = Path(tempfile.gettempdir()) / "ueta_ray" / digest
    if not (root / ".complete").exists():
        from ueta_sumo.fileio import atomic_dir, folder_lock

        # several tasks on one node may need the same bundle at once: one unpacks, the others wait
        with folder_lock(root, wait=True):
            if not (root / ".complete").exists():
                with atomic_dir(root) as tmp:
                    unpack(bundle, tmp)
                    (tmp / ".complete").write_text("", encoding="utf-8")
    return root


# --- running ------------------------------------------------------------------------------


def _failure(label: str, exc: BaseException, retries: int) -> str:
    """One line for a failed task: the user error it raised, or what happened to its worker."""
    cause = getattr(exc, "cause", None)
    if isinstance(cause, UetaError):
        return f"{label}: {cause}"
    if type(exc).__name__ in ("WorkerCrashedError", "NodeDiedError", "OutOfMemoryError"):
        return f"{label}: its worker died {retries + 1} time{'s' if retries else ''} ({type(exc).__name__})"
    first = str(cause if cause is not None else exc).strip().splitlines()
    return f"{label}: {type(cause or exc).__name__}: {first[-1] if first else ''}"


def run_on_ray(
    fn: Callable[..., T],
    tasks: Sequence[tuple[Any, ...]],
    labels: Sequence[str],
    backend: Backend,
    jobs: int,
    fresh_process: bool = False,
    retries: int = RETRIES,
) -> Iterator[tuple[int, T]]:
    """``fn(*args)`` for every task on Ray, yielded as ``(task index, result)`` as they finish.

    Arguments that are Ray object references are resolved by Ray (put a bundle once, pass
    its reference to many tasks). ``fresh_process`` runs each task in a new worker process
    (libsumo holds one simulation per process). Failed tasks are raised together at the end.
    """
    ray = connect(backend, jobs)
    remote = ray.remote(max_retries=retries, max_calls=1 if fresh_process else 0)(fn)
    running = {remote.remote(*args): k for k, args in enumerate(tasks)}
    failed: list[str] = []
    try:
        while running:
            ready, _ = ray.wait(list(running), num_returns=1)
            k = running.pop(ready[0])
            try:
                result = ray.get(ready[0])
            except Exception as exc:  # a task's error, or its worker died RETRIES + 1 times
                failed.append(_failure(labels[k], exc, retries))
                continue
            yield k, result
    finally:
        for ref in running:  # Ctrl-C or a caller that stopped early: nothing keeps running for us
            ray.cancel(ref, force=True)
    if failed:
        more = f" (and {len(failed) - 3} more)" if len(failed) > 3 else ""
        raise SimulationError(
            f"{len(failed)} of {len(tasks)} Ray tasks failed; the others are written, rerun to resume: "
            + "; ".join(failed[:3])
            + more
        )
