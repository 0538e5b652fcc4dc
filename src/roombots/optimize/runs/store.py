"""Experiment store: one SQLite file holding runs, their evaluations and their checkpoints.

One writer (the driver), any number of readers. WAL journal, ``synchronous=FULL``; each
iteration is one transaction (its P evaluations, the optimizer checkpoint taken after it and
the run's status), so a kill -9 loses at most the iteration in flight and never leaves
evaluations without the matching checkpoint. Floats are SQLite REALs (IEEE doubles, exact);
modes and parameters are JSON (``repr`` floats round-trip exactly).

Tables (format ``roombots-runs/2``):

- ``runs(id, robot, mode, optimizer, seed, particles, iterations, settings, status, created,
  updated)``: ``settings`` is the run's whole specification as JSON (equal settings = same
  run): the robot's name and content hash (``robot_sha256``, never its file's path), the
  physics-model version, the optimizer, budget and evaluation settings; ``status`` is
  ``running`` or ``done``.
- ``evaluations(run_id, iteration, particle, modes, params, fitness, status, seconds,
  distance_m)``: ``modes`` is ``{joint: type}``, ``params`` ``{name: rad}``; fitness in m/s.
- ``checkpoints(run_id, iteration, state, created)``: the latest optimizer state of each run
  (``iteration`` = iterations told so far), replaced every iteration.

Old databases: a ``roombots-runs/1`` file (runs identified by the robot file's path) is
migrated when opened for writing: its rows are kept as they are and its format becomes /2; its
runs stay readable (``gait best``, ``gait export``, fig10 documents) but cannot be resumed
(they carry no content hash). Read-only opens read /1 files without changing them. Any other
format is refused with one line.

A process driving a run holds a lock on it (:meth:`ExperimentStore.claim`: a POSIX byte-range
lock at offset ``run id`` of ``DB-runs.lock``, released when the process ends, even by kill -9),
so a second process resuming the same run is told "run in use".
"""

from __future__ import annotations

import fcntl
import json
import os
import sqlite3
import time
from collections.abc import Iterator, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from roombots.errors import RoombotsError

STORE_FORMAT = "roombots-runs/2"
LEGACY_FORMATS = ("roombots-runs/1",)
"""Formats migrated to :data:`STORE_FORMAT` on a writable open (rows kept; runs not resumable)."""
RUNNING = "running"
DONE = "done"

_SCHEMA = """
CREATE TABLE IF NOT EXISTS meta (key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS runs (
    id INTEGER PRIMARY KEY AUTOINCREMENT,
    robot TEXT NOT NULL, mode TEXT NOT NULL, optimizer TEXT NOT NULL, seed INTEGER NOT NULL,
    particles INTEGER NOT NULL, iterations INTEGER NOT NULL,
    settings TEXT NOT NULL, status TEXT NOT NULL, created TEXT NOT NULL, updated TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS evaluations (
    run_id INTEGER NOT NULL REFERENCES runs(id), iteration INTEGER NOT NULL,
    particle INTEGER NOT NULL, modes TEXT NOT NULL, params TEXT NOT NULL, fitness REAL,
    status TEXT NOT NULL, seconds REAL NOT NULL, distance_m REAL,
    PRIMARY KEY (run_id, iteration, particle));
CREATE TABLE IF NOT EXISTS checkpoints (
    run_id INTEGER PRIMARY KEY REFERENCES runs(id), iteration INTEGER NOT NULL,
    state TEXT NOT NULL, created TEXT NOT NULL);
"""


def _now() -> str:
    return time.strftime("%Y-%m-%dT%H:%M:%S%z")


def canonical_json(value: Any) -> str:
    """JSON with sorted keys: equal settings give equal strings."""
    return json.dumps(value, sort_keys=True, allow_nan=False)


@dataclass(frozen=True, kw_only=True)
class RunRow:
    """One row of ``runs``."""

    id: int
    robot: str
    mode: str
    optimizer: str
    seed: int
    particles: int
    iterations: int
    settings: dict[str, Any]
    status: str
    created: str


@dataclass(frozen=True, kw_only=True)
class EvaluationRow:
    """One stored evaluation (fitness in m/s, parameters in rad)."""

    run_id: int
    iteration: int
    particle: int
    modes: dict[str, str]
    params: dict[str, float]
    fitness: float
    status: str
    seconds: float
    distance_m: float


