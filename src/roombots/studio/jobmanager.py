"""Jobs of the studio: a process pool runs them, the server keeps their state and progress.

A job is queued (waiting for a free worker), running, done or failed. Progress of a build is
read from its trace file as the worker writes it (seeds filled of seeds total, moves,
collisions, simulated time), so no channel is needed between the processes. A worker that
dies fails its own job only: the pool is replaced and every job that was on it is started
again: the jobs that had not begun run as if nothing happened, and a job that was running when
its worker died is tried at most :data:`ATTEMPTS` times (so a job that kills its worker fails
alone); no job is lost.
"""

from __future__ import annotations

import json
import logging
import multiprocessing
import secrets
import threading
from collections.abc import Callable
from concurrent.futures import Future, ProcessPoolExecutor
from concurrent.futures.process import BrokenProcessPool
from dataclasses import dataclass, field
from functools import partial
from pathlib import Path
from typing import Any

from roombots.studio import jobs
from roombots.studio.errors import NotFound, NotReady

log = logging.getLogger("roombots.studio")
STARTED = ".started"
"""Marker file a worker writes into a job's folder when it begins the job."""
ATTEMPTS = 2
"""Starts of a job before a dying worker fails it."""
FILES = {"trace": jobs.TRACE, "recipe": jobs.RECIPE, "result": jobs.RESULT, "replay": jobs.REPLAY,
         "video.mp4": "video.mp4", "video.gif": "video.gif"}


def _marked(fn: Callable[..., dict[str, Any]], args: tuple[Any, ...]) -> dict[str, Any]:
    """Run ``fn(*args)`` in the worker after marking the job's folder (its last argument) as begun."""
    (Path(args[-1]) / STARTED).touch()
    return fn(*args)


@dataclass
class _Progress:
    """Counts read from a growing trace file."""

    offset: int = 0
    seeds_total: int = 0
    seeds_filled: int = 0
    moves: int = 0
    collisions: int = 0
    simulated_s: float = 0.0

    def read(self, path: Path) -> None:
        """Read the complete lines written since the last call."""
        if not path.exists():
            return
        with path.open("rb") as f:
            f.seek(self.offset)
            chunk = f.read()
        end = chunk.rfind(b"\n") + 1
        self.offset += end
        for line in chunk[:end].splitlines():
            e = json.loads(line)
            self.simulated_s = max(self.simulated_s, float(e.get("t", 0.0)))
            kind = e.get("event")
            if kind == "run_start":
                self.seeds_total = len(e.get("seeds", []))
            elif kind == "seed_filled":
                self.seeds_filled += 1
            elif kind == "move_start":
                self.moves += 1
            elif kind == "abort":
                self.collisions += 1

    def document(self) -> dict[str, Any]:
        frac = self.seeds_filled / self.seeds_total if self.seeds_total else 0.0
        return {"fraction": round(frac, 4), "seeds_filled": self.seeds_filled,
                "seeds_total": self.seeds_total, "moves": self.moves, "collisions": self.collisions,
                "simulated_s": round(self.simulated_s, 3)}


@dataclass
class Job:
    """One job: what it runs, where its files go, and how it stands."""

    id: str
    kind: str
    folder: Path
    call: tuple[Callable[..., dict[str, Any]], tuple[Any, ...]]
    state: str = "queued"
    error: str | None = None
    result: dict[str, Any] | None = None
    progress: _Progress = field(default_factory=_Progress)
    parent: str | None = None
    attempts: int = 0
    future: Future[dict[str, Any]] | None = None
    pool: ProcessPoolExecutor | None = None

    def document(self, with_trace: bool = True) -> dict[str, Any]:
        """The ``GET /api/jobs/{id}`` document."""
        if self.kind == "build" and self.state in ("running", "done"):
            self.progress.read(self.folder / jobs.TRACE)
        state = "queued" if self.state == "running" and not (self.folder / STARTED).exists() else self.state
        doc: dict[str, Any] = {"id": self.id, "kind": self.kind, "state": state,
                               "progress": self.progress.document(), "error": self.error}
        if self.state == "done" and self.result is not None:
            doc["progress"]["fraction"] = 1.0
            doc["result"] = self.result
            names = [k for k, v in FILES.items() if (self.folder / v).exists()]
            doc["files"] = {k: f"/api/jobs/{self.id}/files/{k}" for k in names}
            if with_trace and (self.folder / jobs.TRACE).exists():
                doc["trace"] = [json.loads(s) for s in (self.folder / jobs.TRACE).read_text().splitlines()
                                if s.strip()]
        return doc


