"""Experiment store: round trips, atomic iterations, best tie rule, export."""

from __future__ import annotations

import csv
import math
import sqlite3
from pathlib import Path

import pytest

from roombots.errors import RoombotsError
from roombots.optimize.runs.export import export_evaluations
from roombots.optimize.runs.store import DONE, RUNNING, EvaluationRow, ExperimentStore

SETTINGS = {"robot": "PER", "mode": "hybrid", "optimizer": "hybrid-pso", "seed": 3, "particles": 2,
            "iterations": 2, "fixed": []}


def _row(run_id: int, it: int, k: int, fitness: float) -> EvaluationRow:
    return EvaluationRow(run_id=run_id, iteration=it, particle=k, modes={"a": "oscillation", "b": "rotation"},
                         params={"R:a": 0.1 + k, "X:a": -math.pi, "psi:a|b": 1 / 3}, fitness=fitness,
                         status="ok", seconds=0.01, distance_m=0.5)


def test_round_trip_and_wal(tmp_path: Path) -> None:
    with ExperimentStore.open(tmp_path / "r.db") as store:
        run = store.create_run(SETTINGS)
        assert store.find_run(dict(reversed(list(SETTINGS.items())))) == run  # key order is irrelevant
        assert store.find_run(SETTINGS | {"seed": 4}) is None
        store.record_iteration(run, [_row(run, 0, 0, 0.1), _row(run, 0, 1, 0.2)], state={"it": 1},
                               iteration=1, done=False)
        assert store.run(run).status == RUNNING
        store.record_iteration(run, [_row(run, 1, 0, 0.2), _row(run, 1, 1, 0.05)], state={"it": 2},
                               iteration=2, done=True)
        assert store.run(run).status == DONE
        assert store.checkpoint(run) == (2, {"it": 2})
        rows = list(store.evaluations(run))
        assert [(r.iteration, r.particle) for r in rows] == [(0, 0), (0, 1), (1, 0), (1, 1)]
        assert rows[0].params == {"R:a": 0.1, "X:a": -math.pi, "psi:a|b": 1 / 3}  # exact floats
        best = store.best(run)
        assert best is not None and (best.iteration, best.particle) == (0, 1)  # first of the ties
        mode = store.db.execute("PRAGMA journal_mode").fetchone()[0]
        assert mode == "wal"


def test_failed_iteration_is_rolled_back(tmp_path: Path) -> None:
    with ExperimentStore.open(tmp_path / "r.db") as store:
        run = store.create_run(SETTINGS)
        store.record_iteration(run, [_row(run, 0, 0, 0.1)], state={"it": 1}, iteration=1, done=False)
        with pytest.raises(sqlite3.IntegrityError):  # duplicate key in the middle of the batch
            store.record_iteration(run, [_row(run, 1, 0, 0.3), _row(run, 0, 0, 0.1)], state={"it": 2},
                                   iteration=2, done=False)
        assert store.count(run) == 1 and store.checkpoint(run) == (1, {"it": 1})


def test_errors(tmp_path: Path) -> None:
    with pytest.raises(RoombotsError, match="no such experiment database"):
        ExperimentStore.open(tmp_path / "missing.db", create=False)
    bad = tmp_path / "bad.db"
    bad.write_bytes(b"not a database at all, just some bytes" * 100)
    with pytest.raises(RoombotsError, match="not a usable experiment database"):
        ExperimentStore.open(bad)
    with ExperimentStore.open(tmp_path / "r.db") as store, pytest.raises(RoombotsError, match="run 7"):
        store.run(7)


def test_csv_export_is_exact(tmp_path: Path) -> None:
    with ExperimentStore.open(tmp_path / "r.db") as store:
        run = store.create_run(SETTINGS)
        store.record_iteration(run, [_row(run, 0, 0, 0.1), _row(run, 0, 1, 1 / 7)], state={}, iteration=1,
                               done=False)
        assert export_evaluations(store, tmp_path / "e.csv") == 2
        with pytest.raises(RoombotsError, match=r"\.csv or \.parquet"):
            export_evaluations(store, tmp_path / "e.txt")
    rows = list(csv.DictReader((tmp_path / "e.csv").open()))
    assert float(rows[1]["fitness"]) == 1 / 7 and rows[1]["type:b"] == "rotation"
    assert float(rows[0]["X:a"]) == -math.pi and rows[0]["robot"] == "PER"