class ExperimentStore:
    """The SQLite experiment database (open with :meth:`open`, close with :meth:`close`)."""

    def __init__(self, path: Path, connection: sqlite3.Connection) -> None:
        self.path = path
        self.db = connection
        self._locks: dict[int, int] = {}
        """Run id -> descriptor of the lock file, for the runs this store claimed."""

    @classmethod
    def open(cls, path: str | Path, *, create: bool = True) -> ExperimentStore:
        """Open the database at ``path`` for writing (made if absent, a /1 file migrated), or with
        ``create=False`` read-only: then nothing is created or changed (a missing file, a folder
        or a file that is not a store is one line)."""
        path = Path(path)
        if not create:
            return cls._open_read_only(path)
        if path.is_dir():
            raise RoombotsError(f"{path}: is a directory, not an experiment database")
        path.parent.mkdir(parents=True, exist_ok=True)
        try:
            db = sqlite3.connect(path, timeout=60.0, isolation_level=None)
            db.execute("PRAGMA journal_mode=WAL")
            db.execute("PRAGMA synchronous=FULL")
            db.execute("PRAGMA foreign_keys=ON")
            row = _format(db)
            if row is not None and row not in (STORE_FORMAT, *LEGACY_FORMATS):
                db.close()
                raise RoombotsError(f"{path}: format {row!r} is not {STORE_FORMAT!r} (a newer roombots wrote it?)")
            db.executescript(_SCHEMA)  # idempotent
            db.execute("BEGIN IMMEDIATE")
            if _format(db) is None:
                db.execute("INSERT OR IGNORE INTO meta VALUES ('format', ?)", (STORE_FORMAT,))
            else:
                marks = ",".join("?" * len(LEGACY_FORMATS))
                db.execute(f"UPDATE meta SET value = ? WHERE key = 'format' AND value IN ({marks})",
                           (STORE_FORMAT, *LEGACY_FORMATS))
            if db.in_transaction:
                db.execute("COMMIT")
        except sqlite3.DatabaseError as exc:
            raise RoombotsError(f"{path}: not a usable experiment database ({exc})") from None
        return cls(path, db)

    @classmethod
    def _open_read_only(cls, path: Path) -> ExperimentStore:
        if not path.exists():
            raise RoombotsError(f"{path}: no such experiment database")
        if not path.is_file():
            raise RoombotsError(f"{path}: is not a file (expected an experiment database)")
        try:
            # no -wal file: no writer is active and every commit is in the main file, which is then
            # read as immutable (a plain read-only open would create the -wal and -shm files)
            quiet = not path.with_name(path.name + "-wal").exists()
            uri = f"{path.resolve().as_uri()}?mode=ro" + ("&immutable=1" if quiet else "")
            db = sqlite3.connect(uri, uri=True, timeout=60.0, isolation_level=None)
            row = _format(db)
            if row is None:
                db.close()
                raise RoombotsError(f"{path}: not an experiment database (no format entry)")
            if row not in (STORE_FORMAT, *LEGACY_FORMATS):
                db.close()
                raise RoombotsError(f"{path}: format {row!r} is not {STORE_FORMAT!r} (a newer roombots wrote it?)")
        except sqlite3.DatabaseError as exc:
            raise RoombotsError(f"{path}: not a usable experiment database ({exc})") from None
        return cls(path, db)

    def close(self) -> None:
        """Close the connection (and release the runs this store claimed)."""
        for fd in self._locks.values():
            os.close(fd)
        self._locks.clear()
        self.db.close()

    # -- run locks ------------------------------------------------------------------------
    @property
    def lock_path(self) -> Path:
        """The lock file of the runs being driven (``DB-runs.lock``)."""
        return self.path.with_name(self.path.name + "-runs.lock")

    def claim(self, run_id: int) -> None:
        """Lock run ``run_id`` for this process until :meth:`release` or :meth:`close` (or the
        process's end); RoombotsError "run in use" if another process holds it."""
        if run_id in self._locks:
            return
        fd = os.open(self.lock_path, os.O_RDWR | os.O_CREAT, 0o644)
        try:
            fcntl.lockf(fd, fcntl.LOCK_EX | fcntl.LOCK_NB, 1, run_id)
        except OSError:
            os.close(fd)
            raise RoombotsError(f"{self.path}: run {run_id} in use: another process is writing it "
                                "(wait for it to end, or resume another run)") from None
        self._locks[run_id] = fd

    def release(self, run_id: int) -> None:
        """Give up the lock of run ``run_id`` (taken by :meth:`claim`)."""
        fd = self._locks.pop(run_id, None)
        if fd is not None:
            os.close(fd)

    def __enter__(self) -> ExperimentStore:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    # -- runs ---------------------------------------------------------------------------
    def create_run(self, settings: Mapping[str, Any]) -> int:
        """Insert a run (status ``running``); ``settings`` must hold the ``runs`` columns."""
        s = dict(settings)
        now = _now()
        cur = self.db.execute(
            "INSERT INTO runs (robot, mode, optimizer, seed, particles, iterations, settings, status,"
            " created, updated) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?)",
            (s["robot"], s["mode"], s["optimizer"], int(s["seed"]), int(s["particles"]),
             int(s["iterations"]), canonical_json(s), RUNNING, now, now))
        assert cur.lastrowid is not None
        return int(cur.lastrowid)

    def run(self, run_id: int) -> RunRow:
        """The run ``run_id`` (RoombotsError if absent)."""
        row = self.db.execute("SELECT id, robot, mode, optimizer, seed, particles, iterations, settings,"
                              " status, created FROM runs WHERE id = ?", (run_id,)).fetchone()
        if row is None:
            raise RoombotsError(f"{self.path}: run {run_id} does not exist")
        return _run_row(row)

    def runs(self) -> list[RunRow]:
        """All runs, oldest first."""
        rows = self.db.execute("SELECT id, robot, mode, optimizer, seed, particles, iterations, settings,"
                               " status, created FROM runs ORDER BY id").fetchall()
        return [_run_row(r) for r in rows]

    def latest_run(self) -> int | None:
        """Id of the newest run, None if there is none."""
        row = self.db.execute("SELECT MAX(id) FROM runs").fetchone()
        return None if row[0] is None else int(row[0])

    def find_run(self, settings: Mapping[str, Any]) -> int | None:
        """Newest run with exactly these settings, None if there is none."""
        row = self.db.execute("SELECT MAX(id) FROM runs WHERE settings = ?",
                              (canonical_json(dict(settings)),)).fetchone()
        return None if row[0] is None else int(row[0])

    # -- iterations ---------------------------------------------------------------------
    def record_iteration(self, run_id: int, rows: Sequence[EvaluationRow], *, state: Mapping[str, Any],
                         iteration: int, done: bool) -> None:
        """One transaction: the iteration's evaluations, the checkpoint after it, the status."""
        now = _now()
        state_text = json.dumps(state, allow_nan=False)
        try:
            self.db.execute("BEGIN IMMEDIATE")
            self.db.executemany(
                "INSERT INTO evaluations VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?)",
                [(run_id, r.iteration, r.particle, json.dumps(r.modes), json.dumps(r.params),
                  r.fitness, r.status, r.seconds, r.distance_m) for r in rows])
            self.db.execute("INSERT OR REPLACE INTO checkpoints VALUES (?, ?, ?, ?)",
                            (run_id, iteration, state_text, now))
            self.db.execute("UPDATE runs SET status = ?, updated = ? WHERE id = ?",
                            (DONE if done else RUNNING, now, run_id))
            self.db.execute("COMMIT")
        except BaseException:
            if self.db.in_transaction:
                self.db.execute("ROLLBACK")
            raise

    def checkpoint(self, run_id: int) -> tuple[int, dict[str, Any]] | None:
        """(iterations told, optimizer state) of the latest checkpoint, None before the first."""
        row = self.db.execute("SELECT iteration, state FROM checkpoints WHERE run_id = ?",
                              (run_id,)).fetchone()
        return None if row is None else (int(row[0]), json.loads(row[1]))

    # -- evaluations --------------------------------------------------------------------
    def evaluations(self, run_id: int | None = None) -> Iterator[EvaluationRow]:
        """Stored evaluations (of one run or all), ordered by run, iteration, particle."""
        sql = "SELECT * FROM evaluations"
        args: tuple[int, ...] = ()
        if run_id is not None:
            sql += " WHERE run_id = ?"
            args = (run_id,)
        for row in self.db.execute(sql + " ORDER BY run_id, iteration, particle", args):
            yield _evaluation_row(row)

    def count(self, run_id: int | None = None) -> int:
        """Number of stored evaluations (of one run or all)."""
        if run_id is None:
            return int(self.db.execute("SELECT COUNT(*) FROM evaluations").fetchone()[0])
        return int(self.db.execute("SELECT COUNT(*) FROM evaluations WHERE run_id = ?",
                                   (run_id,)).fetchone()[0])

    def seconds(self, run_id: int) -> float:
        """Wall time spent on the run's stored evaluations (s)."""
        row = self.db.execute("SELECT TOTAL(seconds) FROM evaluations WHERE run_id = ?", (run_id,)).fetchone()
        return float(row[0])

    def best(self, run_id: int) -> EvaluationRow | None:
        """Best evaluation of a run; ties go to the first (iteration, then particle), as in the
        optimizers, where only a strictly better fitness replaces a best."""
        row = self.db.execute(
            "SELECT * FROM evaluations WHERE run_id = ? AND fitness IS NOT NULL"
            " ORDER BY fitness DESC, iteration, particle LIMIT 1", (run_id,)).fetchone()
        return None if row is None else _evaluation_row(row)


def _format(db: sqlite3.Connection) -> str | None:
    """The ``meta`` format entry, None in an empty database (no ``meta`` table yet)."""
    if db.execute("SELECT 1 FROM sqlite_master WHERE type = 'table' AND name = 'meta'").fetchone() is None:
        return None
    row = db.execute("SELECT value FROM meta WHERE key = 'format'").fetchone()
    return None if row is None else str(row[0])


def _run_row(row: Sequence[Any]) -> RunRow:
    return RunRow(id=int(row[0]), robot=row[1], mode=row[2], optimizer=row[3], seed=int(row[4]),
                  particles=int(row[5]), iterations=int(row[6]), settings=json.loads(row[7]),
                  status=row[8], created=row[9])


def _evaluation_row(row: Sequence[Any]) -> EvaluationRow:
    return EvaluationRow(run_id=int(row[0]), iteration=int(row[1]), particle=int(row[2]),
                         modes=json.loads(row[3]), params=json.loads(row[4]),
                         fitness=float("nan") if row[5] is None else float(row[5]), status=row[6],
                         seconds=float(row[7]), distance_m=float("nan") if row[8] is None else float(row[8]))