class JobManager:
    """Runs jobs on a process pool of ``workers`` processes, files under ``root``."""

    def __init__(self, root: Path, workers: int) -> None:
        self.root = root
        self.workers = workers
        self._jobs: dict[str, Job] = {}
        self._lock = threading.RLock()  # a done callback may run inside submit
        self._pool: ProcessPoolExecutor | None = None

    def _executor(self) -> ProcessPoolExecutor:
        if self._pool is None:
            self._pool = ProcessPoolExecutor(max_workers=self.workers,
                                             mp_context=multiprocessing.get_context("spawn"))
        return self._pool

    def submit(self, kind: str, fn: Callable[..., dict[str, Any]], *args: Any,
               parent: str | None = None) -> Job:
        """Queue ``fn(*args, folder)`` in a worker, ``folder`` (str) being the job's new folder;
        returns the job."""
        ident = secrets.token_hex(6)
        job_folder = self.root / ident
        job_folder.mkdir(parents=True, exist_ok=True)
        job = Job(id=ident, kind=kind, folder=job_folder, call=(fn, (*args, str(job_folder))), parent=parent)
        with self._lock:
            self._jobs[ident] = job
            self._start(job)
        return job

    def _start(self, job: Job) -> None:
        fn, args = job.call
        (job.folder / STARTED).unlink(missing_ok=True)
        job.progress = _Progress()
        job.state = "running"
        job.pool = self._executor()
        try:
            job.future = job.pool.submit(_marked, fn, args)
        except BrokenProcessPool:  # broken before its callbacks replaced it
            self._pool = None
            job.pool = self._executor()
            job.future = job.pool.submit(_marked, fn, args)
        job.future.add_done_callback(partial(self._finished, job))

    def _finished(self, job: Job, future: Future[dict[str, Any]]) -> None:
        from roombots.errors import RoombotsError

        with self._lock:
            if future is not job.future:  # an earlier attempt's future
                return
            try:
                job.result = future.result()
                job.state = "done"
            except BrokenProcessPool:
                self._broken(job)
            except RoombotsError as exc:
                job.state, job.error = "failed", str(exc)
            except Exception as exc:  # a bug: report it on the job and in the server log
                log.exception("job %s failed", job.id)
                job.state, job.error = "failed", f"internal error: {type(exc).__name__}: {exc}"

    def _broken(self, job: Job) -> None:
        """A worker died: replace the pool (once per broken pool) and start ``job`` again; a
        job that had begun counts a try, and fails after :data:`ATTEMPTS` of them."""
        if self._pool is not None and self._pool is job.pool:
            self._pool.shutdown(wait=False, cancel_futures=True)
            self._pool = None
        if (job.folder / STARTED).exists():
            job.attempts += 1
        if job.attempts >= ATTEMPTS:
            job.state, job.error = "failed", f"the worker process died running this job ({job.attempts} tries)"
            return
        self._start(job)

    def get(self, ident: str) -> Job:
        """The job ``ident``; :class:`NotFound` when there is none."""
        with self._lock:
            job = self._jobs.get(ident)
        if job is None:
            raise NotFound(f"job {ident!r}: no such job")
        return job

    def file(self, ident: str, name: str) -> Path:
        """The path of one of a job's files (``FILES``)."""
        job = self.get(ident)
        if name not in FILES:
            raise NotFound(f"job {ident}: file {name!r}: unknown (one of {', '.join(FILES)})")
        path = job.folder / FILES[name]
        if not path.exists() or (job.state != "done" and name != "trace"):
            raise NotReady(f"job {ident}: file {name}: not written yet (job is {job.state})")
        return path

    def close(self) -> None:
        """Stop the pool (running jobs are abandoned)."""
        if self._pool is not None:
            self._pool.shutdown(wait=False, cancel_futures=True)
            self._pool = None
