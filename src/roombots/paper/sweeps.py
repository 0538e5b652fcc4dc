"""Where the runs of a reconfiguration sweep execute: here, in local worker processes, or on a
Dask distributed cluster (``--scheduler ADDR``, as ``gait random``/``optimize`` evaluate gaits).

A sweep is a list of independent runs; a run is a picklable task handed to a module-level
function (pickled by reference, so Dask workers need ``roombots`` installed). Every run is
simulated deterministically from its own parameters (its seed drives clocks, jitter and faults),
so the records do not depend on where a run executed, in which order, or what that process ran
before: the per-process look-up tables (:func:`tables_for`) are pure caches. The records come
back in the order of the tasks.

Dask, as ``roombots.sim.dask_executor`` does for gaits: the address is checked before a
``Client`` is made (a client on a malformed address hangs on exit), one task per run with
``pure=False`` and ``retries`` re-runs of a task that raised; a task whose worker dies is
rescheduled by the scheduler (``distributed.scheduler.allowed-failures``, default 3), so a
killed worker loses no result. Recommended workers: one single-threaded process per core,
``dask worker ADDR --nworkers N --nthreads 1``.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any, TypeVar

from roombots.errors import RoombotsError
from roombots.reconfig.planning.planner import Tables

__all__ = ["tables_for", "check_address", "check_reachable", "connect", "map_runs", "CONNECT_TIMEOUT_S"]

CONNECT_TIMEOUT_S = 10.0
"""How long to wait for the scheduler before giving up, s (as the gait executor)."""

T = TypeVar("T")
R = TypeVar("R")
Progress = Callable[[int, int], None]
"""Called with (runs done, runs in all) as a sweep progresses."""

_TABLES: dict[str | None, Tables] = {}
"""The look-up tables of this process, per cloud-cache folder, shared by its runs."""


def tables_for(cache_dir: str | None) -> Tables:
    """This process's tables over the cloud cache in ``cache_dir`` (None: the default cache and
    the packaged table). One per process: the planner's memos hang on it (a fresh copy per run
    grew a worker by about 270 MB per run)."""
    from roombots.reconfig.grid.cloud_cache import CloudTable

    tables = _TABLES.get(cache_dir)
    if tables is None:
        tables = _TABLES[cache_dir] = Tables(CloudTable(cache_dir=Path(cache_dir) if cache_dir else None))
    return tables


def check_address(address: str) -> None:
    """A one-line RoombotsError for a malformed scheduler address (before any Client exists)."""
    from distributed.comm import get_address_host_port

    if address.startswith("inproc://"):
        return
    try:
        get_address_host_port(address)
    except ValueError as exc:
        raise RoombotsError(f"--scheduler {address}: bad address ({exc}); "
                            f"expected e.g. tcp://127.0.0.1:8786") from None


def connect(address: str, timeout_s: float = CONNECT_TIMEOUT_S) -> Any:
    """A Dask ``Client`` of the scheduler at ``address``; one-line errors when it cannot be had."""
    from distributed import Client

    check_address(address)
    try:
        return Client(address, timeout=timeout_s, set_as_default=False)
    except (OSError, TimeoutError, ValueError) as exc:
        reason = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
        raise RoombotsError(f"--scheduler {address}: cannot connect ({reason[:200]})") from None


def check_reachable(address: str, timeout_s: float = CONNECT_TIMEOUT_S) -> None:
    """Connect to the scheduler at ``address`` once and close: the one-line error of
    :func:`connect` before any work starts or any progress is shown."""
    connect(address, timeout_s).close()


def map_runs(fn: Callable[[T], R], tasks: Sequence[T], *, workers: int = 1, scheduler: str | None = None,
             progress: Progress | None = None, chunksize: int = 1, retries: int = 2) -> list[R]:
    """``[fn(t) for t in tasks]``: on the Dask cluster at ``scheduler`` when given, else in
    ``workers`` local processes (``chunksize`` runs per hand-out; 1: in this process)."""
    if workers < 1:
        raise RoombotsError(f"--workers: expected a positive number, got {workers}")
    if scheduler:
        return _on_dask(fn, tasks, scheduler, progress=progress, retries=retries)
    out: list[R] = []
    if workers == 1 or len(tasks) <= 1:
        for t in tasks:
            out.append(fn(t))
            if progress:
                progress(len(out), len(tasks))
        return out
    from concurrent.futures import ProcessPoolExecutor

    with ProcessPoolExecutor(max_workers=workers) as pool:
        for r in pool.map(fn, tasks, chunksize=max(1, chunksize)):
            out.append(r)
            if progress:
                progress(len(out), len(tasks))
    return out


def _on_dask(fn: Callable[[T], R], tasks: Sequence[T], address: str, *, progress: Progress | None,
             retries: int) -> list[R]:
    """One task per run, gathered as they complete, returned in the order of ``tasks``."""
    from distributed import KilledWorker, as_completed

    client = connect(address)
    futures: list[Any] = []
    try:
        futures = [client.submit(fn, t, pure=False, retries=retries) for t in tasks]
        where = {f.key: i for i, f in enumerate(futures)}
        results: dict[int, R] = {}
        for done, fut in enumerate(as_completed(futures, loop=client.loop), 1):
            results[where[fut.key]] = fut.result()
            if progress:
                progress(done, len(tasks))
        return [results[i] for i in range(len(tasks))]
    except KilledWorker as exc:
        raise RoombotsError(f"--scheduler {address}: a run killed too many workers "
                            f"(distributed.scheduler.allowed-failures): {exc}") from None
    finally:
        for f in futures:
            f.release()
        client.close()
