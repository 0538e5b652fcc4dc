"""Batches of gaits on a Dask distributed cluster (``roombots gait random --scheduler ADDR``).

Each batch is cut into chunks of ``chunk`` gaits; each chunk is one task, the module-level
function :func:`evaluate_chunk` (pickled by reference, so workers need ``roombots`` installed).
A task ships the robot description and the evaluation settings themselves (frozen dataclasses
of plain data, a few kB); each worker process compiles the MuJoCo model once per
(description, settings) and keeps it in :data:`_ENGINES`.

Threads: a task simulates its chunk with a one-thread engine (``threads=1``); parallelism comes
from the workers. Recommended: one single-threaded worker process per core,
``dask worker ADDR --nworkers N --nthreads 1``. Workers with several threads also work (MuJoCo
releases the GIL in its rollout): each concurrently running task takes its own engine
(own ``MjData`` and rollout pool) that shares the compiled model.

Fault tolerance: a task whose worker dies is rescheduled by the scheduler (up to the
``distributed.scheduler.allowed-failures`` config, default 3); a task that raises is retried
``retries`` times. Since each gait is simulated independently and deterministically, the
results do not depend on the chunking, the number of workers, or which worker ran a chunk.
"""

from __future__ import annotations

import hashlib
import pickle
import threading
from collections.abc import Sequence
from typing import Any

import mujoco

from roombots.errors import RoombotsError
from roombots.robot.description import RobotDescription
from roombots.sim.engine import GaitEngine
from roombots.sim.fitness import GaitResult
from roombots.sim.gait import Gait
from roombots.sim.settings import EvaluationSettings

CONNECT_TIMEOUT_S = 10.0
"""How long to wait for the scheduler before giving up (s)."""

_ENGINES: dict[str, list[GaitEngine]] = {}
"""Per worker process: idle compiled engines, keyed by :func:`engine_key`."""
_MODELS: dict[str, GaitEngine] = {}
"""Per worker process: the first engine built for a key (its compiled model is shared)."""
_LOCK = threading.Lock()


def engine_key(description: RobotDescription, settings: EvaluationSettings) -> str:
    """Cache key of a compiled engine: digest of the pickled (description, settings).

    (The description holds a dict, so it is not hashable itself.)
    """
    return hashlib.sha256(pickle.dumps((description, settings), protocol=5)).hexdigest()


def _take_engine(key: str, description: RobotDescription, settings: EvaluationSettings) -> GaitEngine:
    """An idle engine for this key; the model is compiled on first use in this process."""
    with _LOCK:
        idle = _ENGINES.setdefault(key, [])
        if idle:
            return idle.pop()
        first = _MODELS.get(key)
    if first is None:
        engine = GaitEngine.build(description, settings, threads=1)
        with _LOCK:
            _MODELS.setdefault(key, engine)
        return engine
    return GaitEngine(robot=first.robot, controller=first.controller, threads=1, chunk=first.chunk)


def _give_back(key: str, engine: GaitEngine) -> None:
    with _LOCK:
        _ENGINES.setdefault(key, []).append(engine)


def cached_engines() -> int:
    """Number of compiled models cached in this process (one per (description, settings))."""
    with _LOCK:
        return len(_MODELS)


def evaluate_chunk(description: RobotDescription, settings: EvaluationSettings,
                   gaits: Sequence[Gait]) -> list[GaitResult]:
    """One task: the results of a chunk of gaits, on this worker, with a one-thread engine."""
    if settings.mujoco_version != mujoco.__version__:
        raise RoombotsError(f"dask worker: MuJoCo {mujoco.__version__} cannot reproduce fitness of "
                            f"MuJoCo {settings.mujoco_version} (install the same version on every worker)")
    key = engine_key(description, settings)
    engine = _take_engine(key, description, settings)
    try:
        return engine.evaluate(gaits)
    finally:
        _give_back(key, engine)


class DaskExecutor:
    """Evaluates batches of gaits on the workers of a running Dask scheduler."""

    def __init__(self, address: str, description: RobotDescription, settings: EvaluationSettings, *,
                 chunk: int = 8, retries: int = 2, timeout_s: float = CONNECT_TIMEOUT_S) -> None:
        """Connect to the scheduler at ``address`` (e.g. ``tcp://127.0.0.1:8786``).

        ``chunk``: gaits per task; ``retries``: re-runs of a task that raised;
        ``timeout_s``: connection timeout (s).
        """
        if chunk < 1:
            raise RoombotsError(f"dask executor: chunk must be >= 1, got {chunk}")
        from distributed import Client
        from distributed.comm import get_address_host_port

        if not address.startswith("inproc://"):
            try:  # before Client: a Client that failed on a malformed address hangs on exit
                get_address_host_port(address)
            except ValueError as exc:
                raise RoombotsError(f"dask scheduler {address}: bad address ({exc}); "
                                    f"expected e.g. tcp://127.0.0.1:8786") from None
        self.address = address
        self.description = description
        self.settings = settings
        self.chunk = chunk
        self.retries = retries
        try:
            self.client: Any = Client(address, timeout=timeout_s, set_as_default=False)
        except (OSError, TimeoutError, ValueError) as exc:
            reason = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
            raise RoombotsError(f"dask scheduler {address}: cannot connect ({reason[:200]})") from None

    def evaluate(self, gaits: Sequence[Gait]) -> list[GaitResult]:
        """Results in the order of ``gaits`` (one task per chunk, gathered in order)."""
        from distributed import KilledWorker

        chunks = [list(gaits[s:s + self.chunk]) for s in range(0, len(gaits), self.chunk)]
        futures = [self.client.submit(evaluate_chunk, self.description, self.settings, c,
                                      pure=False, retries=self.retries) for c in chunks]
        try:
            parts: list[list[GaitResult]] = self.client.gather(futures)
        except KilledWorker as exc:
            raise RoombotsError(f"dask scheduler {self.address}: a task killed too many workers "
                                f"(distributed.scheduler.allowed-failures): {exc}") from None
        finally:
            for f in futures:
                f.release()
        return [r for part in parts for r in part]

    def close(self) -> None:
        """Close the connection to the scheduler (the cluster keeps running)."""
        self.client.close()
